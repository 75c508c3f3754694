// The results folder: cell fields, VTU/PVTU/PVD, statistics.csv,
// probes.csv, the final report, and the folder discipline that keeps a
// failed run from overwriting results.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/output/results_writer.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/data_out.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace InvertibleElasticity
{
  namespace Output
  {
    namespace
    {
      bool
      is_root(const MPI_Comm communicator)
      {
        return Utilities::MPI::this_mpi_process(communicator) == 0;
      }



      /// Write @p text to @p path through a temporary file and a rename, so
      /// that a reader never sees half a file; returns what went wrong, or
      /// an empty string.
      std::string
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
      std::string
      append(const std::string &path, const std::string &text)
      {
        std::ofstream out(path, std::ios::app);
        out << text;
        out.close();
        return out ? std::string() :
                     "cannot write '" + path + "' (disk full?).";
      }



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



      /// Throw OutputError on every rank if rank 0 reported @p failure.
      void
      check_on_all_ranks(const MPI_Comm communicator, std::string failure)
      {
        failure = Utilities::MPI::broadcast(communicator, failure, 0);
        if (!failure.empty())
          throw OutputError("Output/Output folder: " + failure);
      }
    } // namespace



    template <int dim>
    ResultsWriter<dim>::ResultsWriter(const Solid::ElasticSolid<dim> &solid,
                                      const OutputParameters &parameters,
                                      const bool              dynamic,
                                      TimerOutput            &timer)
      : solid(solid)
      , parameters(parameters)
      , dynamic(dynamic)
      , timer(timer)
      , partial(parameters.folder + ".partial")
    {
      solid.reinit_ghosted(ghosted);
      // The probes: each is evaluated by the rank that owns a cell around it.
      for (unsigned int k = 0; k < parameters.probe_points.size(); ++k)
        {
          Point<dim> p;
          for (unsigned int c = 0; c < dim; ++c)
            p[c] = parameters.probe_points[k][c];
          unsigned int found = 0;
          try
            {
              const auto cell_and_point =
                GridTools::find_active_cell_around_point(*solid.mapping,
                                                         solid.dof_handler,
                                                         p);
              if (cell_and_point.first.state() == IteratorState::valid &&
                  cell_and_point.first->is_locally_owned())
                found = 1;
              if (found)
                {
                  probe_cells.emplace_back(cell_and_point.first,
                                           cell_and_point.second);
                  probe_index.push_back(k);
                }
            }
          catch (const ExceptionBase &)
            {}
          // Exactly one rank evaluates each probe: the lowest that found it.
          const unsigned int rank =
            Utilities::MPI::this_mpi_process(solid.communicator);
          const unsigned int owner =
            Utilities::MPI::min(found ? rank : numbers::invalid_unsigned_int,
                                solid.communicator);
          if (owner == numbers::invalid_unsigned_int)
            throw InputError("Output/Probe points: point " +
                             std::to_string(k + 1) + " lies outside the mesh.");
          if (found && owner != rank)
            {
              probe_cells.pop_back();
              probe_index.pop_back();
            }
        }
    }



    template <int dim>
    const std::string &
    ResultsWriter<dim>::partial_folder() const
    {
      return partial;
    }



    template <int dim>
    unsigned int
    ResultsWriter<dim>::last_written_step() const
    {
      return last_step;
    }



    template <int dim>
    double
    ResultsWriter<dim>::last_written_time() const
    {
      return last_time;
    }



    template <int dim>
    StateSummary
    ResultsWriter<dim>::summarize(const VectorType &u,
                                  const bool        fill_cell_data)
    {
      TimerOutput::Scope scope(timer, "postprocessing");
      ghosted                    = u;
      const unsigned int n_cells = solid.triangulation->n_active_cells();
      if (fill_cell_data)
        {
          cell_J.reinit(n_cells);
          cell_inverted.reinit(n_cells);
          cell_energy_density.reinit(n_cells);
          cell_material.reinit(n_cells);
          cell_rank.reinit(n_cells);
          cell_singular_values.assign(dim, Vector<float>(n_cells));
        }
      FEValues<dim>               fe_values(*solid.mapping,
                              *solid.fe,
                              solid.quadrature,
                              update_gradients | update_JxW_values);
      FEValues<dim>               center_values(*solid.mapping,
                                  *solid.fe,
                                  solid.center_quadrature,
                                  update_gradients);
      FEValues<dim>               vertex_values(*solid.mapping,
                                  *solid.fe,
                                  solid.vertex_quadrature,
                                  update_gradients);
      std::vector<Tensor<2, dim>> grad_u_vertex(solid.vertex_quadrature.size());
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<Tensor<2, dim>>          grad_u(solid.quadrature.size());
      std::vector<Tensor<2, dim>>          grad_u_center(1);
      Material::MaterialPointResponse<dim> response;

      double       energy   = 0.;
      unsigned int inverted = 0, inverted_at_vertices = 0;
      double       min_J = std::numeric_limits<double>::max();
      const auto   rank  = Utilities::MPI::this_mpi_process(solid.communicator);
      for (const auto &cell : solid.dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(ghosted, grad_u);
          const Material::HyperelasticMaterial<dim> &law =
            solid.materials[solid.material_index(cell->material_id())];
          bool   cell_inverted_flag = false;
          double cell_energy = 0., cell_volume = 0.;
          for (unsigned int q = 0; q < solid.quadrature.size(); ++q)
            {
              Tensor<2, dim> F = grad_u[q];
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              const double J     = determinant(F);
              min_J              = std::min(min_J, J);
              cell_inverted_flag = cell_inverted_flag || !(J > 0);
              const bool   ok    = law.evaluate(F, response, false);
              const double psi   = (ok && response.has_energy) ?
                                     response.psi :
                                     std::numeric_limits<double>::quiet_NaN();
              cell_energy += psi * fe_values.JxW(q);
              cell_volume += fe_values.JxW(q);
            }
          energy += cell_energy;
          inverted += cell_inverted_flag ? 1 : 0;
          vertex_values.reinit(cell);
          vertex_values[displacement].get_function_gradients(ghosted,
                                                             grad_u_vertex);
          bool vertex_inverted = false;
          for (const auto &G : grad_u_vertex)
            {
              Tensor<2, dim> F = G;
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              // The mapping's Jacobian too: J of x(X(xi)) relative to the
              // reference cell's orientation is det(F) det(dX/dxi), and the
              // mesh's cells are checked to have det(dX/dxi) > 0.
              vertex_inverted = vertex_inverted || !(determinant(F) > 0);
            }
          inverted_at_vertices += vertex_inverted ? 1 : 0;
          if (!fill_cell_data)
            continue;
          center_values.reinit(cell);
          center_values[displacement].get_function_gradients(ghosted,
                                                             grad_u_center);
          Tensor<2, dim> F = grad_u_center[0];
          for (unsigned int i = 0; i < dim; ++i)
            F[i][i] += 1.;
          const auto svd   = Kinematics::compute_signed_svd(F);
          const auto index = cell->active_cell_index();
          cell_J[index]    = determinant(F);
          for (unsigned int i = 0; i < dim; ++i)
            cell_singular_values[i][index] = svd.sigma[i];
          cell_inverted[index]       = cell_inverted_flag ? 1 : 0;
          cell_energy_density[index] = cell_energy / cell_volume;
          cell_material[index]       = cell->material_id();
          cell_rank[index]           = rank;
        }
      StateSummary summary;
      summary.elastic_energy = Utilities::MPI::sum(energy, solid.communicator);
      summary.inverted_cells =
        Utilities::MPI::sum(inverted, solid.communicator);
      summary.inverted_at_vertices =
        Utilities::MPI::sum(inverted_at_vertices, solid.communicator);
      summary.n_cells = solid.triangulation->n_global_active_cells();
      summary.min_J   = Utilities::MPI::min(min_J, solid.communicator);
      latest_summary  = summary;
      return summary;
    }



    // An existing FOLDER, FOLDER.partial or FOLDER.old is only ever
    // replaced if it holds a statistics.csv, i.e. is an earlier run's
    // results: a typo in Output folder must not delete a folder of the
    // user's. All file system work is done by rank 0, which tells the
    // others whether it failed, so that every rank stops together.
    template <int dim>
    const std::vector<std::pair<double, std::string>> &
    ResultsWriter<dim>::written_fields() const
    {
      return pvd_records;
    }



    namespace
    {
      namespace fs = std::filesystem;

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
          last_step   = restart->last_field_step;
          last_time   = restart->last_field_time;
          pvd_records = restart->pvd_records;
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
                failure = append(
                  partial + "/statistics.csv",
                  "step,time,dt,newton_iterations,linear_iterations,elastic_"
                  "energy,kinetic_energy,external_work,damping_dissipation,"
                  "energy_balance_error,ida_order,inverted_cells,inverted_at_"
                  "vertices,min_J,wall_"
                  "seconds\n");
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
    ResultsWriter<dim>::write_statistics(const StepRecord   &record,
                                         const StateSummary &summary)
    {
      std::string failure;
      if (is_root(solid.communicator))
        {
          std::ostringstream row;
          row << std::setprecision(12) << record.step << ',' << record.time
              << ',' << record.dt << ',' << record.newton_iterations << ','
              << record.linear_iterations << ',' << summary.elastic_energy
              << ',' << record.kinetic_energy << ',' << record.external_work
              << ',' << record.damping_dissipation << ','
              << record.energy_balance_error << ',' << record.order << ','
              << summary.inverted_cells << ',' << summary.inverted_at_vertices
              << ',' << summary.min_J << ',' << std::setprecision(4)
              << record.wall_seconds << '\n';
          statistics_row_crc = crc64(row.str());
          failure            = append(partial + "/statistics.csv", row.str());
        }
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    bool
    ResultsWriter<dim>::fields_due(const unsigned int step,
                                   const double       t) const
    {
      if (parameters.time_interval > 0)
        return last_step == numbers::invalid_unsigned_int ||
               t >= last_time + parameters.time_interval * (1. - 1e-9);
      return step % parameters.interval == 0;
    }



    template <int dim>
    void
    ResultsWriter<dim>::write_fields(const unsigned int step,
                                     const double       t,
                                     const VectorType  &u,
                                     const VectorType  *v)
    {
      last_step = step;
      last_time = t;
      if (!parameters.write_vtu)
        return;
      TimerOutput::Scope scope(timer, "output");

      DataOut<dim> data_out;
      data_out.attach_dof_handler(solid.dof_handler);
      const std::vector<
        DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim, DataComponentInterpretation::component_is_part_of_vector);
      ghosted = u;
      data_out.add_data_vector(ghosted,
                               std::vector<std::string>(dim, "displacement"),
                               DataOut<dim>::type_dof_data,
                               interpretation);
      VectorType ghosted_velocity;
      if (v != nullptr)
        {
          solid.reinit_ghosted(ghosted_velocity);
          ghosted_velocity = *v;
          data_out.add_data_vector(ghosted_velocity,
                                   std::vector<std::string>(dim, "velocity"),
                                   DataOut<dim>::type_dof_data,
                                   interpretation);
        }
      data_out.add_data_vector(cell_J, "J");
      for (unsigned int i = 0; i < dim; ++i)
        data_out.add_data_vector(cell_singular_values[i],
                                 "sigma_" + std::to_string(i + 1));
      data_out.add_data_vector(cell_inverted, "inverted");
      data_out.add_data_vector(cell_energy_density, "energy_density");
      data_out.add_data_vector(cell_material, "material_id");
      data_out.add_data_vector(cell_rank, "mpi_rank");
      data_out.build_patches(*solid.mapping,
                             solid.parameters.finite_element.degree);

      // Every rank writes its piece, rank 0 the .pvtu record; each stream
      // is checked after it is closed (a full disk shows only then).
      const unsigned int n_ranks =
        Utilities::MPI::n_mpi_processes(solid.communicator);
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      auto padded = [](const unsigned int value, const unsigned int digits) {
        std::string text = std::to_string(value);
        return std::string(text.size() < digits ? digits - text.size() : 0,
                           '0') +
               text;
      };
      const unsigned int rank_digits = std::to_string(n_ranks - 1).size();
      const std::string  stem  = parameters.base_name + "_" + padded(step, 4);
      auto               piece = [&](const unsigned int r) {
        return stem + "." + padded(r, rank_digits) + ".vtu";
      };
      const std::string pvtu = stem + ".pvtu";
      std::string       failure;
      try
        {
          const std::string file = partial + "/" + piece(rank);
          std::ofstream     out(file);
          data_out.write_vtu(out);
          out.close();
          if (!out)
            failure = "cannot write '" + file + "' (disk full?).";
          if (failure.empty() && rank == 0)
            {
              std::vector<std::string> pieces;
              for (unsigned int r = 0; r < n_ranks; ++r)
                pieces.push_back(piece(r));
              const std::string record = partial + "/" + pvtu;
              std::ofstream     out(record);
              data_out.write_pvtu_record(out, pieces);
              out.close();
              if (!out)
                failure = "cannot write '" + record + "' (disk full?).";
            }
        }
      catch (const ExceptionBase &)
        {
          failure =
            "cannot write '" + partial + "/" + piece(rank) + "' (disk full?).";
        }
      // Any rank may have failed to write its piece.
      for (const auto &f :
           Utilities::MPI::all_gather(solid.communicator, failure))
        if (!f.empty())
          throw OutputError("Output/Output folder: " + f);
      pvd_records.emplace_back(t, pvtu);
      if (is_root(solid.communicator))
        {
          std::ostringstream pvd;
          DataOutBase::write_pvd_record(pvd, pvd_records);
          failure =
            write_atomically(partial + "/" + parameters.base_name + ".pvd",
                             pvd.str());
        }
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    void
    ResultsWriter<dim>::write_probes(const unsigned int step,
                                     const double       t,
                                     const VectorType  &u,
                                     const VectorType  *v)
    {
      if (parameters.probe_points.empty())
        return;
      const unsigned int n_probes = parameters.probe_points.size();
      // Per probe: u, v (dim each), then the signed singular values of F
      // there (the sign convention of Kinematics::compute_signed_svd) and
      // J: the trajectory of the point in sigma space (paper Figs. 1, 2).
      const unsigned int  width = 3 * dim + 1;
      std::vector<double> values(n_probes * width, 0.);
      ghosted = u;
      VectorType ghosted_velocity;
      if (v != nullptr)
        {
          solid.reinit_ghosted(ghosted_velocity);
          ghosted_velocity = *v;
        }
      std::vector<types::global_dof_index> dofs(solid.fe->n_dofs_per_cell());
      for (unsigned int p = 0; p < probe_cells.size(); ++p)
        {
          const auto &[cell, reference] = probe_cells[p];
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const unsigned int c =
                solid.fe->system_to_component_index(i).first;
              const double phi =
                solid.fe->shape_value_component(i, reference, c);
              const unsigned int k = probe_index[p];
              values[k * width + c] += phi * ghosted[dofs[i]];
              if (v != nullptr)
                values[k * width + dim + c] += phi * ghosted_velocity[dofs[i]];
            }
          const Quadrature<dim> at_probe(std::vector<Point<dim>>{reference});
          FEValues<dim>         probe_values(*solid.mapping,
                                     *solid.fe,
                                     at_probe,
                                     update_gradients);
          probe_values.reinit(cell);
          std::vector<Tensor<2, dim>> grad_u(1);
          probe_values[FEValuesExtractors::Vector(0)].get_function_gradients(
            ghosted, grad_u);
          Tensor<2, dim> F = grad_u[0];
          for (unsigned int i = 0; i < dim; ++i)
            F[i][i] += 1.;
          const auto         svd = Kinematics::compute_signed_svd(F);
          const unsigned int k   = probe_index[p];
          for (unsigned int i = 0; i < dim; ++i)
            values[k * width + 2 * dim + i] = svd.sigma[i];
          values[k * width + 3 * dim] = determinant(F);
        }
      Utilities::MPI::sum(values, solid.communicator, values);
      std::string failure;
      if (is_root(solid.communicator))
        {
          std::ostringstream rows;
          rows << std::setprecision(16);
          for (unsigned int k = 0; k < n_probes; ++k)
            {
              rows << step << ',' << t << ',' << k + 1;
              for (unsigned int j = 0; j < width; ++j)
                rows << ',' << values[k * width + j];
              rows << '\n';
            }
          failure = append(partial + "/probes.csv", rows.str());
        }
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



    template <int dim>
    void
    report_final_state(const Solid::ElasticSolid<dim> &solid,
                       const OutputParameters         &output,
                       const Assembly::Assembler<dim> &assembler,
                       const Assembly::AssemblyState  &state,
                       const StateSummary             &summary,
                       const std::vector<std::string> &extra_lines,
                       std::ostream                   &stream)
    {
      const auto        &parameters = solid.parameters;
      std::ostringstream out;
      out << std::scientific << std::setprecision(12);
      out << "final state: t = " << state.time << ", elastic energy = ";
      if (std::isfinite(summary.elastic_energy))
        out << summary.elastic_energy;
      else
        out << "n/a (Extension = ife has no energy below its threshold)";
      out << ", inverted cells = " << summary.inverted_cells
          << ", min J = " << std::setprecision(6) << summary.min_J << '\n';

      // Reaction forces: the internal minus the external force (plus
      // inertia and damping in dynamics), summed over the DoFs of each
      // Dirichlet subsection, per prescribed component.
      if (!parameters.boundary.dirichlet.empty())
        {
          VectorType forces;
          solid.reinit_vector(forces);
          Assembly::AssemblyRequest request;
          request.residual          = true;
          request.apply_constraints = false;
          Assembly::AssemblyOutput output;
          output.residual = &forces;
          if (!assembler.assemble(request, state, output))
            forces = std::numeric_limits<double>::quiet_NaN();
          std::vector<IndexSet> component_dofs;
          for (unsigned int c = 0; c < dim; ++c)
            {
              std::vector<bool> mask(dim, false);
              mask[c] = true;
              component_dofs.push_back(
                DoFTools::extract_dofs(solid.dof_handler, ComponentMask(mask)));
            }
          for (unsigned int k = 0; k < parameters.boundary.dirichlet.size();
               ++k)
            {
              const auto &d = parameters.boundary.dirichlet[k];
              const std::set<types::boundary_id> ids(d.boundary_ids.begin(),
                                                     d.boundary_ids.end());
              // An empty set of ids would mean every boundary to deal.II.
              IndexSet boundary_dofs(solid.dof_handler.n_dofs());
              if (!ids.empty())
                boundary_dofs =
                  DoFTools::extract_boundary_dofs(solid.dof_handler,
                                                  ComponentMask(),
                                                  ids);
              for (const auto &vertex : solid.dirichlet_vertex_dofs[k])
                boundary_dofs.add_index(vertex.first);
              out << "reaction force on " << d.section << ":";
              for (unsigned int c = 0; c < dim; ++c)
                if (d.components[c])
                  {
                    double sum = 0.;
                    for (const auto dof : boundary_dofs)
                      if (solid.locally_owned_dofs.is_element(dof) &&
                          component_dofs[c].is_element(dof))
                        sum += forces[dof];
                    out << ' ' << "xyz"[c] << ' ' << std::setprecision(10)
                        << Utilities::MPI::sum(sum, solid.communicator);
                  }
              out << '\n';
            }
        }
      for (const auto &line : extra_lines)
        out << line << '\n';

      if (!output.reference_displacement.empty())
        {
          const auto exact =
            Solid::make_vector_function<dim>(output.reference_displacement,
                                             "Output/Reference displacement");
          exact->set_time(state.time);
          VectorType error;
          solid.reinit_vector(error);
          solid.interpolate(*exact, error);
          error -= *state.displacement;
          if (!std::isfinite(error.linfty_norm()))
            throw InputError("Output/Reference displacement: not finite at "
                             "some node at t = " +
                             std::to_string(state.time) +
                             " (a division by zero, a root of a negative "
                             "number, an overflow?).");
          out << "largest nodal error against Output/Reference displacement: "
              << std::setprecision(1) << error.linfty_norm() << '\n';
        }
      if (is_root(solid.communicator))
        {
          stream << out.str() << std::flush;
          if ((summary.inverted_cells > 0 ||
               summary.inverted_at_vertices > 0) &&
              !output.require_no_inverted)
            std::cerr << "invertible-elasticity: warning: "
                      << inverted_verdict(summary)
                      << " at the end of the run: the body did not recover "
                         "(Output/Require no inverted elements = true makes "
                         "this an error)."
                      << std::endl;
        }
    }



    std::string
    inverted_verdict(const StateSummary &summary)
    {
      return std::to_string(summary.inverted_cells) + " of " +
             std::to_string(summary.n_cells) +
             " cells are inverted at their quadrature points and " +
             std::to_string(summary.inverted_at_vertices) + " at a vertex";
    }



    template class ResultsWriter<2>;
    template class ResultsWriter<3>;
    template void
    report_final_state<2>(const Solid::ElasticSolid<2> &,
                          const OutputParameters &,
                          const Assembly::Assembler<2> &,
                          const Assembly::AssemblyState &,
                          const StateSummary &,
                          const std::vector<std::string> &,
                          std::ostream &);
    template void
    report_final_state<3>(const Solid::ElasticSolid<3> &,
                          const OutputParameters &,
                          const Assembly::Assembler<3> &,
                          const Assembly::AssemblyState &,
                          const StateSummary &,
                          const std::vector<std::string> &,
                          std::ostream &);
  } // namespace Output
} // namespace InvertibleElasticity
