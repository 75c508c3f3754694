#ifndef invertible_elasticity_output_checkpoint_h
#define invertible_elasticity_output_checkpoint_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/trilinos_vector.h>

#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace dealii;
    using VectorType = TrilinosWrappers::MPI::Vector;

    /**
     * What a run needs to continue from a step as if it had not stopped:
     * the displacement and velocity (in the checkpoint's files), the step,
     * the time and the next step size (after halvings), the energy
     * bookkeeping, and the output series so far. The mesh is not stored:
     * it is rebuilt from the same parameter file, and the vectors are
     * stored per rank in the order of the locally owned DoFs, so a restart
     * needs the same parameter file and the same number of ranks (both
     * checked).
     */
    struct Checkpoint
    {
      std::string  scheme;
      unsigned int n_ranks   = 0;
      std::size_t  n_dofs    = 0;
      unsigned int step      = 0;
      double       time      = 0.;
      double       next_step = 0.;
      double       work = 0., dissipation = 0., initial_total = 0.;
      Tensor<1, 3> initial_momentum;
      /// The step and time of the last fields written (the output schedule
      /// goes on from there).
      unsigned int last_field_step = 0;
      double       last_field_time = 0.;
      /// The fields written so far (time, file), for the .pvd.
      std::vector<std::pair<double, std::string>> pvd_records;
      /// The entries that define the problem
      /// (Solver::SimulationParameters::physics), in parameters.txt.
      std::vector<std::string> physics;
    };

    /**
     * Throw InputError naming the first entry of @p current that differs
     * from (or is missing in) the checkpoint's @p restart.physics: a restart
     * continues the same problem; only the end time, the step size, the
     * solvers and the output may change.
     */
    void
    check_same_problem(const Checkpoint               &restart,
                       const std::vector<std::string> &current,
                       const std::string              &restart_folder);

    /**
     * Write @p checkpoint with @p u and @p v into FOLDER/checkpoint,
     * atomically: into FOLDER/checkpoint.new, whose header.txt is written
     * last, then renamed over the previous checkpoint. Collective; throws
     * OutputError naming the file that could not be written.
     */
    void
    write_checkpoint(const std::string &folder,
                     const Checkpoint  &checkpoint,
                     const VectorType  &u,
                     const VectorType  &v);

    /**
     * Read the checkpoint of @p folder (FOLDER/checkpoint, or, if a writer
     * was stopped between its renames, FOLDER/checkpoint.old) into
     * @p checkpoint, @p u and @p v (laid out already). Throws InputError
     * naming the folder when there is none, it is damaged, or it was
     * written by another number of ranks or for another number of DoFs.
     */
    void
    read_checkpoint(const std::string &folder,
                    Checkpoint        &checkpoint,
                    VectorType        &u,
                    VectorType        &v);
  } // namespace Output
} // namespace InvertibleElasticity

#endif
