// Checkpoints of a run and restarts from them: the files, their checksums
// and the identity that binds them to one run, one step and one folder.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace InvertibleElasticity
{
  namespace Output
  {
    namespace
    {
      namespace fs = std::filesystem;

      /// The first line of every header this program writes.
      const std::string header_format = "invertible-elasticity checkpoint 5";
      /// The first line of the headers of the program before per-part
      /// records (read: its keys are the records' entries by other names).
      const std::string header_format_4 = "invertible-elasticity checkpoint 4";
      /// The container's keys (once each, but `vectors` once per rank);
      /// besides them only the records' entries, `NAME.KEY VALUE`.
      const std::vector<std::string> header_keys = {"id",
                                                    "identity",
                                                    "scheme",
                                                    "ranks",
                                                    "dofs",
                                                    "step",
                                                    "statistics_row",
                                                    "parameters",
                                                    "vectors"};
      /// A format-4 header's keys of the parts: the entry they are now.
      const std::map<std::string, std::string> format_4_entries = {
        {"time", "time.time"},
        {"next_step", "time.next_step"},
        {"time_step", "time.time_step"},
        {"anchor", "time.anchor"},
        {"work", "energy.work"},
        {"dissipation", "energy.dissipation"},
        {"friction_dissipation", "energy.friction_dissipation"},
        {"initial_total", "energy.initial_total"},
        {"initial_momentum", "energy.initial_momentum"},
        {"fields", "output.fields"},
        {"output", "output.field"},
        {"barrier", "contact.barrier"}};
      /// How a damaged checkpoint's message ends.
      const std::string damaged_advice =
        "; restart from another folder or run again.";
      /// The first bytes of every vector file.
      const char vector_magic[8] = {'I', 'E', 'C', 'K', 'P', 'T', '0', '2'};

      std::string
      vector_file(const std::string &directory, const unsigned int rank)
      {
        return directory + "/vectors." + std::to_string(rank) + ".bin";
      }



      std::string
      hex(const std::uint64_t value)
      {
        std::ostringstream text;
        text << std::hex << std::setw(16) << std::setfill('0') << value;
        return text.str();
      }



      /// Every rank throws OutputError if any rank reported a failure.
      void
      agree(const MPI_Comm communicator, const std::string &failure)
      {
        const auto all = Utilities::MPI::all_gather(communicator, failure);
        for (const auto &f : all)
          if (!f.empty())
            throw OutputError("checkpoint: " + f);
      }



      /// Write @p size bytes to the new file @p path and sync it to the
      /// disk before returning ("" or what went wrong).
      std::string
      write_synced(const std::string &path, const void *data, std::size_t size)
      {
        const int fd =
          ::open(path.c_str(),
                 O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW,
                 0644);
        if (fd < 0)
          return "cannot create '" + path + "': " + std::strerror(errno);
        const char *bytes = static_cast<const char *>(data);
        while (size > 0)
          {
            const ssize_t n = ::write(fd, bytes, size);
            if (n < 0 && errno == EINTR)
              continue;
            if (n <= 0)
              {
                const std::string why = std::strerror(n < 0 ? errno : ENOSPC);
                ::close(fd);
                return "cannot write '" + path + "': " + why;
              }
            bytes += n;
            size -= static_cast<std::size_t>(n);
          }
        if (::fsync(fd) != 0)
          {
            const std::string why = std::strerror(errno);
            ::close(fd);
            return "cannot sync '" + path + "' to the disk: " + why;
          }
        if (::close(fd) != 0)
          return "cannot write '" + path + "': " + std::strerror(errno);
        return "";
      }



      /// Sync the folder @p path (its entries: a rename in it).
      void
      sync_folder(const std::string &path)
      {
        const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd >= 0)
          {
            (void)::fsync(fd);
            ::close(fd);
          }
      }



      bool
      parse_count(const std::string &text, std::uint64_t &value, int base = 10)
      {
        if (text.empty() || text.size() > 20 ||
            text.find_first_not_of(base == 16 ?
                                     "0123456789abcdef" :
                                     "0123456789") != std::string::npos)
          return false;
        char *end = nullptr;
        errno     = 0;
        value     = std::strtoull(text.c_str(), &end, base);
        return end == text.c_str() + text.size() && errno == 0;
      }



      /// The fixed part of a vector file, before its values.
      struct VectorFileHead
      {
        char          magic[8];
        std::uint64_t id;
        std::uint64_t identity;
        std::uint64_t rank;
        std::uint64_t n_ranks;
        std::uint64_t n_dofs;
        std::uint64_t step;
        std::uint64_t n_owned;
      };



      /// The identity of a run's checkpoints: the problem's entries, the
      /// rank count and the DoF count.
      std::uint64_t
      run_identity(const std::string  &parameters,
                   const unsigned int  n_ranks,
                   const std::uint64_t n_dofs)
      {
        return crc64(parameters + "ranks " + std::to_string(n_ranks) +
                     "\ndofs " + std::to_string(n_dofs) + '\n');
      }



      /// The header's text, parsed and checked: every key once (output
      /// and vectors as often as they come), and its checksum line last.
      class Header
      {
      public:
        Header(const std::string &text, const std::string &file)
          : file(file)
        {
          const auto last = text.rfind("checksum ");
          if (text.empty())
            fail("it is empty (the run was stopped while writing it?)");
          if (last == std::string::npos ||
              (last != 0 && text[last - 1] != '\n'))
            fail("it has no checksum line (cut short?)");
          std::string   tail = text.substr(last + 9);
          std::uint64_t sum  = 0;
          if (tail.empty() || tail.back() != '\n' ||
              !parse_count(tail.substr(0, tail.size() - 1), sum, 16))
            fail("its checksum line is damaged");
          if (sum != crc64(text.substr(0, last)))
            fail("its checksum does not match its contents");
          std::istringstream in(text.substr(0, last));
          std::string        line;
          bool               first = true, format_4 = false;
          while (std::getline(in, line))
            {
              if (first)
                {
                  format_4 = line == header_format_4;
                  if (line != header_format && !format_4)
                    fail("it is not a checkpoint header of this program "
                         "version (first line '" +
                         line.substr(0, 60) + "')");
                  first = false;
                  continue;
                }
              const auto  space = line.find(' ');
              std::string key   = line.substr(0, space);
              std::string value =
                space == std::string::npos ? "" : line.substr(space + 1);
              if (format_4 && format_4_entries.count(key))
                key = format_4_entries.at(key);
              if (const auto dot = key.find('.'); dot != std::string::npos)
                {
                  const std::string name  = key.substr(0, dot);
                  const std::string entry = key.substr(dot + 1);
                  if (!CheckpointRecord::valid_name(name) ||
                      !CheckpointRecord::valid_name(entry))
                    fail("unknown entry '" + key.substr(0, 40) + "'");
                  auto found = std::find_if(records.begin(),
                                            records.end(),
                                            [&](const CheckpointRecord &r) {
                                              return r.name() == name;
                                            });
                  if (found == records.end())
                    found =
                      records.insert(records.end(), CheckpointRecord(name));
                  found->add(entry, value);
                  continue;
                }
              if (std::find(header_keys.begin(), header_keys.end(), key) ==
                  header_keys.end())
                fail("unknown entry '" + key.substr(0, 40) + "'");
              if (key != "vectors" && values.count(key))
                fail("entry '" + key + "' is there twice");
              values[key].push_back(value);
            }
          for (const auto &key : header_keys)
            if (values.count(key) == 0)
              fail("entry '" + key + "' is missing");
        }

        /// The records' entries, by record in the order they came.
        std::vector<CheckpointRecord> records;

        const std::string &
        get(const std::string &key) const
        {
          return values.at(key).front();
        }

        const std::vector<std::string> &
        all(const std::string &key) const
        {
          static const std::vector<std::string> none;
          const auto                            found = values.find(key);
          return found == values.end() ? none : found->second;
        }

        std::uint64_t
        count(const std::string &key, const int base = 10) const
        {
          std::uint64_t value = 0;
          if (!parse_count(get(key), value, base))
            fail("entry '" + key + "' is not a " +
                 (base == 16 ? "hexadecimal " : "") + "count ('" +
                 get(key).substr(0, 40) + "')");
          return value;
        }

        [[noreturn]] void
        fail(const std::string &what) const
        {
          throw Damaged{file + ": " + what};
        }

        /// Thrown by fail(): the message without the folder.
        struct Damaged
        {
          std::string what;
        };

      private:
        const std::string                               file;
        std::map<std::string, std::vector<std::string>> values;
      };
    } // namespace



    std::uint64_t
    crc64(const void *data, std::size_t size, std::uint64_t crc)
    {
      static const auto table = []() {
        std::array<std::uint64_t, 256> t{};
        for (std::uint64_t i = 0; i < 256; ++i)
          {
            std::uint64_t c = i;
            for (int k = 0; k < 8; ++k)
              c = (c & 1) ? (c >> 1) ^ 0xC96C5795D7870F42ULL : c >> 1;
            t[i] = c;
          }
        return t;
      }();
      const auto *bytes = static_cast<const unsigned char *>(data);
      crc               = ~crc;
      for (std::size_t i = 0; i < size; ++i)
        crc = table[(crc ^ bytes[i]) & 0xff] ^ (crc >> 8);
      return ~crc;
    }



    std::uint64_t
    crc64(const std::string &text)
    {
      return crc64(text.data(), text.size());
    }



    std::string
    special_file_kind(const std::string &path)
    {
      struct stat status;
      if (::lstat(path.c_str(), &status) != 0)
        return "";
      if (S_ISREG(status.st_mode) || S_ISDIR(status.st_mode))
        return "";
      if (S_ISLNK(status.st_mode))
        return "a symbolic link";
      if (S_ISFIFO(status.st_mode))
        return "a FIFO";
      if (S_ISSOCK(status.st_mode))
        return "a socket";
      if (S_ISCHR(status.st_mode) || S_ISBLK(status.st_mode))
        return "a device";
      return "not a regular file";
    }



    std::string
    read_regular_file(const std::string &path,
                      std::string       &content,
                      const std::size_t  max_bytes,
                      const bool         prefix_only)
    {
      content.clear();
      const std::string kind = special_file_kind(path);
      if (!kind.empty())
        return "'" + path + "' is " + kind + ", not a file of this program";
      // O_NONBLOCK: a FIFO put in place after the check does not block the
      // open; fstat then refuses it.
      const int fd =
        ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
      if (fd < 0)
        return errno == ENOENT ?
                 "'" + path + "' is missing" :
                 "cannot read '" + path + "': " + std::strerror(errno);
      struct stat status;
      if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))
        {
          ::close(fd);
          return "'" + path + "' is not a regular file";
        }
      if (static_cast<std::uint64_t>(status.st_size) > max_bytes &&
          !prefix_only)
        {
          ::close(fd);
          return "'" + path + "' is larger (" + std::to_string(status.st_size) +
                 " bytes) than expected (" + std::to_string(max_bytes) + ")";
        }
      content.resize(std::min<std::size_t>(status.st_size, max_bytes));
      std::size_t done = 0;
      while (done < content.size())
        {
          const ssize_t n = ::read(fd, &content[done], content.size() - done);
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0)
            break;
          done += static_cast<std::size_t>(n);
        }
      ::close(fd);
      if (done != content.size())
        return "cannot read '" + path + "' whole";
      return "";
    }



    std::string
    canonical_value(const std::string &value)
    {
      // Tokens: words (letters, digits, _ and . after a letter), numbers
      // (by value), and single other characters; white space is kept only
      // between two words or numbers, where it separates them.
      std::string result;
      bool        last_was_word = false, space_pending = false;
      std::size_t i             = 0;
      const auto  is_word_start = [](const char c) {
        return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
      };
      const auto is_word_char = [](const char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      };
      while (i < value.size())
        {
          const char c = value[i];
          if (std::isspace(static_cast<unsigned char>(c)))
            {
              space_pending = true;
              ++i;
              continue;
            }
          std::string token;
          bool        word = false;
          if (is_word_start(c))
            {
              const std::size_t begin = i;
              while (i < value.size() && is_word_char(value[i]))
                ++i;
              token = value.substr(begin, i - begin);
              word  = true;
            }
          else if (std::isdigit(static_cast<unsigned char>(c)) ||
                   (c == '.' && i + 1 < value.size() &&
                    std::isdigit(static_cast<unsigned char>(value[i + 1]))))
            {
              // An unsigned decimal number: digits, a point, an exponent.
              const std::size_t begin = i;
              while (i < value.size() &&
                     std::isdigit(static_cast<unsigned char>(value[i])))
                ++i;
              if (i < value.size() && value[i] == '.')
                {
                  ++i;
                  while (i < value.size() &&
                         std::isdigit(static_cast<unsigned char>(value[i])))
                    ++i;
                }
              if (i < value.size() && (value[i] == 'e' || value[i] == 'E'))
                {
                  std::size_t j = i + 1;
                  if (j < value.size() && (value[j] == '+' || value[j] == '-'))
                    ++j;
                  if (j < value.size() &&
                      std::isdigit(static_cast<unsigned char>(value[j])))
                    {
                      while (j < value.size() &&
                             std::isdigit(static_cast<unsigned char>(value[j])))
                        ++j;
                      i = j;
                    }
                }
              const std::string  text   = value.substr(begin, i - begin);
              const double       number = std::strtod(text.c_str(), nullptr);
              std::ostringstream printed;
              printed << std::setprecision(17) << number;
              token = printed.str();
              word  = true;
            }
          else
            {
              token = std::string(1, c);
              ++i;
            }
          if (space_pending && word && last_was_word)
            result += ' ';
          result += token;
          last_was_word = word;
          space_pending = false;
        }
      return result;
    }



    CheckpointRecord &
    Checkpoint::record(const std::string &name)
    {
      for (auto &r : records)
        if (r.name() == name)
          return r;
      Assert(CheckpointRecord::valid_name(name),
             ExcMessage("a record's name is a lower-case word"));
      records.emplace_back(name);
      return records.back();
    }



    CheckpointRecord
    Checkpoint::record(const std::string &name) const
    {
      for (const auto &r : records)
        if (r.name() == name)
          return r;
      CheckpointRecord none(name);
      none.set_source("--restart " + folder +
                        ": damaged checkpoint: " + header_file,
                      damaged_advice);
      return none;
    }



    bool
    Checkpoint::has_record(const std::string &name) const
    {
      return std::any_of(records.begin(),
                         records.end(),
                         [&](const CheckpointRecord &r) {
                           return r.name() == name;
                         });
    }



    void
    Checkpoint::refuse(const std::string &what) const
    {
      throw InputError("--restart " + folder + ": " + what + ".");
    }



    void
    write_checkpoint(const std::string &folder,
                     const Checkpoint  &checkpoint,
                     const VectorType  &u,
                     const VectorType  &v,
                     const VectorType  *a)
    {
      const MPI_Comm     communicator = u.get_mpi_communicator();
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      const unsigned int n_ranks =
        Utilities::MPI::n_mpi_processes(communicator);
      const std::string target    = folder + "/checkpoint";
      const std::string directory = target + ".new";
      std::string       failure;

      std::string parameters;
      for (const auto &entry : checkpoint.physics)
        parameters += entry + '\n';
      const std::uint64_t identity =
        run_identity(parameters, n_ranks, u.size());
      // A fresh id for every checkpoint: a file of another checkpoint (of
      // this run or another) does not match it.
      std::uint64_t id = 0;
      if (rank == 0)
        {
          std::random_device device;
          id = (static_cast<std::uint64_t>(device()) << 32) ^ device() ^
               crc64(&checkpoint.step, sizeof(checkpoint.step), identity);
        }
      id = Utilities::MPI::broadcast(communicator, id, 0);

      if (rank == 0)
        {
          std::error_code error;
          fs::remove_all(directory, error);
          fs::create_directories(directory, error);
          if (error)
            failure = "cannot create '" + directory + "': " + error.message();
        }
      agree(communicator, failure);

      // The owned entries of u and v (and a), in the order of the owned
      // DoFs, after a fixed head, with the CRC of all at the end.
      std::uint64_t vector_crc = 0;
      {
        const IndexSet owned = u.locally_owned_elements();
        VectorFileHead head{};
        std::memcpy(head.magic, vector_magic, sizeof(head.magic));
        head.id       = id;
        head.identity = identity;
        head.rank     = rank;
        head.n_ranks  = n_ranks;
        head.n_dofs   = u.size();
        head.step     = checkpoint.step;
        head.n_owned  = owned.n_elements();
        std::string bytes(reinterpret_cast<const char *>(&head), sizeof(head));
        std::vector<const VectorType *> vectors{&u, &v};
        if (a != nullptr)
          vectors.push_back(a);
        bytes.reserve(sizeof(head) + 8 * vectors.size() * owned.n_elements() +
                      8);
        for (const VectorType *x : vectors)
          for (const auto dof : owned)
            {
              const double value = (*x)[dof];
              bytes.append(reinterpret_cast<const char *>(&value),
                           sizeof(value));
            }
        vector_crc = crc64(bytes);
        bytes.append(reinterpret_cast<const char *>(&vector_crc),
                     sizeof(vector_crc));
        failure = write_synced(vector_file(directory, rank),
                               bytes.data(),
                               bytes.size());
      }
      agree(communicator, failure);
      const auto vector_crcs =
        Utilities::MPI::gather(communicator, vector_crc, 0);

      // The problem's entries, then the header last: a checkpoint without
      // it is incomplete.
      if (rank == 0)
        failure = write_synced(directory + "/parameters.txt",
                               parameters.data(),
                               parameters.size());
      agree(communicator, failure);
      if (rank == 0)
        {
          std::ostringstream header;
          header << header_format << "\nid " << hex(id) << "\nidentity "
                 << hex(identity) << "\nscheme " << checkpoint.scheme
                 << "\nranks " << n_ranks << "\ndofs " << u.size() << "\nstep "
                 << checkpoint.step << "\nstatistics_row "
                 << hex(checkpoint.statistics_row) << "\nparameters "
                 << hex(crc64(parameters)) << '\n';
          for (unsigned int r = 0; r < n_ranks; ++r)
            header << "vectors " << r << ' ' << hex(vector_crcs[r]) << '\n';
          // Each part's record, in the order the parts saved them.
          for (const auto &record : checkpoint.records)
            for (const auto &[key, value] : record.entries())
              header << record.name() << '.' << key << ' ' << value << '\n';
          std::string text = header.str();
          text += "checksum " + hex(crc64(text)) + '\n';
          const std::string file = directory + "/header.txt";
          failure                = write_synced(file, text.data(), text.size());
          if (failure.empty())
            {
              sync_folder(directory);
              // Replace the previous checkpoint; between the two renames the
              // reader falls back to checkpoint.old.
              std::error_code error, absent;
              fs::remove_all(target + ".old", error);
              if (fs::exists(fs::symlink_status(target, absent)))
                fs::rename(target, target + ".old", error);
              if (!error)
                fs::rename(directory, target, error);
              if (error)
                failure = "cannot rename '" + directory + "' to '" + target +
                          "': " + error.message();
              else
                {
                  sync_folder(folder);
                  fs::remove_all(target + ".old", error);
                }
            }
        }
      agree(communicator, failure);
    }



    void
    read_checkpoint(const std::string &folder,
                    const std::string &scheme,
                    Checkpoint        &checkpoint,
                    VectorType        &u,
                    VectorType        &v,
                    VectorType        *a)
    {
      const MPI_Comm     communicator = u.get_mpi_communicator();
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      const unsigned int n_ranks =
        Utilities::MPI::n_mpi_processes(communicator);
      const std::string where = "--restart " + folder + ": ";

      // Rank 0 finds the checkpoint and reads its header and parameters;
      // every rank then checks the same text, so that all agree.
      std::string directory, failure, header_text, parameters;
      if (rank == 0)
        {
          std::error_code error;
          const auto      is_folder = [&](const std::string &path) {
            return fs::is_directory(fs::symlink_status(path, error));
          };
          directory = folder + "/checkpoint";
          if (!special_file_kind(folder).empty())
            failure = "'" + folder + "' is " + special_file_kind(folder) +
                      ", not a results folder";
          else if (!special_file_kind(directory).empty())
            failure = "'" + directory + "' is " + special_file_kind(directory) +
                      ", not a checkpoint of this program";
          else if (!is_folder(directory) &&
                   is_folder(folder + "/checkpoint.old"))
            // A writer stopped between its two renames.
            directory = folder + "/checkpoint.old";
          if (failure.empty() && !is_folder(directory))
            failure = "no checkpoint there (no folder " + folder +
                      "/checkpoint; set Output/Checkpoint interval)";
          if (failure.empty())
            {
              failure = read_regular_file(directory + "/header.txt",
                                          header_text,
                                          std::size_t(64) << 20);
              if (failure.empty())
                failure = read_regular_file(directory + "/parameters.txt",
                                            parameters,
                                            std::size_t(16) << 20);
              if (!failure.empty())
                failure = "damaged checkpoint: " + failure;
            }
        }
      failure = Utilities::MPI::broadcast(communicator, failure, 0);
      if (!failure.empty())
        throw InputError(where + failure + ".");
      directory   = Utilities::MPI::broadcast(communicator, directory, 0);
      header_text = Utilities::MPI::broadcast(communicator, header_text, 0);
      parameters  = Utilities::MPI::broadcast(communicator, parameters, 0);

      checkpoint                    = Checkpoint();
      std::uint64_t              id = 0, identity = 0;
      std::vector<std::uint64_t> vector_crcs;
      try
        {
          const Header  header(header_text, directory + "/header.txt");
          std::uint64_t count = 0;
          id                  = header.count("id", 16);
          identity            = header.count("identity", 16);
          // One spelling, the parameter file's: checkpoints written before
          // the scheme table had underscores ("backward_euler").
          checkpoint.scheme = header.get("scheme");
          std::replace(checkpoint.scheme.begin(),
                       checkpoint.scheme.end(),
                       '_',
                       ' ');
          count = header.count("ranks");
          if (count == 0 || count > (1u << 24))
            header.fail("entry 'ranks' is " + std::to_string(count));
          checkpoint.n_ranks = static_cast<unsigned int>(count);
          checkpoint.n_dofs  = header.count("dofs");
          count              = header.count("step");
          if (count > std::numeric_limits<unsigned int>::max() - 1)
            header.fail("entry 'step' is out of range");
          checkpoint.step           = static_cast<unsigned int>(count);
          checkpoint.statistics_row = header.count("statistics_row", 16);
          checkpoint.records        = header.records;
          if (header.count("parameters", 16) != crc64(parameters))
            header.fail("parameters.txt does not match its checksum in the "
                        "header (changed or from another checkpoint)");
          if (run_identity(parameters, checkpoint.n_ranks, checkpoint.n_dofs) !=
              identity)
            header.fail("its identity does not match its parameters, ranks "
                        "and degrees of freedom");
          vector_crcs.assign(checkpoint.n_ranks, 0);
          std::vector<bool> seen(checkpoint.n_ranks, false);
          for (const auto &line : header.all("vectors"))
            {
              const auto    space = line.find(' ');
              std::uint64_t r = 0, crc = 0;
              if (space == std::string::npos ||
                  !parse_count(line.substr(0, space), r) ||
                  !parse_count(line.substr(space + 1), crc, 16) ||
                  r >= checkpoint.n_ranks || seen[r])
                header.fail("entry 'vectors " + line.substr(0, 40) +
                            "' is damaged");
              seen[r]        = true;
              vector_crcs[r] = crc;
            }
          for (unsigned int r = 0; r < checkpoint.n_ranks; ++r)
            if (!seen[r])
              header.fail("entry 'vectors' of rank " + std::to_string(r) +
                          " is missing");
        }
      catch (const Header::Damaged &damaged)
        {
          throw InputError(where + "damaged checkpoint: " + damaged.what +
                           "; restart from another folder or run again.");
        }
      {
        std::istringstream in(parameters);
        std::string        line;
        while (std::getline(in, line))
          checkpoint.physics.push_back(line);
      }
      checkpoint.folder      = folder;
      checkpoint.header_file = directory + "/header.txt";
      for (auto &record : checkpoint.records)
        record.set_source(where +
                            "damaged checkpoint: " + checkpoint.header_file,
                          damaged_advice);

      if (checkpoint.n_ranks != n_ranks)
        throw InputError(where + "the checkpoint was written by " +
                         std::to_string(checkpoint.n_ranks) +
                         " MPI rank(s); restart it with as many (this run "
                         "has " +
                         std::to_string(n_ranks) + ").");
      if (checkpoint.n_dofs != u.size())
        throw InputError(where + "the checkpoint has " +
                         std::to_string(checkpoint.n_dofs) +
                         " degrees of freedom, this parameter file makes " +
                         std::to_string(u.size()) +
                         ": restart with the parameter file of the run.");
      if (checkpoint.scheme != scheme)
        throw InputError(where + "the checkpoint was written by Scheme " +
                         checkpoint.scheme + ", the parameter file asks for " +
                         scheme + ".");

      // Each rank its vector file: the exact size, the head, the CRC, and
      // the CRC the header lists.
      const auto                file  = vector_file(directory, rank);
      const IndexSet            owned = u.locally_owned_elements();
      std::vector<VectorType *> vectors{&u, &v};
      if (a != nullptr)
        vectors.push_back(a);
      const std::size_t expected =
        sizeof(VectorFileHead) + 8 * vectors.size() * owned.n_elements() + 8;
      std::string bytes;
      failure = read_regular_file(file, bytes, expected);
      if (failure.empty() && bytes.size() != expected)
        failure = "'" + file + "' has " + std::to_string(bytes.size()) +
                  " bytes, this rank's part of the mesh needs " +
                  std::to_string(expected) + " (truncated, or another mesh)";
      if (failure.empty())
        {
          VectorFileHead head;
          std::memcpy(&head, bytes.data(), sizeof(head));
          std::uint64_t stored = 0;
          std::memcpy(&stored, bytes.data() + expected - 8, 8);
          if (std::memcmp(head.magic, vector_magic, sizeof(head.magic)) != 0)
            failure = "'" + file + "' is not a vector file of this program";
          else if (crc64(bytes.data(), expected - 8) != stored)
            failure = "'" + file + "' does not match its checksum (damaged)";
          else if (stored != vector_crcs[rank])
            failure = "'" + file +
                      "' does not match the checksum the header lists for "
                      "it (from another checkpoint)";
          else if (head.id != id || head.identity != identity ||
                   head.rank != rank || head.n_ranks != n_ranks ||
                   head.n_dofs != u.size() || head.step != checkpoint.step ||
                   head.n_owned != owned.n_elements())
            failure = "'" + file +
                      "' belongs to another checkpoint (its id, problem, "
                      "rank, step or size differ from the header's)";
          else
            {
              std::size_t k = sizeof(head);
              for (VectorType *x : vectors)
                for (const auto dof : owned)
                  {
                    double value;
                    std::memcpy(&value, bytes.data() + k, sizeof(value));
                    k += sizeof(value);
                    if (!std::isfinite(value))
                      failure = "'" + file + "' holds a non-finite value";
                    (*x)[dof] = value;
                  }
            }
        }
      const auto all = Utilities::MPI::all_gather(communicator, failure);
      for (const auto &f : all)
        if (!f.empty())
          throw InputError(where + "damaged checkpoint: " + f +
                           "; restart from another folder or run again.");
      for (VectorType *x : vectors)
        x->compress(VectorOperation::insert);
    }



    void
    check_same_problem(const Checkpoint               &restart,
                       const std::vector<std::string> &current,
                       const std::string              &restart_folder,
                       const std::function<bool(const std::string &)> &is_free,
                       const std::map<std::string, std::string>       &added)
    {
      const auto name = [](const std::string &entry) {
        return entry.substr(0, entry.find(" = "));
      };
      const auto value = [](const std::string &entry) {
        const auto equal = entry.find(" = ");
        return equal == std::string::npos ? std::string() :
                                            entry.substr(equal + 3);
      };
      const std::string advice =
        "; a restart continues the same problem (only end times, solvers, "
        "tangent projections, the cell cache and threads and output other "
        "than Probe points and Base name may change, and the time step).";
      std::map<std::string, std::string> written;
      for (const auto &entry : restart.physics)
        if (!is_free || !is_free(name(entry)))
          written[name(entry)] = value(entry);
      std::set<std::string> names;
      for (const auto &entry : current)
        {
          names.insert(name(entry));
          const auto found = written.find(name(entry));
          if (found == written.end())
            {
              const auto later = added.find(name(entry));
              if (later != added.end() && canonical_value(later->second) ==
                                            canonical_value(value(entry)))
                continue;
            }
          if (found == written.end() ||
              canonical_value(found->second) != canonical_value(value(entry)))
            throw InputError(
              "--restart " + restart_folder + ": " + name(entry) + " is '" +
              value(entry) + "' in this parameter file but " +
              (found == written.end() ?
                 std::string("not an entry of the run that wrote the "
                             "checkpoint") :
                 "'" + found->second +
                   "' in the run that wrote the checkpoint") +
              advice);
        }
      for (const auto &[entry, old_value] : written)
        if (names.count(entry) == 0)
          throw InputError("--restart " + restart_folder + ": " + entry +
                           " is '" + old_value +
                           "' in the run that wrote the checkpoint but not "
                           "an entry of this program" +
                           advice);
    }
  } // namespace Output
} // namespace InvertibleElasticity
