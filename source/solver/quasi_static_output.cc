// Postprocessing and output of QuasiStaticSimulation: the per-cell fields
// (J, singular values, inverted flag, energy density, material id, rank),
// VTU/PVTU files with a PVD series, statistics.csv, the final report, and
// the folder discipline that keeps a failed run from overwriting results.
#include <invertible_elasticity/base/input_error.h>
#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/solver/quasi_static_simulation.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/data_out.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Solver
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
          if (!out)
            return "cannot write '" + temporary + "'.";
        }
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        return error ? "cannot rename '" + temporary + "': " + error.message() :
                       std::string();
      }
    } // namespace



    template <int dim>
    typename QuasiStaticSimulation<dim>::StateSummary
    QuasiStaticSimulation<dim>::summarize(const VectorType &u,
                                          const bool        fill_cell_data)
    {
      TimerOutput::Scope scope(timer, "postprocessing");
      ghosted                    = u;
      const unsigned int n_cells = triangulation->n_active_cells();
      if (fill_cell_data)
        {
          cell_J.reinit(n_cells);
          cell_inverted.reinit(n_cells);
          cell_energy_density.reinit(n_cells);
          cell_material.reinit(n_cells);
          cell_rank.reinit(n_cells);
          cell_singular_values.assign(dim, Vector<float>(n_cells));
        }
      FEValues<dim>                        fe_values(*mapping,
                              *fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      FEValues<dim>                        center_values(*mapping,
                                  *fe,
                                  center_quadrature,
                                  update_gradients);
      const FEValuesExtractors::Vector     displacement(0);
      std::vector<Tensor<2, dim>>          grad_u(quadrature.size());
      std::vector<Tensor<2, dim>>          grad_u_center(1);
      Material::MaterialPointResponse<dim> response;

      double       energy   = 0.;
      unsigned int inverted = 0;
      double       min_J    = std::numeric_limits<double>::max();
      const auto   rank     = Utilities::MPI::this_mpi_process(communicator);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(ghosted, grad_u);
          const auto material = material_of_id.find(cell->material_id());
          const Material::HyperelasticMaterial<dim> &law =
            materials[material == material_of_id.end() ? 0 : material->second];
          bool   cell_inverted_flag = false;
          double cell_energy = 0., cell_volume = 0.;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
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
      summary.elastic_energy = Utilities::MPI::sum(energy, communicator);
      summary.inverted_cells = Utilities::MPI::sum(inverted, communicator);
      summary.min_J          = Utilities::MPI::min(min_J, communicator);
      return summary;
    }



    // An existing FOLDER, FOLDER.partial or FOLDER.old is only ever
    // replaced if it holds a statistics.csv, i.e. is an earlier run's
    // results: a typo in Output folder must not delete a folder of the
    // user's. All file system work is done by rank 0, which tells the
    // others whether it failed, so that every rank stops together.
    template <int dim>
    void
    QuasiStaticSimulation<dim>::prepare_output_folder()
    {
      namespace fs             = std::filesystem;
      const std::string folder = parameters.output.folder;
      partial_folder           = folder + ".partial";
      std::string failure;
      if (is_root(communicator))
        {
          std::error_code error;
          for (const std::string &path :
               {folder, partial_folder, folder + ".old"})
            if (failure.empty() && fs::exists(path, error) &&
                !(fs::is_directory(path, error) &&
                  fs::exists(path + "/statistics.csv", error)))
              failure = "Output/Output folder: '" + path +
                        "' exists and is not a results folder of this "
                        "program (it has no statistics.csv); remove it or "
                        "choose another Output folder.";
          if (failure.empty())
            {
              fs::remove_all(partial_folder, error);
              fs::create_directories(partial_folder, error);
              std::ofstream statistics(partial_folder + "/statistics.csv");
              statistics << "step,time,dt,newton_iterations,linear_"
                            "iterations,elastic_energy,kinetic_energy,"
                            "inverted_cells,min_J,wall_seconds\n";
              if (!statistics)
                failure = "Output/Output folder: cannot create '" +
                          partial_folder + "'.";
            }
        }
      failure = Utilities::MPI::broadcast(communicator, failure, 0);
      if (!failure.empty())
        throw InputError(failure);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::write_statistics(const StepRecord   &record,
                                                 const StateSummary &summary)
    {
      if (!is_root(communicator))
        return;
      std::ofstream out(partial_folder + "/statistics.csv", std::ios::app);
      out << std::setprecision(12) << record.step << ',' << record.time << ','
          << record.dt << ',' << record.newton_iterations << ','
          << record.linear_iterations << ',' << summary.elastic_energy << ','
          << 0. << ',' << summary.inverted_cells << ',' << summary.min_J << ','
          << std::setprecision(4) << record.wall_seconds << '\n';
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::write_output(const unsigned int step,
                                             const double       t)
    {
      last_written_step = step;
      if (!parameters.output.write_vtu)
        return;
      TimerOutput::Scope scope(timer, "output");
      ghosted = solution;

      DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      const std::vector<std::string> names(dim, "displacement");
      const std::vector<
        DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(ghosted,
                               names,
                               DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(cell_J, "J");
      for (unsigned int i = 0; i < dim; ++i)
        data_out.add_data_vector(cell_singular_values[i],
                                 "sigma_" + std::to_string(i + 1));
      data_out.add_data_vector(cell_inverted, "inverted");
      data_out.add_data_vector(cell_energy_density, "energy_density");
      data_out.add_data_vector(cell_material, "material_id");
      data_out.add_data_vector(cell_rank, "mpi_rank");
      data_out.build_patches(*mapping, parameters.finite_element.degree);

      const std::string pvtu =
        data_out.write_vtu_with_pvtu_record(partial_folder + "/",
                                            parameters.output.base_name,
                                            step,
                                            communicator,
                                            4);
      pvd_records.emplace_back(t, pvtu);
      std::string failure;
      if (is_root(communicator))
        {
          std::ostringstream pvd;
          DataOutBase::write_pvd_record(pvd, pvd_records);
          failure = write_atomically(partial_folder + "/" +
                                       parameters.output.base_name + ".pvd",
                                     pvd.str());
        }
      failure = Utilities::MPI::broadcast(communicator, failure, 0);
      if (!failure.empty())
        throw InputError("Output/Output folder: " + failure);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::report_final_state(const StateSummary &summary)
    {
      std::ostringstream out;
      out << std::scientific << std::setprecision(12);
      out << "final state: t = " << time
          << ", elastic energy = " << summary.elastic_energy
          << ", inverted cells = " << summary.inverted_cells
          << ", min J = " << std::setprecision(6) << summary.min_J << '\n';

      // Reaction forces: the internal minus the external force, summed over
      // the DoFs of each Dirichlet subsection, per prescribed component.
      if (!parameters.boundary.dirichlet.empty())
        {
          VectorType forces;
          reinit_vector(forces);
          assemble(solution, nullptr, &forces, false, false);
          std::vector<IndexSet> component_dofs;
          for (unsigned int c = 0; c < dim; ++c)
            {
              std::vector<bool> mask(dim, false);
              mask[c] = true;
              component_dofs.push_back(
                DoFTools::extract_dofs(dof_handler, ComponentMask(mask)));
            }
          for (unsigned int k = 0; k < parameters.boundary.dirichlet.size();
               ++k)
            {
              const auto &d = parameters.boundary.dirichlet[k];
              const std::set<types::boundary_id> ids(d.boundary_ids.begin(),
                                                     d.boundary_ids.end());
              const IndexSet                     boundary_dofs =
                DoFTools::extract_boundary_dofs(dof_handler,
                                                ComponentMask(),
                                                ids);
              out << "reaction force on Dirichlet " << k + 1 << ":";
              for (unsigned int c = 0; c < dim; ++c)
                if (d.components[c])
                  {
                    double sum = 0.;
                    for (const auto dof : boundary_dofs)
                      if (locally_owned_dofs.is_element(dof) &&
                          component_dofs[c].is_element(dof))
                        sum += forces[dof];
                    out << ' ' << "xyz"[c] << ' ' << std::setprecision(10)
                        << Utilities::MPI::sum(sum, communicator);
                  }
              out << '\n';
            }
        }

      if (adaptive_projection)
        out << "Newton iterations with the projected tangent: "
            << n_projected_tangents << '\n';
      if (parameters.linear.type != "direct")
        out << "AMG hierarchies built: "
            << tangent_solver.n_preconditioner_builds() << '\n';

      if (!parameters.output.reference_displacement.empty())
        {
          const auto exact =
            make_vector_function<dim>(parameters.output.reference_displacement,
                                      "Output/Reference displacement");
          exact->set_time(time);
          VectorType error;
          reinit_vector(error);
          interpolate(*exact, error);
          error -= solution;
          out << "largest nodal error against Output/Reference displacement: "
              << std::setprecision(1) << error.linfty_norm() << '\n';
        }
      pcout << out.str() << std::flush;
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::publish_output_folder()
    {
      std::string failure;
      if (is_root(communicator))
        {
          namespace fs            = std::filesystem;
          const std::string final = parameters.output.folder;
          const std::string old   = final + ".old";
          std::error_code   error;
          fs::remove_all(old, error);
          if (fs::exists(final, error))
            fs::rename(final, old, error);
          if (!error)
            fs::rename(partial_folder, final, error);
          if (error)
            failure = "Output/Output folder: cannot rename '" + partial_folder +
                      "' to '" + final + "': " + error.message() + ".";
          else
            fs::remove_all(old, error);
        }
      failure = Utilities::MPI::broadcast(communicator, failure, 0);
      if (!failure.empty())
        throw InputError(failure);
      pcout << "results: " << parameters.output.folder << "/statistics.csv";
      if (parameters.output.write_vtu)
        pcout << ", " << parameters.output.folder << "/"
              << parameters.output.base_name << ".pvd (open in ParaView)";
      pcout << std::endl;
    }



    // The members defined in this file; the class itself is instantiated
    // in quasi_static_simulation.cc.
#define INSTANTIATE(dim)                                                     \
  template QuasiStaticSimulation<dim>::StateSummary                          \
  QuasiStaticSimulation<dim>::summarize(const VectorType &, const bool);     \
  template void QuasiStaticSimulation<dim>::prepare_output_folder();         \
  template void QuasiStaticSimulation<dim>::write_statistics(                \
    const StepRecord &, const StateSummary &);                               \
  template void QuasiStaticSimulation<dim>::write_output(const unsigned int, \
                                                         const double);      \
  template void QuasiStaticSimulation<dim>::report_final_state(              \
    const StateSummary &);                                                   \
  template void QuasiStaticSimulation<dim>::publish_output_folder();

    INSTANTIATE(2)
    INSTANTIATE(3)
#undef INSTANTIATE
  } // namespace Solver
} // namespace InvertibleElasticity
