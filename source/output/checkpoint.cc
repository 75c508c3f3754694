// Checkpoints of a run and restarts from them.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>

#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Output
  {
    namespace
    {
      namespace fs = std::filesystem;

      std::string
      vector_file(const std::string &directory, const unsigned int rank)
      {
        return directory + "/vectors." + std::to_string(rank) + ".bin";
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
    } // namespace



    void
    write_checkpoint(const std::string &folder,
                     const Checkpoint  &checkpoint,
                     const VectorType  &u,
                     const VectorType  &v)
    {
      const MPI_Comm     communicator = u.get_mpi_communicator();
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      const std::string  target    = folder + "/checkpoint";
      const std::string  directory = target + ".new";
      std::string        failure;
      if (rank == 0)
        {
          std::error_code error;
          fs::remove_all(directory, error);
          fs::create_directories(directory, error);
          if (error)
            failure = "cannot create '" + directory + "': " + error.message();
        }
      agree(communicator, failure);

      // The owned entries of u and v, in the order of the owned DoFs.
      {
        const IndexSet      owned = u.locally_owned_elements();
        std::vector<double> values;
        values.reserve(2 * owned.n_elements());
        for (const auto dof : owned)
          values.push_back(u[dof]);
        for (const auto dof : owned)
          values.push_back(v[dof]);
        const std::string file = vector_file(directory, rank);
        std::ofstream     out(file, std::ios::binary);
        const auto        n = static_cast<std::uint64_t>(owned.n_elements());
        out.write(reinterpret_cast<const char *>(&n), sizeof(n));
        out.write(reinterpret_cast<const char *>(values.data()),
                  values.size() * sizeof(double));
        out.close();
        if (!out)
          failure = "cannot write '" + file + "'";
      }
      agree(communicator, failure);

      // The problem's entries, then the header last: a checkpoint without
      // it is incomplete.
      if (rank == 0)
        {
          const std::string parameters = directory + "/parameters.txt";
          std::ofstream     out(parameters);
          for (const auto &entry : checkpoint.physics)
            out << entry << '\n';
          out.close();
          if (!out)
            failure = "cannot write '" + parameters + "'";
        }
      agree(communicator, failure);
      if (rank == 0)
        {
          std::ostringstream header;
          header << std::setprecision(17) << "scheme " << checkpoint.scheme
                 << "\nranks " << checkpoint.n_ranks << "\ndofs "
                 << checkpoint.n_dofs << "\nstep " << checkpoint.step
                 << "\ntime " << checkpoint.time << "\nnext_step "
                 << checkpoint.next_step << "\nwork " << checkpoint.work
                 << "\ndissipation " << checkpoint.dissipation
                 << "\ninitial_total " << checkpoint.initial_total
                 << "\ninitial_momentum " << checkpoint.initial_momentum[0]
                 << ' ' << checkpoint.initial_momentum[1] << ' '
                 << checkpoint.initial_momentum[2] << "\nfields "
                 << checkpoint.last_field_step << ' '
                 << checkpoint.last_field_time << '\n';
          for (const auto &[t, file] : checkpoint.pvd_records)
            header << "output " << t << ' ' << file << '\n';
          const std::string file = directory + "/header.txt";
          std::ofstream     out(file);
          out << header.str();
          out.close();
          std::error_code error;
          if (!out)
            failure = "cannot write '" + file + "'";
          else
            {
              // Replace the previous checkpoint; between the two renames the
              // reader falls back to checkpoint.old.
              fs::remove_all(target + ".old", error);
              if (fs::exists(target, error))
                fs::rename(target, target + ".old", error);
              if (!error)
                fs::rename(directory, target, error);
              if (error)
                failure = "cannot rename '" + directory + "' to '" + target +
                          "': " + error.message();
              else
                fs::remove_all(target + ".old", error);
            }
        }
      agree(communicator, failure);
    }



    void
    read_checkpoint(const std::string &folder,
                    Checkpoint        &checkpoint,
                    VectorType        &u,
                    VectorType        &v)
    {
      const MPI_Comm     communicator = u.get_mpi_communicator();
      const unsigned int rank = Utilities::MPI::this_mpi_process(communicator);
      std::string        directory = folder + "/checkpoint";
      std::error_code    error;
      if (!fs::exists(directory + "/header.txt", error) &&
          fs::exists(folder + "/checkpoint.old/header.txt", error))
        directory = folder + "/checkpoint.old";
      const std::string where = "--restart " + folder + ": ";

      std::ifstream header(directory + "/header.txt");
      if (!header)
        throw InputError(where + "no checkpoint there (no " + directory +
                         "/header.txt; set Output/Checkpoint interval).");
      checkpoint = Checkpoint();
      std::string key;
      while (header >> key)
        {
          if (key == "scheme")
            header >> checkpoint.scheme;
          else if (key == "ranks")
            header >> checkpoint.n_ranks;
          else if (key == "dofs")
            header >> checkpoint.n_dofs;
          else if (key == "step")
            header >> checkpoint.step;
          else if (key == "time")
            header >> checkpoint.time;
          else if (key == "next_step")
            header >> checkpoint.next_step;
          else if (key == "work")
            header >> checkpoint.work;
          else if (key == "dissipation")
            header >> checkpoint.dissipation;
          else if (key == "initial_total")
            header >> checkpoint.initial_total;
          else if (key == "initial_momentum")
            header >> checkpoint.initial_momentum[0] >>
              checkpoint.initial_momentum[1] >> checkpoint.initial_momentum[2];
          else if (key == "fields")
            header >> checkpoint.last_field_step >> checkpoint.last_field_time;
          else if (key == "output")
            {
              double      t;
              std::string file;
              header >> t >> file;
              checkpoint.pvd_records.emplace_back(t, file);
            }
          else
            throw InputError(where +
                             "damaged checkpoint header (unknown "
                             "entry '" +
                             key + "').");
          if (!header)
            throw InputError(where + "damaged checkpoint header (entry '" +
                             key + "').");
        }
      {
        std::ifstream parameters(directory + "/parameters.txt");
        if (!parameters)
          throw InputError(where + "damaged checkpoint (no " + directory +
                           "/parameters.txt).");
        std::string line;
        while (std::getline(parameters, line))
          checkpoint.physics.push_back(line);
      }
      const unsigned int n_ranks =
        Utilities::MPI::n_mpi_processes(communicator);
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

      std::string   failure;
      const auto    file = vector_file(directory, rank);
      std::ifstream in(file, std::ios::binary);
      std::uint64_t n = 0;
      in.read(reinterpret_cast<char *>(&n), sizeof(n));
      const IndexSet owned = u.locally_owned_elements();
      if (!in || n != owned.n_elements())
        failure = "'" + file + "' is missing or does not match this mesh";
      else
        {
          std::vector<double> values(2 * n);
          in.read(reinterpret_cast<char *>(values.data()),
                  values.size() * sizeof(double));
          if (!in)
            failure = "'" + file + "' is truncated";
          else
            {
              std::size_t k = 0;
              for (const auto dof : owned)
                u[dof] = values[k++];
              for (const auto dof : owned)
                v[dof] = values[k++];
            }
        }
      const auto all = Utilities::MPI::all_gather(communicator, failure);
      for (const auto &f : all)
        if (!f.empty())
          throw InputError(where + "damaged checkpoint: " + f + ".");
      u.compress(VectorOperation::insert);
      v.compress(VectorOperation::insert);
    }



    void
    check_same_problem(const Checkpoint               &restart,
                       const std::vector<std::string> &current,
                       const std::string              &restart_folder)
    {
      const auto name = [](const std::string &entry) {
        return entry.substr(0, entry.find(" = "));
      };
      const auto value = [](const std::string &entry) {
        const auto equal = entry.find(" = ");
        return equal == std::string::npos ? std::string() :
                                            entry.substr(equal + 3);
      };
      std::map<std::string, std::string> written;
      for (const auto &entry : restart.physics)
        written[name(entry)] = value(entry);
      for (const auto &entry : current)
        {
          const auto found = written.find(name(entry));
          if (found == written.end() || found->second != value(entry))
            throw InputError(
              "--restart " + restart_folder + ": " + name(entry) + " is '" +
              value(entry) + "' in this parameter file but " +
              (found == written.end() ? std::string("unknown") :
                                        "'" + found->second + "'") +
              " in the run that wrote the checkpoint; a restart continues "
              "the same problem (only end times, step sizes, solvers and "
              "output other than Probe points and Base name may change).");
        }
    }
  } // namespace Output
} // namespace InvertibleElasticity
