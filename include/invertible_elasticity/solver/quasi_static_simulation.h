#ifndef invertible_elasticity_solver_quasi_static_simulation_h
#define invertible_elasticity_solver_quasi_static_simulation_h

#include <invertible_elasticity/material/hyperelastic_material.h>
#include <invertible_elasticity/solver/nonlinear_solvers.h>
#include <invertible_elasticity/solver/simulation_parameters.h>
#include <invertible_elasticity/solver/tangent_solver.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solver
  {
    /// A run that stopped because a load step did not converge even after
    /// the allowed step halvings (exit status 4).
    class SolverFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * The quasi-static finite-element simulation: minimizes (or, for the
     * stress-only IFE extension, zeroes the gradient of) the total energy
     * \f$E(u) = \int_\Omega \Psi(I + \nabla u) - b\cdot u\,dX - \int_{\Gamma_t}
     * t\cdot u\,dS\f$ over displacements that satisfy the Dirichlet data, at
     * each pseudo-time of the load stepping. The mesh is distributed with
     * p4est (hexahedra) or as a fully distributed triangulation (simplices);
     * vectors and matrices are Trilinos'.
     *
     * Read top to bottom: setup (mesh, element, constraints, materials,
     * loads), the initial state, the load-step loop with step halving, and
     * the NonlinearProblem functions the nonlinear solvers call. Output and
     * postprocessing are in quasi_static_output.cc.
     */
    template <int dim>
    class QuasiStaticSimulation : public NonlinearProblem
    {
    public:
      /// Build everything from @p parameters (@p prm is needed for the
      /// models' own entries). Throws InputError for input the mesh
      /// contradicts (an unknown boundary id, ...); writes nothing.
      QuasiStaticSimulation(const SimulationParameters &parameters,
                            ParameterHandler           &prm,
                            const MPI_Comm              communicator);
      ~QuasiStaticSimulation() override;

      /// Run the load steps and write the results; throws SolverFailure.
      void
      run();

      void
      reinit_vector(VectorType &v) const override;
      bool
      has_energy() const override;
      bool
      energy(const VectorType &u, double &value) override;
      bool
      residual(const VectorType &u, VectorType &r) override;
      void
      setup_jacobian(const VectorType &u) override;
      bool
      project_tangent() override;
      unsigned int
      solve_jacobian(const VectorType &rhs, VectorType &x) override;

    private:
      /// Reduced quantities of a state, for the progress line, the
      /// statistics and the output.
      struct StateSummary
      {
        double       elastic_energy = 0.;
        unsigned int inverted_cells = 0;
        double       min_J          = 0.;
      };

      /// Per-step record for statistics.csv.
      struct StepRecord
      {
        unsigned int step              = 0;
        double       time              = 0.;
        double       dt                = 0.;
        unsigned int newton_iterations = 0;
        unsigned int linear_iterations = 0;
        double       wall_seconds      = 0.;
      };

      void
      make_mesh();
      void
      setup_system();
      void
      setup_materials(ParameterHandler &prm);
      void
      setup_loads();
      void
      setup_rigid_body_constraint();
      void
      set_initial_state();
      /// The first guess of the load step that ends at @p t: one
      /// linearized step that carries the Dirichlet increment into the body.
      /// Returns the norm of that step's right-hand side (the force scale
      /// of the step).
      double
      predict(const double t);
      /// The near null space handed to AMG at the state @p u.
      std::vector<VectorType>
      near_null_space_for(const VectorType &u) const;
      /// Write the Dirichlet values at @p t into @p u.
      void
      apply_boundary_values(const double t, VectorType &u) const;

      /**
       * One pass over the locally owned cells: the energy (if @p energy),
       * the residual (if @p residual; with the constrained rows zeroed
       * when @p apply_constraints) and the tangent (if @p assemble_matrix).
       * With @p predictor_constraints (inhomogeneous, matrix and residual
       * together) their inhomogeneities enter the right-hand side.
       * Returns false, collectively, where the material is undefined.
       */
      bool
      assemble(
        const VectorType                &u,
        double                          *energy,
        VectorType                      *residual,
        const bool                       assemble_matrix,
        const bool                       apply_constraints     = true,
        const AffineConstraints<double> *predictor_constraints = nullptr);

      /// Call @p f(X, x, c) for every locally owned DoF with reference
      /// support point X, current position x (with @p displacement, or X
      /// when it is null) and component c, and store the result in @p v.
      void
      set_nodal_values(const std::function<double(const Point<dim> &,
                                                  const Point<dim> &,
                                                  const unsigned int)> &f,
                       const VectorType *displacement,
                       VectorType       &v) const;

      /// The nodal interpolant of the vector function @p f (of the
      /// reference coordinates) in @p v.
      void
      interpolate(const Function<dim> &f, VectorType &v) const;

      /// Hand the tangent at @p u to the tangent solver (its near null
      /// space, if the AMG hierarchy is rebuilt, is computed at @p u).
      void
      initialize_tangent_solver(const VectorType &u);

      /// The dim translations and the rotations about the centroid, at the
      /// current positions for @p displacement (or the reference positions).
      std::vector<VectorType>
      rigid_body_modes(const VectorType *displacement) const;

      StateSummary
      summarize(const VectorType &u, const bool fill_cell_data);
      void
      prepare_output_folder();
      /// The fields of the solution at @p step, with the cell data of the
      /// last summarize(solution, true).
      void
      write_output(const unsigned int step, const double t);
      void
      write_statistics(const StepRecord &record, const StateSummary &summary);
      void
      report_final_state(const StateSummary &summary);
      void
      publish_output_folder();

      const MPI_Comm              communicator;
      const SimulationParameters &parameters;
      ConditionalOStream          pcout;
      TimerOutput                 timer;

      std::unique_ptr<Triangulation<dim>> triangulation;
      bool                                simplex = false;
      std::unique_ptr<FiniteElement<dim>> fe;
      std::unique_ptr<Mapping<dim>>       mapping;
      Quadrature<dim>                     quadrature;
      Quadrature<dim - 1>                 face_quadrature;
      Quadrature<dim>                     center_quadrature;
      DoFHandler<dim>                     dof_handler;
      IndexSet                            locally_owned_dofs;
      IndexSet                            locally_relevant_dofs;
      AffineConstraints<double>           zero_constraints;
      double                              mean_cell_size = 1.;

      TrilinosWrappers::SparseMatrix tangent_matrix;
      VectorType                     solution;
      VectorType                     ghosted;
      TangentSolver                  tangent_solver;
      VectorType                     tangent_state;

      std::vector<Material::HyperelasticMaterial<dim>> materials;
      /// The same materials with the blocks projection where `Tangent
      /// projection = adaptive`, used by project_tangent().
      std::vector<Material::HyperelasticMaterial<dim>> projected_materials;
      bool                                       adaptive_projection   = false;
      bool                                       use_projected_tangent = false;
      unsigned int                               n_projected_tangents  = 0;
      std::map<types::material_id, unsigned int> material_of_id;
      bool                                       energy_defined     = true;
      double                                     max_youngs_modulus = 0.;

      std::unique_ptr<FunctionParser<dim>>              body_force;
      std::vector<std::unique_ptr<FunctionParser<dim>>> tractions;
      std::map<types::boundary_id, unsigned int>        traction_of_boundary;
      std::vector<std::unique_ptr<FunctionParser<dim>>> dirichlet_functions;
      double                                            time = 0.;

      /// The rigid body constraint: orthonormal Z and the coefficient c of
      /// the penalty \f$\frac{c}{2}|Z^T(u - u_0)|^2\f$.
      bool                    rigid_body_constraint = false;
      std::vector<VectorType> rigid_modes;
      double                  rigid_penalty = 0.;
      VectorType              initial_displacement;

      std::string                                 partial_folder;
      std::vector<std::pair<double, std::string>> pvd_records;
      Vector<float> cell_J, cell_inverted, cell_energy_density, cell_material,
        cell_rank;
      std::vector<Vector<float>> cell_singular_values;
      unsigned int last_written_step = numbers::invalid_unsigned_int;
    };

    /// The FunctionParser of a vector expression of x, y, (z), t (entries
    /// are checked while parsing; @p entry names it in messages).
    template <int dim>
    std::unique_ptr<FunctionParser<dim>>
    make_vector_function(const std::string &expression,
                         const std::string &entry);

    /// Build and run the simulation of @p parameters in their dimension.
    void
    run_quasi_static_simulation(const SimulationParameters &parameters,
                                ParameterHandler           &prm,
                                const MPI_Comm              communicator);
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
