#ifndef invertible_elasticity_solver_simulation_parameters_h
#define invertible_elasticity_solver_simulation_parameters_h

#include <invertible_elasticity/material/material_parameters.h>
#include <invertible_elasticity/mesh/mesh_parameters.h>
#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using namespace dealii;

    /// Largest number of `Dirichlet k` and `Traction k` subsections, and of
    /// extra `Material k` subsections.
    constexpr unsigned int max_dirichlet_boundaries = 6;
    constexpr unsigned int max_traction_boundaries  = 4;
    constexpr unsigned int max_extra_materials      = 3;

    /// `subsection Finite element`.
    struct FiniteElementParameters
    {
      /// Degree of FE_Q (hexahedra) or FE_SimplexP (simplices): 1 or 2.
      unsigned int degree = 1;
      /// Points per direction of the Gauss rule; 0 means degree + 1.
      unsigned int quadrature_points = 0;

      /// Declare the entries of `subsection Finite element` (in it).
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(const ParameterHandler &prm);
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

    /// `subsection Boundary conditions`.
    struct BoundaryParameters
    {
      std::vector<DirichletBoundary> dirichlet;
      std::vector<TractionBoundary>  traction;
      /// Whether the mean translation and rotation of the displacement are
      /// held (`Rigid body constraint`; auto resolved while parsing: on for
      /// a static problem without Dirichlet boundary).
      bool rigid_body_constraint = false;
    };

    /// `subsection Loading`: the body force and gravity.
    struct LoadingParameters
    {
      std::string body_force;
      /// The acceleration of gravity (m/s^2), dim numbers.
      std::vector<double> gravity;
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
      std::string         velocity;
      std::vector<double> collapse_point;
      /// Box of the scattered vertices; empty: the mesh's bounding box.
      std::vector<double> scatter_lower, scatter_upper;
      unsigned int        seed = 1;
    };

    /// `Nonlinear solver/Method`.
    enum class NonlinearMethod
    {
      /// Our Newton on the energy, with a backtracking line search.
      newton,
      /// SUNDIALS KINSOL on the residual.
      kinsol
    };

    /// `Nonlinear solver/KINSOL strategy`.
    enum class KinsolStrategy
    {
      newton,
      linesearch
    };

    /// `subsection Nonlinear solver`.
    struct NonlinearSolverParameters
    {
      NonlinearMethod method              = NonlinearMethod::newton;
      KinsolStrategy  kinsol_strategy     = KinsolStrategy::linesearch;
      unsigned int    max_iterations      = 50;
      double          absolute_tolerance  = 1e-10;
      double          relative_tolerance  = 1e-9;
      unsigned int    jacobian_interval   = 1;
      double          minimum_step_length = 1e-6;
      unsigned int    max_step_halvings   = 6;
      /// Not an entry: the round-off level of the residual (N), set by the
      /// stepper to 1e-12 E_max |body|^((dim-1)/dim). Where it is positive
      /// the absolute tolerance is at most 1e-6 of the step's force scale
      /// (but not below this floor): a fixed tolerance in newtons would
      /// stop a micrometre body or a soft material after one iteration.
      double force_floor = 0.;

      /// Declare the entries of `subsection Nonlinear solver` (in it).
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(const ParameterHandler &prm);
    };

    /// `Linear solver/Type`.
    enum class LinearSolverType
    {
      cg,
      gmres,
      /// Amesos KLU.
      direct
    };

    /// `Linear solver/Near null space`: what AMG is told.
    enum class NearNullSpace
    {
      none,
      translations,
      rigid_body_modes
    };

    /// `subsection Linear solver`.
    struct LinearSolverParameters
    {
      LinearSolverType type                  = LinearSolverType::cg;
      double           relative_tolerance    = 1e-8;
      unsigned int     max_iterations        = 1000;
      NearNullSpace    near_null_space       = NearNullSpace::rigid_body_modes;
      double           aggregation_threshold = 1e-4;
      unsigned int     smoother_sweeps       = 2;
      /// Keep the AMG hierarchy across Newton iterations while it works.
      bool reuse_preconditioner = true;

      /// Declare the entries of `subsection Linear solver` (in it).
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(const ParameterHandler &prm);
    };

    /// `subsection Output`.
    struct OutputParameters
    {
      std::string  folder    = "results";
      std::string  base_name = "solution";
      unsigned int interval  = 1;
      /// Write a checkpoint every this many steps (IDA: outputs); 0: never.
      unsigned int checkpoint_interval = 0;
      /// Write the fields every this much time instead (0: by steps).
      double time_interval = 0.;
      /// Points (reference coordinates, dim numbers each) whose
      /// displacement and velocity go to probes.csv every step.
      std::vector<std::vector<double>> probe_points;
      bool                             write_vtu = true;
      /// Optional exact displacement (dim expressions of x, y, (z,) t):
      /// the largest nodal error against it is printed at the end.
      std::string reference_displacement;
      bool        timer_summary = true;
      /// Output/Require no inverted elements: a run that ends with a cell
      /// inverted at a quadrature point or a vertex exits with status 6 and
      /// leaves its results in FOLDER.partial (not published).
      bool require_no_inverted = false;

      /// Declare the entries of `subsection Output` (in it).
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(const ParameterHandler &prm, const unsigned int dim);
    };

    /**
     * Every entry of a simulation's parameter file: `Dimension`, the
     * subsections Geometry, Finite element, Material (and Material 1..3 for
     * further material ids), Boundary conditions (Dirichlet 1..6, Traction
     * 1..4), Loading, Initial state, Nonlinear solver, Linear solver and
     * Output.
     */
    struct SimulationParameters
    {
      unsigned int            dimension = 3;
      Mesh::MeshParameters    mesh;
      FiniteElementParameters finite_element;
      /// The material of each listed material id; `default_material` holds
      /// for every other id.
      Material::MaterialParameters               default_material;
      std::map<types::material_id, unsigned int> material_of_id;
      std::vector<Material::MaterialParameters>  extra_materials;
      /// The subsection ("Material k") each of extra_materials comes from.
      std::vector<std::string>                   extra_material_sections;
      BoundaryParameters                         boundary;
      LoadingParameters                          loading;
      TimeIntegration::TimeIntegrationParameters time_integration;
      InitialStateParameters                     initial_state;
      NonlinearSolverParameters                  nonlinear;
      LinearSolverParameters                     linear;
      OutputParameters                           output;
      /// The entries that define the problem ("Material/Young's modulus =
      /// 1e6", one per entry, in the file's order): a restart must find
      /// them unchanged. Everything in Dimension, Geometry, Finite element,
      /// Material*, Boundary conditions, Loading, Initial state, and
      /// Time integration's Scheme, Mass matrix and Rayleigh coefficients,
      /// and Output's Probe points and Base name (their series go on); not
      /// the end time or step size, the solvers or the other output.
      std::vector<std::string> physics;

      /// Declare the entries of the subsections above (not Dimension,
      /// Geometry and Material, which declare_program_parameters declares).
      static void
      declare_parameters(ParameterHandler &prm);

      /// Read and check every entry; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);

    private:
      /// Refuse inputs whose products in the assembly (rho g, rho / dt^2)
      /// would overflow a double, naming the entry.
      void
      check_scales() const;
    };

    /// The constants the expressions know: pi.
    std::map<std::string, double>
    expression_constants();

    /// "x,y,t" or "x,y,z,t": the variables of the expressions.
    std::string
    expression_variables(const unsigned int dim);

    /// Split a vector expression at ';' into exactly @p n_components parts;
    /// throws InputError naming @p entry otherwise.
    std::vector<std::string>
    split_vector_expression(const std::string &expression,
                            const unsigned int n_components,
                            const std::string &entry);
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
