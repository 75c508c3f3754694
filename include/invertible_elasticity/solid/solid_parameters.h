#ifndef invertible_elasticity_solid_solid_parameters_h
#define invertible_elasticity_solid_solid_parameters_h

#include <invertible_elasticity/material/material_assignment.h>
#include <invertible_elasticity/mesh/mesh_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solid
  {
    using namespace dealii;

    /// `subsection Finite element`.
    struct FiniteElementParameters
    {
      /// Degree of FE_Q (hexahedra) or FE_SimplexP (simplices): 1 or 2.
      unsigned int degree = 1;
      /// Points per direction of the Gauss rule; 0 means degree + 1.
      unsigned int quadrature_points = 0;
      /// `Quadrature rule`: Gauss, or Gauss-Lobatto (tensor-product cells
      /// only), whose points include the vertices.
      bool gauss_lobatto = false;
      /// `Cell cache (MiB)`: the memory per rank the assembly may keep
      /// each cell's reference data in (shape gradients, JxW, matrix
      /// positions); 0 evaluates them anew on every assembly.
      double cell_cache_mib = 2048.;
      /// `Threads`: threads per MPI rank for the assembly's cell loop; 0:
      /// the cores of the node divided among its ranks.
      unsigned int threads = 1;

      /// Declare the entries of `subsection Finite element`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// The entries a restart may change: the cache's budget and the
      /// threads, which change no result (the threads: its round-off).
      static std::vector<std::string>
      free_on_restart();
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);
    };

    /// One `subsection Dirichlet k`: a prescribed displacement on some
    /// boundary ids and components.
    struct DirichletBoundary
    {
      /// The subsection it comes from ("Dirichlet 3"), for messages.
      std::string                     section;
      std::vector<types::boundary_id> boundary_ids;
      /// Points (dim coordinates each) at mesh vertices whose displacement
      /// is prescribed too: a point-like support or a pulled vertex.
      std::vector<std::vector<double>> vertices;
      /// Which of x, y, z are prescribed.
      std::vector<bool> components;
      /// dim muParser expressions of x, y, (z,) t, separated by ';'.
      std::string displacement;
    };

    /// One `subsection Traction k`: a nominal (reference) traction.
    struct TractionBoundary
    {
      /// The subsection it comes from ("Traction 2"), for messages.
      std::string                     section;
      std::vector<types::boundary_id> boundary_ids;
      std::string                     traction;
    };

    /// `Boundary conditions/Rigid body constraint`, as given.
    enum class RigidBodyConstraint
    {
      automatic,
      on,
      off
    };

    /// `subsection Boundary conditions`: the used `Dirichlet k` and
    /// `Traction k` subsections (an unused one is checked too).
    struct BoundaryParameters
    {
      /// Largest number of `Dirichlet k` and `Traction k` subsections.
      static constexpr unsigned int max_dirichlet_boundaries = 6;
      static constexpr unsigned int max_traction_boundaries  = 4;

      std::vector<DirichletBoundary> dirichlet;
      std::vector<TractionBoundary>  traction;
      /// Whether the mean translation and rotation of the displacement are
      /// to be held; `auto` is resolved by the simulation, which knows the
      /// scheme (Simulation::Parameters::rigid_body_constraint()).
      RigidBodyConstraint rigid_body_constraint =
        RigidBodyConstraint::automatic;

      /// Declare the entries of `subsection Boundary conditions`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them in @p dim dimensions; throws InputError naming
      /// the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);
    };

    /// `subsection Loading`: the body force and gravity. (Its older entries
    /// End time and Time step belong to the time axis:
    /// TimeIntegration::TimeIntegrationParameters.)
    struct LoadingParameters
    {
      std::string body_force;
      /// The acceleration of gravity (m/s^2), dim numbers.
      std::vector<double> gravity;

      /// Declare Gravity and Body force in `subsection Loading`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);
    };

    /// `Initial state/Type`.
    enum class InitialStateType
    {
      rest,
      displacement,
      collapsed,
      scattered
    };

    /// `subsection Initial state`.
    struct InitialStateParameters
    {
      InitialStateType type = InitialStateType::rest;
      std::string      displacement;
      /// dim expressions of x, y, (z), or empty (at rest).
      std::string velocity;
      /// Velocity by material ids: a velocity (dim numbers) per material
      /// id, in place of the expression at the nodes of those ids' cells.
      std::map<unsigned int, std::vector<double>> velocity_by_material;
      std::vector<double>                         collapse_point;
      /// Box of the scattered vertices; empty: the mesh's bounding box.
      std::vector<double> scatter_lower, scatter_upper;
      unsigned int        seed = 1;

      /// Declare the entries of `subsection Initial state`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);
    };

    /**
     * Everything the discretized body is built from: `Dimension`, the
     * subsections Geometry, Material (and Material k), Finite element,
     * Boundary conditions, Loading (Gravity, Body force) and Initial state,
     * each declared and read by its own struct. Nothing about time,
     * solvers or output.
     */
    struct SolidParameters
    {
      unsigned int                 dimension = 3;
      Mesh::MeshParameters         mesh;
      Material::MaterialAssignment materials;
      FiniteElementParameters      finite_element;
      BoundaryParameters           boundary;
      LoadingParameters            loading;
      InitialStateParameters       initial_state;

      /// Declare `Dimension` and the subsections above.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace Solid
} // namespace InvertibleElasticity

#endif
