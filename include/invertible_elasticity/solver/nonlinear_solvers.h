#ifndef invertible_elasticity_solver_nonlinear_solvers_h
#define invertible_elasticity_solver_nonlinear_solvers_h

#include <invertible_elasticity/base/vector_types.h>
#include <invertible_elasticity/solver/solver_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>

namespace InvertibleElasticity
{
  namespace Solver
  {

    /**
     * What a nonlinear solver needs of a discrete problem: the total energy
     * (where the problem has one), its gradient (the residual), and linear
     * solves with the tangent. Vectors hold the locally owned entries;
     * constrained entries of the residual are zero and the solve returns
     * zero there, so iterates keep satisfying the constraints. Every
     * function is collective over the problem's communicator.
     */
    class NonlinearProblem
    {
    public:
      virtual ~NonlinearProblem() = default;

      /// A vector with the problem's layout.
      virtual void
      reinit_vector(VectorType &v) const = 0;

      /// Whether energy() is meaningful (not for the stress-only IFE).
      virtual bool
      has_energy() const = 0;

      /// The total energy at @p u; false where it is not defined (e.g. an
      /// inverted element of an energy without extension).
      virtual bool
      energy(const VectorType &u, double &value) = 0;

      /// The size of the round-off in energy(): energy differences below it
      /// cannot be told from zero (the line search then looks at the
      /// residual instead). Default: none known.
      virtual double
      energy_round_off() const
      {
        return 0.;
      }

      /// The energy scale of the body (the largest Young's modulus times
      /// the volume): an energy far below minus this scale is no state of a
      /// solid but an energy unbounded below (the energy Newton stops
      /// there). Default: none known (no such test).
      virtual double
      energy_scale() const
      {
        return 0.;
      }

      /// The round-off level of residual() in its units: where positive,
      /// the absolute tolerance is at most 1e-6 of the step's force scale
      /// (but not below this floor), since a fixed tolerance in newtons
      /// would stop a micrometre body or a soft material after one
      /// iteration. Default: none known (the absolute tolerance holds).
      virtual double
      residual_round_off() const
      {
        return 0.;
      }

      /// The round-off that residual() carries at @p u whatever the
      /// iterate: no Newton iteration can get the residual below it, so
      /// the tolerance of a solve from @p u is never smaller (a body far
      /// from its reference position, whose inertial force M (u - x)/h^2
      /// is the difference of two large numbers, stalled at a residual
      /// just above a relative tolerance and halved its steps until it
      /// failed: each halving quadrupled that round-off). Default: none.
      virtual double
      residual_noise(const VectorType &u) const
      {
        (void)u;
        return 0.;
      }

      /// The residual (energy gradient) at @p u; false where undefined.
      virtual bool
      residual(const VectorType &u, VectorType &r) = 0;

      /// The energy and the residual at @p u together, in one pass where
      /// the problem can (the line search's first trial, mostly the step it
      /// takes, needs both); false where either is undefined. Default:
      /// energy(), then residual() where the energy is defined.
      virtual bool
      energy_and_residual(const VectorType &u, double &value, VectorType &r)
      {
        return energy(u, value) && residual(u, r);
      }

      /// The largest step length in (0, 1] along @p d from @p u that the
      /// problem allows (contact: no point may reach an obstacle); the
      /// line search starts there. Default: 1.
      virtual double
      maximum_step(const VectorType &u, const VectorType &d)
      {
        (void)u;
        (void)d;
        return 1.;
      }

      /// Assemble the tangent at @p u and set up its preconditioner; throws
      /// SolverFailure where the tangent is not defined.
      virtual void
      setup_jacobian(const VectorType &u) = 0;

      /**
       * Replace the tangent of the last setup_jacobian() by its SPD
       * projection (`Tangent projection = adaptive`), ready for
       * solve_jacobian(); false where there is nothing to switch to. The
       * next setup_jacobian() is exact again.
       */
      virtual bool
      project_tangent()
      {
        return false;
      }

      /**
       * Make the following setup_jacobian() calls assemble the exact
       * tangent (@p exact) or the configured one, where the configured
       * one is projected (`Tangent projection = blocks`); false where
       * there is no such choice. The energy Newton switches to the exact
       * tangent once the projected one converges only linearly near a
       * minimum, and back where the exact direction fails.
       */
      virtual bool
      set_exact_tangent(const bool exact)
      {
        (void)exact;
        return false;
      }

      /// Solve tangent * @p x = @p rhs to the relative residual
      /// @p relative_tolerance of an iterative solver (0, or below
      /// `Linear solver/Relative tolerance`: that one); returns the
      /// iteration count and throws SolverFailure when the linear solver
      /// fails.
      virtual unsigned int
      solve_jacobian(const VectorType &rhs,
                     VectorType       &x,
                     const double      relative_tolerance) = 0;
    };

    /// The outcome of one nonlinear solve (one load step).
    struct NonlinearSolveResult
    {
      bool         converged         = false;
      unsigned int iterations        = 0;
      unsigned int linear_iterations = 0;
      double       residual_norm     = 0.;
      /// Why it did not converge.
      std::string failure;
    };

    /**
     * Newton's method on the total energy: solve K d = -r, then backtrack
     * d -> d/2 until the energy decreases by the Armijo condition
     * \f$E(u + \alpha d) \le E(u) + 10^{-4}\alpha\, r\cdot d\f$ (an
     * undefined or NaN energy counts as an increase); fails when \f$\alpha\f$
     * falls below the minimum step, when d is not a descent direction (or
     * the linear solve fails) even with the projected tangent of
     * NonlinearProblem::project_tangent(), or after the maximum number of
     * iterations. Converged when the residual
     * norm is below the absolute tolerance or the relative tolerance times
     * the larger of the initial residual norm and @p reference_norm (the
     * force scale of the load step, when the initial guess is already
     * close).
     *
     * With @p log (`Nonlinear solver/Iteration log`; every rank passes
     * it, the stream prints on rank 0), one line per iteration: the
     * residual norm after it, the step's potential (elastic energy minus
     * the work of the loads, plus the inertia terms of a dynamic step),
     * the Newton decrement -r.d, the step length, the largest nodal
     * increment |alpha d|_inf and whether the exact finish gave the
     * direction.
     */
    NonlinearSolveResult
    solve_energy_newton(NonlinearProblem                &problem,
                        const NonlinearSolverParameters &parameters,
                        VectorType                      &u,
                        const double                     reference_norm = 0.,
                        const ConditionalOStream        *log = nullptr);

    /**
     * SUNDIALS KINSOL (Newton or its line search on the residual norm)
     * through deal.II's wrapper; the Jacobian is rebuilt every
     * `Jacobian rebuild interval` iterations.
     */
    NonlinearSolveResult
    solve_kinsol(NonlinearProblem                &problem,
                 const NonlinearSolverParameters &parameters,
                 VectorType                      &u,
                 const double                     reference_norm = 0.);
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
