// Dynamics with SUNDIALS IDA: the only file that touches deal.II's IDA
// wrapper (and, for IDA's step statistics, IDA's C interface).
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/ida_stepper.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/sundials/ida.h>

#include <cmath>
#include <ida/ida.h>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    namespace
    {
      using BlockVectorType = TrilinosWrappers::MPI::BlockVector;
      using IDA             = SUNDIALS::IDA<BlockVectorType>;

      // deal.II 9.4's IDA keeps IDA's memory private, and with it the
      // order and step size of the last step, which statistics.csv reports.
      // An explicit instantiation may name a private member (C++17
      // [temp.spec]/6); this one exposes IDA::ida_mem to this file only.
      struct IdaMemoryTag
      {
        using type = void *IDA::*;
        friend type        get(IdaMemoryTag);
      };
      template <typename Tag, typename Tag::type member>
      struct ExposeMember
      {
        friend typename Tag::type
        get(Tag)
        {
          return member;
        }
      };
      template struct ExposeMember<IdaMemoryTag, &IDA::ida_mem>;

      /// IDA's counters.
      struct IdaCounters
      {
        long   steps                = 0;
        long   nonlinear_iterations = 0;
        int    last_order           = 0;
        double last_step            = 0.;
      };

      IdaCounters
      counters(IDA &ida)
      {
        void       *memory = ida.*get(IdaMemoryTag());
        IdaCounters c;
        if (memory == nullptr)
          return c;
        IDAGetNumSteps(memory, &c.steps);
        IDAGetNumNonlinSolvIters(memory, &c.nonlinear_iterations);
        IDAGetLastOrder(memory, &c.last_order);
        IDAGetLastStep(memory, &c.last_step);
        return c;
      }
    } // namespace



    template <int dim>
    IdaStepper<dim>::IdaStepper(const SimulationParts<dim> &parts)
      : parts(parts)
      , tangent(parts)
    {}



    template <int dim>
    void
    IdaStepper<dim>::run(VectorType &u0, VectorType &v0)
    {
      const auto        &solid        = parts.solid;
      const auto        &time_axis    = solid.parameters.time_integration;
      const auto        &mass         = *parts.mass;
      const auto        &damping      = *parts.damping;
      auto              &writer       = parts.writer;
      auto              &pcout        = parts.pcout;
      const MPI_Comm     communicator = solid.communicator;
      const unsigned int n_dofs       = solid.dof_handler.n_dofs();

      // The locally owned Dirichlet DoFs: their rows are algebraic.
      std::vector<types::global_dof_index> constrained;
      for (const auto dof : solid.locally_owned_dofs)
        if (solid.zero_constraints.is_constrained(dof))
          constrained.push_back(dof);

      const std::vector<IndexSet> partitioning(2, solid.locally_owned_dofs);
      auto                        reinit_block = [&](BlockVectorType &y) {
        y.reinit(partitioning, communicator);
      };
      VectorType g, g_dot, scratch, force;
      for (VectorType *x : {&g, &g_dot, &scratch, &force})
        solid.reinit_vector(*x);

      // The state IDA sees, as the assembler's state.
      auto state_of = [&](const double           t,
                          const BlockVectorType &y,
                          const BlockVectorType &y_dot) {
        Assembly::AssemblyState state;
        state.displacement = &y.block(0);
        state.velocity     = &y.block(1);
        state.acceleration = &y_dot.block(1);
        state.time         = t;
        return state;
      };

      // The consistent initial acceleration M a0 = f_ext - f_int(u0) - C v0
      // on the free DoFs.
      BlockVectorType y, y_dot;
      reinit_block(y);
      reinit_block(y_dot);
      y.block(0)     = u0;
      y.block(1)     = v0;
      y_dot.block(0) = v0;
      if (time_axis.ida_initial_condition == InitialCondition::computed)
        {
          Assembly::AssemblyRequest request;
          request.residual = true;
          Assembly::AssemblyOutput output;
          output.residual = &force;
          if (!parts.assembler.assemble(request,
                                        state_of(0., y, y_dot),
                                        output))
            throw SolverFailure("the residual is not defined at the initial "
                                "state (an inverted element without "
                                "extension?)");
          force *= -1.;
          mass.solve_free(y_dot.block(1), force);
        }

      Solver::CallbackGuard guard;
      unsigned int          linear_iterations = 0;
      double                alpha             = 0.;

      IDA::AdditionalData data(0.,
                               time_axis.end_time,
                               time_axis.ida_initial_step,
                               time_axis.time_step,
                               time_axis.ida_minimum_step,
                               time_axis.ida_maximum_order,
                               time_axis.ida_maximum_nonlinear_iterations,
                               0.,
                               time_axis.ida_absolute_tolerance,
                               time_axis.ida_relative_tolerance,
                               true,
                               time_axis.ida_initial_condition ==
                                   InitialCondition::ida ?
                                 IDA::AdditionalData::use_y_diff :
                                 IDA::AdditionalData::none,
                               IDA::AdditionalData::none);
      IDA                 ida(data, communicator);

      ida.reinit_vector = reinit_block;

      ida.differential_components = [&]() {
        IndexSet differential(2 * n_dofs);
        for (const auto dof : solid.locally_owned_dofs)
          if (!solid.zero_constraints.is_constrained(dof))
            {
              differential.add_index(dof);
              differential.add_index(n_dofs + dof);
            }
        differential.compress();
        return differential;
      };

      ida.residual = [&](const double           t,
                         const BlockVectorType &y,
                         const BlockVectorType &y_dot,
                         BlockVectorType       &F) -> int {
        return guard.call([&]() {
          TimerOutput::Scope        scope(parts.timer, "assembly: residual");
          Assembly::AssemblyRequest request;
          request.residual = true;
          Assembly::AssemblyOutput output;
          output.residual = &F.block(1);
          if (!parts.assembler.assemble(request, state_of(t, y, y_dot), output))
            return 1;
          F.block(0) = y_dot.block(0);
          F.block(0) -= y.block(1);
          // The Dirichlet rows: u - g(t) and v - g'(t).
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
          return Utilities::MPI::min(finite ? 1 : 0, communicator) == 1 ? 0 : 1;
        });
      };

      ida.setup_jacobian = [&](const double           t,
                               const BlockVectorType &y,
                               const BlockVectorType &y_dot,
                               const double           a) -> int {
        return guard.call([&]() {
          alpha = a;
          tangent.setup(state_of(t, y, y_dot), a * a, a, false);
          return 0;
        });
      };

      // The block system [aI, -I; K, aM + C] [x_u; x_v] = [b_u; b_v] on the
      // free rows, identity on the Dirichlet rows. Eliminating x_v = a x_u -
      // b_u gives (K + aC + a^2 M) x_u = b_v + (aM + C)_ff b_u - (aM + C)_fc
      // b_v,c - K_fc b_u,c. The last term is left out (the tangent has no
      // K_fc): b_u,c is the mismatch of IDA's prediction with g(t), zero
      // after the first Newton iteration, so this only makes IDA's Newton a
      // little more inexact in the first iteration of a step.
      ida.solve_with_jacobian = [&](const BlockVectorType &rhs,
                                    BlockVectorType       &x,
                                    const double) -> int {
        return guard.call([&]() {
          const VectorType &b_u = rhs.block(0);
          const VectorType &b_v = rhs.block(1);
          scratch               = b_u;
          for (const auto dof : constrained)
            scratch[dof] = -b_v[dof];
          scratch.compress(VectorOperation::insert);
          VectorType &reduced = x.block(1);
          mass.vmult(reduced, scratch);
          reduced *= alpha;
          if (!damping.is_zero())
            {
              damping.vmult(force, scratch);
              reduced += force;
            }
          reduced += b_v;
          solid.zero_constraints.set_zero(reduced);
          VectorType &x_u = x.block(0);
          x_u             = 0.;
          linear_iterations += tangent.solve(reduced, x_u);
          // x_v = a x_u - b_u; the Dirichlet rows are the identity.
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
          return 0;
        });
      };

      // Energy bookkeeping at the reported times: the power of the loads
      // and of the Dirichlet reactions and the dissipation rate, integrated
      // by the trapezoidal rule between reports.
      auto power = [&](const double           t,
                       const BlockVectorType &y,
                       const BlockVectorType &y_dot,
                       double                &dissipation_rate) {
        const VectorType &v = y.block(1);
        double            p = 0.;
        {
          Assembly::AssemblyRequest request;
          request.energy = true;
          Assembly::AssemblyState load_state;
          load_state.displacement = &v;
          load_state.time         = t;
          Assembly::AssemblyOutput output;
          parts.load_assembler.assemble(request, load_state, output);
          p -= output.energy;
        }
        if (!constrained.empty() ||
            !solid.parameters.boundary.dirichlet.empty())
          {
            Assembly::AssemblyRequest request;
            request.residual          = true;
            request.apply_constraints = false;
            Assembly::AssemblyOutput output;
            output.residual = &force;
            parts.assembler.assemble(request, state_of(t, y, y_dot), output);
            double local = 0.;
            for (const auto dof : constrained)
              local += force[dof] * v[dof];
            p += Utilities::MPI::sum(local, communicator);
          }
        dissipation_rate = damping.is_zero() ? 0. : damping.norm_squared(v);
        return p;
      };

      Output::StepRecord   record;
      Output::StateSummary summary;
      IdaCounters          last_counters;
      unsigned int         last_linear = 0;
      double last_time = 0., last_power = 0., last_dissipation_rate = 0.;
      double work = 0., dissipation = 0., initial_total = 0.;
      BlockVectorType last_y, last_y_dot;
      Timer           wall;

      ida.output_step = [&](const double           t,
                            const BlockVectorType &y,
                            const BlockVectorType &y_dot,
                            const unsigned int     step) {
        const VectorType &u                = y.block(0);
        const VectorType &v                = y.block(1);
        double            dissipation_rate = 0.;
        const double      p = power(t, y, y_dot, dissipation_rate);
        if (step > 0)
          {
            work += 0.5 * (p + last_power) * (t - last_time);
            dissipation += 0.5 * (dissipation_rate + last_dissipation_rate) *
                           (t - last_time);
          }
        last_power            = p;
        last_dissipation_rate = dissipation_rate;

        const IdaCounters c = counters(ida);
        const bool last = !(t < time_axis.end_time * (1. - 1e-12)) || step == 0;
        const bool write = last || writer.fields_due(step, t);
        summary          = writer.summarize(u, write);
        record.step      = step;
        record.time      = t;
        record.dt        = c.last_step;
        record.order     = c.last_order;
        record.newton_iterations =
          c.nonlinear_iterations - last_counters.nonlinear_iterations;
        record.linear_iterations = linear_iterations - last_linear;
        record.kinetic_energy    = 0.5 * mass.norm_squared(v);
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
                << c.steps - last_counters.steps << "  last dt "
                << scientific(c.last_step) << "  order " << c.last_order
                << "  nonlinear " << std::setw(3) << record.newton_iterations
                << "  linear " << std::setw(4) << record.linear_iterations;
        pcout << "  energy " << scientific(summary.elastic_energy, 10)
              << "  kinetic " << scientific(record.kinetic_energy, 6)
              << "  inverted cells " << summary.inverted_cells << "  min J "
              << scientific(summary.min_J) << std::endl;
        last_counters = c;
        last_linear   = linear_iterations;
        last_time     = t;
        last_y        = y;
        last_y_dot    = y_dot;
      };

      try
        {
          TimerOutput::Scope scope(parts.timer, "IDA");
          ida.solve_dae(y, y_dot);
        }
      catch (const std::exception &e)
        {
          guard.rethrow_internal_error();
          std::string message  = e.what();
          const auto  position = message.find("IDA");
          message =
            position == std::string::npos ?
              std::string() :
              ": " + message.substr(position,
                                    message.find('\n', position) - position);
          if (!guard.last_failure.empty())
            message += " (" + guard.last_failure + ")";
          throw SolverFailure("IDA failed after t = " + scientific(last_time) +
                              message + ". The last reported state is in " +
                              writer.partial_folder() + "/.");
        }
      guard.rethrow_internal_error();
      u0 = y.block(0);
      v0 = y.block(1);

      std::vector<std::string> lines;
      {
        const IdaCounters  c = counters(ida);
        std::ostringstream line;
        line << std::scientific << std::setprecision(6)
             << "energy balance: kinetic " << record.kinetic_energy
             << ", work of loads and boundaries " << work
             << ", dissipated by damping " << dissipation << ", balance error "
             << record.energy_balance_error;
        lines.push_back(line.str());
        lines.push_back(
          "IDA: " + std::to_string(c.steps) + " steps, " +
          std::to_string(c.nonlinear_iterations) + " Newton iterations, " +
          std::to_string(linear_iterations) + " linear iterations");
      }
      if (solid.parameters.linear.type != Solver::LinearSolverType::direct)
        lines.push_back(
          "AMG hierarchies built: " +
          std::to_string(parts.tangent_solver.n_preconditioner_builds()));
      Output::report_final_state(solid,
                                 parts.assembler,
                                 state_of(last_time, last_y, last_y_dot),
                                 summary,
                                 lines,
                                 std::cout);
    }



    template class IdaStepper<2>;
    template class IdaStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
