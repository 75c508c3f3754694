#ifndef invertible_elasticity_solver_tangent_solver_h
#define invertible_elasticity_solver_tangent_solver_h

#include <invertible_elasticity/solver/solver_parameters.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <functional>
#include <memory>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solver
  {
    /**
     * Linear solves with the tangent K, or with \f$K + c\,ZZ^T\f$ where the
     * orthonormal columns of Z span the rigid-body motions held by the
     * rigid body constraint. Iterative: CG or GMRES preconditioned with ML
     * smoothed-aggregation AMG, told the near null space (translations, and
     * rotations about the current positions) through ML's parameter list;
     * direct: Amesos KLU or MUMPS, the symbolic factorization kept while
     * the matrix is the same (with the low-rank term, the factorization
     * preconditions GMRES, which then converges in a few iterations);
     * auto: direct for small tangents, CG (GMRES if indefinite) above.
     */
    class TangentSolver
    {
    public:
      explicit TangentSolver(const LinearSolverParameters &parameters);
      ~TangentSolver();

      /**
       * Take @p matrix (kept by reference until the last solve()) and set
       * up its preconditioner or factorization. @p near_null_space returns
       * owned-entry vectors, translations first; it is called only when
       * the AMG hierarchy is built. @p low_rank_vectors and
       * @p low_rank_coefficient describe the term \f$c\,ZZ^T\f$ (empty:
       * none). With `Reuse preconditioner`, an AMG hierarchy built for an
       * earlier matrix is kept while CG needs at most max(5, 50 %) more
       * iterations than right after it was built, counted per decade of
       * residual reduction when the solves' tolerances differ (an inexact
       * Newton); a solve with a kept hierarchy stops at that limit, and the
       * hierarchy is rebuilt and the solve repeated.
       * Returns whether it was (re)built.
       */
      bool
      initialize(
        const TrilinosWrappers::SparseMatrix &matrix,
        const std::function<std::vector<TrilinosWrappers::MPI::Vector>()>
                                                         &near_null_space,
        const std::vector<TrilinosWrappers::MPI::Vector> &low_rank_vectors,
        const double                                      low_rank_coefficient,
        const unsigned int                                n_components,
        const bool higher_order_elements);

      /// Drop the factorization and the AMG hierarchy, which refer to the
      /// matrix of the last initialize(): call before that matrix goes.
      void
      release();

      /// Whether the last initialize() chose CG or GMRES with AMG (Type =
      /// auto decides by the tangent's size) rather than a factorization.
      bool
      iterative() const;

      /// How often the AMG hierarchy was built.
      unsigned int
      n_preconditioner_builds() const;

      /// Solve; an iterative solver to the relative residual
      /// max(@p relative_tolerance, `Relative tolerance`) (an inexact
      /// Newton asks for less than the configured accuracy). Returns the
      /// iterations (1 for a direct solve). Throws SolverFailure when the
      /// iterative solver does not converge.
      unsigned int
      solve(const TrilinosWrappers::MPI::Vector &rhs,
            TrilinosWrappers::MPI::Vector       &x,
            const double                         relative_tolerance = 0.);

    private:
      void
      build_preconditioner();

      struct Data;
      const LinearSolverParameters parameters;
      std::unique_ptr<Data>        data;
    };
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
