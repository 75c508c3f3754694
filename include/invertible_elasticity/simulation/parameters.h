#ifndef invertible_elasticity_simulation_parameters_h
#define invertible_elasticity_simulation_parameters_h

#include <invertible_elasticity/contact/contact_parameters.h>
#include <invertible_elasticity/output/output_parameters.h>
#include <invertible_elasticity/solid/solid_parameters.h>
#include <invertible_elasticity/solver/solver_parameters.h>
#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <deal.II/base/parameter_handler.h>

#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Simulation
  {
    using namespace dealii;

    /**
     * Every entry of a simulation, gathered from the parts that declare and
     * read them: the solid (Dimension, Geometry, Material*, Finite element,
     * Boundary conditions, Loading, Initial state), the obstacles
     * (Contact), the time axis (Time integration), the solvers (Nonlinear
     * solver, Linear solver) and the output (Output). This aggregate owns only
     * what concerns several parts: the checks between them, the resolved
     * rigid-body constraint, and which entries define the problem.
     */
    struct Parameters
    {
      Solid::SolidParameters                     solid;
      TimeIntegration::TimeIntegrationParameters time_integration;
      Solver::NonlinearSolverParameters          nonlinear;
      Solver::LinearSolverParameters             linear;
      Output::OutputParameters                   output;
      Contact::ContactParameters                 contact;

      /// The entries that define the problem ("Material/Young's modulus =
      /// 1e6", one per entry, in the printed order): a restart must find
      /// them unchanged. Every entry of the file except those a part lists
      /// as free to change (its free_on_restart(): the end time, the step
      /// limit, IDA's and the solvers' settings, the output other than
      /// Probe points and Base name, the primary contour); an entry or
      /// section added later counts until its part lists it.
      std::vector<std::string> physics;

      /// Declare the entries of every part, and fix the order in which the
      /// sections are printed (`--print-parameters`).
      static void
      declare_parameters(ParameterHandler &prm);

      /// Read and check every entry, then the checks between parts; throws
      /// InputError naming the entry. @p also_free: entries of parts that
      /// are not the simulation's (the primary contour) that a restart may
      /// change too.
      void
      parse_parameters(ParameterHandler               &prm,
                       const std::vector<std::string> &also_free = {});

      /// Whether the mean translation and rotation of the displacement are
      /// held by a penalty: `Rigid body constraint = on`, or `auto` for a
      /// static problem without a Dirichlet boundary and without contact
      /// (obstacles hold the body, or the problem is the user's to fix).
      bool
      rigid_body_constraint() const;

      /// Whether the body may move rigidly without any constraint holding
      /// it (the dynamic schemes, the penalty, or obstacles): the solid then
      /// does not check that its Dirichlet boundaries fix the rigid motions.
      bool
      free_body() const;

      /// The entries every part lists as free to change on a restart.
      static std::vector<std::string>
      free_on_restart();

      /// Whether @p path ("Material/Tangent projection") is one of the
      /// entries parse_parameters() took as free to change on a restart
      /// (an entry, or inside a free section).
      bool
      is_free_on_restart(const std::string &path) const;

      /// The entries added to the program after checkpoints were first
      /// written that change nothing at the value given here (the
      /// behaviour before them): a restart from an older checkpoint that
      /// lacks one is accepted at that value (Output::check_same_problem).
      static std::map<std::string, std::string>
      added_entries();

    private:
      /// free_on_restart() and parse_parameters()'s also_free.
      std::vector<std::string> free_entries;

      /// Refuse inputs whose products in the assembly (rho g, rho / dt^2)
      /// would overflow a double, naming the entry.
      void
      check_scales() const;
    };
  } // namespace Simulation
} // namespace InvertibleElasticity

#endif
