#ifndef invertible_elasticity_solver_ida_solver_h
#define invertible_elasticity_solver_ida_solver_h

#include <invertible_elasticity/base/vector_types.h>

#include <deal.II/base/index_set.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using namespace dealii;

    /// IDA's counters after a step or at the end.
    struct IdaStatistics
    {
      long steps                = 0;
      long nonlinear_iterations = 0;
      /// BDF order and size of the last internal step.
      int    last_order = 0;
      double last_step  = 0.;
    };

    /// What solve_dae_with_ida() is told of the integration.
    struct IdaSettings
    {
      double initial_time = 0.;
      /// IDA's stop time: it never steps past it, and the last output is
      /// reported at exactly this time.
      double final_time   = 1.;
      double initial_step = 1e-2;
      /// output() is called every this much time (the last interval may
      /// be shorter, ending at final_time).
      double       output_period                = 1e-1;
      double       minimum_step                 = 1e-12;
      unsigned int maximum_order                = 5;
      unsigned int maximum_nonlinear_iterations = 10;
      /// IDA gives up after this many internal steps between two outputs.
      long   maximum_steps_per_output = 100000;
      double absolute_tolerance       = 1e-8;
      double relative_tolerance       = 1e-6;
      /// Let IDA make the derivatives of the differential components
      /// consistent (IDACalcIC with use_y_diff) before the first step.
      bool correct_initial_condition = false;
    };

    /**
     * What IDA needs of an implicit system \f$F(t, y, \dot y) = 0\f$: the
     * residual, the Newton matrix \f$\partial F/\partial y + \alpha\,
     * \partial F/\partial \dot y\f$ (set up, then solved with), which
     * components are differential, and a place to report the solution at
     * each output time. Vectors are Trilinos block vectors; every function
     * is collective. residual() returns false and the others throw
     * SolverFailure for a recoverable failure (IDA retries with a shorter
     * step); any other exception ends the integration and is rethrown.
     */
    class DaeProblem
    {
    public:
      virtual ~DaeProblem() = default;

      virtual void
      reinit_vector(BlockVectorType &v) const = 0;

      /// The locally owned differential components (the others are
      /// algebraic and left out of IDA's error test).
      virtual IndexSet
      differential_components() const = 0;

      virtual bool
      residual(const double           t,
               const BlockVectorType &y,
               const BlockVectorType &y_dot,
               BlockVectorType       &F) = 0;

      virtual void
      setup_jacobian(const double           t,
                     const BlockVectorType &y,
                     const BlockVectorType &y_dot,
                     const double           alpha) = 0;

      /// Solve with the last set-up matrix; returns linear iterations.
      virtual unsigned int
      solve_jacobian(const BlockVectorType &rhs, BlockVectorType &x) = 0;

      /// The solution at @p t (output number @p step, 0 the initial state).
      virtual void
      output(const double           t,
             const BlockVectorType &y,
             const BlockVectorType &y_dot,
             const unsigned int     step,
             const IdaStatistics   &statistics) = 0;
    };

    /**
     * Integrate @p problem from (@p y, @p y_dot) with SUNDIALS IDA through
     * deal.II's wrapper. Throws SolverFailure, with IDA's reason and the
     * last output time, when IDA gives up. This file is the only one that
     * touches IDA.
     */
    IdaStatistics
    solve_dae_with_ida(DaeProblem        &problem,
                       const IdaSettings &settings,
                       BlockVectorType   &y,
                       BlockVectorType   &y_dot);
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
