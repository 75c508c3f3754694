// Contact's part of each step of the incremental schemes: the sweep, the
// feasible guess, the friction lag, the core crossing and the obstacles'
// work (a StepHook of IncrementalStepper::run).

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/contact_step.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    template <int dim>
    ContactStep<dim>::ContactStep(const SimulationParts<dim> &parts)
      : parts(parts)
      , contact(*parts.contact)
    {}



    template <int dim>
    std::string
    ContactStep<dim>::begin_step(const StepState               &state,
                                 Postprocessing::EnergyAccount &account)
    {
      // The obstacles sweep over the step (continuous collision): the
      // points they reach are pushed, those they touch follow their
      // surface's normal motion, from the converged state to the step's
      // first state, `start` (the Dirichlet values of t1); the scheme's
      // guess moves with them. The guess (the inertial or linearized
      // predictor) may still jump a point through a thin obstacle: start
      // instead at the feasible part of the way from `start` to it (the
      // obstacles at t1), with the Dirichlet values of t1.
      TimerOutput::Scope scope(parts.timer, "contact: feasible guess");
      // Adaptive barrier stiffness: the step's kappa from the last
      // accepted states (once per state: a retried step finds its gap no
      // smaller); the jump of the barrier energy at u0 is work done on the
      // body.
      account.add_work(contact.adapt_stiffness(state.u0, state.t0));
      contact.start_step();
      sweeps = contact.obstacles().step_sweeps(state.u0, state.t0, state.t1);
      VectorType start(state.u0), carried;
      parts.solid.apply_boundary_values(state.t1, start);
      parts.solid.reinit_vector(carried);
      const auto sweep = contact.obstacles().carry(
        state.u0, start, sweeps, state.t0, state.t1, carried);
      if (sweep.moved > 0)
        {
          start += carried;
          state.u += carried;
        }
      // The surface barrier (self-contact, surface obstacles): the body's
      // vertices near a moving surface obstacle go along with it. The jump
      // to `start` (the Dirichlet values of t1, the obstacles' carry, the
      // surface obstacles' motion over the step) is prescribed, not
      // searched; a step whose jump brings two primitives within 1 % of
      // their distance (or through each other) is refused before it is
      // solved, and the step loop halves it.
      if (const auto *self = contact.self_contact())
        {
          VectorType along;
          parts.solid.reinit_vector(along);
          // From the swept state (a vertex is moved once), and kept clear
          // of the analytic obstacles at t1 on the way.
          if (self->carry(start, state.t0, state.t1, along) > 0)
            {
              if (sweep.infeasible.empty() &&
                  contact.obstacles().feasible_step(start, along, state.t1) <
                    1.)
                return "the surface obstacles' carry moves a contact point "
                       "onto an analytic obstacle";
              start += along;
              state.u += along;
            }
          if (self->feasible_jump(state.u0, state.t0, start, state.t1, 1e-2) <
              1.)
            return "the step's prescribed motion (the Dirichlet values of "
                   "the new time, the obstacles' carry, the surface "
                   "obstacles' motion) brings two primitives of the "
                   "surfaces within 1 % of their distance";
        }
      // The friction of the step, lagged at its start.
      if (auto *friction = contact.friction())
        friction->begin_step(state.u0, start, state.t0, state.t1);
      VectorType increment(state.u);
      increment -= start;
      // With self-contact, the guess also stops before any pair of the
      // surface meets (continuous collision detection along the way).
      const double alpha =
        sweep.infeasible.empty() ?
          contact.feasible_step(start, increment, state.t1) :
          (contact.self_contact() != nullptr ?
             contact.self_contact()->feasible_step(start, increment, state.t1) :
             1.);
      if (alpha < 1.)
        {
          state.u = start;
          state.u.add(alpha, increment);
          parts.solid.apply_boundary_values(state.t1, state.u);
        }
      return sweep.infeasible;
    }



    template <int dim>
    bool
    ContactStep<dim>::solve_again(const StepState   &state,
                                  const unsigned int pass)
    {
      // The friction lagging loop: the normal forces again at the
      // solution, and the step again, until they settle.
      auto *friction = contact.friction();
      if (friction == nullptr || pass >= friction->iterations())
        return false;
      const double change =
        friction->update_lag(state.u0, state.t0, state.u, state.t1);
      contact.note_lag_update();
      return change > friction->tolerance();
    }



    template <int dim>
    std::string
    ContactStep<dim>::check_step(const StepState &state)
    {
      // The barrier keeps the nodes clear of the obstacles, not the faces
      // between them: a step in which an obstacle's core passes through
      // the contact surface (between two nodes) is not one.
      TimerOutput::Scope scope(parts.timer, "contact: core crossing");
      return contact.obstacles().core_crossing(
        state.u0, state.t0, state.u, state.t1, sweeps);
    }



    template <int dim>
    void
    ContactStep<dim>::accepted_step(const StepState               &state,
                                    Postprocessing::EnergyAccount &account)
    {
      // The moving obstacles' work on the body over the step.
      account.add_work(
        contact.barrier().obstacle_work(state.u0, state.t0, state.u, state.t1));
      // The surface obstacles' work.
      if (const auto *self = contact.self_contact())
        account.add_work(
          self->rigid_work(state.u0,
                           state.t0,
                           contact.barrier().step_start_stiffness(),
                           state.u,
                           state.t1,
                           contact.barrier().stiffness()));
      // Friction's work over the step, dissipated.
      if (auto *friction = contact.friction())
        {
          const double work = friction->friction_work(state.u);
          contact.set_step_friction_work(work);
          account.add_friction_dissipation(work);
          // A moving surface obstacle's work through friction.
          account.add_work(friction->rigid_work(state.u));
        }
    }



    template <int dim>
    void
    ContactStep<dim>::save(Output::Checkpoint &checkpoint) const
    {
      checkpoint.record("contact").set_numbers(
        "barrier",
        {contact.barrier().stiffness(), contact.barrier().previous_min_gap()});
    }



    template <int dim>
    void
    ContactStep<dim>::restore(const Output::Checkpoint &checkpoint)
    {
      const CheckpointRecord record = checkpoint.record("contact");
      record.expect_only({"barrier"});
      const auto barrier = record.numbers("barrier", 2);
      try
        {
          contact.barrier().restore_stiffness(barrier[0], barrier[1]);
        }
      catch (const InputError &e)
        {
          checkpoint.refuse(e.what());
        }
    }



    template class ContactStep<2>;
    template class ContactStep<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
