// Dynamics with SUNDIALS IDA: the solid's first-order system as a
// Solver::DaeProblem.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/solver/ida_solver.h>
#include <invertible_elasticity/time_integration/ida_stepper.h>
#include <invertible_elasticity/time_integration/step_reporter.h>
#include <invertible_elasticity/time_integration/time_control.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {



    namespace
    {

      /**
       * The solid's first-order system for IDA. Rows of y = [u; v]: on the
       * free DoFs \f$\dot u - v\f$ and \f$M\dot v + C v + f_{int}(u) -
       * f_{ext}(t)\f$ (M and C in full, so that prescribed velocities and
       * accelerations act on the free rows), on the Dirichlet DoFs the
       * algebraic \f$u - g(t)\f$ and \f$v - \dot g(t)\f$. Adds the work and
       * the dissipation between output times to the reporter's account and
       * reports each output time.
       */
      template <int dim>
      class SolidDae : public Solver::DaeProblem
      {
      public:
        SolidDae(const SimulationParts<dim> &parts,
                 TangentSystem<dim>         &tangent,
                 StepReporter<dim>          &reporter,
                 TimeControl                &control)
          : parts(parts)
          , solid(parts.solid)
          , tangent(tangent)
          , reporter(reporter)
          , control(control)
          , n_dofs(solid.discretization().dof_handler.n_dofs())
        {
          for (const auto dof : solid.discretization().locally_owned_dofs)
            if (solid.discretization().zero_constraints.is_constrained(dof))
              constrained.push_back(dof);
          for (VectorType *x : {&g, &g_dot, &scratch, &force})
            solid.reinit_vector(*x);
        }

        /// The assembler's state of (y, y_dot) at t.
        Assembly::AssemblyState
        state_of(const double           t,
                 const BlockVectorType &y,
                 const BlockVectorType &y_dot) const
        {
          Assembly::AssemblyState state;
          state.displacement = &y.block(0);
          state.velocity     = &y.block(1);
          state.acceleration = &y_dot.block(1);
          state.time         = t;
          return state;
        }

        void
        reinit_vector(BlockVectorType &v) const override
        {
          v.reinit(
            std::vector<IndexSet>(2, solid.discretization().locally_owned_dofs),
            solid.communicator);
        }

        IndexSet
        differential_components() const override
        {
          IndexSet differential(2 * n_dofs);
          for (const auto dof : solid.discretization().locally_owned_dofs)
            if (!solid.discretization().zero_constraints.is_constrained(dof))
              {
                differential.add_index(dof);
                differential.add_index(n_dofs + dof);
              }
          differential.compress();
          return differential;
        }

        /// The free rows of M a0 = f_ext - f_int(u0) - C v0 into
        /// y_dot.block(1) (a consistent initial acceleration).
        void
        consistent_acceleration(const double           t,
                                const BlockVectorType &y,
                                BlockVectorType       &y_dot)
        {
          TimeIntegration::consistent_acceleration(
            parts, t, y.block(0), y.block(1), y_dot.block(1), force, scratch);
        }

        bool
        residual(const double           t,
                 const BlockVectorType &y,
                 const BlockVectorType &y_dot,
                 BlockVectorType       &F) override
        {
          TimerOutput::Scope        scope(parts.timer, "assembly: residual");
          Assembly::AssemblyRequest request;
          request.residual = true;
          Assembly::AssemblyOutput output;
          output.residual = &F.block(1);
          if (!parts.assembler.assemble(request, state_of(t, y, y_dot), output))
            return false;
          F.block(0) = y_dot.block(0);
          F.block(0) -= y.block(1);
          g = y.block(0);
          solid.apply_boundary_values(t, g);
          g_dot = y.block(1);
          solid.apply_boundary_velocities(t, g_dot);
          for (const auto dof : constrained)
            {
              F.block(0)[dof] = y.block(0)[dof] - g[dof];
              F.block(1)[dof] = y.block(1)[dof] - g_dot[dof];
            }
          F.compress(VectorOperation::insert);
          bool finite = true;
          for (unsigned int b = 0; b < 2; ++b)
            for (const auto value : F.block(b))
              finite = finite && std::isfinite(value);
          return Utilities::MPI::min(finite ? 1 : 0, solid.communicator) == 1;
        }

        void
        setup_jacobian(const double           t,
                       const BlockVectorType &y,
                       const BlockVectorType &y_dot,
                       const double           a) override
        {
          alpha = a;
          tangent.setup(state_of(t, y, y_dot), a * a, a, false);
        }

        // The block system [aI, -I; K, aM + C] [x_u; x_v] = [b_u; b_v] on
        // the free rows, identity on the Dirichlet rows. Eliminating x_v =
        // a x_u - b_u gives (K + aC + a^2 M) x_u = b_v + (aM + C)_ff b_u -
        // (aM + C)_fc b_v,c - K_fc b_u,c. The last term is left out (the
        // tangent has no K_fc): b_u,c is the mismatch of IDA's prediction
        // with g(t), zero after the first Newton iteration of a step, so
        // only that iteration is a little more inexact.
        unsigned int
        solve_jacobian(const BlockVectorType &rhs, BlockVectorType &x) override
        {
          const VectorType &b_u = rhs.block(0);
          const VectorType &b_v = rhs.block(1);
          scratch               = b_u;
          for (const auto dof : constrained)
            scratch[dof] = -b_v[dof];
          scratch.compress(VectorOperation::insert);
          VectorType &reduced = x.block(1);
          parts.mass->vmult(reduced, scratch);
          reduced *= alpha;
          if (!parts.damping->is_zero())
            {
              parts.damping->vmult(force, scratch);
              reduced += force;
            }
          reduced += b_v;
          solid.discretization().zero_constraints.set_zero(reduced);
          VectorType &x_u               = x.block(0);
          x_u                           = 0.;
          const unsigned int iterations = tangent.solve(reduced, x_u);
          linear_iterations += iterations;
          VectorType &x_v = x.block(1);
          x_v             = x_u;
          x_v *= alpha;
          x_v -= b_u;
          for (const auto dof : constrained)
            {
              x_u[dof] = b_u[dof];
              x_v[dof] = b_v[dof];
            }
          x.compress(VectorOperation::insert);
          return iterations;
        }

        // The energy account at the output times: the power and the
        // dissipation rate v.Cv integrated by the trapezoidal rule between
        // outputs (so its error is O(output period^2), not IDA's).
        void
        output(const double                 t,
               const BlockVectorType       &y,
               const BlockVectorType       &y_dot,
               const unsigned int           ida_output,
               const Solver::IdaStatistics &statistics) override
        {
          const unsigned int step = first_step + ida_output;
          const VectorType  &u    = y.block(0);
          const VectorType  &v    = y.block(1);
          const double       rate =
            parts.damping->is_zero() ? 0. : parts.damping->norm_squared(v);
          if (ida_output > 0)
            {
              // The work as the trapezoid of f . du between reported states
              // (exact for dead loads), not of the power f . v: the reported
              // velocities alias a vibration faster than the reporting
              // interval, and their trapezoid gave gravity negative work.
              VectorType increment = u;
              increment -= last_y.block(0);
              reporter.account.add_work(
                0.5 *
                (external_work_rate(parts, state_of(t, y, y_dot), increment) +
                 external_work_rate(parts,
                                    state_of(last_time, last_y, last_y_dot),
                                    increment)));
              reporter.account.add_dissipation(0.5 * (rate + last_rate) *
                                               (t - last_time));
            }
          last_rate = rate;
          if (ida_output == 0 && first_step > 0)
            {
              // A restart: this state is the checkpoint's, already reported.
              last        = statistics;
              last_linear = linear_iterations;
              last_time   = t;
              last_y      = y;
              last_y_dot  = y_dot;
              return;
            }

          if (const std::string why = parts.solid.unresolved_displacement(u);
              !why.empty())
            throw SolverFailure("at t = " + scientific(t) + ": " + why);
          const double       end   = parts.time_integration.end_time;
          const bool         final = !(t < end * (1. - 1e-9)) || step == 0;
          Output::StepRecord record;
          record.step  = step;
          record.time  = t;
          record.dt    = statistics.last_step;
          record.order = statistics.last_order;
          record.newton_iterations =
            statistics.nonlinear_iterations - last.nonlinear_iterations;
          record.linear_iterations = linear_iterations - last_linear;
          std::ostringstream progress;
          if (step == 0)
            progress << "  initial state";
          else
            progress << "  IDA steps " << std::setw(3)
                     << statistics.steps - last.steps << "  last dt "
                     << scientific(statistics.last_step) << "  order "
                     << statistics.last_order << "  nonlinear " << std::setw(3)
                     << record.newton_iterations << "  linear " << std::setw(4)
                     << record.linear_iterations;
          reporter.report(record, u, v, final, step == 0, wall, progress.str());
          wall.restart();
          last        = statistics;
          last_linear = linear_iterations;
          last_time   = t;
          last_y      = y;
          last_y_dot  = y_dot;
          // IDA's axis: its last internal step to go on with, anchored at
          // the report (a restart starts IDA afresh there).
          control.reached(step, t, statistics.last_step);
          if (reporter.checkpoint_due())
            {
              Output::Checkpoint checkpoint;
              control.save(checkpoint);
              reporter.write_checkpoint(u, v, checkpoint);
            }
        }

        /// The step number of IDA's first output (the restart step).
        unsigned int first_step = 0;

        const SimulationParts<dim>          &parts;
        const Solid::ElasticSolid<dim>      &solid;
        TangentSystem<dim>                  &tangent;
        StepReporter<dim>                   &reporter;
        TimeControl                         &control;
        const types::global_dof_index        n_dofs;
        std::vector<types::global_dof_index> constrained;
        VectorType                           g, g_dot, scratch, force;
        double                               alpha             = 0.;
        unsigned int                         linear_iterations = 0;

        Solver::IdaStatistics last;
        unsigned int          last_linear = 0;
        double                last_time = 0., last_rate = 0.;
        BlockVectorType       last_y, last_y_dot;
        Timer                 wall;
      };
    } // namespace



    template <int dim>
    IdaStepper<dim>::IdaStepper(const SimulationParts<dim> &parts)
      : Stepper<dim>(parts, 0, 0, true)
      , tangent(parts)
    {}



    template <int dim>
    void
    IdaStepper<dim>::restore(const Output::Checkpoint &checkpoint,
                             const VectorType         &u,
                             const VectorType         &v)
    {
      this->restore_time(checkpoint);
      this->restore_account(checkpoint, u, v);
    }



    template <int dim>
    void
    IdaStepper<dim>::run(VectorType &u, VectorType &v)
    {
      const auto     &time_axis = parts.time_integration;
      auto           &reporter  = *this->reporter;
      SolidDae<dim>   dae(parts, tangent, reporter, control);
      BlockVectorType y, y_dot;
      dae.reinit_vector(y);
      dae.reinit_vector(y_dot);
      y.block(0)     = u;
      y.block(1)     = v;
      y_dot.block(0) = v;
      // The time axis: IDA takes its own steps and reports at the
      // control's period from the start (or the checkpoint's time).
      const double t0 = control.time();
      dae.first_step  = control.step();
      this->announce_restart();
      if (!restarted)
        reporter.start(v);
      // A restart always starts from a consistent acceleration: IDA's
      // history (order, step sizes) is not in the checkpoint.
      if (time_axis.ida_initial_condition == InitialCondition::computed ||
          restarted)
        dae.consistent_acceleration(t0, y, y_dot);

      Solver::IdaSettings settings;
      settings.initial_time  = t0;
      settings.final_time    = time_axis.end_time;
      settings.initial_step  = time_axis.ida_initial_step;
      settings.output_period = control.report_period();
      settings.minimum_step  = time_axis.ida_minimum_step;
      settings.maximum_order = time_axis.ida_maximum_order;
      settings.maximum_nonlinear_iterations =
        time_axis.ida_maximum_nonlinear_iterations;
      settings.absolute_tolerance = time_axis.ida_absolute_tolerance;
      settings.relative_tolerance = time_axis.ida_relative_tolerance;
      settings.correct_initial_condition =
        (time_axis.ida_initial_condition == InitialCondition::ida &&
         !restarted);

      Solver::IdaStatistics statistics;
      const bool            finished =
        restarted && !(t0 < time_axis.end_time * (1. - 1e-9));
      if (finished)
        {
          // A finished run restarted with the same End time: nothing is
          // left to integrate; the report is the checkpoint's state.
          dae.last_y     = y;
          dae.last_y_dot = y_dot;
          dae.last_time  = t0;
        }
      else
        try
          {
            TimerOutput::Scope scope(parts.timer, "IDA");
            statistics = Solver::solve_dae_with_ida(dae, settings, y, y_dot);
          }
        catch (const SolverFailure &e)
          {
            if (dae.last_y.size() > 0)
              reporter.save_last_state(dae.last_y.block(0),
                                       dae.last_y.block(1));
            throw SolverFailure(std::string(e.what()) +
                                ". The last reported state is in " +
                                parts.writer.partial_folder() + "/.");
          }
      u = y.block(0);
      v = y.block(1);

      reporter.finish(dae.state_of(dae.last_time, dae.last_y, dae.last_y_dot),
                      v,
                      {"IDA: " + std::to_string(statistics.steps) + " steps, " +
                       std::to_string(statistics.nonlinear_iterations) +
                       " Newton iterations, " +
                       std::to_string(dae.linear_iterations) +
                       " linear iterations"});
    }



    template class IdaStepper<2>;
    template class IdaStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
