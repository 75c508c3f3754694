#ifndef invertible_elasticity_time_integration_step_reporter_h
#define invertible_elasticity_time_integration_step_reporter_h

#include <invertible_elasticity/postprocessing/energy_account.h>
#include <invertible_elasticity/time_integration/stepper.h>

#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * What every stepper reports, in one place: the energy account, the
     * progress line, the row of statistics.csv and of probes.csv, the
     * fields when they are due, the checkpoint when it is due, and the
     * final lines. A stepper computes its step (and adds the step's work
     * and dissipation to @p account); the reporter does the rest.
     */
    template <int dim>
    class StepReporter
    {
    public:
      /// @p dynamic: the scheme has a velocity (kinetic energy, momentum,
      /// the energy balance).
      StepReporter(const SimulationParts<dim> &parts, const bool dynamic);

      /// A fresh run from (@p u, @p v): the initial momentum.
      void
      start(const VectorType &v);

      /// A restart from @p restart, whose state is (@p u, @p v): its
      /// account (the record "energy"), step and time, the summary of its
      /// state (what the final report sees if no step is left). Prints
      /// nothing: the results folder is checked after it.
      void
      restart(const Output::Checkpoint &restart,
              const VectorType         &u,
              const VectorType         &v);

      /// The line "restart at step N, t = T", when the restarted run
      /// starts.
      void
      announce_restart() const;

      /**
       * Report the state (@p u, @p v) of @p record (whose step, time, dt,
       * iterations and order the stepper fills; the energies and the wall
       * time are filled here): the row of statistics.csv, the probes, the
       * fields if @p final or due, and the progress line "step N  t = T"
       * @p progress "  energy .. inverted cells .. min J ..". With
       * @p initial the state is that of t = 0, where the account starts.
       * The row's wall time is @p wall's (read after the summary).
       */
      void
      report(const Output::StepRecord &record,
             const VectorType         &u,
             const VectorType         &v,
             const bool                final,
             const bool                initial,
             const Timer              &wall,
             const std::string        &progress);

      /// The state of t = 0 of a minimizing scheme: as report() with
      /// @p initial, but the row's energy columns stay zero and the
      /// fields are written before the probes.
      void
      report_initial_state(const VectorType &u, const VectorType &v);

      /// Whether `Checkpoint interval` asks for a checkpoint of the last
      /// reported step.
      bool
      checkpoint_due() const;

      /// Write the checkpoint of the last reported step: @p checkpoint
      /// holds the stepper's parts' records (the time control's, the step
      /// hooks'); the reporter adds the container (scheme, ranks, DoFs,
      /// the problem's entries), its energy account (record "energy") and
      /// the writer's part (ResultsWriter::save()). The vectors are
      /// @p u, @p v and the scheme's @p acceleration if it has one.
      void
      write_checkpoint(const VectorType   &u,
                       const VectorType   &v,
                       Output::Checkpoint &checkpoint,
                       const VectorType   *acceleration = nullptr);

      /// Before a failure is thrown: the fields of the last reported state
      /// (@p u, @p v at its step and time), unless they were written.
      void
      save_last_state(const VectorType &u, const VectorType &v);

      /// The final report at @p state (velocity @p v) to std::cout, its
      /// warning to std::cerr: the final state, the reactions, the energy
      /// balance and the momentum (dynamic schemes), then the scheme's
      /// @p scheme_lines.
      void
      finish(const Assembly::AssemblyState  &state,
             const VectorType               &v,
             const std::vector<std::string> &scheme_lines);

      /// The last reported (or restarted) step.
      const Output::StepRecord &
      last_record() const
      {
        return record;
      }

      Postprocessing::EnergyAccount account;

    private:
      /// The potential energy of the balance: the stored energy plus the
      /// barrier energy of contact.
      double
      potential() const
      {
        return summary.elastic_energy + summary.contact_energy;
      }
      double
      kinetic_energy(const VectorType &v) const;
      /// @p v if the scheme has a velocity, else null.
      const VectorType *
      velocity(const VectorType &v) const;
      void
      print_line(const std::string &progress) const;

      const SimulationParts<dim>  &parts;
      const bool                   dynamic;
      Output::StepRecord           record;
      Postprocessing::StateSummary summary;
      /// The cell fields of the next field output.
      Postprocessing::CellFields cells;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
