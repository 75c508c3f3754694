// What the steppers share: the tangent system, one step of the static or
// backward Euler scheme as a NonlinearProblem, and the step loop with step
// halving of those two schemes (what is reported: StepReporter).
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/time_integration/backward_euler_stepper.h>
#include <invertible_elasticity/time_integration/contact_step.h>
#include <invertible_elasticity/time_integration/ida_stepper.h>
#include <invertible_elasticity/time_integration/newmark_stepper.h>
#include <invertible_elasticity/time_integration/quasi_static_stepper.h>
#include <invertible_elasticity/time_integration/step_reporter.h>
#include <invertible_elasticity/time_integration/stepper.h>

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <algorithm>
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
          for (const auto dof : solid.discretization().locally_owned_dofs)
            if (solid.discretization().zero_constraints.is_constrained(dof))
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
      for (const auto dof : solid.discretization().locally_owned_dofs)
        if (!solid.discretization().zero_constraints.is_constrained(dof))
          a[dof] = scratch[dof];
      a.compress(VectorOperation::insert);
    }



    // ------------------------------ tangent --------------------------------

    template <int dim>
    TangentSystem<dim>::TangentSystem(const SimulationParts<dim> &parts)
      : parts(parts)
    {
      matrix.reinit(parts.solid.discretization().sparsity);
      positions = parts.assembler.matrix_positions(matrix);
    }



    template <int dim>
    TangentSystem<dim>::~TangentSystem()
    {
      parts.tangent_solver.release();
    }



    template <int dim>
    void
    TangentSystem<dim>::setup(const Assembly::AssemblyState &state,
                              const double                   mass_coefficient,
                              const double damping_coefficient,
                              const bool   projected,
                              const bool   exact)
    {
      prepare(state);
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
        output.tangent           = &matrix;
        output.tangent_positions = positions.get();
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
    TangentSystem<dim>::prepare(const Assembly::AssemblyState &state)
    {
      const auto needed = parts.assembler.couplings(state, false);
      // Whether every (owned row, column) of the needed groups is in the
      // matrix's graph.
      const auto &disc    = parts.solid.discretization();
      const auto &graph   = matrix.trilinos_sparsity_pattern();
      bool        present = true;
      for (const auto &group : needed)
        {
          for (const auto row : group)
            {
              if (!disc.locally_owned_dofs.is_element(row) ||
                  disc.zero_constraints.is_constrained(row))
                continue;
              const int local_row =
                graph.LRID(static_cast<TrilinosWrappers::types::int_type>(row));
              int  n       = 0;
              int *columns = nullptr;
              if (local_row < 0 ||
                  graph.ExtractMyRowView(local_row, n, columns) != 0)
                {
                  present = false;
                  break;
                }
              for (const auto column : group)
                {
                  if (disc.zero_constraints.is_constrained(column))
                    continue;
                  const int local_column = graph.LCID(
                    static_cast<TrilinosWrappers::types::int_type>(column));
                  if (local_column < 0 ||
                      std::find(columns, columns + n, local_column) ==
                        columns + n)
                    {
                      present = false;
                      break;
                    }
                }
              if (!present)
                break;
            }
          if (!present)
            break;
        }
      // A pattern widened in an earlier step is made again at a step's
      // first tangent, so that it does not keep the couplings of pairs long
      // apart. (A run restarted from a checkpoint starts from the mesh's
      // pattern and may keep it where the uninterrupted run widened it by
      // the margin: the same matrix entries, other structural zeros, so
      // solves that differ by round-off.)
      const bool new_step = !(state.time == pattern_time);
      if (Utilities::MPI::min(present ? 1 : 0, parts.solid.communicator) == 1 &&
          !(new_step && widened))
        return;
      TimerOutput::Scope scope(parts.timer, "tangent pattern");
      const auto         wider = parts.assembler.couplings(state, true);
      std::vector<std::vector<types::global_dof_index>> groups = needed;
      groups.insert(groups.end(), wider.begin(), wider.end());
      TrilinosWrappers::SparsityPattern pattern;
      parts.assembler.make_pattern(groups, pattern);
      parts.tangent_solver.release();
      matrix.reinit(pattern);
      positions    = parts.assembler.matrix_positions(matrix);
      pattern_time = state.time;
      widened = Utilities::MPI::max(needed.empty() && wider.empty() ? 0 : 1,
                                    parts.solid.communicator) == 1;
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
          if (linear.near_null_space == Solver::NearNullSpace::none)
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
      parts.solid.discretization().zero_constraints.set_zero(x);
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
      return parts.solid.materials().energy_defined();
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::energy(const VectorType &u, double &value)
    {
      TimerOutput::Scope scope(parts.timer, "assembly: energy");
      return energy_pass(u, value, nullptr);
    }



    template <int dim>
    bool
    IncrementalProblem<dim>::energy_pass(const VectorType &u,
                                         double           &value,
                                         VectorType       *r)
    {
      Assembly::AssemblyRequest request;
      request.energy           = true;
      request.residual         = (r != nullptr);
      request.mass_coefficient = mass_divisor > 0 ? 1. / mass_divisor : 0.;
      request.damping_coefficient =
        mass_divisor > 0 ? 1. / damping_divisor : 0.;
      Assembly::AssemblyOutput output;
      output.residual = r;
      const bool defined =
        parts.assembler.assemble(request, state_at(u, a, w), output);
      value = output.energy;
      return defined;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::energy_round_off() const
    {
      return 1e3 * std::numeric_limits<double>::epsilon() *
             parts.solid.materials().max_youngs_modulus() *
             parts.solid.discretization().volume;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::maximum_step(const VectorType &u,
                                          const VectorType &d)
    {
      if (parts.contact == nullptr)
        return 1.;
      TimerOutput::Scope scope(parts.timer, "contact: feasible step");
      return parts.contact->maximum_step(u, d, time);
    }



    template <int dim>
    double
    IncrementalProblem<dim>::energy_scale() const
    {
      return parts.solid.materials().max_youngs_modulus() *
             parts.solid.discretization().volume;
    }



    template <int dim>
    double
    IncrementalProblem<dim>::residual_round_off() const
    {
      // The nodal forces are stresses of the size of E times areas.
      return 1e-12 * parts.solid.materials().max_youngs_modulus() *
             std::pow(parts.solid.discretization().volume,
                      (dim - 1.) / static_cast<double>(dim));
    }



    template <int dim>
    double
    IncrementalProblem<dim>::residual_noise(const VectorType &u) const
    {
      const double eps   = std::numeric_limits<double>::epsilon();
      double       noise = parts.solid.materials().max_youngs_modulus() *
                     parts.solid.discretization().mean_cell_size * u.l2_norm();
      if (mass_divisor > 0 && parts.mass != nullptr && x_a != nullptr)
        {
          VectorType size, force;
          parts.solid.reinit_vector(size);
          parts.solid.reinit_vector(force);
          for (const auto i : parts.solid.discretization().locally_owned_dofs)
            size[i] = std::max(std::abs(u[i]), std::abs((*x_a)[i]));
          size.compress(VectorOperation::insert);
          parts.mass->vmult(force, size);
          noise += force.l2_norm() / mass_divisor;
        }
      // The barrier's forces carry the round-off of the gaps they are
      // computed from (BarrierTerm::residual_noise()): with a stiff barrier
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
    bool
    IncrementalProblem<dim>::energy_and_residual(const VectorType &u,
                                                 double           &value,
                                                 VectorType       &r)
    {
      TimerOutput::Scope scope(parts.timer, "assembly: energy and residual");
      return energy_pass(u, value, &r);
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
      if (!parts.solid.materials().adaptive_projection() || projected)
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
      // The blocks projection of the materials and self-contact's
      // projected pair Hessians have an exact tangent to finish with. (For
      // a material of Tangent projection = none or adaptive the exact
      // tangent is its own: self-contact's switch changes nothing there.)
      const bool available =
        parts.solid.materials().blocks_projection() ||
        (parts.contact != nullptr && parts.contact->self_contact() != nullptr);
      exact = exact_ && available;
      return available;
    }



    template <int dim>
    unsigned int
    IncrementalProblem<dim>::solve_jacobian(const VectorType &rhs,
                                            VectorType       &x,
                                            const double relative_tolerance)
    {
      return tangent.solve(rhs, x, relative_tolerance);
    }



    // ------------------------------ the steppers ---------------------------

    template <int dim>
    Stepper<dim>::Stepper(const SimulationParts<dim> &parts,
                          const unsigned int          max_halvings,
                          const unsigned int          growth_iterations,
                          const bool                  dynamic)
      : parts(parts)
      , reporter(std::make_unique<StepReporter<dim>>(parts, dynamic))
      , control(parts.time_integration, max_halvings, growth_iterations)
    {}



    template <int dim>
    Stepper<dim>::~Stepper() = default;



    template <int dim>
    void
    Stepper<dim>::restore_time(const Output::Checkpoint &checkpoint)
    {
      restart_line = control.restore(checkpoint);
      restarted    = true;
    }



    template <int dim>
    void
    Stepper<dim>::restore_account(const Output::Checkpoint &checkpoint,
                                  const VectorType         &u,
                                  const VectorType         &v)
    {
      reporter->restart(checkpoint, u, v);
    }



    template <int dim>
    void
    Stepper<dim>::announce_restart() const
    {
      if (restarted)
        reporter->announce_restart();
      if (!restart_line.empty())
        parts.pcout << restart_line << std::endl;
    }



    template <int dim>
    IncrementalStepper<dim>::IncrementalStepper(
      const SimulationParts<dim> &parts)
      : Stepper<dim>(parts,
                     parts.nonlinear.max_step_halvings,
                     parts.nonlinear.step_growth_iterations,
                     parts.time_integration.dynamic())
      , tangent(parts)
      , problem(parts, tangent)
    {
      if (parts.contact != nullptr)
        hooks.push_back(std::make_unique<ContactStep<dim>>(parts));
    }



    template <int dim>
    void
    IncrementalStepper<dim>::restore(const Output::Checkpoint &checkpoint,
                                     const VectorType         &u,
                                     const VectorType         &v)
    {
      this->restore_time(checkpoint);
      for (const auto &hook : hooks)
        hook->restore(checkpoint);
      this->restore_account(checkpoint, u, v);
      // The checkpoint's state, as the final report sees it if no step is
      // left (a finished run restarted with the same End time).
      problem.set_step(control.time(), 0., nullptr, nullptr);
    }



    template <int dim>
    void
    IncrementalStepper<dim>::run(VectorType &u, VectorType &v)
    {
      this->announce_restart();
      if (!restarted)
        {
          start(u, v);
          reporter->start(v);
          reporter->report_initial_state(u, v);
        }
      while (!control.finished())
        {
          Timer                    wall;
          const TimeControl::Trial trial = control.trial();
          u_n                            = u;
          v_n                            = v;
          const StepState state{control.time(), trial.t_new, u_n, u};
          const Solver::NonlinearSolveResult result =
            solve_step(state, trial.dt, reporter->account);
          if (!result.converged)
            {
              reject_step(state, trial, result.failure, v);
              continue;
            }
          if (const std::string why = parts.solid.unresolved_displacement(u);
              !why.empty())
            {
              u = u_n;
              v = v_n;
              reporter->save_last_state(u, v);
              throw SolverFailure(
                step_name(control.step() + 1, trial.t_new) + ": " + why +
                ". The last state (t = " + scientific(control.time()) +
                ") is in " + parts.writer.partial_folder() + "/.");
            }
          control.accept(trial, result.iterations);
          book_step(state, trial.dt, v, reporter->account);
          Output::StepRecord record;
          record.step              = control.step();
          record.time              = control.time();
          record.dt                = trial.dt;
          record.newton_iterations = result.iterations;
          record.linear_iterations = result.linear_iterations;
          std::ostringstream progress;
          progress << "  dt = " << scientific(trial.dt) << "  nonlinear "
                   << std::setw(3) << result.iterations << "  linear "
                   << std::setw(4) << result.linear_iterations;
          reporter->report(
            record, u, v, control.finished(), false, wall, progress.str());
          checkpoint_if_due(u, v);
        }
      finish(u, v);
    }



    template <int dim>
    void
    IncrementalStepper<dim>::checkpoint_if_due(const VectorType &u,
                                               const VectorType &v)
    {
      if (!reporter->checkpoint_due())
        return;
      Output::Checkpoint checkpoint;
      control.save(checkpoint);
      for (const auto &hook : hooks)
        hook->save(checkpoint);
      reporter->write_checkpoint(u, v, checkpoint, this->checkpoint_vector());
    }



    template <int dim>
    std::string
    IncrementalStepper<dim>::step_name(const unsigned int step,
                                       const double       t) const
    {
      return std::string(dynamic() ? "time step " : "load step ") +
             std::to_string(step) + " (t = " + scientific(t) + ")";
    }



    template <int dim>
    Solver::NonlinearSolveResult
    IncrementalStepper<dim>::solve_step(const StepState               &state,
                                        const double                   dt,
                                        Postprocessing::EnergyAccount &account)
    {
      const double step_force = begin_step(state.t1, dt, state.u);
      // Why a hook refuses the step before it is solved (empty: none does).
      std::string refused;
      for (const auto &hook : hooks)
        if (refused.empty())
          refused = hook->begin_step(state, account);
      Solver::NonlinearSolveResult result;
      {
        TimerOutput::Scope scope(parts.timer, "nonlinear solve");
        const auto         solve = [&]() {
          return parts.nonlinear.method == Solver::NonlinearMethod::newton ?
                           Solver::solve_energy_newton(problem,
                                               parts.nonlinear,
                                               state.u,
                                               step_force,
                                               parts.nonlinear.iteration_log ?
                                                         &parts.pcout :
                                                         nullptr) :
                           Solver::solve_kinsol(problem,
                                        parts.nonlinear,
                                        state.u,
                                        step_force);
        };
        if (!refused.empty())
          {
            result.failure = refused;
            return result;
          }
        result = solve();
        // Again while a hook's lagged quantities move (friction's normal
        // forces).
        for (unsigned int pass = 1; result.converged; ++pass)
          {
            bool again = false;
            for (const auto &hook : hooks)
              again = hook->solve_again(state, pass) || again;
            if (!again)
              break;
            Solver::NonlinearSolveResult next = solve();
            next.iterations += result.iterations;
            next.linear_iterations += result.linear_iterations;
            result = next;
          }
      }
      for (const auto &hook : hooks)
        if (result.converged)
          if (const std::string why = hook->check_step(state); !why.empty())
            {
              result.converged = false;
              result.failure   = why;
            }
      return result;
    }



    template <int dim>
    void
    IncrementalStepper<dim>::reject_step(const StepState          &state,
                                         const TimeControl::Trial &trial,
                                         const std::string        &failure,
                                         VectorType               &v)
    {
      state.u = u_n;
      v       = v_n;
      for (const auto &hook : hooks)
        hook->rejected_step(state);
      parts.pcout << "step " << std::setw(4) << control.step() + 1
                  << "  t = " << scientific(trial.t_new)
                  << "  not converged: " << failure << std::endl;
      const unsigned int halvings = control.halvings();
      if (control.halve(trial))
        return;
      reporter->save_last_state(state.u, v);
      throw SolverFailure(
        step_name(control.step() + 1, trial.t_new) +
        " did not converge with a step of " + scientific(trial.dt) + " (" +
        std::to_string(halvings) +
        " halvings in a row; steps may shrink to Time step / 2^" +
        std::to_string(control.max_halvings()) + "): " + failure +
        ". The last converged state (t = " + scientific(control.time()) +
        ") is in " + parts.writer.partial_folder() + "/.");
    }



    template <int dim>
    void
    IncrementalStepper<dim>::book_step(const StepState               &state,
                                       const double                   dt,
                                       VectorType                    &v,
                                       Postprocessing::EnergyAccount &account)
    {
      // The step's work of the loads and the boundaries (f . du) and its
      // dissipation (dt v.Cv with the step's mean velocity du/dt: exact for
      // the average acceleration rule on linear problems).
      end_step(state.t1, dt, state.u, v);
      VectorType increment(state.u), a, w;
      increment -= state.u0;
      parts.solid.reinit_vector(a);
      parts.solid.reinit_vector(w);
      account.add_work(external_work_rate(parts,
                                          end_state(state.t1, state.u, v, a, w),
                                          increment));
      if (dynamic() && parts.damping != nullptr && !parts.damping->is_zero())
        {
          increment /= dt;
          account.add_dissipation(dt * parts.damping->norm_squared(increment));
        }
      for (const auto &hook : hooks)
        hook->accepted_step(state, account);
    }



    template <int dim>
    void
    IncrementalStepper<dim>::finish(const VectorType &u, const VectorType &v)
    {
      const double             t = control.time();
      std::vector<std::string> lines;
      if (parts.solid.materials().adaptive_projection())
        lines.push_back("Newton iterations with the projected tangent: " +
                        std::to_string(problem.n_projected_tangents));
      if (problem.n_exact_tangents > 0)
        lines.push_back(
          "Newton iterations with the exact tangent (after "
          "the blocks projection" +
          std::string(parts.contact != nullptr &&
                          parts.contact->self_contact() != nullptr ?
                        " or self-contact's projected pairs" :
                        "") +
          " converged linearly): " + std::to_string(problem.n_exact_tangents));
      VectorType a, w;
      parts.solid.reinit_vector(a);
      parts.solid.reinit_vector(w);
      reporter->finish(end_state(t, u, v, a, w), v, lines);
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
    template class Stepper<2>;
    template class Stepper<3>;
    template class TangentSystem<2>;
    template class TangentSystem<3>;
    template class IncrementalProblem<2>;
    template class IncrementalProblem<3>;
    template class IncrementalStepper<2>;
    template class IncrementalStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
