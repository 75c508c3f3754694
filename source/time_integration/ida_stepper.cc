// Dynamics with SUNDIALS IDA: the solid's first-order system as a
// Solver::DaeProblem.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/ida_solver.h>
#include <invertible_elasticity/time_integration/ida_stepper.h>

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
      using Solver::BlockVectorType;

      /**
       * The solid's first-order system for IDA. Rows of y = [u; v]: on the
       * free DoFs \f$\dot u - v\f$ and \f$M\dot v + C v + f_{int}(u) -
       * f_{ext}(t)\f$ (M and C in full, so that prescribed velocities and
       * accelerations act on the free rows), on the Dirichlet DoFs the
       * algebraic \f$u - g(t)\f$ and \f$v - \dot g(t)\f$. Reports each
       * output time to the results writer with the energy bookkeeping.
       */
      template <int dim>
      class SolidDae : public Solver::DaeProblem
      {
      public:
        SolidDae(const SimulationParts<dim> &parts, TangentSystem<dim> &tangent)
          : parts(parts)
          , solid(parts.solid)
          , tangent(tangent)
          , n_dofs(solid.dof_handler.n_dofs())
        {
          for (const auto dof : solid.locally_owned_dofs)
            if (solid.zero_constraints.is_constrained(dof))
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
          v.reinit(std::vector<IndexSet>(2, solid.locally_owned_dofs),
                   solid.communicator);
        }

        IndexSet
        differential_components() const override
        {
          IndexSet differential(2 * n_dofs);
          for (const auto dof : solid.locally_owned_dofs)
            if (!solid.zero_constraints.is_constrained(dof))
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
          // The prescribed accelerations on the Dirichlet DoFs act on the
          // free rows through M_fc.
          y_dot.block(1) = 0.;
          solid.apply_boundary_accelerations(t, y_dot.block(1));
          Assembly::AssemblyRequest request;
          request.residual = true;
          Assembly::AssemblyOutput output;
          output.residual = &force;
          if (!parts.assembler.assemble(request, state_of(t, y, y_dot), output))
            throw SolverFailure("the residual is not defined at the initial "
                                "state (an inverted element without "
                                "extension?)");
          force *= -1.;
          parts.mass->solve_free(scratch, force);
          for (const auto dof : solid.locally_owned_dofs)
            if (!solid.zero_constraints.is_constrained(dof))
              y_dot.block(1)[dof] = scratch[dof];
          y_dot.block(1).compress(VectorOperation::insert);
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
          solid.zero_constraints.set_zero(reduced);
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

        // Energy bookkeeping at the output times: the power and the
        // dissipation rate v.Cv integrated by the trapezoidal rule between
        // outputs (so its error is O(output period^2), not IDA's).
        void
        output(const double                 t,
               const BlockVectorType       &y,
               const BlockVectorType       &y_dot,
               const unsigned int           ida_output,
               const Solver::IdaStatistics &statistics) override
        {
          const unsigned int step   = first_step + ida_output;
          auto              &writer = parts.writer;
          auto              &pcout  = parts.pcout;
          const VectorType  &u      = y.block(0);
          const VectorType  &v      = y.block(1);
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
              work +=
                0.5 *
                (external_work_rate(parts, state_of(t, y, y_dot), increment) +
                 external_work_rate(parts,
                                    state_of(last_time, last_y, last_y_dot),
                                    increment));
              dissipation += 0.5 * (rate + last_rate) * (t - last_time);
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

          const double end   = parts.time_integration.end_time;
          const bool   final = !(t < end * (1. - 1e-9)) || step == 0;
          const bool   write = final || writer.fields_due(step, t);
          summary            = writer.summarize(u, write);
          record.step        = step;
          record.time        = t;
          record.dt          = statistics.last_step;
          record.order       = statistics.last_order;
          record.newton_iterations =
            statistics.nonlinear_iterations - last.nonlinear_iterations;
          record.linear_iterations = linear_iterations - last_linear;
          record.kinetic_energy    = 0.5 * parts.mass->norm_squared(v);
          if (step == 0)
            initial_total = summary.elastic_energy + record.kinetic_energy;
          record.external_work        = work;
          record.damping_dissipation  = dissipation;
          record.energy_balance_error = summary.elastic_energy +
                                        record.kinetic_energy + dissipation -
                                        work - initial_total;
          record.wall_seconds = wall.wall_time();
          wall.restart();
          writer.write_statistics(record, summary);
          writer.write_probes(step, t, u, &v);
          if (write)
            writer.write_fields(step, t, u, &v);
          pcout << "step " << std::setw(4) << step << "  t = " << scientific(t);
          if (step == 0)
            pcout << "  initial state";
          else
            pcout << "  IDA steps " << std::setw(3)
                  << statistics.steps - last.steps << "  last dt "
                  << scientific(statistics.last_step) << "  order "
                  << statistics.last_order << "  nonlinear " << std::setw(3)
                  << record.newton_iterations << "  linear " << std::setw(4)
                  << record.linear_iterations;
          pcout << "  energy " << scientific(summary.elastic_energy, 10)
                << "  kinetic " << scientific(record.kinetic_energy, 6)
                << "  inverted cells " << summary.inverted_cells << "  min J "
                << scientific(summary.min_J) << std::endl;
          last        = statistics;
          last_linear = linear_iterations;
          last_time   = t;
          last_y      = y;
          last_y_dot  = y_dot;

          const unsigned int interval = parts.output.checkpoint_interval;
          if (interval > 0 && step > 0 && step % interval == 0)
            {
              const Output::Checkpoint checkpoint =
                make_checkpoint(parts,
                                step,
                                t,
                                statistics.last_step,
                                work,
                                dissipation,
                                initial_total,
                                initial_momentum);
              Output::write_checkpoint(writer.partial_folder(),
                                       checkpoint,
                                       u,
                                       v);
            }
        }

        /// The step number of IDA's first output (the restart step).
        unsigned int   first_step = 0;
        Tensor<1, dim> initial_momentum;

        const SimulationParts<dim>          &parts;
        const Solid::ElasticSolid<dim>      &solid;
        TangentSystem<dim>                  &tangent;
        const types::global_dof_index        n_dofs;
        std::vector<types::global_dof_index> constrained;
        VectorType                           g, g_dot, scratch, force;
        double                               alpha             = 0.;
        unsigned int                         linear_iterations = 0;

        Output::StepRecord    record;
        Output::StateSummary  summary;
        Solver::IdaStatistics last;
        unsigned int          last_linear = 0;
        double                last_time = 0., last_rate = 0.;
        double                work = 0., dissipation = 0., initial_total = 0.;
        BlockVectorType       last_y, last_y_dot;
        Timer                 wall;
      };
    } // namespace



    template <int dim>
    IdaStepper<dim>::IdaStepper(const SimulationParts<dim> &parts)
      : parts(parts)
      , tangent(parts)
    {}



    template <int dim>
    void
    IdaStepper<dim>::run(VectorType               &u,
                         VectorType               &v,
                         const Output::Checkpoint *restart)
    {
      const auto     &time_axis = parts.time_integration;
      SolidDae<dim>   dae(parts, tangent);
      double          t0 = 0.;
      BlockVectorType y, y_dot;
      dae.reinit_vector(y);
      dae.reinit_vector(y_dot);
      y.block(0)                      = u;
      y.block(1)                      = v;
      y_dot.block(0)                  = v;
      Tensor<1, dim> initial_momentum = parts.mass->momentum(v);
      if (restart != nullptr)
        {
          t0                = restart->time;
          dae.first_step    = restart->step;
          dae.record.step   = restart->step;
          dae.record.time   = t0;
          dae.work          = restart->work;
          dae.dissipation   = restart->dissipation;
          dae.initial_total = restart->initial_total;
          for (unsigned int c = 0; c < dim; ++c)
            initial_momentum[c] = restart->initial_momentum[c];
          parts.pcout << "restart at step " << restart->step
                      << ", t = " << scientific(t0) << std::endl;
        }
      dae.initial_momentum = initial_momentum;
      // A restart always starts from a consistent acceleration: IDA's
      // history (order, step sizes) is not in the checkpoint.
      if (time_axis.ida_initial_condition == InitialCondition::computed ||
          restart != nullptr)
        dae.consistent_acceleration(t0, y, y_dot);

      Solver::IdaSettings settings;
      settings.initial_time = t0;
      settings.final_time   = time_axis.end_time;
      settings.initial_step = time_axis.ida_initial_step;
      // Reports every Time step, the last one at End time; where End time
      // leaves a remainder shorter than end_merge_fraction Time step, the
      // reports are spread evenly instead (each interval longer by less
      // than that fraction), so that no report is a sliver of its own.
      const double rest    = time_axis.end_time - t0;
      const double reports = time_axis.steps_from(t0);
      settings.output_period =
        (reports * time_axis.time_step > rest ? time_axis.time_step :
                                                rest / reports);
      settings.minimum_step  = time_axis.ida_minimum_step;
      settings.maximum_order = time_axis.ida_maximum_order;
      settings.maximum_nonlinear_iterations =
        time_axis.ida_maximum_nonlinear_iterations;
      settings.absolute_tolerance = time_axis.ida_absolute_tolerance;
      settings.relative_tolerance = time_axis.ida_relative_tolerance;
      settings.correct_initial_condition =
        (time_axis.ida_initial_condition == InitialCondition::ida &&
         restart == nullptr);

      Solver::IdaStatistics statistics;
      const bool            finished =
        restart != nullptr && !(t0 < time_axis.end_time * (1. - 1e-9));
      if (finished)
        {
          // A finished run restarted with the same End time: nothing is
          // left to integrate; the report is the checkpoint's state.
          dae.summary                    = parts.writer.summarize(u, false);
          dae.record.kinetic_energy      = 0.5 * parts.mass->norm_squared(v);
          dae.record.external_work       = dae.work;
          dae.record.damping_dissipation = dae.dissipation;
          dae.record.energy_balance_error =
            dae.summary.elastic_energy + dae.record.kinetic_energy +
            dae.dissipation - dae.work - dae.initial_total;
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
            if (dae.last_y.size() > 0 &&
                parts.writer.last_written_step() != dae.record.step)
              {
                parts.writer.summarize(dae.last_y.block(0), true);
                parts.writer.write_fields(dae.record.step,
                                          dae.last_time,
                                          dae.last_y.block(0),
                                          &dae.last_y.block(1));
              }
            throw SolverFailure(std::string(e.what()) +
                                ". The last reported state is in " +
                                parts.writer.partial_folder() + "/.");
          }
      u = y.block(0);
      v = y.block(1);

      std::vector<std::string> lines;
      lines.push_back(
        energy_balance_line(dae.record, dae.work, dae.dissipation));
      lines.push_back(momentum_line(initial_momentum, parts.mass->momentum(v)));
      lines.push_back("IDA: " + std::to_string(statistics.steps) + " steps, " +
                      std::to_string(statistics.nonlinear_iterations) +
                      " Newton iterations, " +
                      std::to_string(dae.linear_iterations) +
                      " linear iterations");
      if (parts.linear.type != Solver::LinearSolverType::direct)
        lines.push_back(
          "AMG hierarchies built: " +
          std::to_string(parts.tangent_solver.n_preconditioner_builds()));
      Output::report_final_state(parts.solid,
                                 parts.output,
                                 parts.assembler,
                                 dae.state_of(dae.last_time,
                                              dae.last_y,
                                              dae.last_y_dot),
                                 dae.summary,
                                 lines,
                                 std::cout);
    }



    template class IdaStepper<2>;
    template class IdaStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
