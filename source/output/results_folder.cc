// The results folder's life cycle: its lock, FOLDER.partial (fresh, or
// continued by a restart after its checks) and its publication as FOLDER,
// the discipline that keeps a failed run from overwriting results.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/output/results_writer.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "results_files.h"

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace internal;

    // An existing FOLDER or FOLDER.partial is only ever
    // replaced if it holds a statistics.csv, i.e. is an earlier run's
    // results: a typo in Output folder must not delete a folder of the
    // user's. All file system work is done by rank 0, which tells the
    // others whether it failed, so that every rank stops together.
    namespace
    {
      namespace fs = std::filesystem;

      /// Whether @p path is a results folder of this program: a folder
      /// whose statistics.csv starts with this program's header.
      bool
      is_results_folder(const std::string &path)
      {
        std::error_code error;
        if (!std::filesystem::is_directory(
              std::filesystem::symlink_status(path, error)))
          return false;
        std::string content;
        if (!read_regular_file(path + "/statistics.csv", content, 64, true)
               .empty())
          return false;
        return content.rfind("step,time,", 0) == 0;
      }

      /// The rows of a CSV file of ours (statistics.csv, probes.csv):
      /// read safely (a regular file, never through a link or from a
      /// FIFO), each row's step checked.
      struct StepRows
      {
        std::string                header;
        std::vector<std::string>   rows;
        std::vector<unsigned long> steps;
      };

      /// Read @p path into @p table; what went wrong, or an empty string.
      std::string
      read_step_rows(const std::string &path, StepRows &table)
      {
        std::string       content;
        const std::string failure =
          read_regular_file(path, content, std::size_t(1) << 34);
        if (!failure.empty())
          return failure + ".";
        std::istringstream in(content);
        std::string        line;
        if (!std::getline(in, table.header) ||
            table.header.rfind("step,", 0) != 0)
          return "'" + path + "' has no header of this program.";
        while (std::getline(in, line))
          {
            if (line.empty())
              continue;
            std::size_t   used = 0;
            unsigned long step = 0;
            try
              {
                step = std::stoul(line, &used);
              }
            catch (const std::exception &)
              {
                used = 0;
              }
            if (used == 0 || used >= line.size() || line[used] != ',' ||
                !std::isdigit(static_cast<unsigned char>(line[0])))
              return "'" + path + "' holds a row that is not this " +
                     "program's ('" + line.substr(0, 40) +
                     "'); restore the file or restart from another folder.";
            table.rows.push_back(line);
            table.steps.push_back(step);
          }
        return "";
      }



      /// Rewrite @p path with the rows of @p table up to @p step.
      std::string
      keep_rows_up_to(const std::string &path,
                      const StepRows    &table,
                      const unsigned int step)
      {
        std::string kept = table.header + '\n';
        for (std::size_t i = 0; i < table.rows.size(); ++i)
          if (table.steps[i] <= step)
            kept += table.rows[i] + '\n';
        return write_atomically(path, kept);
      }



      /// The first entry of @p folder (and of its checkpoint folders) that
      /// is not a regular file or a folder, as a refusal; or "".
      std::string
      special_entry(const std::string &folder)
      {
        std::error_code error;
        for (const std::string &path :
             {folder, folder + "/checkpoint", folder + "/checkpoint.old"})
          {
            if (!special_file_kind(path).empty())
              return "'" + path + "' is " + special_file_kind(path) +
                     ", not a file of this program";
            if (!fs::is_directory(fs::symlink_status(path, error)))
              continue;
            for (const auto &entry : fs::directory_iterator(path, error))
              {
                const std::string kind =
                  special_file_kind(entry.path().string());
                if (!kind.empty())
                  return "'" + entry.path().string() + "' is " + kind +
                         ", not a file of this program; remove it";
              }
          }
        return "";
      }



      /// @p path as an absolute, normal path without a trailing '/'.
      std::string
      normal_path(const std::string &path)
      {
        std::error_code error;
        fs::path        normal = fs::absolute(path, error).lexically_normal();
        std::string     text   = normal.string();
        while (text.size() > 1 && text.back() == '/')
          text.pop_back();
        return text;
      }



      /// Whether @p a and @p b name the same folder: the same normal path,
      /// or the same file when both exist.
      bool
      same_folder(const std::string &a, const std::string &b)
      {
        std::error_code error;
        return normal_path(a) == normal_path(b) || fs::equivalent(a, b, error);
      }
    } // namespace



    template <int dim>
    void
    ResultsWriter<dim>::lock_folder(const std::string &restart_folder)
    {
      const std::string folder = parameters.folder;
      std::string       refusal, failure;
      if (is_root(solid.communicator) && !folder_lock.held())
        {
          if (!restart_folder.empty() && !same_folder(restart_folder, folder) &&
              !same_folder(restart_folder, partial))
            refusal =
              "--restart " + restart_folder +
              ": the parameter file's Output/"
              "Output folder is '" +
              folder +
              "'; a restart continues in the folder of the run it continues "
              "(give --restart " +
              folder + " or " + partial +
              ", or set Output folder to the run's folder).";
          else
            {
              // The folder's parent may not exist yet ("runs/case1").
              const auto      parent = fs::path(folder).parent_path();
              std::error_code error;
              if (!parent.empty())
                fs::create_directories(parent, error);
              failure = folder_lock.acquire(folder);
            }
        }
      refusal = Utilities::MPI::broadcast(solid.communicator, refusal, 0);
      if (!refusal.empty())
        throw InputError(refusal);
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    void
    ResultsWriter<dim>::prepare_folder(const Checkpoint  *restart,
                                       const std::string &restart_folder)
    {
      const std::string folder = parameters.folder;
      lock_folder(restart_folder);
      std::string not_results, failure, refusal;
      if (restart != nullptr)
        {
          restore(*restart);
          // A finished run's FOLDER is copied to FOLDER.partial, where the
          // restart continues; FOLDER itself stays until a successful end
          // publishes over it (a failed restart leaves it as it was).
          // Everything is checked before any file is changed.
          if (is_root(solid.communicator))
            {
              const bool        finished = same_folder(restart_folder, folder);
              const std::string source   = finished ? folder : partial;
              std::error_code   error;
              StepRows          statistics, probes;
              if (finished && (fs::exists(fs::symlink_status(partial, error)) ||
                               fs::is_symlink(partial, error)))
                refusal = "--restart " + restart_folder + ": '" + partial +
                          "' exists too; remove it, or restart from it.";
              else if (!(refusal = special_entry(source)).empty())
                refusal = "--restart " + restart_folder + ": " + refusal + ".";
              else
                {
                  failure =
                    read_step_rows(source + "/statistics.csv", statistics);
                  if (failure.empty() && !parameters.probe_points.empty())
                    failure = read_step_rows(source + "/probes.csv", probes);
                }
              if (refusal.empty() && failure.empty())
                {
                  // The checkpoint's row: the same bytes as when it was
                  // written (a checkpoint of another run, or rows of
                  // another run, do not match).
                  bool found = false;
                  for (std::size_t i = 0; i < statistics.rows.size(); ++i)
                    if (statistics.steps[i] == restart->step)
                      found = found || crc64(statistics.rows[i] + '\n') ==
                                         restart->statistics_row;
                  if (!found)
                    refusal = "--restart " + restart_folder + ": '" + source +
                              "/statistics.csv' has no row of step " +
                              std::to_string(restart->step) +
                              " as the checkpoint recorded it: the checkpoint "
                              "belongs to another run, or the file was "
                              "changed; restart from the folder the "
                              "checkpoint was written in.";
                }
              if (refusal.empty() && failure.empty() && finished)
                {
                  fs::copy(folder, partial, fs::copy_options::recursive, error);
                  if (error)
                    {
                      failure = "cannot copy '" + folder + "' to '" + partial +
                                "': " + error.message() + ".";
                      std::error_code ignored;
                      fs::remove_all(partial, ignored);
                    }
                }
              if (refusal.empty() && failure.empty())
                {
                  failure = keep_rows_up_to(partial + "/statistics.csv",
                                            statistics,
                                            restart->step);
                  if (failure.empty() && !parameters.probe_points.empty())
                    failure = keep_rows_up_to(partial + "/probes.csv",
                                              probes,
                                              restart->step);
                }
              if (refusal.empty() && failure.empty())
                {
                  // The field files of the steps after the restart step.
                  const std::string prefix = parameters.base_name + "_";
                  for (const auto &entry :
                       fs::directory_iterator(partial, error))
                    {
                      const std::string name = entry.path().filename().string();
                      if (name.rfind(prefix, 0) != 0 ||
                          name.size() < prefix.size() + 4 ||
                          !entry.is_regular_file(error))
                        continue;
                      const std::string digits = name.substr(prefix.size(), 4);
                      if (digits.find_first_not_of("0123456789") ==
                            std::string::npos &&
                          std::stoul(digits) > restart->step)
                        fs::remove(entry.path(), error);
                    }
                }
            }
          refusal = Utilities::MPI::broadcast(solid.communicator, refusal, 0);
          if (!refusal.empty())
            throw InputError(refusal);
          check_on_all_ranks(solid.communicator, failure);
          return;
        }
      if (is_root(solid.communicator))
        {
          std::error_code error;
          for (const std::string &path : {folder, partial})
            if (not_results.empty() &&
                (fs::exists(path, error) || fs::is_symlink(path, error)) &&
                !is_results_folder(path))
              not_results = "Output/Output folder: '" + path +
                            "' exists and is not a results folder of this "
                            "program (it has no statistics.csv of ours); "
                            "remove it or choose another Output folder.";
          if (not_results.empty())
            {
              fs::remove_all(partial, error);
              fs::create_directories(partial, error);
              if (error)
                failure =
                  "cannot create '" + partial + "': " + error.message() + ".";
              else
                failure =
                  append(partial + "/statistics.csv", statistics_header + "\n");
              if (failure.empty() && !parameters.probe_points.empty())
                {
                  std::string header = "step,time,probe";
                  for (const char *quantity : {"u", "v"})
                    for (unsigned int c = 0; c < dim; ++c)
                      header += std::string(",") + quantity + "_" + "xyz"[c];
                  for (unsigned int i = 0; i < dim; ++i)
                    header += ",sigma_" + std::to_string(i + 1);
                  header += ",J";
                  failure = append(partial + "/probes.csv", header + "\n");
                }
            }
        }
      not_results =
        Utilities::MPI::broadcast(solid.communicator, not_results, 0);
      if (!not_results.empty())
        throw InputError(not_results);
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    void
    ResultsWriter<dim>::publish()
    {
      std::string failure;
      if (is_root(solid.communicator))
        {
          // An earlier FOLDER is moved aside under a name no one uses,
          // replaced, and only then removed: nothing but FOLDER (checked to
          // be an earlier run's results) and our own FOLDER.partial is ever
          // renamed or deleted.
          namespace fs            = std::filesystem;
          const std::string final = parameters.folder;
          std::error_code   error;
          std::string       aside;
          if (fs::exists(final, error) || fs::is_symlink(final, error))
            {
              if (!is_results_folder(final))
                failure = "'" + final +
                          "' appeared during the run and is not a results "
                          "folder of this program; the results stay in '" +
                          partial + "'.";
              else
                {
                  for (unsigned int k = 0;
                       aside.empty() || fs::exists(aside, error);
                       ++k)
                    aside = final + ".replaced-" + std::to_string(::getpid()) +
                            "-" + std::to_string(k);
                  fs::rename(final, aside, error);
                  if (error)
                    failure = "cannot move the earlier '" + final +
                              "' aside: " + error.message() + ".";
                }
            }
          if (failure.empty())
            {
              fs::rename(partial, final, error);
              if (error)
                {
                  failure = "cannot rename '" + partial + "' to '" + final +
                            "': " + error.message() + ".";
                  if (!aside.empty())
                    fs::rename(aside, final, error);
                }
              else if (!aside.empty())
                fs::remove_all(aside, error);
            }
          folder_lock.release();
        }
      check_on_all_ranks(solid.communicator, failure);
      if (is_root(solid.communicator))
        {
          std::cout << "results: " << parameters.folder << "/statistics.csv";
          if (!parameters.probe_points.empty())
            std::cout << ", " << parameters.folder << "/probes.csv";
          if (parameters.write_vtu)
            std::cout << ", " << parameters.folder << "/"
                      << parameters.base_name << ".pvd (open in ParaView)";
          std::cout << std::endl;
        }
    }



    // The rest of the class is instantiated in results_writer.cc.
#define INSTANTIATE(dim)                                                 \
  template void ResultsWriter<dim>::lock_folder(const std::string &);    \
  template void ResultsWriter<dim>::prepare_folder(const Checkpoint *,   \
                                                   const std::string &); \
  template void ResultsWriter<dim>::publish();
    INSTANTIATE(2)
    INSTANTIATE(3)
#undef INSTANTIATE
  } // namespace Output
} // namespace InvertibleElasticity
