#ifndef invertible_elasticity_output_checkpoint_h
#define invertible_elasticity_output_checkpoint_h

#include <invertible_elasticity/base/checkpoint_record.h>
#include <invertible_elasticity/base/vector_types.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace dealii;

    /**
     * What a run needs to continue from a step as if it had not stopped:
     * the container (what binds the checkpoint to one run, one step and
     * one results folder) and every stateful part's named record
     * (CheckpointRecord: "time" of the TimeControl, "energy" of the energy
     * account, "output" of the results writer, "contact" of the adaptive
     * barrier stiffness), with the displacement and velocity (and the
     * acceleration of a second-order scheme) in the checkpoint's vector
     * files. The mesh is not stored: it is rebuilt from the same parameter
     * file, and the vectors are stored per rank in the order of the
     * locally owned DoFs, so a restart needs the same parameter file and
     * the same number of ranks (both checked).
     *
     * The trust model (doc/simulation.md, "Checkpoints and restarts"):
     * every file of a checkpoint carries a CRC-64 of its bytes and the
     * checkpoint's identity (a random id drawn when it is written, and a
     * hash of the problem's entries, the rank and DoF counts); the header
     * lists the container's keys once, every record's entries as
     * `NAME.KEY VALUE`, the CRCs of the other files and the CRC of the row
     * of statistics.csv written at the checkpoint's step. Reading verifies
     * the container before the restart touches any file; each part then
     * reads its own record (and refuses a damaged entry naming it) before
     * the results folder is prepared.
     */
    struct Checkpoint
    {
      std::string  scheme;
      unsigned int n_ranks = 0;
      std::size_t  n_dofs  = 0;
      /// The step of the state (the vector files carry it too).
      unsigned int step = 0;
      /// The entries that define the problem
      /// (Simulation::Parameters::physics), in parameters.txt.
      std::vector<std::string> physics;
      /// The CRC-64 of the row of statistics.csv written at @p step (with
      /// its newline): binds the checkpoint to its results folder.
      std::uint64_t statistics_row = 0;
      /// The parts' records, by name.
      std::vector<CheckpointRecord> records;
      /// The folder a restart read it from and its header (empty while
      /// writing).
      std::string folder, header_file;

      /// The record @p name, added if there is none (for writing).
      CheckpointRecord &
      record(const std::string &name);

      /// The record @p name as read (an empty one if the checkpoint has
      /// none: its getters refuse every entry as missing, naming it).
      CheckpointRecord
      record(const std::string &name) const;

      /// Whether the checkpoint has a record @p name.
      bool
      has_record(const std::string &name) const;

      /// Throw InputError: the restart from this checkpoint cannot go on,
      /// because @p what ("--restart FOLDER: what.").
      [[noreturn]] void
      refuse(const std::string &what) const;
    };

    /// CRC-64 (the polynomial of ECMA-182, reflected, as in xz) of
    /// @p size bytes at @p data, continuing from @p crc.
    std::uint64_t
    crc64(const void *data, std::size_t size, std::uint64_t crc = 0);

    /// crc64() of a string.
    std::uint64_t
    crc64(const std::string &text);

    /**
     * Read the file @p path whole into @p content, never through a
     * symbolic link and never blocking: a FIFO, device, socket, folder or
     * symbolic link is refused, and so is a file of more than @p max_bytes
     * (with @p prefix_only, only its first @p max_bytes are read). Returns
     * what is wrong (empty when the file was read).
     */
    std::string
    read_regular_file(const std::string &path,
                      std::string       &content,
                      std::size_t        max_bytes,
                      bool               prefix_only = false);

    /**
     * What @p path is when it is not a regular file or a folder (for
     * example "a FIFO" or "a symbolic link"), or empty (also when it does
     * not exist). Symbolic links are not followed.
     */
    std::string
    special_file_kind(const std::string &path);

    /**
     * The canonical form of a parameter value for comparisons: white space
     * dropped except between two words, numbers by their value (`1e3` and
     * `1000`, `0,-1` and `0, -1` are the same).
     */
    std::string
    canonical_value(const std::string &value);

    /**
     * Throw InputError naming the first entry of @p current that differs
     * in value (canonical_value()) from the checkpoint's @p restart.physics,
     * or that one of them has and the other has not: a restart continues
     * the same problem; only the entries that each part lists as free
     * (end time, solvers, output) may change. An entry of the checkpoint
     * for which @p is_free is true (one made free to change after the
     * checkpoint was written) is not compared. An entry of @p current that
     * the checkpoint does not have is accepted where @p added gives its
     * path with the value it has (an entry added to the program after the
     * checkpoint was written, at the value that means what the program
     * did before it).
     */
    void
    check_same_problem(
      const Checkpoint                               &restart,
      const std::vector<std::string>                 &current,
      const std::string                              &restart_folder,
      const std::function<bool(const std::string &)> &is_free = {},
      const std::map<std::string, std::string>       &added   = {});

    /**
     * Write @p checkpoint with @p u and @p v (and @p a, the acceleration of
     * a second-order scheme, if given) into FOLDER/checkpoint,
     * atomically: into FOLDER/checkpoint.new, every file written with its
     * CRC and synced to the disk, the header last, then renamed over the
     * previous checkpoint (and the folder synced). Collective; throws
     * OutputError naming the file that could not be written.
     */
    void
    write_checkpoint(const std::string &folder,
                     const Checkpoint  &checkpoint,
                     const VectorType  &u,
                     const VectorType  &v,
                     const VectorType  *a = nullptr);

    /**
     * Read and verify the checkpoint of @p folder (FOLDER/checkpoint, or,
     * if a writer was stopped between its renames, FOLDER/checkpoint.old)
     * into @p checkpoint, @p u and @p v (laid out already), and @p a if
     * given (a scheme that has an acceleration). A checkpoint of another
     * @p scheme (scheme_name()) is refused before its vectors are read.
     * Collective.
     * Throws InputError naming the file and what is wrong when there is
     * no checkpoint, any of its files is damaged, not a regular file, or
     * belongs to another checkpoint, or it was written by another number of
     * ranks or for another number of DoFs. Reads only; the caller holds
     * the folder's lock.
     */
    void
    read_checkpoint(const std::string &folder,
                    const std::string &scheme,
                    Checkpoint        &checkpoint,
                    VectorType        &u,
                    VectorType        &v,
                    VectorType        *a = nullptr);
  } // namespace Output
} // namespace InvertibleElasticity

#endif
