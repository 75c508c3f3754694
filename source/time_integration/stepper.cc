// What the steppers share: the tangent system, one step of the static or
// backward Euler scheme as a NonlinearProblem, and the step loop with step
// halving of those two schemes (what is reported: StepReporter).
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/step_reporter.h>
#include <invertible_elasticity/time_integration/stepper.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    std::string
    scientific(const double x, const int digits)
    {
      // Not a number only where a quantity is not defined (Extension = ife
      // has no energy): every state is checked finite before it is
      // reported.
      if (std::isnan(x))
        return "n/a";
      std::ostringstream s;
      s << std::scientific << std::setprecision(digits) << x;
      return s.str();
    }



    std::string
    scheme_name(const Scheme scheme)
    {
      switch (scheme)
        {
          case Scheme::static_loading:
            return "static";
          case Scheme::backward_euler:
            return "backward_euler";
          case Scheme::ida:
            return "ida";
          case Scheme::newmark:
            return "newmark";
          case Scheme::generalized_alpha:
            return "generalized_alpha";
        }
      return "";
    }



    template <int dim>
    double
    external_work_rate(const SimulationParts<dim>    &parts,
                       const Assembly::AssemblyState &state,
                       const VectorType              &w)
    {
      const auto &solid = parts.solid;
      double      rate  = 0.;
      {
        // The load energy is linear in u: its value at w is -f_ext . w.
        Assembly::AssemblyRequest request;
        request.energy = true;
        Assembly::AssemblyState load_state;
        load_state.displacement = &w;
        load_state.time         = state.time;
        Assembly::AssemblyOutput output;
        parts.load_assembler.assemble(request, load_state, output);
        rate -= output.energy;
      }
      if (!solid.parameters.boundary.dirichlet.empty())
        {
          VectorType forces;
          parts.postprocessor.boundary_forces(state, forces);
          double local = 0.;
          for (const auto dof : solid.locally_owned_dofs)
            if (solid.zero_constraints.is_constrained(dof))
              local += forces[dof] * w[dof];
          rate += Utilities::MPI::sum(local, solid.communicator);
        }
      return rate;
    }



    template <int dim>
    void
    consistent_acceleration(const SimulationParts<dim> &parts,
                            const double                t,
                            const VectorType           &u,
                            const VectorType           &v,
                            VectorType                 &a,
                            VectorType                 &force,
                            VectorType                 &scratch)
    {
      const auto &solid = parts.solid;
      a                 = 0.;
      solid.apply_boundary_accelerations(t, a);
      Assembly::AssemblyRequest request;
      request.residual = true;
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.velocity     = &v;
      state.acceleration = &a;
      state.time         = t;
      Assembly::AssemblyOutput output;
      output.residual = &force;
      if (!parts.assembler.assemble(request, state, output))
        throw SolverFailure("the residual is not defined at the initial "
                            "state (an inverted element without "
                            "extension?)");
      force *= -1.;
      parts.mass->solve_free(scratch, force);
      for (const auto dof : solid.locally_owned_dofs)
        if (!solid.zero_constraints.is_constrained(dof))
          a[dof] = scratch[dof];
      a.compress(VectorOperation::insert);
    }



    // ------------------------------ tangent --------------------------------

    template <int dim>
    TangentSystem<dim>::TangentSystem(const SimulationParts<dim> &parts)
      : parts(parts)
    {
      matrix.reinit(parts.solid.sparsity);
    }



    template <int dim>
    void
    TangentSystem<dim>::setup(const Assembly::AssemblyState &state,
                              const double                   mass_coefficient,
                              const double damping_coefficient,
                              const bool   projected,
                              const bool   exact)
    {
      {
        TimerOutput::Scope        scope(parts.timer, "assembly: tangent");
        Assembly::AssemblyRequest request;
        request.tangent             = true;
        request.projected_tangent   = projected;
        request.exact_tangent       = exact;
        request.mass_coefficient    = mass_coefficient;
        request.damping_coefficient = damping_coefficient;
        Assembly::AssemblyState tangent_state;
        tangent_state.displacement = state.displacement;
        tangent_state.time         = state.time;
        // The mass and damping terms add their tangents without looking at
        // the state's vectors; give them something to skip the force on.
        tangent_state.acceleration = state.displacement;
        tangent_state.velocity     = state.displacement;
        Assembly::AssemblyOutput output;
        output.tangent = &matrix;
        if (!parts.assembler.assemble(request, tangent_state, output))
          throw SolverFailure("the tangent is not defined at this state (an "
                              "inverted element without extension, or an "
                              "overflow?)");
      }
      TimerOutput::Scope scope(parts.timer, "linear solver setup");
      initialize_solver(*state.displacement);
    }



    template <int dim>
    void
    TangentSystem<dim>::initialize_solver(const VectorType &u)
    {
      // The state the near null space is computed at, kept for a rebuild of
      // the preconditioner during a later solve.
      tangent_state = u;
      static const std::vector<VectorType> no_modes;
      const auto                          *rigid  = parts.rigid_body_penalty;
      const auto                          &linear = parts.linear;
      parts.tangent_solver.initialize(
        matrix,
        [this, &linear]() {
          if (linear.type == Solver::LinearSolverType::direct ||
              linear.near_null_space == Solver::NearNullSpace::none)
            return std::vector<VectorType>();
          return parts.solid.rigid_body_modes(&tangent_state);
        },
        rigid != nullptr ? rigid->modes() : no_modes,
        rigid != nullptr ? rigid->coefficient() : 0.,
        dim,
        parts.solid.parameters.finite_element.degree > 1);
    }



    template <int dim>
    unsigned int
    TangentSystem<dim>::solve(const VectorType &rhs,
                              VectorType       &x,
                              const double      relative_tolerance)
    {
      TimerOutput::Scope scope(parts.timer, "linear solve");
      const unsigned int iterations =
        parts.tangent_solver.solve(rhs, x, relative_tolerance);
      parts.solid.zero_constraints.set_zero(x);
      return iterations;
    }



    // ------------------------------ one step -------------------------------

    template <int dim>
    IncrementalProblem<dim>::IncrementalProblem(
      const SimulationParts<dim> &parts,
      TangentSystem<dim>         &tangent)
      : parts(parts)
      , tangent(tangent)
    {
      parts.solid.reinit_vector(a);
      parts.solid.reinit_vector(w);
    }



    template <int dim>
    void
    IncrementalProblem<dim>::set_step(const double      t,
                                      const double      step,
                                      const VectorType *previous,
                                      const VectorType *inertial_guess)
    {
      set_step(t, step * step, step, inertial_guess, previous, nullptr);
    }



    template <int dim>
    void
    IncrementalProblem<dim>::set_step(const double      t,
                                      const double      mass_divisor_,
                                      const double      damping_divisor_,
                                      const VectorType *inertial_guess,
                                      const VectorType *velocity_origin,
                                      const VectorType *velocity_base)
    {
      time            = t;
      mass_divisor    = mass_divisor_;
      damping_divisor = damping_divisor_;
      x_a             = inertial_guess;
      x_v             = velocity_origin;
      v_b             = velocity_base;
    }



    template <int dim>
    Assembly::AssemblyState
    IncrementalProblem<dim>::state_at(const VectorType &u,
                                      VectorType       &acceleration,
                                      VectorType       &velocity) const
    {
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.time         = time;
      if (mass_divisor > 0)
        {
          acceleration = u;
          acceleration -= *x_a;
          acceleration /= mass_divisor;
          velocity = u;
          velocity -= *x_v;
          velocity /= damping_divisor;
          if (v_b != nullptr)
            velocity += *v_b;
          state.acceleration = &acceleration;
          state.velocity     = &velocity;
        }
      return state;
    }



    template <int dim>
    void
    IncrementalProblem<dim>::reinit_vector(VectorType &v) const
    {
      parts.solid.reinit_vector(v);
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::has_energy() const
    {
      return parts.solid.energy_defined;
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::energy(const VectorType &u, double &value)
    {
      TimerOutput::Scope        scope(parts.timer, "assembly: energy");
      Assembly::AssemblyRequest request;
      request.energy           = true;
      request.mass_coefficient = mass_divisor > 0 ? 1. / mass_divisor : 0.;
      request.damping_coefficient =
        mass_divisor > 0 ? 1. / damping_divisor : 0.;
      Assembly::AssemblyOutput output;
      const bool               defined =
        parts.assembler.assemble(request, state_at(u, a, w), output);
      value = output.energy;
      return defined;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::energy_round_off() const
    {
      return 1e3 * std::numeric_limits<double>::epsilon() *
             parts.solid.max_youngs_modulus * parts.solid.volume;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::maximum_step(const VectorType &u,
                                          const VectorType &d)
    {
      if (parts.contact == nullptr)
        return 1.;
      TimerOutput::Scope scope(parts.timer, "contact: feasible step");
      const double       alpha = parts.contact->feasible_step(u, d, time);
      if (alpha < 1.)
        parts.contact->note_clipped();
      return alpha;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::energy_scale() const
    {
      return parts.solid.max_youngs_modulus * parts.solid.volume;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::residual_round_off() const
    {
      // The nodal forces are stresses of the size of E times areas.
      return 1e-12 * parts.solid.max_youngs_modulus *
             std::pow(parts.solid.volume,
                      (dim - 1.) / static_cast<double>(dim));
    }



    template <int dim>
    double
    IncrementalProblem<dim>::residual_noise(const VectorType &u) const
    {
      const double eps   = std::numeric_limits<double>::epsilon();
      double       noise = parts.solid.max_youngs_modulus *
                     parts.solid.mean_cell_size * u.l2_norm();
      if (mass_divisor > 0 && parts.mass != nullptr && x_a != nullptr)
        {
          VectorType size, force;
          parts.solid.reinit_vector(size);
          parts.solid.reinit_vector(force);
          for (const auto i : parts.solid.locally_owned_dofs)
            size[i] = std::max(std::abs(u[i]), std::abs((*x_a)[i]));
          size.compress(VectorOperation::insert);
          parts.mass->vmult(force, size);
          noise += force.l2_norm() / mass_divisor;
        }
      // The barrier's forces carry the round-off of the gaps they are
      // computed from (ContactTerm::residual_noise()): with a stiff barrier
      // it is above the elastic forces' (measured: a residual stalled at
      // 2e-9 N against a tolerance of 1.5e-9 N under a pressed disc).
      const double contact =
        parts.contact != nullptr ? parts.contact->residual_noise(u, time) : 0.;
      return 10. * eps * noise + contact;
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::residual(const VectorType &u, VectorType &r)
    {
      TimerOutput::Scope        scope(parts.timer, "assembly: residual");
      Assembly::AssemblyRequest request;
      request.residual = true;
      Assembly::AssemblyOutput output;
      output.residual = &r;
      return parts.assembler.assemble(request, state_at(u, a, w), output);
    }



    template <int dim>
    void
    IncrementalProblem<dim>::setup_jacobian(const VectorType &u)
    {
      last_u = u;
      tangent.setup(state_at(u, a, w),
                    mass_divisor > 0 ? 1. / mass_divisor : 0.,
                    mass_divisor > 0 ? 1. / damping_divisor : 0.,
                    projected,
                    exact && !projected);
      if (exact && !projected)
        ++n_exact_tangents;
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::project_tangent()
    {
      if (!parts.solid.adaptive_projection || projected)
        return false;
      projected = true;
      try
        {
          setup_jacobian(last_u);
        }
      catch (...)
        {
          projected = false;
          throw;
        }
      projected = false;
      ++n_projected_tangents;
      return true;
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::set_exact_tangent(const bool exact_)
    {
      exact = exact_ && parts.solid.blocks_projection;
      return parts.solid.blocks_projection;
    }



    template <int dim>
    unsigned int
    IncrementalProblem<dim>::solve_jacobian(const VectorType &rhs,
                                            VectorType       &x,
                                            const double relative_tolerance)
    {
      return tangent.solve(rhs, x, relative_tolerance);
    }



    // ------------------------------ the step loop --------------------------

    template <int dim>
    IncrementalStepper<dim>::IncrementalStepper(
      const SimulationParts<dim> &parts)
      : parts(parts)
      , tangent(parts)
      , problem(parts, tangent)
    {}



    template <int dim>
    void
    IncrementalStepper<dim>::run(VectorType               &u,
                                 VectorType               &v,
                                 const Output::Checkpoint *restart)
    {
      const auto &solid     = parts.solid;
      const auto &time_axis = parts.time_integration;
      const Solver::NonlinearSolverParameters &nonlinear = parts.nonlinear;
      const bool                               inertia   = dynamic();
      StepReporter<dim>                        reporter(parts, inertia);

      double       time = 0.;
      unsigned int step = 0;
      double       dt   = time_axis.time_step;
      if (restart != nullptr)
        {
          step = restart->step;
          time = restart->time;
          dt   = restart->next_step;
          reporter.restart(*restart, u, v);
          // The checkpoint's state, as the final report sees it if no step
          // is left (a finished run restarted with the same End time).
          problem.set_step(time, 0., nullptr, nullptr);
        }
      else
        {
          start(u, v);
          reporter.start(v);
          reporter.report_initial_state(u, v);
        }

      unsigned int halvings = 0;
      VectorType   increment, a, w;
      // Steps of the full Time step are counted from the last time another
      // step ended (t = anchor + n Time step, no drift of summed steps); the
      // last step ends exactly at End time, a remainder shorter than
      // end_merge_fraction Time step merged into it.
      // A restart goes on counting from the checkpoint's anchor, so that its
      // times are those of the uninterrupted run bit for bit.
      double       anchor    = restart ? restart->time_anchor : time;
      unsigned int n_uniform = restart ? restart->uniform_steps : 0;
      // A restart with another Time step (one that continues a struggling
      // run with smaller steps): the axis starts anew at the checkpoint's
      // time, t = time + n Time step, from a step no longer than the new
      // one.
      if (restart != nullptr && restart->time_step != time_axis.time_step)
        {
          anchor    = time;
          n_uniform = 0;
          dt        = std::min(dt, time_axis.time_step);
          parts.pcout << "restart: Time step "
                      << scientific(time_axis.time_step)
                      << " instead of the checkpoint's "
                      << scientific(restart->time_step)
                      << ": the time axis starts anew at t = "
                      << scientific(time) << std::endl;
        }
      while (!time_axis.at_end(time))
        {
          Timer        wall;
          const double t_end = time_axis.step_end(time, dt);
          const bool   uniform =
            (t_end != time_axis.end_time && dt == time_axis.time_step);
          const double t_new =
            uniform ? anchor + (n_uniform + 1) * time_axis.time_step : t_end;
          const double dt_try     = t_new - time;
          u_n                     = u;
          v_n                     = v;
          const double step_force = begin_step(t_new, dt_try, u);
          // Why the obstacles' sweep cannot make the step (empty: it can).
          std::string infeasible;
          if (parts.contact != nullptr)
            {
              // The obstacles sweep over the step (continuous collision):
              // the points they reach are pushed, those they touch follow
              // their surface's normal motion, from the converged state to
              // the step's first state, `start` (the Dirichlet values of
              // t_new); the scheme's guess moves with them. The guess (the
              // inertial or linearized predictor) may still jump a point
              // through a thin obstacle: start instead at the feasible part
              // of the way from `start` to it (the obstacles at t_new),
              // with the Dirichlet values of t_new.
              TimerOutput::Scope scope(parts.timer, "contact: feasible guess");
              // Adaptive barrier stiffness: the step's kappa from the last
              // accepted states (once per state: a retried step finds its
              // gap no smaller); the jump of the barrier energy at u_n is
              // work done on the body.
              reporter.account.add_work(
                parts.contact->adapt_stiffness(u_n, time));
              parts.contact->start_step_statistics();
              VectorType start(u_n), carried;
              parts.solid.apply_boundary_values(t_new, start);
              parts.solid.reinit_vector(carried);
              const auto sweep =
                parts.contact->carry(u_n, start, time, t_new, carried);
              infeasible = sweep.infeasible;
              if (sweep.moved > 0)
                {
                  start += carried;
                  u += carried;
                }
              // The friction of the step, lagged at its start.
              if (parts.contact->has_friction())
                parts.contact->begin_step(u_n, start, time, t_new);
              increment = u;
              increment -= start;
              const double alpha =
                infeasible.empty() ?
                  parts.contact->feasible_step(start, increment, t_new) :
                  1.;
              if (alpha < 1.)
                {
                  u = start;
                  u.add(alpha, increment);
                  parts.solid.apply_boundary_values(t_new, u);
                }
            }

          Solver::NonlinearSolveResult result;
          {
            TimerOutput::Scope scope(parts.timer, "nonlinear solve");
            const auto         solve = [&]() {
              return nonlinear.method == Solver::NonlinearMethod::newton ?
                               Solver::solve_energy_newton(problem,
                                                   nonlinear,
                                                   u,
                                                   step_force,
                                                   nonlinear.iteration_log ?
                                                             &parts.pcout :
                                                             nullptr) :
                               Solver::solve_kinsol(problem, nonlinear, u, step_force);
            };
            if (infeasible.empty())
              result = solve();
            else
              result.failure = infeasible;
            // The friction lagging loop: the normal forces again at the
            // solution, and the step again, until they settle.
            if (parts.contact != nullptr && parts.contact->has_friction())
              for (unsigned int lag = 1;
                   result.converged &&
                   lag < parts.contact->friction_iterations();
                   ++lag)
                {
                  const double change =
                    parts.contact->update_lag(u_n, time, u, t_new);
                  parts.contact->note_lag_update();
                  if (change <= parts.contact->friction_tolerance())
                    break;
                  Solver::NonlinearSolveResult again = solve();
                  again.iterations += result.iterations;
                  again.linear_iterations += result.linear_iterations;
                  result = again;
                }
          }
          // The barrier keeps the nodes clear of the obstacles, not the
          // faces between them: a step in which an obstacle's core passes
          // through the contact surface (between two nodes) is not one.
          if (result.converged && parts.contact != nullptr)
            {
              TimerOutput::Scope scope(parts.timer, "contact: core crossing");
              const std::string  crossing =
                parts.contact->core_crossing(u_n, time, u, t_new);
              if (!crossing.empty())
                {
                  result.converged = false;
                  result.failure   = crossing;
                }
            }
          if (!result.converged)
            {
              u = u_n;
              v = v_n;
              parts.pcout << "step " << std::setw(4) << step + 1
                          << "  t = " << scientific(t_new)
                          << "  not converged: " << result.failure << std::endl;
              // The step may not shrink below Time step / 2^(Maximum step
              // halvings) in total (halvings in a row reset after every
              // accepted step, so alone they let the steps creep towards a
              // singular time with ever smaller steps), nor below the
              // resolution of t.
              const double smallest_step =
                time_axis.time_step *
                std::ldexp(1., -static_cast<int>(nonlinear.max_step_halvings));
              if (halvings == nonlinear.max_step_halvings ||
                  dt_try / 2 < smallest_step * (1. - 1e-12) ||
                  !(time + dt_try / 2 > time))
                {
                  reporter.save_last_state(u, v);
                  throw SolverFailure(
                    std::string(inertia ? "time step " : "load step ") +
                    std::to_string(step + 1) + " (t = " + scientific(t_new) +
                    ") did not converge with a step of " + scientific(dt_try) +
                    " (" + std::to_string(halvings) +
                    " halvings in a row; steps may shrink to Time step / 2^" +
                    std::to_string(nonlinear.max_step_halvings) +
                    "): " + result.failure +
                    ". The last converged state (t = " + scientific(time) +
                    ") is in " + parts.writer.partial_folder() + "/.");
                }
              ++halvings;
              dt = dt_try / 2;
              continue;
            }
          if (const std::string why = solid.unresolved_displacement(u);
              !why.empty())
            {
              u = u_n;
              v = v_n;
              reporter.save_last_state(u, v);
              throw SolverFailure(
                std::string(inertia ? "time step " : "load step ") +
                std::to_string(step + 1) + " (t = " + scientific(t_new) +
                "): " + why + ". The last state (t = " + scientific(time) +
                ") is in " + parts.writer.partial_folder() + "/.");
            }
          halvings = 0;
          time     = t_new;
          ++step;
          if (uniform)
            ++n_uniform;
          else
            {
              anchor    = time;
              n_uniform = 0;
            }
          // After a halving, grow back towards the requested step: after
          // every accepted step, or (Step growth iterations) only after one
          // that converged easily, so that a step that barely converged is
          // not doubled into another failure.
          if (nonlinear.step_growth_iterations == 0 ||
              result.iterations <= nonlinear.step_growth_iterations)
            dt = std::min(2 * dt_try, time_axis.time_step);

          // The step's work of the loads and the boundaries (f . du) and
          // its dissipation (dt v.Cv with the step's mean velocity du/dt:
          // exact for the average acceleration rule on linear problems).
          end_step(time, dt_try, u, v);
          increment = u;
          increment -= u_n;
          solid.reinit_vector(a);
          solid.reinit_vector(w);
          reporter.account.add_work(
            external_work_rate(parts, end_state(time, u, v, a, w), increment));
          if (inertia && parts.damping != nullptr && !parts.damping->is_zero())
            {
              increment /= dt_try;
              reporter.account.add_dissipation(
                dt_try * parts.damping->norm_squared(increment));
            }
          // The moving obstacles' work on the body over the step.
          if (parts.contact != nullptr)
            reporter.account.add_work(
              parts.contact->obstacle_work(u_n, time - dt_try, u, time));
          // Friction's work over the step, dissipated.
          if (parts.contact != nullptr && parts.contact->has_friction())
            reporter.account.add_friction_dissipation(
              parts.contact->friction_work(u));

          Output::StepRecord record;
          record.step              = step;
          record.time              = time;
          record.dt                = dt_try;
          record.newton_iterations = result.iterations;
          record.linear_iterations = result.linear_iterations;
          std::ostringstream progress;
          progress << "  dt = " << scientific(dt_try) << "  nonlinear "
                   << std::setw(3) << result.iterations << "  linear "
                   << std::setw(4) << result.linear_iterations;
          reporter.report(
            record, u, v, time_axis.at_end(time), false, wall, progress.str());
          reporter.checkpoint_if_due(
            u, v, dt, anchor, n_uniform, checkpoint_vector());
        }

      std::vector<std::string> lines;
      if (solid.adaptive_projection)
        lines.push_back("Newton iterations with the projected tangent: " +
                        std::to_string(problem.n_projected_tangents));
      if (problem.n_exact_tangents > 0)
        lines.push_back("Newton iterations with the exact tangent (after "
                        "the blocks projection converged linearly): " +
                        std::to_string(problem.n_exact_tangents));
      solid.reinit_vector(a);
      solid.reinit_vector(w);
      reporter.finish(end_state(time, u, v, a, w), v, lines);
    }



    template <int dim>
    void
    IncrementalStepper<dim>::start(const VectorType &, const VectorType &)
    {}



    template <int dim>
    void
    IncrementalStepper<dim>::end_step(const double,
                                      const double dt,
                                      VectorType  &u,
                                      VectorType  &v)
    {
      if (!dynamic())
        return;
      v = u;
      v -= u_n;
      v /= dt;
    }



    template <int dim>
    Assembly::AssemblyState
    IncrementalStepper<dim>::end_state(const double,
                                       const VectorType &u,
                                       const VectorType &,
                                       VectorType &a,
                                       VectorType &w) const
    {
      // The problem still has the last step (or, after a restart with no
      // step left, no step: a static state).
      return problem.state_at(u, a, w);
    }



    template <int dim>
    const VectorType *
    IncrementalStepper<dim>::checkpoint_vector() const
    {
      return nullptr;
    }



#define INSTANTIATE(dim)                                                \
  template double external_work_rate(const SimulationParts<dim> &,      \
                                     const Assembly::AssemblyState &,   \
                                     const VectorType &);               \
  template void   consistent_acceleration(const SimulationParts<dim> &, \
                                          const double,                 \
                                          const VectorType &,           \
                                          const VectorType &,           \
                                          VectorType &,                 \
                                          VectorType &,                 \
                                          VectorType &);
    INSTANTIATE(2)
    INSTANTIATE(3)
#undef INSTANTIATE
    template class TangentSystem<2>;
    template class TangentSystem<3>;
    template class IncrementalProblem<2>;
    template class IncrementalProblem<3>;
    template class IncrementalStepper<2>;
    template class IncrementalStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
