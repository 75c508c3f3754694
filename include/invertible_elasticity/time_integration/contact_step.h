#ifndef invertible_elasticity_time_integration_contact_step_h
#define invertible_elasticity_time_integration_contact_step_h

#include <invertible_elasticity/time_integration/step_hooks.h>
#include <invertible_elasticity/time_integration/stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * Contact's part of a step (a StepHook): at its start the adaptive
     * barrier stiffness (its energy jump at u0 booked as work), the
     * obstacles' sweep from the converged state to the step's first state
     * (the Dirichlet values of t1; the scheme's guess moves with it) and
     * the clipping of the guess to the feasible part of the way from that
     * state (a guess may still jump a point through a thin obstacle), and
     * friction lagged at the swept state; after each solve the friction
     * lagging loop (`Friction iterations`, `Friction tolerance`); after the
     * solve the check that no obstacle passed between the contact points
     * (ObstacleSet::core_crossing()); at an accepted step the obstacles'
     * work and friction's dissipation. Its checkpoint record "contact"
     * holds the adaptive barrier stiffness reached (barrier: kappa in Pa
     * and the smallest gap it was last adapted at, in m, -1 for none).
     */
    template <int dim>
    class ContactStep : public StepHook
    {
    public:
      explicit ContactStep(const SimulationParts<dim> &parts);

      std::string
      begin_step(const StepState               &state,
                 Postprocessing::EnergyAccount &account) override;

      bool
      solve_again(const StepState &state, const unsigned int pass) override;

      std::string
      check_step(const StepState &state) override;

      void
      accepted_step(const StepState               &state,
                    Postprocessing::EnergyAccount &account) override;

      void
      save(Output::Checkpoint &checkpoint) const override;

      /// The barrier stiffness of @p checkpoint; one this Contact section
      /// cannot reach (the initial one doubled up to the maximum) is
      /// refused.
      void
      restore(const Output::Checkpoint &checkpoint) override;

    private:
      const SimulationParts<dim> &parts;
      Contact::ContactModel<dim> &contact;
      /// The obstacles' sweeps of the step being tried (begin_step()),
      /// which carry and the core crossing share.
      std::vector<Contact::ObstacleSweep<dim>> sweeps;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
