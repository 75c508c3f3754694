#ifndef invertible_elasticity_output_results_writer_h
#define invertible_elasticity_output_results_writer_h

#include <invertible_elasticity/base/columns.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/output/folder_lock.h>
#include <invertible_elasticity/output/output_parameters.h>
#include <invertible_elasticity/postprocessing/state_summary.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/timer.h>
#include <deal.II/lac/vector.h>

#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace dealii;

    /// One row of statistics.csv (besides the StateSummary).
    struct StepRecord
    {
      unsigned int step = 0;
      double       time = 0.;
      /// The step taken (IDA: its last internal step).
      double       dt                = 0.;
      unsigned int newton_iterations = 0;
      unsigned int linear_iterations = 0;
      double       kinetic_energy    = 0.;
      /// Work done on the body by the loads, the Dirichlet boundaries and
      /// moving obstacles since t = 0, and the energy damping and friction
      /// took out.
      double external_work        = 0.;
      double damping_dissipation  = 0.;
      double friction_dissipation = 0.;
      /// (kinetic + elastic + dissipated - work) - (its value at t = 0).
      double energy_balance_error = 0.;
      /// IDA's BDF order of the last step (0 for the other schemes).
      unsigned int order        = 0;
      double       wall_seconds = 0.;
    };

    /**
     * The columns of statistics.csv for the step @p record and its state's
     * @p summary, in their order: the one list the header (from a default
     * record and a summary with the run's contact columns) and every row
     * are written from. A new column is one line here.
     */
    template <int dim>
    Columns
    statistics_columns(const StepRecord                   &record,
                       const Postprocessing::StateSummary &summary);

    /**
     * The results folder and what goes into it: VTU/PVTU per output step
     * with a PVD series (displacement, velocity, and the cell fields of
     * Postprocessing::CellFields), statistics.csv, probes.csv; what is
     * written is computed by the Postprocessor. Everything is written into
     * FOLDER.partial and renamed to FOLDER by publish(); an existing
     * folder is replaced only if it holds a statistics.csv (an earlier
     * run's results). File-system work is done on rank 0, which tells the
     * others whether it failed. Failures throw OutputError naming the file.
     */
    template <int dim>
    class ResultsWriter
    {
    public:
      ResultsWriter(const Solid::ElasticSolid<dim> &solid,
                    const OutputParameters         &parameters,
                    const bool                      dynamic,
                    TimerOutput                    &timer);

      /// Create FOLDER.partial with the header of statistics.csv (and of
      /// probes.csv), after taking the folder's lock (lock_folder()). With
      /// @p restart read from @p restart_folder (FOLDER.partial, a stopped
      /// run, or FOLDER, a finished one, copied to FOLDER.partial), check
      /// the folder first (no special files, statistics.csv holding the
      /// checkpoint's row), then continue there: the rows and field files
      /// after the restart step are dropped, the .pvd series kept.
      void
      prepare_folder(const Checkpoint  *restart        = nullptr,
                     const std::string &restart_folder = "");

      /// Take the Output folder's lock (rank 0; collective), unless it is
      /// held already. With @p restart_folder, refuse first unless it names
      /// FOLDER or FOLDER.partial: a restart continues in its own folder.
      /// A restart takes the lock before it reads the checkpoint.
      void
      lock_folder(const std::string &restart_folder = "");

      /// The CRC-64 of the last row written to statistics.csv (rank 0):
      /// a checkpoint records it, a restart finds it again.
      std::uint64_t
      last_statistics_row() const
      {
        return statistics_row_crc;
      }

      /// The writer's part of @p checkpoint: the row of statistics.csv
      /// it binds to (the container's statistics_row) and the record
      /// "output" (fields: the step and time of the last fields written,
      /// from which the output schedule goes on; field: time and .pvtu
      /// file of each output so far, for the .pvd).
      void
      save(Checkpoint &checkpoint) const;

      /// The output record of @p checkpoint (prepare_folder() with a
      /// restart starts with it); a damaged entry is refused naming it.
      void
      restore(const Checkpoint &checkpoint);

      void
      write_statistics(const StepRecord                   &record,
                       const Postprocessing::StateSummary &summary);

      /// Whether the fields are due at @p step, time @p t (every Output
      /// interval steps, or every Output time interval of time).
      bool
      fields_due(const unsigned int step, const double t) const;

      /// The fields of @p u (and @p v, if given) at @p step and time @p t,
      /// with the cell fields @p cells.
      void
      write_fields(const unsigned int                step,
                   const double                      t,
                   const VectorType                 &u,
                   const VectorType                 *v,
                   const Postprocessing::CellFields &cells);

      /// The rows of probes.csv at @p step, time @p t: one per probe, with
      /// its 3 dim + 1 @p values (Postprocessor::probe_values()).
      void
      write_probes(const unsigned int         step,
                   const double               t,
                   const std::vector<double> &values);

      /// The step of the last write_fields() (invalid_unsigned_int: none).
      unsigned int
      last_written_step() const;

      /// Rename FOLDER.partial to FOLDER and say where the results are.
      void
      publish();

      const std::string &
      partial_folder() const;

      /// With contact (before prepare_folder()): the contact columns of
      /// statistics.csv (contact_energy, min_gap, active_contacts and the
      /// force components of each obstacle), and with every field output
      /// the obstacles' surfaces at its time, BASE_NNNN_obstacles.vtu
      /// (cell data `obstacle`, the obstacle's number), in the series
      /// BASE_obstacles.pvd.
      void
      set_contact(const Contact::ContactModel<dim> &term);

    private:
      const Contact::ContactModel<dim> *contact = nullptr;
      /// Writes the obstacles' file of the field output @p stem at @p t
      /// and their series (rank 0); returns a failure or "".
      std::string
      write_obstacles(const std::string &stem, const double t) const;
      const Solid::ElasticSolid<dim> &solid;
      const OutputParameters         &parameters;
      const bool                      dynamic;
      TimerOutput                    &timer;
      std::string                     partial;
      /// The header of statistics.csv: the names of statistics_columns().
      std::string                                 statistics_header;
      std::vector<std::pair<double, std::string>> pvd_records;
      unsigned int  last_step = numbers::invalid_unsigned_int;
      double        last_time = 0.;
      VectorType    ghosted;
      std::uint64_t statistics_row_crc = 0;
      /// Rank 0's lock of the Output folder, from lock_folder() on.
      FolderLock folder_lock;
    };
  } // namespace Output
} // namespace InvertibleElasticity

#endif
