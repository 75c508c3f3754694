#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/tangent_solver.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>

#include <Amesos.h>
#include <Amesos_BaseSolver.h>
#include <Epetra_CrsGraph.h>
#include <Epetra_CrsGraphData.h>
#include <Epetra_CrsMatrix.h>
#include <Epetra_LinearProblem.h>
#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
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

      /**
       * A sparse direct factorization through Amesos, with its symbolic
       * part (KLU: the block triangular form and the fill-reducing
       * ordering; MUMPS: the analysis) kept while the matrix is the same
       * object with the same graph: the tangent's sparsity pattern does
       * not change from one Newton iteration to the next (the symbolic
       * part was 12 % of Fig. 10's factorizations, doc/benchmarks.md).
       * Whether the matrix is the same is decided on every rank and
       * agreed on (the factorizations are collective).
       */
      class DirectFactorization
      {
      public:
        /// Factorize @p matrix with Amesos' @p solver_name ("Amesos_Klu",
        /// "Amesos_Mumps"); throws SolverFailure when it is singular.
        void
        factorize(const TrilinosWrappers::SparseMatrix &matrix,
                  const std::string                    &solver_name)
        {
          const Epetra_CrsMatrix &A = matrix.trilinos_matrix();
          const bool              same =
            Utilities::MPI::min(same_matrix(A) && solver_name == name ? 1 : 0,
                                matrix.get_mpi_communicator()) == 1;
          if (!same)
            {
              solver.reset();
              problem = std::make_unique<Epetra_LinearProblem>();
              problem->SetOperator(const_cast<Epetra_CrsMatrix *>(&A));
              Amesos factory;
              solver.reset(factory.Create(solver_name.c_str(), *problem));
              AssertThrow(solver != nullptr, ExcInternalError());
              Teuchos::ParameterList list;
              list.set("MaxProcs", -3); // MUMPS: all ranks
              solver->SetParameters(list);
              if (solver->SymbolicFactorization() != 0)
                {
                  solver.reset();
                  throw SolverFailure("the direct solver's symbolic "
                                      "factorization failed");
                }
              name    = solver_name;
              matrix_ = &A;
              graph   = A.Graph().DataPtr();
              nnz     = A.NumGlobalNonzeros64();
              rows    = A.NumMyRows();
              ++n_symbolic;
            }
          if (solver->NumericFactorization() != 0)
            throw SolverFailure("the direct solver found the tangent "
                                "singular");
          ++n_numeric;
        }

        void
        solve(TrilinosVector &x, const TrilinosVector &b) const
        {
          problem->SetLHS(&x.trilinos_vector());
          problem->SetRHS(const_cast<Epetra_MultiVector *>(
            static_cast<const Epetra_MultiVector *>(&b.trilinos_vector())));
          const int ierr = solver->Solve();
          problem->SetLHS(nullptr);
          problem->SetRHS(nullptr);
          if (ierr != 0)
            throw SolverFailure("the direct solve failed (Amesos error " +
                                std::to_string(ierr) + ")");
        }

        /// Also the preconditioner of GMRES with the low-rank term.
        void
        vmult(TrilinosVector &dst, const TrilinosVector &src) const
        {
          solve(dst, src);
        }

        void
        release()
        {
          solver.reset();
          problem.reset();
          matrix_ = nullptr;
          graph   = nullptr;
        }

        unsigned int n_symbolic = 0;
        unsigned int n_numeric  = 0;

      private:
        bool
        same_matrix(const Epetra_CrsMatrix &A) const
        {
          return solver != nullptr && matrix_ == &A &&
                 graph == A.Graph().DataPtr() &&
                 nnz == A.NumGlobalNonzeros64() && rows == A.NumMyRows();
        }

        std::unique_ptr<Epetra_LinearProblem> problem;
        std::unique_ptr<Amesos_BaseSolver>    solver;
        std::string                           name;
        const Epetra_CrsMatrix               *matrix_ = nullptr;
        const Epetra_CrsGraphData            *graph   = nullptr;
        long long                             nnz     = -1;
        int                                   rows    = -1;
      };



      /// The decades of residual reduction a relative tolerance asks for
      /// (at least one).
      double
      decades_of(const double tolerance)
      {
        return std::max(-std::log10(tolerance), 1.);
      }
    } // namespace



    struct TangentSolver::Data
    {
      TangentOperator                     op;
      TrilinosWrappers::PreconditionAMG   amg;
      std::unique_ptr<Epetra_MultiVector> modes;
      DirectFactorization                 direct;
      /// What initialize() chose (Type = auto decides by size).
      LinearSolverType type = LinearSolverType::cg;

      std::function<std::vector<TrilinosVector>()> near_null_space;
      unsigned int                                 n_components = 1;
      bool                                         higher_order = false;
      /// The state of the AMG hierarchy: built at all, built for an
      /// earlier matrix, not yet used since built; CG iterations per
      /// decade of residual reduction of the first solve since.
      bool         amg_built        = false;
      bool         stale            = false;
      bool         just_built       = false;
      double       rate_after_build = 0.;
      unsigned int n_builds         = 0;

      /// The most CG iterations a kept hierarchy may take for a solve
      /// over @p decades of residual reduction (@p configured: the decades
      /// of the configured tolerance) before it is rebuilt: max(5, 50 %)
      /// more per decade than right after it was built, or as many more as
      /// a set-up costs (@p setup_cost, in CG iterations), since up to
      /// there keeping it is the cheaper choice.
      unsigned int
      reuse_limit(const double configured,
                  const double decades,
                  const double setup_cost) const
      {
        const double per_decade =
          std::max(rate_after_build + 5. / configured, 1.5 * rate_after_build) +
          1e-12 * rate_after_build;
        // Clamped in doubles before the cast: a huge Maximum iterations
        // times many decades must not overflow it.
        return static_cast<unsigned int>(std::min(
          std::max({1.,
                    std::floor(per_decade * decades),
                    std::floor(rate_after_build * decades + setup_cost)}),
          static_cast<double>(std::numeric_limits<unsigned int>::max())));
      }
    };



    TangentSolver::TangentSolver(const LinearSolverParameters &parameters)
      : parameters(parameters)
      , data(std::make_unique<Data>())
    {
      data->type = parameters.type;
    }



    TangentSolver::~TangentSolver() = default;



    bool
    TangentSolver::initialize(
      const TrilinosWrappers::SparseMatrix               &matrix,
      const std::function<std::vector<TrilinosVector>()> &near_null_space,
      const std::vector<TrilinosVector>                  &low_rank_vectors,
      const double                                        low_rank_coefficient,
      const unsigned int                                  n_components,
      const bool                                          higher_order_elements)
    {
      data->op.matrix = &matrix;
      data->op.z      = low_rank_vectors.empty() ? nullptr : &low_rank_vectors;
      data->op.coefficient  = low_rank_coefficient;
      data->near_null_space = near_null_space;
      data->n_components    = n_components;
      data->higher_order    = higher_order_elements;

      data->type = parameters.type;
      if (data->type == LinearSolverType::automatic)
        {
          // Measured (doc/benchmarks.md, "The linear solver by size"): a
          // KLU factorization costs less than an AMG set-up and its CG
          // solves up to about 50 000 nonzeros in 2D, 25 000 in 3D. With the
          // rigid body constraint's low-rank term, the factorization
          // preconditions GMRES (solve()).
          const bool small =
            static_cast<unsigned long long>(matrix.n_nonzero_elements()) <=
            parameters.direct_limit[n_components == 3 ? 1 : 0];
          if (small)
            data->type = LinearSolverType::direct;
          else
            data->type = parameters.indefinite_tangent ?
                           LinearSolverType::gmres :
                           LinearSolverType::cg;
        }
      if (data->type == LinearSolverType::direct)
        {
          data->direct.factorize(matrix,
                                 parameters.direct_solver ==
                                     DirectSolver::mumps ?
                                   "Amesos_Mumps" :
                                   "Amesos_Klu");
          return true;
        }

      // Keep the AMG hierarchy of an earlier tangent while CG needs at most
      // a few more iterations than right after it was built: its set-up
      // costs several solves (doc/benchmarks.md). Counted per decade of
      // residual reduction, since an inexact Newton asks for different
      // tolerances: 5 more iterations over the decades of the configured
      // tolerance, or 50 % more (the iteration counts themselves where
      // every solve is to the configured tolerance). solve() cuts a kept
      // hierarchy's iterations off at that limit and rebuilds it (contact
      // squeezes, where the tangent changes from one Newton iteration to
      // the next: a kept hierarchy needed 15 times the iterations of a
      // fresh one, doc/benchmarks.md), so a hierarchy that is still there
      // has met it in its last solve.
      const bool reuse = parameters.reuse_preconditioner && data->amg_built;
      data->stale      = reuse;
      if (reuse)
        return false;
      build_preconditioner();
      return true;
    }



    void
    TangentSolver::build_preconditioner()
    {
      const TrilinosWrappers::SparseMatrix &matrix = *data->op.matrix;
      TrilinosWrappers::PreconditionAMG::AdditionalData amg_data;
      amg_data.elliptic              = true;
      amg_data.higher_order_elements = data->higher_order;
      amg_data.smoother_sweeps       = parameters.smoother_sweeps;
      amg_data.aggregation_threshold = parameters.aggregation_threshold;
      Teuchos::ParameterList              ml_list;
      std::unique_ptr<Epetra_MultiVector> unused;
      amg_data.set_parameters(ml_list, unused, matrix);
      if (parameters.smoother == AmgSmoother::symmetric_gauss_seidel)
        ml_list.set("smoother: type", "symmetric Gauss-Seidel");
      else if (parameters.smoother == AmgSmoother::ilu)
        ml_list.set("smoother: type", "ILU");
      // Plain aggregation: ML's tentative prolongator unsmoothed, whose
      // Galerkin product is far cheaper to form.
      if (parameters.prolongator == AmgProlongator::plain)
        ml_list.set("aggregation: damping factor", 0.);

      const std::vector<TrilinosVector> modes =
        parameters.near_null_space == NearNullSpace::none ?
          std::vector<TrilinosVector>() :
          data->near_null_space();
      std::size_t n_modes = 0;
      if (parameters.near_null_space == NearNullSpace::translations)
        n_modes = data->n_components;
      else if (parameters.near_null_space == NearNullSpace::rigid_body_modes)
        n_modes = modes.size();
      n_modes = std::min(n_modes, modes.size());
      if (n_modes > 0)
        {
          // deal.II 9.4's PreconditionAMG takes only constant modes; the
          // rotations go through ML's "pre-computed" null space instead.
          const Epetra_Map &map = matrix.trilinos_matrix().DomainMap();
          data->modes = std::make_unique<Epetra_MultiVector>(map, n_modes);
          for (std::size_t k = 0; k < n_modes; ++k)
            {
              const Epetra_MultiVector &v = modes[k].trilinos_vector();
              AssertThrow(v.MyLength() == map.NumMyElements(),
                          ExcInternalError());
              for (int i = 0; i < v.MyLength(); ++i)
                (*data->modes)[k][i] = v[0][i];
            }
          ml_list.set("PDE equations", static_cast<int>(data->n_components));
          ml_list.set("null space: type", "pre-computed");
          ml_list.set("null space: dimension", static_cast<int>(n_modes));
          ml_list.set("null space: vectors", data->modes->Values());
        }
      data->amg.initialize(matrix, ml_list);
      data->amg_built  = true;
      data->stale      = false;
      data->just_built = true;
      ++data->n_builds;
    }



    unsigned int
    TangentSolver::solve(const TrilinosVector &rhs,
                         TrilinosVector       &x,
                         const double          relative_tolerance)
    {
      if (data->type == LinearSolverType::direct && data->op.z == nullptr)
        {
          data->direct.solve(x, rhs);
          return 1;
        }

      const double tolerance =
        std::max(relative_tolerance, parameters.relative_tolerance);
      const double  decades = decades_of(tolerance);
      SolverControl control(parameters.max_iterations,
                            tolerance * rhs.l2_norm(),
                            false,
                            false);
      // A kept hierarchy gets as many CG iterations as it may take and
      // still be kept (initialize()); past them it is rebuilt at once.
      if (data->stale)
        control.set_max_steps(
          std::min(parameters.max_iterations,
                   data->reuse_limit(decades_of(parameters.relative_tolerance),
                                     decades,
                                     parameters.amg_setup_cost)));
      // A reused AMG hierarchy that no longer converges is rebuilt once;
      // the solve goes on from where the kept one left it (CG's iterates
      // only get closer in the energy norm, GMRES's residuals only fall).
      unsigned int spent            = 0;
      double       restart_residual = 0.;
      for (unsigned int attempt = 0;; ++attempt)
        try
          {
            if (attempt > 0)
              control.set_max_steps(parameters.max_iterations);
            if (data->type == LinearSolverType::direct)
              {
                // GMRES, not CG: the IFE tangent is not the Jacobian
                // of its residual (doc/architecture.md) and need not be
                // definite. It converges in a few iterations, the
                // low-rank term being all that KLU does not factorize.
                // Right-preconditioned, so that the tolerance applies to
                // the residual itself: left-preconditioned GMRES would
                // stop on |K^-1 r|, a displacement compared with a
                // force, and return x = 0 for a stiff body.
                SolverGMRES<TrilinosVector> gmres(
                  control,
                  SolverGMRES<TrilinosVector>::AdditionalData(30, true));
                gmres.solve(data->op, x, rhs, data->direct);
              }
            else if (data->type == LinearSolverType::cg)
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
            break;
          }
        catch (const SolverControl::NoConvergence &e)
          {
            if (data->stale && attempt == 0)
              {
                spent = e.last_step;
                // A breakdown (a residual that is not finite) leaves no
                // iterate to go on from: start again from zero.
                if (std::isfinite(e.last_residual))
                  restart_residual = e.last_residual;
                else
                  x = 0.;
                build_preconditioner();
                continue;
              }
            throw SolverFailure(
              std::string("the linear solver (") +
              (data->type == LinearSolverType::cg ? "cg" : "gmres") +
              ") did not converge in " + std::to_string(e.last_step) +
              " iterations (residual " + std::to_string(e.last_residual) + ")");
          }
      // A fresh hierarchy's iterations per decade: from the residual it
      // started at, which after a cut-off is the kept one's last.
      if (data->just_built)
        data->rate_after_build =
          control.last_step() /
          (restart_residual > 0. ?
             std::max(std::log10(restart_residual / control.tolerance()), 1.) :
             decades);
      data->just_built = false;
      return spent + control.last_step();
    }



    void
    TangentSolver::release()
    {
      data->direct.release();
      data->amg.clear();
      data->modes.reset();
      data->amg_built       = false;
      data->stale           = false;
      data->just_built      = false;
      data->op.matrix       = nullptr;
      data->near_null_space = nullptr;
    }



    bool
    TangentSolver::iterative() const
    {
      return data->type == LinearSolverType::cg ||
             data->type == LinearSolverType::gmres;
    }



    unsigned int
    TangentSolver::n_preconditioner_builds() const
    {
      return data->n_builds;
    }
  } // namespace Solver
} // namespace InvertibleElasticity
