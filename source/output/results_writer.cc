// The files of a run: statistics.csv, VTU/PVTU/PVD, probes.csv (what
// goes into them is computed by the Postprocessor; the folder's life cycle
// is results_folder.cc).
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/output/results_writer.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "results_files.h"

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace internal;

    namespace
    {
      /// The contact fields from a vector holding the gap in component 0
      /// and the pressure in component 1 (ContactModel::output_fields()):
      /// contact_gap, contact_pressure, and contact_active (1 where the
      /// pressure is positive, at a node within d_hat of an obstacle); or
      /// self-contact's distance, pressure and active flag.
      template <int dim>
      class ContactFields : public DataPostprocessor<dim>
      {
      public:
        /// The three names (the obstacles': contact_gap, contact_pressure,
        /// contact_active; self-contact's: self_contact_distance, ...).
        explicit ContactFields(const std::array<std::string, 3> &names)
          : names(names)
        {}

        void
        evaluate_vector_field(
          const DataPostprocessorInputs::Vector<dim> &inputs,
          std::vector<Vector<double>>                &computed) const override
        {
          for (unsigned int q = 0; q < computed.size(); ++q)
            {
              computed[q](0) = inputs.solution_values[q](0);
              computed[q](1) = inputs.solution_values[q](1);
              computed[q](2) = inputs.solution_values[q](1) > 0. ? 1. : 0.;
            }
        }

        std::vector<std::string>
        get_names() const override
        {
          return {names[0], names[1], names[2]};
        }

        std::vector<DataComponentInterpretation::DataComponentInterpretation>
        get_data_component_interpretation() const override
        {
          return std::vector<
            DataComponentInterpretation::DataComponentInterpretation>(
            3, DataComponentInterpretation::component_is_scalar);
        }

        UpdateFlags
        get_needed_update_flags() const override
        {
          return update_values;
        }

      private:
        const std::array<std::string, 3> names;
      };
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
      , statistics_header(
          statistics_columns<dim>(StepRecord(), Postprocessing::StateSummary())
            .header())
    {
      solid.reinit_ghosted(ghosted);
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
    void
    ResultsWriter<dim>::save(Checkpoint &checkpoint) const
    {
      checkpoint.statistics_row = statistics_row_crc;
      CheckpointRecord &record  = checkpoint.record("output");
      record.set_numbers("fields",
                         {static_cast<double>(last_step),
                          static_cast<double>(last_time)});
      for (const auto &[t, file] : pvd_records)
        {
          std::ostringstream line;
          line << std::setprecision(17) << t << ' ' << file;
          record.add("field", line.str());
        }
    }



    template <int dim>
    void
    ResultsWriter<dim>::restore(const Checkpoint &checkpoint)
    {
      const CheckpointRecord record = checkpoint.record("output");
      record.expect_only({"fields", "field"});
      const std::vector<double> fields = record.numbers("fields", 2);
      if (fields[0] < 0. || fields[0] > numbers::invalid_unsigned_int ||
          fields[0] != std::floor(fields[0]))
        record.fail("fields", "is not a step and a time");
      last_step = static_cast<unsigned int>(fields[0]);
      last_time = fields[1];
      pvd_records.clear();
      // The file name is the rest of the line (it may hold spaces).
      for (const std::string &line : record.all("field"))
        {
          const auto space = line.find(' ');
          double     t     = 0.;
          if (space == std::string::npos || space + 1 == line.size() ||
              !CheckpointRecord::parse_number(line.substr(0, space), t))
            record.fail("field", "'" + line.substr(0, 40) + "' is damaged");
          pvd_records.emplace_back(t, line.substr(space + 1));
        }
    }



    template <int dim>
    Columns
    statistics_columns(const StepRecord                   &record,
                       const Postprocessing::StateSummary &summary)
    {
      Columns row;
      row.add("step", record.step);
      row.add("time", record.time);
      row.add("dt", record.dt);
      row.add("newton_iterations", record.newton_iterations);
      row.add("linear_iterations", record.linear_iterations);
      row.add("elastic_energy", summary.elastic_energy);
      row.add("kinetic_energy", record.kinetic_energy);
      row.add("external_work", record.external_work);
      row.add("damping_dissipation", record.damping_dissipation);
      row.add("energy_balance_error", record.energy_balance_error);
      row.add("ida_order", record.order);
      row.add("inverted_cells", summary.inverted_cells);
      row.add("inverted_at_vertices", summary.inverted_at_vertices);
      row.add("min_J", summary.min_J);
      row.add("wall_seconds", record.wall_seconds, 4);
      // Contact's columns, as the contact part computed them, then the
      // energy account's friction dissipation.
      if (summary.has_contact)
        {
          row.append(summary.contact_columns);
          row.add("friction_dissipation", record.friction_dissipation);
        }
      return row;
    }



    template <int dim>
    void
    ResultsWriter<dim>::write_statistics(
      const StepRecord                   &record,
      const Postprocessing::StateSummary &summary)
    {
      std::string failure;
      if (is_root(solid.communicator))
        {
          const Columns columns = statistics_columns<dim>(record, summary);
          // The row under the header the folder was made with (a state
          // summary with other contact columns would shift every value).
          if (columns.header() != statistics_header)
            failure = "internal error: the statistics row's columns (" +
                      columns.header() + ") are not those of statistics.csv (" +
                      statistics_header + ").";
          else
            {
              const std::string row = columns.row() + '\n';
              statistics_row_crc    = crc64(row);
              failure               = append(partial + "/statistics.csv", row);
            }
        }
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    void
    ResultsWriter<dim>::set_contact(const Contact::ContactModel<dim> &term)
    {
      contact = &term;
      Postprocessing::StateSummary schema;
      schema.has_contact     = true;
      schema.contact_columns = term.columns(term.empty_summary());
      statistics_header =
        statistics_columns<dim>(StepRecord(), schema).header();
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
    ResultsWriter<dim>::write_fields(const unsigned int                step,
                                     const double                      t,
                                     const VectorType                 &u,
                                     const VectorType                 *v,
                                     const Postprocessing::CellFields &cells)
    {
      last_step = step;
      last_time = t;
      if (!parameters.write_vtu)
        return;
      TimerOutput::Scope scope(timer, "output");

      DataOut<dim> data_out;
      data_out.attach_dof_handler(solid.discretization().dof_handler);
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
      // The contact fields (ContactModel::output_fields()): the gap and
      // the pressure are components 0 and 1 of a vector of the solid's
      // layout, the active flag the pressure's sign.
      VectorType contact_scalars, friction_traction, self_scalars;
      std::unique_ptr<DataPostprocessor<dim>> contact_fields, self_fields;
      if (contact != nullptr)
        {
          VectorType scalars, friction, self;
          contact->output_fields(u, t, scalars, friction, self);
          solid.reinit_ghosted(contact_scalars);
          solid.reinit_ghosted(friction_traction);
          contact_scalars   = scalars;
          friction_traction = friction;
          contact_fields =
            std::make_unique<ContactFields<dim>>(std::array<std::string, 3>{
              {"contact_gap", "contact_pressure", "contact_active"}});
          data_out.add_data_vector(contact_scalars, *contact_fields);
          // Self-contact's: the smallest distance of the surface's pairs
          // at a node, the barrier's pressure, where it acts.
          if (contact->self_contact() != nullptr)
            {
              solid.reinit_ghosted(self_scalars);
              self_scalars = self;
              self_fields  = std::make_unique<ContactFields<dim>>(
                std::array<std::string, 3>{{"self_contact_distance",
                                             "self_contact_pressure",
                                             "self_contact_active"}});
              data_out.add_data_vector(self_scalars, *self_fields);
            }
          data_out.add_data_vector(
            friction_traction,
            std::vector<std::string>(dim, "friction_traction"),
            DataOut<dim>::type_dof_data,
            interpretation);
        }
      data_out.add_data_vector(cells.J, "J");
      for (unsigned int i = 0; i < dim; ++i)
        data_out.add_data_vector(cells.singular_values[i],
                                 "sigma_" + std::to_string(i + 1));
      data_out.add_data_vector(cells.inverted, "inverted");
      data_out.add_data_vector(cells.energy_density, "energy_density");
      data_out.add_data_vector(cells.material_id, "material_id");
      data_out.add_data_vector(cells.rank, "mpi_rank");
      data_out.build_patches(*solid.discretization().mapping,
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
          if (failure.empty() && contact != nullptr)
            failure = write_obstacles(stem, t);
        }
      check_on_all_ranks(solid.communicator, failure);
    }



    template <int dim>
    std::string
    ResultsWriter<dim>::write_obstacles(const std::string &stem,
                                        const double       t) const
    {
      // ASCII VTU of triangles (3D) or segments (2D), one file for all
      // obstacles.
      const auto         surfaces = contact->surfaces(t);
      std::ostringstream points, connectivity, offsets, types, ids;
      points << std::setprecision(12);
      unsigned int n_points = 0, n_cells = 0;
      for (unsigned int k = 0; k < surfaces.size(); ++k)
        {
          for (const auto &p : surfaces[k].points)
            {
              for (unsigned int i = 0; i < 3; ++i)
                points << (i < dim ? p[i] : 0.) << ' ';
              points << '\n';
            }
          for (const auto &cell : surfaces[k].cells)
            {
              for (const unsigned int v : cell)
                connectivity << n_points + v << ' ';
              ++n_cells;
              offsets << dim * n_cells << ' ';
              types << (dim == 3 ? 5 : 3) << ' ';
              ids << k + 1 << ' ';
            }
          n_points += surfaces[k].points.size();
        }
      std::ostringstream vtu;
      vtu << "<?xml version=\"1.0\"?>\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
             "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
          << "<Piece NumberOfPoints=\"" << n_points << "\" NumberOfCells=\""
          << n_cells << "\">\n"
          << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
             "format=\"ascii\">\n"
          << points.str() << "</DataArray></Points>\n<Cells>\n"
          << "<DataArray type=\"Int64\" Name=\"connectivity\" "
             "format=\"ascii\">\n"
          << connectivity.str() << "\n</DataArray>\n"
          << "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n"
          << offsets.str() << "\n</DataArray>\n"
          << "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n"
          << types.str() << "\n</DataArray>\n</Cells>\n"
          << "<CellData Scalars=\"obstacle\"><DataArray type=\"Int32\" "
             "Name=\"obstacle\" format=\"ascii\">\n"
          << ids.str() << "\n</DataArray></CellData>\n"
          << "</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
      const std::string file = stem + "_obstacles.vtu";
      std::string failure = write_atomically(partial + "/" + file, vtu.str());
      if (!failure.empty())
        return failure;
      // The series: one obstacles file per field output.
      std::vector<std::pair<double, std::string>> records;
      for (const auto &[time, pvtu] : pvd_records)
        records.emplace_back(time,
                             pvtu.substr(0, pvtu.size() - 5) +
                               "_obstacles.vtu");
      std::ostringstream pvd;
      DataOutBase::write_pvd_record(pvd, records);
      return write_atomically(partial + "/" + parameters.base_name +
                                "_obstacles.pvd",
                              pvd.str());
    }



    template <int dim>
    void
    ResultsWriter<dim>::write_probes(const unsigned int         step,
                                     const double               t,
                                     const std::vector<double> &values)
    {
      if (parameters.probe_points.empty())
        return;
      const unsigned int n_probes = parameters.probe_points.size();
      const unsigned int width    = 3 * dim + 1;
      AssertDimension(values.size(), n_probes * width);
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



    template Columns
    statistics_columns<2>(const StepRecord &,
                          const Postprocessing::StateSummary &);
    template Columns
    statistics_columns<3>(const StepRecord &,
                          const Postprocessing::StateSummary &);
    template class ResultsWriter<2>;
    template class ResultsWriter<3>;
  } // namespace Output
} // namespace InvertibleElasticity
