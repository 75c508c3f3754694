// Output::write_checkpoint and Output::read_checkpoint without a mesh (on
// vectors of 50 DoFs split over the ranks):
// - a checkpoint read back gives the container's fields, every part's
//   record (CheckpointRecord) and both vectors bit for bit (including -0,
//   values that need 17 digits, 1e300 and -1e-300, the largest and the
//   smallest normal double, a field file name with spaces), reading changes
//   no byte of it, a second checkpoint replaces the first (no .new or .old
//   left), a header of format 4 (the keys before per-part records) is read
//   into the same records, and a writer stopped between its renames (only
//   checkpoint.old) is read from there;
// - every damaged checkpoint is refused, on every rank alike, with a
//   message that names the damaged file: a flipped byte in a vector file
//   (with and without its own checksum repaired), a vector file cut short,
//   grown, with another magic or from another checkpoint, a removed file, a
//   symbolic link or a FIFO in place of a file, a header with a flipped
//   byte, cut short, empty, with another first line, a renamed, missing,
//   unknown or repeated key, a record missing, or a changed value (with its
//   checksum repaired, so that the checks behind the checksum are reached;
//   a record's entries are refused when its part reads them, as the test
//   does after reading), a changed parameters.txt,
//   a non-finite value, another number of DoFs, no checkpoint at all, a
//   results folder that is a symbolic link, and (on more than one rank) a
//   checkpoint read by another number of ranks;
// - a checkpoint that cannot be written is an OutputError naming the path;
// - check_same_problem skips an older checkpoint's entry that is now free
//   to change, and refuses it (and any changed entry) otherwise.
// The reader's refusals are InputErrors (the restart's input is damaged;
// include/invertible_elasticity/output/checkpoint.h), the writer's
// failures OutputErrors. The exception class and the message are printed,
// the folder being relative to the test's working folder.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <tuple>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;
using InvertibleElasticity::CheckpointRecord;
using Output::Checkpoint;
namespace fs = std::filesystem;

namespace
{
  const MPI_Comm     communicator = MPI_COMM_WORLD;
  const unsigned int n_dofs       = 50;

  // ------------------------------------------------------------------------
  // The one place that knows the fields of a Checkpoint: a sample with a
  // value in every field of the container and records as the program's
  // parts write them (the time control's, the energy account's, the
  // writer's with a list of fields, contact's), and the comparison of two.
  // Adapt these when the struct changes.
  template <typename T>
  bool
  same_bits(const T &a, const T &b)
  {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
  }

  /// The numbers of the sample's records: -0, values that need 17 digits,
  /// 1e300 and -1e-300, the largest and the smallest normal double.
  const std::vector<std::tuple<std::string, std::string, std::vector<double>>> &
  sample_numbers()
  {
    static const std::vector<
      std::tuple<std::string, std::string, std::vector<double>>>
      numbers = {{"time", "time", {0.1 + 0.2}},
                 {"time", "next_step", {1. / 3.}},
                 {"time", "time_step", {1. / 48.}},
                 {"time", "anchor", {0.125, 9.}},
                 {"energy", "work", {-0.}},
                 {"energy", "dissipation", {1e300}},
                 {"energy", "friction_dissipation", {2.5e-7}},
                 {"energy", "initial_total", {-2.5e-7}},
                 {"energy",
                  "initial_momentum",
                  {1. / 7., -1e-300, std::numeric_limits<double>::max()}}};
    return numbers;
  }

  Checkpoint
  sample_checkpoint()
  {
    Checkpoint c;
    c.scheme         = "backward euler";
    c.n_ranks        = Utilities::MPI::n_mpi_processes(communicator);
    c.n_dofs         = n_dofs;
    c.step           = 17;
    c.physics        = {"Dimension = 3",
                        "Material/Model = neo_hookean",
                        "Loading/Body force = 0; 0; -9.81*t"};
    c.statistics_row = Output::crc64("17,0.3,...\n");
    for (const auto &[record, key, values] : sample_numbers())
      c.record(record).set_numbers(key, values);
    auto &output = c.record("output");
    output.set_numbers("fields", {16., 0.25});
    output.add("field", "0 solution_000.pvtu");
    output.add("field", "0.125 solution_008.pvtu");
    output.add("field", "0.25 a name with spaces.pvtu");
    c.record("contact").set_numbers("barrier",
                                    {3.2e5,
                                     std::numeric_limits<double>::min()});
    return c;
  }

  /// Whether every number of sample_numbers() comes back from @p read bit
  /// for bit (the writer's 17 digits).
  bool
  numbers_read_back(const Checkpoint &read)
  {
    bool same = true;
    for (const auto &[record, key, values] : sample_numbers())
      {
        const auto x = read.record(record).numbers(key, values.size());
        for (unsigned int i = 0; i < values.size(); ++i)
          same = same && same_bits(x[i], values[i]);
      }
    return same;
  }


  /// The fields of @p a and @p b that differ, by name (a record's entries
  /// as their texts, and their numbers bit for bit).
  std::vector<std::string>
  differing_fields(const Checkpoint &a, const Checkpoint &b)
  {
    std::vector<std::string> d;
    const auto check = [&](const bool same, const std::string &name) {
      if (!same)
        d.emplace_back(name);
    };
    check(a.scheme == b.scheme, "scheme");
    check(a.n_ranks == b.n_ranks, "n_ranks");
    check(a.n_dofs == b.n_dofs, "n_dofs");
    check(a.step == b.step, "step");
    check(a.physics == b.physics, "physics");
    check(a.statistics_row == b.statistics_row, "statistics_row");
    check(a.records.size() == b.records.size(), "number of records");
    for (const auto &record : a.records)
      {
        const CheckpointRecord other = b.record(record.name());
        check(record.entries() == other.entries(), record.name());
        for (const auto &[key, value] : record.entries())
          if (key != "field")
            {
              const unsigned int n =
                std::count(value.begin(), value.end(), ' ') + 1;
              const auto x = record.numbers(key, n), y = other.numbers(key, n);
              bool       same = true;
              for (unsigned int i = 0; i < n; ++i)
                same = same && same_bits(x[i], y[i]);
              check(same, record.name() + "." + key + " (bits)");
            }
      }
    return d;
  }

  /// Read every entry of @p read that the sample has, as the parts do
  /// (a number list by its count, the list of fields by all()): throws
  /// what a part would throw.
  void
  read_as_parts(const Checkpoint &read)
  {
    for (const auto &record : sample_checkpoint().records)
      {
        const CheckpointRecord   part = read.record(record.name());
        std::vector<std::string> keys;
        for (const auto &entry : record.entries())
          keys.push_back(entry.first);
        part.expect_only(keys);
        for (const auto &[key, value] : record.entries())
          if (key == "field")
            part.all(key);
          else
            part.numbers(key, std::count(value.begin(), value.end(), ' ') + 1);
      }
  }
  // ------------------------------------------------------------------------

  // (After MPI_Init.)
  unsigned int rank = 0, n_ranks = 1;

  /// Only rank 0 writes the output file.
  std::ostream &
  out()
  {
    static std::ostringstream sink;
    return rank == 0 ? static_cast<std::ostream &>(Testing::output()) : sink;
  }

  /// The vectors: contiguous blocks of the 50 DoFs per rank.
  VectorType
  make_vector(const unsigned int size = n_dofs)
  {
    IndexSet owned(size);
    owned.add_range(rank * size / n_ranks, (rank + 1) * size / n_ranks);
    return VectorType(owned, communicator);
  }

  /// Values that need every bit: random doubles of every magnitude, -0,
  /// the largest and the smallest normal double.
  void
  fill(VectorType &v, const std::uint64_t seed)
  {
    Testing::Random random(seed);
    for (unsigned int i = 0; i < n_dofs; ++i)
      {
        const double x = random.uniform(-1., 1.) *
                         std::pow(10., std::floor(random.uniform(-300, 300)));
        if (v.locally_owned_elements().is_element(i))
          v[i] = (i == 3 ? -0. :
                  i == 4 ? std::numeric_limits<double>::max() :
                  i == 5 ? std::numeric_limits<double>::min() :
                           x);
      }
    v.compress(VectorOperation::insert);
  }

  bool
  same_vector(const VectorType &a, const VectorType &b)
  {
    bool same = true;
    for (const auto i : a.locally_owned_elements())
      same = same && same_bits(a[i], b[i]);
    return Utilities::MPI::min(same ? 1 : 0, communicator) == 1;
  }

  const std::string folder    = "run";
  const std::string directory = folder + "/checkpoint";
  const std::string header    = directory + "/header.txt";
  const std::string parameter = directory + "/parameters.txt";
  /// The last rank's vector file (its failure reaches every rank).
  std::string vectors;

  std::string
  read_file(const std::string &path)
  {
    std::ifstream      in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  void
  write_file(const std::string &path, const std::string &content)
  {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
  }

  /// Every file of the checkpoint folder and its bytes.
  std::vector<std::pair<std::string, std::string>>
  snapshot(const std::string &path)
  {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto &entry : fs::directory_iterator(path))
      files.emplace_back(entry.path().filename().string(),
                         read_file(entry.path().string()));
    std::sort(files.begin(), files.end());
    return files;
  }

  /// The header with its checksum line recomputed, as a writer would.
  std::string
  with_checksum(std::string text)
  {
    const auto last = text.rfind("checksum ");
    text.resize(last);
    std::ostringstream sum;
    sum << std::hex << std::setw(16) << std::setfill('0')
        << Output::crc64(text);
    return text + "checksum " + sum.str() + '\n';
  }

  /// A vector file with its own trailing CRC recomputed.
  std::string
  with_vector_crc(std::string bytes)
  {
    const std::uint64_t crc = Output::crc64(bytes.data(), bytes.size() - 8);
    std::memcpy(&bytes[bytes.size() - 8], &crc, 8);
    return bytes;
  }

  /// The header @p text listing the CRC of the vector file @p bytes for the
  /// last rank, its checksum recomputed.
  std::string
  with_listed_crc(std::string text, const std::string &bytes)
  {
    std::uint64_t crc;
    std::memcpy(&crc, &bytes[bytes.size() - 8], 8);
    const std::string  key = "\nvectors " + std::to_string(n_ranks - 1) + ' ';
    const auto         at  = text.find(key) + key.size();
    std::ostringstream hex;
    hex << std::hex << std::setw(16) << std::setfill('0') << crc;
    return with_checksum(text.replace(at, 16, hex.str()));
  }

  /// @p text with the line of @p key replaced by @p line (removed if empty).
  std::string
  with_line(std::string text, const std::string &key, const std::string &line)
  {
    const auto at = text.find("\n" + key + ' ');
    AssertThrow(at != std::string::npos, ExcMessage("no entry " + key));
    const auto end = text.find('\n', at + 1);
    return text.replace(at + 1, end - at, line.empty() ? "" : line + '\n');
  }

  /// Replace the first @p from in @p text by @p to.
  std::string
  replaced(std::string text, const std::string &from, const std::string &to)
  {
    const auto at = text.find(from);
    AssertThrow(at != std::string::npos, ExcMessage("no '" + from + "'"));
    return text.replace(at, from.size(), to);
  }

  /**
   * Restore the good checkpoint, let rank 0 damage it with @p damage, read
   * it on every rank and print how it was refused: the exception's class,
   * its message, whether the message names @p named and whether every rank
   * refused it with the same message.
   */
  void
  expect_refused(
    const std::string                 &what,
    const std::function<void()>       &damage,
    const std::string                 &named,
    const std::string                 &from   = folder,
    const std::function<VectorType()> &layout = [] { return make_vector(); })
  {
    if (rank == 0)
      {
        fs::remove_all(folder);
        fs::create_directories(folder);
        fs::copy("good", directory, fs::copy_options::recursive);
        damage();
      }
    MPI_Barrier(communicator);
    Checkpoint  checkpoint;
    VectorType  u = layout(), v = layout();
    std::string kind = "no exception", message;
    try
      {
        Output::read_checkpoint(from, "backward euler", checkpoint, u, v);
        read_as_parts(checkpoint);
      }
    catch (const InputError &e)
      {
        kind    = "InputError";
        message = e.what();
      }
    catch (const OutputError &e)
      {
        kind    = "OutputError";
        message = e.what();
      }
    catch (const std::exception &e)
      {
        kind    = "other exception";
        message = e.what();
      }
    const auto all =
      Utilities::MPI::gather(communicator, kind + ": " + message, 0);
    bool alike = true;
    for (const auto &m : all)
      alike = alike && m == all[0];
    out() << what << ":\n  " << kind << ": " << message << "\n  names " << named
          << ": " << Testing::yes_no(message.find(named) != std::string::npos)
          << "; every rank alike: " << Testing::yes_no(alike) << std::endl;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rank    = Utilities::MPI::this_mpi_process(communicator);
  n_ranks = Utilities::MPI::n_mpi_processes(communicator);
  vectors = directory + "/vectors." + std::to_string(n_ranks - 1) + ".bin";
  const auto clean = [] {
    for (const char *path : {"run", "good", "other", "moved"})
      fs::remove_all(path);
  };
  if (rank == 0)
    {
      clean();
      fs::create_directories(folder);
    }
  MPI_Barrier(communicator);

  // 1. Write, read back, compare bit for bit.
  const Checkpoint written = sample_checkpoint();
  VectorType       u = make_vector(), v = make_vector();
  fill(u, 1);
  fill(v, 2);
  Output::write_checkpoint(folder, written, u, v);
  if (rank == 0)
    {
      out() << "files:";
      for (const auto &[name, bytes] : snapshot(directory))
        out() << ' ' << name;
      out() << "; folder: ";
      for (const auto &entry : fs::directory_iterator(folder))
        out() << entry.path().filename().string() << ' ';
      out() << std::endl;
    }
  const auto before =
    (rank == 0 ? snapshot(directory) : decltype(snapshot(directory))());
  {
    Checkpoint read;
    VectorType u_read = make_vector(), v_read = make_vector();
    Output::read_checkpoint(folder, "backward euler", read, u_read, v_read);
    const auto d = differing_fields(written, read);
    out() << "every field read back bit for bit: "
          << Testing::yes_no(d.empty() && numbers_read_back(read));
    for (const auto &name : d)
      out() << ' ' << name;
    out() << std::endl;
    out() << "u and v read back bit for bit: "
          << Testing::yes_no(same_vector(u, u_read) && same_vector(v, v_read))
          << std::endl;
  }
  if (rank == 0)
    out() << "reading changed no byte: "
          << Testing::yes_no(snapshot(directory) == before) << std::endl;

  // 2. A second checkpoint replaces the first.
  {
    Checkpoint next = written;
    next.step       = 18;
    next.record("time").set("time", 0.375);
    // u and v swapped.
    Output::write_checkpoint(folder, next, v, u);
    Checkpoint read;
    VectorType u_read = make_vector(), v_read = make_vector();
    Output::read_checkpoint(folder, "backward euler", read, u_read, v_read);
    bool tidy = true;
    if (rank == 0)
      tidy = !fs::exists(directory + ".new") && !fs::exists(directory + ".old");
    out() << "a second checkpoint replaces the first: "
          << Testing::yes_no(differing_fields(next, read).empty() &&
                             same_vector(v, u_read) && same_vector(u, v_read))
          << ", no checkpoint.new or checkpoint.old left: "
          << Testing::yes_no(tidy) << std::endl;
    // A scheme with an acceleration: three vectors, read back bit for bit;
    // a reader of another scheme refuses it by name before the vectors.
    Checkpoint second_order = written;
    second_order.scheme     = "newmark";
    VectorType a            = make_vector();
    fill(a, 3);
    Output::write_checkpoint(folder, second_order, u, v, &a);
    VectorType a_read = make_vector();
    Output::read_checkpoint(folder, "newmark", read, u_read, v_read, &a_read);
    out() << "with an acceleration: u, v and a read back bit for bit: "
          << Testing::yes_no(differing_fields(second_order, read).empty() &&
                             same_vector(u, u_read) && same_vector(v, v_read) &&
                             same_vector(a, a_read))
          << std::endl;
    try
      {
        Output::read_checkpoint(folder, "backward euler", read, u_read, v_read);
        out() << "read by another scheme: no exception" << std::endl;
      }
    catch (const InputError &e)
      {
        out() << "read by another scheme: " << e.what() << std::endl;
      }
    // Back to the first one, kept as "good" for the damage below; the same
    // state once more in "other" (another checkpoint: another id).
    Output::write_checkpoint(folder, written, u, v);
    Output::write_checkpoint("other", written, u, v);
    if (rank == 0)
      fs::copy(directory, "good", fs::copy_options::recursive);
    MPI_Barrier(communicator);
  }

  // 3a. A header of the format before per-part records (its keys without
  // the records' names) is read into the same records.
  {
    if (rank == 0)
      {
        std::string text = read_file(header);
        text             = replaced(text, "checkpoint 5\n", "checkpoint 4\n");
        for (const auto &[now, then] :
             std::vector<std::pair<std::string, std::string>>{
               {"time.time ", "time "},
               {"time.next_step ", "next_step "},
               {"time.time_step ", "time_step "},
               {"time.anchor ", "anchor "},
               {"energy.work ", "work "},
               {"energy.dissipation ", "dissipation "},
               {"energy.friction_dissipation ", "friction_dissipation "},
               {"energy.initial_total ", "initial_total "},
               {"energy.initial_momentum ", "initial_momentum "},
               {"output.fields ", "fields "},
               {"contact.barrier ", "barrier "}})
          text = replaced(text, "\n" + now, "\n" + then);
        for (int i = 0; i < 3; ++i)
          text = replaced(text, "\noutput.field ", "\noutput ");
        write_file(header, with_checksum(text));
      }
    MPI_Barrier(communicator);
    Checkpoint read;
    VectorType u_read = make_vector(), v_read = make_vector();
    Output::read_checkpoint(folder, "backward euler", read, u_read, v_read);
    // The records in the order the old header had their keys.
    std::sort(read.records.begin(),
              read.records.end(),
              [](const auto &x, const auto &y) { return x.name() < y.name(); });
    Checkpoint sorted = written;
    std::sort(sorted.records.begin(),
              sorted.records.end(),
              [](const auto &x, const auto &y) { return x.name() < y.name(); });
    const auto d = differing_fields(sorted, read);
    out() << "a format-4 header read into the same records: "
          << Testing::yes_no(d.empty());
    for (const auto &name : d)
      out() << ' ' << name;
    out() << std::endl;
    if (rank == 0)
      {
        fs::remove_all(directory);
        fs::copy("good", directory, fs::copy_options::recursive);
      }
    MPI_Barrier(communicator);
  }

  // 3. A writer stopped between its two renames leaves checkpoint.old.
  {
    if (rank == 0)
      fs::rename(directory, directory + ".old");
    MPI_Barrier(communicator);
    Checkpoint read;
    VectorType u_read = make_vector(), v_read = make_vector();
    Output::read_checkpoint(folder, "backward euler", read, u_read, v_read);
    out() << "only checkpoint.old: read from there: "
          << Testing::yes_no(differing_fields(written, read).empty() &&
                             same_vector(u, u_read))
          << std::endl;
  }

  // 4. Damaged checkpoints.
  const auto flip = [](const std::string &path, const std::size_t from_end) {
    std::string bytes = read_file(path);
    bytes[bytes.size() - from_end] ^= 0x10;
    return bytes;
  };
  expect_refused(
    "a flipped byte in a vector file",
    [&] { write_file(vectors, flip(vectors, 20)); },
    vectors);
  expect_refused(
    "a flipped byte in a vector file, its own checksum repaired",
    [&] { write_file(vectors, with_vector_crc(flip(vectors, 20))); },
    vectors);
  expect_refused(
    "a vector file cut short by 8 bytes",
    [&] {
      const std::string bytes = read_file(vectors);
      write_file(vectors, bytes.substr(0, bytes.size() - 8));
    },
    vectors);
  expect_refused(
    "a vector file one byte longer",
    [&] { write_file(vectors, read_file(vectors) + 'x'); },
    vectors);
  expect_refused(
    "a vector file with another magic",
    [&] {
      std::string bytes = read_file(vectors);
      bytes[7]          = '1';
      write_file(vectors, with_vector_crc(bytes));
    },
    vectors);
  expect_refused(
    "a vector file removed", [&] { fs::remove(vectors); }, vectors);
  expect_refused(
    "a symbolic link in place of a vector file",
    [&] {
      fs::rename(vectors, folder + "/moved.bin");
      fs::create_symlink("../moved.bin", vectors);
    },
    vectors);
  const std::string other_vectors =
    "other/checkpoint/vectors." + std::to_string(n_ranks - 1) + ".bin";
  expect_refused(
    "a vector file of another checkpoint",
    [&] { write_file(vectors, read_file(other_vectors)); },
    vectors);
  expect_refused(
    "a vector file of another checkpoint, the header's list repaired",
    [&] {
      const std::string bytes = read_file(other_vectors);
      write_file(vectors, bytes);
      write_file(header, with_listed_crc(read_file(header), bytes));
    },
    vectors);
  expect_refused(
    "a non-finite value in a vector file (its checksums repaired)",
    [&] {
      std::string  bytes = read_file(vectors);
      const double nan   = std::numeric_limits<double>::quiet_NaN();
      std::memcpy(&bytes[bytes.size() - 16], &nan, 8);
      bytes = with_vector_crc(bytes);
      write_file(vectors, bytes);
      write_file(header, with_listed_crc(read_file(header), bytes));
    },
    vectors);
  expect_refused(
    "a flipped byte in the header",
    [&] { write_file(header, flip(header, 30)); },
    header);
  expect_refused(
    "the header cut in half",
    [&] {
      const std::string text = read_file(header);
      write_file(header, text.substr(0, text.size() / 2));
    },
    header);
  expect_refused(
    "an empty header", [&] { write_file(header, ""); }, header);
  expect_refused(
    "the header removed", [&] { fs::remove(header); }, header);
  expect_refused(
    "a FIFO in place of the header",
    [&] {
      fs::remove(header);
      ::mkfifo(header.c_str(), 0644);
    },
    header);
  expect_refused(
    "another first line in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(replaced(read_file(header),
                                        "checkpoint 5\n",
                                        "checkpoint 6\n")));
    },
    header);
  expect_refused(
    "a renamed key in the header (checksum not repaired)",
    [&] {
      write_file(header,
                 replaced(read_file(header),
                          "\nenergy.work ",
                          "\nenergy.wrok "));
    },
    header);
  expect_refused(
    "a renamed key in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(replaced(read_file(header),
                                        "\nenergy.work ",
                                        "\nenergy.wrok ")));
    },
    header);
  expect_refused(
    "a key missing from the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(
                   with_line(read_file(header), "energy.dissipation", "")));
    },
    header);
  expect_refused(
    "a record missing from the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(
                   with_line(read_file(header), "contact.barrier", "")));
    },
    "'contact.barrier' is missing");
  expect_refused(
    "an unknown container key in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(replaced(read_file(header),
                                        "\nstep 17\n",
                                        "\nstep 17\nstage 17\n")));
    },
    "unknown entry 'stage'");
  expect_refused(
    "a number with a word left over in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(with_line(read_file(header),
                                         "time.next_step",
                                         "time.next_step 0.25 more")));
    },
    "'time.next_step' is not a finite number");
  expect_refused(
    "three numbers and a fourth in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(with_line(read_file(header),
                                         "energy.initial_momentum",
                                         "energy.initial_momentum 1 2 3 4")));
    },
    "'energy.initial_momentum' is not 3 finite numbers");
  expect_refused(
    "an entry of a record that its part does not write (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(replaced(read_file(header),
                                        "\nenergy.work ",
                                        "\nenergy.bogus 1\nenergy.work ")));
    },
    "'energy.bogus' is not one this program writes");
  expect_refused(
    "a record's entry twice in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(with_line(read_file(header),
                                         "energy.work",
                                         "energy.work -0\nenergy.work 1")));
    },
    "'energy.work' is there twice");
  expect_refused(
    "a key twice in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(replaced(read_file(header),
                                        "\nstep 17\n",
                                        "\nstep 17\nstep 17\n")));
    },
    header);
  expect_refused(
    "a non-finite time in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(
                   with_line(read_file(header), "time.time", "time.time nan")));
    },
    header);
  expect_refused(
    "another number of DoFs in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(
                   replaced(read_file(header), "\ndofs 50\n", "\ndofs 51\n")));
    },
    header);
  expect_refused(
    "another step in the header (checksum repaired)",
    [&] {
      write_file(header,
                 with_checksum(
                   replaced(read_file(header), "\nstep 17\n", "\nstep 16\n")));
    },
    // Every rank's file disagrees; the first rank's is named.
    directory + "/vectors.0.bin");
  expect_refused(
    "a changed parameters.txt",
    [&] {
      write_file(parameter,
                 replaced(read_file(parameter), "neo_hookean", "stvk"));
    },
    "parameters.txt");
  expect_refused(
    "parameters.txt removed", [&] { fs::remove(parameter); }, parameter);
  expect_refused(
    "no checkpoint folder", [&] { fs::remove_all(directory); }, directory);
  expect_refused(
    "a results folder that is a symbolic link",
    [&] {
      fs::rename(folder, "moved");
      fs::create_directory_symlink("moved", folder);
    },
    folder);
  expect_refused(
    "read with another number of DoFs",
    [] {},
    "50 degrees of freedom",
    folder,
    [] { return make_vector(n_dofs + 1); });

  // On more than one rank: the checkpoint of all ranks read by rank 0 alone.
  if (n_ranks > 1)
    {
      if (rank == 0)
        {
          fs::remove_all(folder);
          fs::create_directories(folder);
          fs::copy("good", directory, fs::copy_options::recursive);
          IndexSet all(n_dofs);
          all.add_range(0, n_dofs);
          VectorType u_self(all, MPI_COMM_SELF), v_self(all, MPI_COMM_SELF);
          Checkpoint read;
          try
            {
              Output::read_checkpoint(
                folder, "backward euler", read, u_self, v_self);
              out() << "read by one rank: no exception" << std::endl;
            }
          catch (const InputError &e)
            {
              out() << "read by one rank:\n  InputError: " << e.what()
                    << std::endl;
            }
        }
      MPI_Barrier(communicator);
    }

  // 5. A checkpoint that cannot be written: the results folder is a file.
  {
    if (rank == 0)
      {
        fs::remove_all(folder);
        write_file(folder, "not a folder");
      }
    MPI_Barrier(communicator);
    std::string kind = "no exception", message;
    try
      {
        Output::write_checkpoint(folder, written, u, v);
      }
    catch (const OutputError &e)
      {
        kind    = "OutputError";
        message = e.what();
      }
    catch (const std::exception &e)
      {
        kind    = "other exception";
        message = e.what();
      }
    out() << "write into a results folder that is a file:\n  " << kind << ": "
          << message << "\n  names " << directory << ".new: "
          << Testing::yes_no(message.find(directory + ".new") !=
                             std::string::npos)
          << std::endl;
  }
  MPI_Barrier(communicator);

  // 6. check_same_problem: an entry that an older checkpoint lists and
  // that is now free to change (is_free) is skipped; without the
  // predicate it is refused, and a changed entry that is not free is
  // refused either way.
  {
    Checkpoint older;
    older.physics                          = {"Material/Young's modulus = 1e3",
                                              "Material/Tangent projection = blocks"};
    const std::vector<std::string> current = {"Material/Young's modulus = "
                                              "1000"};
    const auto                     is_free = [](const std::string &path) {
      return path == "Material/Tangent projection";
    };
    const auto attempt =
      [&](const std::vector<std::string>                 &now,
          const std::function<bool(const std::string &)> &f) {
        try
          {
            Output::check_same_problem(older, now, "run", f);
            return std::string("accepted");
          }
        catch (const InputError &e)
          {
            return std::string("InputError: ") + e.what();
          }
      };
    out() << "an older checkpoint's entry now free, skipped:\n  "
          << attempt(current, is_free) << "\nthe same without is_free:\n  "
          << attempt(current, {}) << "\na changed entry that is not free:\n  "
          << attempt({"Material/Young's modulus = 2000"}, is_free) << std::endl;
    // An entry added to the program after the checkpoint: accepted at the
    // value that means the old behaviour, refused at another.
    const std::map<std::string, std::string> added = {
      {"Contact/Self friction coefficient", "0"}};
    const auto with_added = [&](const std::string &value) {
      try
        {
          Output::check_same_problem(older,
                                     {"Material/Young's modulus = 1000",
                                      "Contact/Self friction coefficient = " +
                                        value},
                                     "run",
                                     is_free,
                                     added);
          return std::string("accepted");
        }
      catch (const InputError &e)
        {
          return std::string("InputError: ") + e.what();
        }
    };
    out() << "an entry added later, at its old meaning (0.0):\n  "
          << with_added("0.0") << "\nat another value:\n  " << with_added("0.3")
          << std::endl;
  }
  MPI_Barrier(communicator);
  if (rank == 0)
    clean();
}
