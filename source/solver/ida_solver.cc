// SUNDIALS IDA for a DaeProblem: the only file that touches deal.II's IDA
// wrapper (and, for IDA's step statistics, IDA's C interface).
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/ida_solver.h>
#include <invertible_elasticity/solver/sundials_support.h>

#include <deal.II/sundials/ida.h>

#include <ida/ida.h>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using IDA = SUNDIALS::IDA<BlockVectorType>;

    // deal.II 9.4's IDA keeps IDA's memory private, and with it the order
    // and step size of the last step, which statistics.csv reports: it is
    // reached through solver/sundials_support.h.
    struct IdaMemoryTag
    {
      using type = void *IDA::*;
      friend type        get(IdaMemoryTag);
    };
    template struct ExposeMember<IdaMemoryTag, &IDA::ida_mem>;

    namespace
    {
      /// IDA's error messages, kept for the SolverFailure instead of being
      /// printed by SUNDIALS (on every rank).
      void
      keep_error_message(int error_code,
                         const char *,
                         const char *function,
                         char       *message,
                         void       *kept)
      {
        // The first error is the cause (IDACalcIC's failure is followed by
        // IDASolve's "repeated recoverable residual errors"). A warning
        // (error_code > 0, e.g. idaLsPerf's "poor iterative algorithm
        // performance" long before the failure) is kept, marked by a
        // leading '\1', only until an error comes.
        auto      &text    = *static_cast<std::string *>(kept);
        const bool warning = (error_code > 0);
        if (text.empty() || (!warning && text[0] == '\1'))
          {
            text = std::string(warning ? "\1" : "") + function + ": " + message;
            while (!text.empty() && (text.back() == ' ' || text.back() == '.'))
              text.pop_back();
          }
      }

      IdaStatistics
      statistics_of(IDA &ida)
      {
        void         *memory = ida.*get(IdaMemoryTag());
        IdaStatistics s;
        if (memory == nullptr)
          return s;
        IDAGetNumSteps(memory, &s.steps);
        IDAGetNumNonlinSolvIters(memory, &s.nonlinear_iterations);
        IDAGetLastOrder(memory, &s.last_order);
        IDAGetLastStep(memory, &s.last_step);
        return s;
      }
    } // namespace



    IdaStatistics
    solve_dae_with_ida(DaeProblem        &problem,
                       const IdaSettings &settings,
                       BlockVectorType   &y,
                       BlockVectorType   &y_dot)
    {
      // deal.II's loop reports while t < final time, with output times
      // summed up from the period: a final time a hair below the requested
      // one keeps round-off from adding an output after the last (the
      // caller merges a remainder of the period's round-off size into the
      // last interval).
      const double final_time =
        settings.final_time -
        1e-9 * std::min(settings.output_period, settings.final_time);
      IDA::AdditionalData data(settings.initial_time,
                               final_time,
                               settings.initial_step,
                               settings.output_period,
                               settings.minimum_step,
                               settings.maximum_order,
                               settings.maximum_nonlinear_iterations,
                               0.,
                               settings.absolute_tolerance,
                               settings.relative_tolerance,
                               true,
                               settings.correct_initial_condition ?
                                 IDA::AdditionalData::use_y_diff :
                                 IDA::AdditionalData::none,
                               IDA::AdditionalData::none);
      IDA                 ida(data, y.block(0).get_mpi_communicator());

      // Every callback IDA calls runs through the guard: SolverFailure -> 1
      // (recoverable), anything else -> -1 and rethrown once IDA has
      // returned.
      CallbackGuard guard;
      std::string   ida_message;
      ida.reinit_vector = [&](BlockVectorType &v) { problem.reinit_vector(v); };
      // Called by IDA::reset() after IDAInit and before IDACalcIC: the
      // first moment the memory exists, so that IDACalcIC's messages are
      // caught too instead of printed by SUNDIALS.
      ida.differential_components = [&]() {
        if (void *memory = ida.*get(IdaMemoryTag()))
          IDASetErrHandlerFn(memory, keep_error_message, &ida_message);
        return problem.differential_components();
      };
      ida.residual = [&](const double           t,
                         const BlockVectorType &y,
                         const BlockVectorType &y_dot,
                         BlockVectorType       &F) -> int {
        return guard.call([&]() {
          if (problem.residual(t, y, y_dot, F))
            return 0;
          guard.last_failure = "the residual is not defined at that state "
                               "(an inverted element without extension?)";
          return 1;
        });
      };
      ida.setup_jacobian = [&](const double           t,
                               const BlockVectorType &y,
                               const BlockVectorType &y_dot,
                               const double           alpha) -> int {
        return guard.call([&]() {
          problem.setup_jacobian(t, y, y_dot, alpha);
          return 0;
        });
      };
      ida.solve_with_jacobian = [&](const BlockVectorType &rhs,
                                    BlockVectorType       &x,
                                    const double) -> int {
        return guard.call([&]() {
          problem.solve_jacobian(rhs, x);
          return 0;
        });
      };
      // deal.II 9.4 checks IDASolve's return value only in debug builds:
      // an IDA that gave up (too many steps, repeated error test or Newton
      // failures, the minimum step) returns short of the output time and
      // the loop goes on. So every output time is checked here, and IDA's
      // message is caught instead of printed.
      double last_output_time = settings.initial_time;
      ida.output_step         = [&](const double           t,
                            const BlockVectorType &y,
                            const BlockVectorType &y_dot,
                            const unsigned int     step) {
        if (step == 0)
          {
            void *memory = ida.*get(IdaMemoryTag());
            IDASetErrHandlerFn(memory, keep_error_message, &ida_message);
            IDASetMaxNumSteps(memory, settings.maximum_steps_per_output);
            // IDA steps past an output time and interpolates back: the stop
            // time keeps it (and the expressions it evaluates) inside the
            // time axis, and returns there exactly when the last output
            // time passes it.
            IDASetStopTime(memory, settings.final_time);
          }
        // deal.II reports the initial state as t = 0 whatever the initial
        // time (a restart starts later). The last output time, summed up
        // from the period, may fall short of the final time by round-off:
        // it is reported as the final time.
        const double time =
          (step == 0 ? settings.initial_time :
                               (t >= final_time ? settings.final_time : t));
        const double expected =
          settings.initial_time + step * settings.output_period;
        if (time <
            std::min(expected, final_time) - 1e-9 * settings.output_period)
          {
            guard.rethrow_kept_exception();
            std::ostringstream text;
            text << std::scientific << std::setprecision(3)
                 << "IDA stopped at t = " << t << ", short of t = " << expected;
            if (!ida_message.empty() && ida_message[0] == '\1')
              ida_message = "warning: " + ida_message.substr(1);
            if (!ida_message.empty())
              text << " (" << ida_message
                   << (guard.last_failure.empty() ? "" :
                                                            "; " + guard.last_failure)
                   << ")";
            else if (!guard.last_failure.empty())
              text << " (" << guard.last_failure << ")";
            throw SolverFailure(text.str());
          }
        problem.output(time, y, y_dot, step, statistics_of(ida));
        last_output_time = time;
      };

      if (const auto report = guard.solve([&]() { ida.solve_dae(y, y_dot); }))
        {
          // deal.II's report that IDA failed.
          const auto  position = report->find("IDA");
          std::string message =
            position == std::string::npos ?
              std::string() :
              ": " + report->substr(position,
                                    report->find('\n', position) - position);
          if (!guard.last_failure.empty())
            message += " (" + guard.last_failure + ")";
          std::ostringstream time;
          time << std::scientific << std::setprecision(3) << last_output_time;
          throw SolverFailure("IDA failed after t = " + time.str() + message);
        }
      return statistics_of(ida);
    }
  } // namespace Solver
} // namespace InvertibleElasticity
