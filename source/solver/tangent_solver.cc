#include <invertible_elasticity/solver/tangent_solver.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <stdexcept>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using TrilinosVector = TrilinosWrappers::MPI::Vector;

    namespace
    {
      /// \f$K + c\,ZZ^T\f$ as an operator for deal.II's Krylov solvers.
      class TangentOperator
      {
      public:
        const TrilinosWrappers::SparseMatrix *matrix      = nullptr;
        const std::vector<TrilinosVector>    *z           = nullptr;
        double                                coefficient = 0.;

        void
        vmult(TrilinosVector &dst, const TrilinosVector &src) const
        {
          matrix->vmult(dst, src);
          if (z != nullptr)
            for (const auto &zk : *z)
              dst.add(coefficient * (zk * src), zk);
        }
      };

      /// A preconditioner that applies a direct solver.
      class DirectPreconditioner
      {
      public:
        TrilinosWrappers::SolverDirect *solver = nullptr;

        void
        vmult(TrilinosVector &dst, const TrilinosVector &src) const
        {
          solver->solve(dst, src);
        }
      };
    } // namespace



    struct TangentSolver::Data
    {
      TangentOperator                                 op;
      TrilinosWrappers::PreconditionAMG               amg;
      std::unique_ptr<Epetra_MultiVector>             modes;
      SolverControl                                   direct_control;
      std::unique_ptr<TrilinosWrappers::SolverDirect> direct;
    };



    TangentSolver::TangentSolver(const LinearSolverParameters &parameters)
      : parameters(parameters)
      , data(std::make_unique<Data>())
    {}



    TangentSolver::~TangentSolver() = default;



    void
    TangentSolver::initialize(
      const TrilinosWrappers::SparseMatrix &matrix,
      const std::vector<TrilinosVector>    &near_null_space,
      const std::vector<TrilinosVector>    &low_rank_vectors,
      const double                          low_rank_coefficient,
      const unsigned int                    n_components,
      const bool                            higher_order_elements)
    {
      data->op.matrix = &matrix;
      data->op.z      = low_rank_vectors.empty() ? nullptr : &low_rank_vectors;
      data->op.coefficient = low_rank_coefficient;

      if (parameters.type == "direct")
        {
          data->direct = std::make_unique<TrilinosWrappers::SolverDirect>(
            data->direct_control,
            TrilinosWrappers::SolverDirect::AdditionalData(false,
                                                           "Amesos_Klu"));
          data->direct->initialize(matrix);
          return;
        }

      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.elliptic              = true;
      amg_data.higher_order_elements = higher_order_elements;
      amg_data.smoother_sweeps       = parameters.smoother_sweeps;
      amg_data.aggregation_threshold = parameters.aggregation_threshold;
      Teuchos::ParameterList              ml_list;
      std::unique_ptr<Epetra_MultiVector> unused;
      amg_data.set_parameters(ml_list, unused, matrix);

      std::size_t n_modes = 0;
      if (parameters.near_null_space == "translations")
        n_modes = n_components;
      else if (parameters.near_null_space == "rigid body modes")
        n_modes = near_null_space.size();
      n_modes = std::min(n_modes, near_null_space.size());
      if (n_modes > 0)
        {
          // deal.II 9.4's PreconditionAMG takes only constant modes; the
          // rotations go through ML's "pre-computed" null space instead.
          const Epetra_Map &map = matrix.trilinos_matrix().DomainMap();
          data->modes = std::make_unique<Epetra_MultiVector>(map, n_modes);
          for (std::size_t k = 0; k < n_modes; ++k)
            {
              const Epetra_MultiVector &v =
                near_null_space[k].trilinos_vector();
              AssertThrow(v.MyLength() == map.NumMyElements(),
                          ExcInternalError());
              for (int i = 0; i < v.MyLength(); ++i)
                (*data->modes)[k][i] = v[0][i];
            }
          ml_list.set("PDE equations", static_cast<int>(n_components));
          ml_list.set("null space: type", "pre-computed");
          ml_list.set("null space: dimension", static_cast<int>(n_modes));
          ml_list.set("null space: vectors", data->modes->Values());
        }
      data->amg.initialize(matrix, ml_list);
    }



    unsigned int
    TangentSolver::solve(const TrilinosVector &rhs, TrilinosVector &x)
    {
      if (parameters.type == "direct" && data->op.z == nullptr)
        {
          data->direct->solve(x, rhs);
          return 1;
        }

      SolverControl control(parameters.max_iterations,
                            parameters.relative_tolerance * rhs.l2_norm(),
                            false,
                            false);
      try
        {
          if (parameters.type == "direct")
            {
              DirectPreconditioner preconditioner;
              preconditioner.solver = data->direct.get();
              SolverCG<TrilinosVector> cg(control);
              cg.solve(data->op, x, rhs, preconditioner);
            }
          else if (parameters.type == "cg")
            {
              SolverCG<TrilinosVector> cg(control);
              cg.solve(data->op, x, rhs, data->amg);
            }
          else
            {
              SolverGMRES<TrilinosVector> gmres(
                control, SolverGMRES<TrilinosVector>::AdditionalData(100));
              gmres.solve(data->op, x, rhs, data->amg);
            }
        }
      catch (const SolverControl::NoConvergence &e)
        {
          throw std::runtime_error(
            "the linear solver (" + parameters.type + ") did not converge in " +
            std::to_string(e.last_step) + " iterations (residual " +
            std::to_string(e.last_residual) + ")");
        }
      return control.last_step();
    }
  } // namespace Solver
} // namespace InvertibleElasticity
