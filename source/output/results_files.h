// What the two files of the ResultsWriter (results_writer.cc: the files
// of a run; results_folder.cc: the folder's life cycle) share. Internal.
#ifndef invertible_elasticity_output_results_files_h
#define invertible_elasticity_output_results_files_h

#include <invertible_elasticity/base/errors.h>

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace InvertibleElasticity
{
  namespace Output
  {
    namespace internal
    {
      inline bool
      is_root(const MPI_Comm communicator)
      {
        return Utilities::MPI::this_mpi_process(communicator) == 0;
      }



      /// Write @p text to @p path through a temporary file and a rename, so
      /// that a reader never sees half a file; returns what went wrong, or
      /// an empty string.
      inline std::string
      write_atomically(const std::string &path, const std::string &text)
      {
        const std::string temporary = path + ".tmp";
        {
          std::ofstream out(temporary);
          out << text;
          out.close();
          if (!out)
            return "cannot write '" + temporary + "' (disk full?).";
        }
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        return error ? "cannot rename '" + temporary + "': " + error.message() :
                       std::string();
      }



      /// Append @p text to @p path; what went wrong, or an empty string.
      inline std::string
      append(const std::string &path, const std::string &text)
      {
        std::ofstream out(path, std::ios::app);
        out << text;
        out.close();
        return out ? std::string() :
                     "cannot write '" + path + "' (disk full?).";
      }



      /// Throw OutputError on every rank if rank 0 reported @p failure.
      inline void
      check_on_all_ranks(const MPI_Comm communicator, std::string failure)
      {
        failure = Utilities::MPI::broadcast(communicator, failure, 0);
        if (!failure.empty())
          throw OutputError("Output/Output folder: " + failure);
      }
    } // namespace internal
  }   // namespace Output
} // namespace InvertibleElasticity

#endif
