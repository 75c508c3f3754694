// What every stepper reports: the energy account, the progress line, the
// rows, the fields, the checkpoints and the final lines.
#include <invertible_elasticity/time_integration/step_reporter.h>

#include <deal.II/base/mpi.h>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    template <int dim>
    StepReporter<dim>::StepReporter(const SimulationParts<dim> &parts,
                                    const bool                  dynamic)
      : parts(parts)
      , dynamic(dynamic)
    {}



    template <int dim>
    double
    StepReporter<dim>::kinetic_energy(const VectorType &v) const
    {
      return dynamic ? 0.5 * parts.mass->norm_squared(v) : 0.;
    }



    template <int dim>
    const VectorType *
    StepReporter<dim>::velocity(const VectorType &v) const
    {
      return dynamic ? &v : nullptr;
    }



    template <int dim>
    void
    StepReporter<dim>::start(const VectorType &v)
    {
      account = Postprocessing::EnergyAccount();
      if (dynamic)
        account.set_initial_momentum(parts.mass->momentum(v));
    }



    template <int dim>
    void
    StepReporter<dim>::restart(const Output::Checkpoint &restart,
                               const VectorType         &u,
                               const VectorType         &v)
    {
      account.load(restart.record("energy"));
      const double time           = restart.record("time").number("time");
      summary                     = parts.postprocessor.summarize(u, time);
      record                      = Output::StepRecord();
      record.step                 = restart.step;
      record.time                 = time;
      record.kinetic_energy       = kinetic_energy(v);
      record.external_work        = account.work;
      record.damping_dissipation  = account.dissipation;
      record.friction_dissipation = account.friction_dissipation;
      record.energy_balance_error =
        dynamic ? account.balance_error(potential(), record.kinetic_energy) :
                  0.;
    }



    template <int dim>
    void
    StepReporter<dim>::announce_restart() const
    {
      parts.pcout << "restart at step " << record.step
                  << ", t = " << scientific(record.time) << std::endl;
    }



    template <int dim>
    void
    StepReporter<dim>::report_initial_state(const VectorType &u,
                                            const VectorType &v)
    {
      auto &writer          = parts.writer;
      summary               = parts.postprocessor.summarize(u, 0., &cells);
      record                = Output::StepRecord();
      record.kinetic_energy = kinetic_energy(v);
      account.start(potential(), record.kinetic_energy);
      writer.write_statistics(record, summary);
      writer.write_fields(0, 0., u, velocity(v), cells);
      writer.write_probes(0,
                          0.,
                          parts.postprocessor.probe_values(u, velocity(v)));
      print_line("  initial state");
    }



    template <int dim>
    void
    StepReporter<dim>::report(const Output::StepRecord &step_record,
                              const VectorType         &u,
                              const VectorType         &v,
                              const bool                final,
                              const bool                initial,
                              const Timer              &wall,
                              const std::string        &progress)
    {
      auto &writer     = parts.writer;
      record           = step_record;
      const bool write = final || writer.fields_due(record.step, record.time);
      summary =
        parts.postprocessor.summarize(u, record.time, write ? &cells : nullptr);
      record.kinetic_energy = kinetic_energy(v);
      if (initial)
        account.start(potential(), record.kinetic_energy);
      record.external_work        = account.work;
      record.damping_dissipation  = account.dissipation;
      record.friction_dissipation = account.friction_dissipation;
      record.energy_balance_error =
        dynamic ? account.balance_error(potential(), record.kinetic_energy) :
                  0.;
      record.wall_seconds = wall.wall_time();
      writer.write_statistics(record, summary);
      writer.write_probes(record.step,
                          record.time,
                          parts.postprocessor.probe_values(u, velocity(v)));
      if (write)
        writer.write_fields(record.step, record.time, u, velocity(v), cells);
      print_line(progress);
    }



    template <int dim>
    void
    StepReporter<dim>::print_line(const std::string &progress) const
    {
      std::ostringstream line;
      line << "step " << std::setw(4) << record.step
           << "  t = " << scientific(record.time) << progress << "  energy "
           << scientific(summary.elastic_energy, 10);
      if (dynamic)
        line << "  kinetic " << scientific(record.kinetic_energy, 6);
      line << "  inverted cells " << summary.inverted_cells << "  min J "
           << scientific(summary.min_J);
      parts.pcout << line.str() << std::endl;
    }



    template <int dim>
    bool
    StepReporter<dim>::checkpoint_due() const
    {
      const unsigned int interval = parts.output.checkpoint_interval;
      return interval > 0 && record.step > 0 && record.step % interval == 0;
    }



    template <int dim>
    void
    StepReporter<dim>::write_checkpoint(const VectorType   &u,
                                        const VectorType   &v,
                                        Output::Checkpoint &checkpoint,
                                        const VectorType   *acceleration)
    {
      TimerOutput::Scope scope(parts.timer, "checkpoint");
      const auto        &solid = parts.solid;
      checkpoint.scheme        = scheme_name(parts.time_integration.scheme);
      checkpoint.n_ranks = Utilities::MPI::n_mpi_processes(solid.communicator);
      checkpoint.n_dofs  = solid.discretization().dof_handler.n_dofs();
      checkpoint.physics = parts.physics;
      account.save(checkpoint.record("energy"));
      parts.writer.save(checkpoint);
      Output::write_checkpoint(
        parts.writer.partial_folder(), checkpoint, u, v, acceleration);
    }



    template <int dim>
    void
    StepReporter<dim>::save_last_state(const VectorType &u, const VectorType &v)
    {
      auto &writer = parts.writer;
      if (writer.last_written_step() == record.step)
        return;
      parts.postprocessor.summarize(u, record.time, &cells);
      writer.write_fields(record.step, record.time, u, velocity(v), cells);
    }



    template <int dim>
    void
    StepReporter<dim>::finish(const Assembly::AssemblyState  &state,
                              const VectorType               &v,
                              const std::vector<std::string> &scheme_lines)
    {
      std::vector<std::string> lines;
      if (dynamic)
        {
          lines.push_back(
            account.balance_line(record.kinetic_energy,
                                 record.energy_balance_error,
                                 parts.contact != nullptr &&
                                   parts.contact->friction() != nullptr));
          lines.push_back(account.momentum_line(parts.mass->momentum(v)));
        }
      lines.insert(lines.end(), scheme_lines.begin(), scheme_lines.end());
      if (parts.output.stability_check)
        lines.push_back(parts.postprocessor.stability_line(
          *state.displacement, state.time, parts.rigid_body_penalty));
      if (parts.tangent_solver.iterative())
        lines.push_back(
          "AMG hierarchies built: " +
          std::to_string(parts.tangent_solver.n_preconditioner_builds()));
      parts.postprocessor.report_final_state(
        state,
        summary,
        lines,
        parts.output.reference_displacement,
        !parts.output.require_no_inverted,
        std::cout,
        std::cerr);
    }



    template class StepReporter<2>;
    template class StepReporter<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
