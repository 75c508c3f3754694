#ifndef invertible_elasticity_time_integration_step_hooks_h
#define invertible_elasticity_time_integration_step_hooks_h

#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/postprocessing/energy_account.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <string>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {

    /// What a step hook sees of a step from @p t0 to @p t1: the converged
    /// state @p u0 at t0 and the unknown @p u the loop solves for (the
    /// scheme's guess before the solve, the solution after it).
    struct StepState
    {
      double            t0;
      double            t1;
      const VectorType &u0;
      VectorType       &u;
    };

    /**
     * A part that acts around each step of IncrementalStepper::run(), which
     * calls its hooks in this order, every hook in the order of the list:
     * begin_step() after the scheme's guess; the solve; solve_again() after
     * each converged solve, while a hook asks for another; check_step()
     * once the solve has converged; then accepted_step() or, where the
     * solve failed or a hook refused the step, rejected_step() before the
     * step is retried with half the length. The step loop itself names no
     * part: contact, friction and the adaptive barrier stiffness are one
     * hook (ContactStep), and the next stateful part is another. A hook
     * with state of its own keeps it in its own checkpoint record:
     * save() adds it to every checkpoint, restore() reads it back before
     * the restart changes any file (and refuses a damaged entry naming
     * it).
     */
    class StepHook
    {
    public:
      virtual ~StepHook() = default;

      /// Before the solve: the hook may move the guess state.u. Returns
      /// why the step cannot be made (empty: it can; the solve is then
      /// skipped and the step fails with this reason). Energy the hook
      /// puts into the body at the step's start goes to @p account.
      virtual std::string
      begin_step(const StepState &, Postprocessing::EnergyAccount &)
      {
        return "";
      }

      /// After the converged solve number @p pass (1 the first): whether
      /// the step must be solved again from state.u (a lagged quantity of
      /// the hook moved).
      virtual bool
      solve_again(const StepState &, const unsigned int /*pass*/)
      {
        return false;
      }

      /// After the converged solve: why state.u is not an acceptable end
      /// of the step (empty: it is); the step is then rejected.
      virtual std::string
      check_step(const StepState &)
      {
        return "";
      }

      /// The step was accepted at state.u: its work and dissipation of
      /// the hook's part go to @p account.
      virtual void
      accepted_step(const StepState &, Postprocessing::EnergyAccount &)
      {}

      /// The step failed (state.u is already back at state.u0).
      virtual void
      rejected_step(const StepState &)
      {}

      virtual void
      save(Output::Checkpoint &) const
      {}

      virtual void
      restore(const Output::Checkpoint &)
      {}
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
