#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/parameter_file.h>
#include <invertible_elasticity/material/material_parameters.h>
#include <invertible_elasticity/mesh/mesh_parameters.h>
#include <invertible_elasticity/simulation/simulation.h>
#include <invertible_elasticity/solver/simulation_parameters.h>

#include <deal.II/grid/tria.h>

#include <fstream>
#include <sstream>

namespace InvertibleElasticity
{
  namespace App
  {
    void
    declare_program_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Dimension",
                        "3",
                        Patterns::Integer(2, 3),
                        "Spatial dimension of the problem: 2 or 3.");
      prm.enter_subsection("Geometry");
      Mesh::MeshParameters::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Material");
      Material::MaterialParameters::declare_parameters(prm);
      prm.leave_subsection();

      Solver::SimulationParameters::declare_parameters(prm);

      prm.enter_subsection("Primary contour");
      prm.declare_entry("Minimum stretch",
                        "-1.5",
                        Patterns::Double(),
                        "Lower end of the plotted range of each principal "
                        "stretch (dimensionless).");
      prm.declare_entry("Maximum stretch",
                        "2.5",
                        Patterns::Double(),
                        "Upper end of the plotted range of each principal "
                        "stretch (dimensionless).");
      prm.declare_entry("Resolution",
                        "161",
                        Patterns::Integer(3, 4001),
                        "Number of grid points along each axis.");
      prm.declare_entry("Slice stretch",
                        "1.5",
                        Patterns::Double(),
                        "3D only: the value of sigma_1 on the plotted slice "
                        "(the paper's constraint planes, Fig. 3).");
      prm.declare_entry("Output folder",
                        "primary_contour",
                        Patterns::FileName(Patterns::FileName::output),
                        "Folder for grid.csv, contour.csv and "
                        "primary_contour.png; created if missing.");
      prm.declare_entry("Plot",
                        "true",
                        Patterns::Bool(),
                        "Whether to draw primary_contour.png with "
                        "scripts/plot_primary_contour.py (python3 with "
                        "matplotlib).");
      prm.leave_subsection();
    }



    void
    read_parameter_file(ParameterHandler &prm, const std::string &filename)
    {
      declare_program_parameters(prm);
      const ParameterFileIndex index = check_parameter_file(filename);
      std::ifstream            file(filename);
      if (!file)
        throw InputError("cannot open the parameter file '" + filename + "'.");
      try
        {
          prm.parse_input(file, filename);
        }
      catch (const ExceptionBase &e)
        {
          throw InputError(index.rewrite(single_line_message(e)));
        }
    }
  } // namespace App
} // namespace InvertibleElasticity

namespace InvertibleElasticity
{
  namespace App
  {
    namespace
    {
      template <int dim>
      int
      mesh_info(const ParameterHandler &prm, std::ostream &out)
      {
        Mesh::MeshParameters parameters;
        parameters.parse_parameters(prm, dim);
        Triangulation<dim> mesh;
        Mesh::create_mesh(parameters, mesh);
        Mesh::print_mesh_info(mesh, out);
        return 0;
      }
    } // namespace



    int
    run_mesh_info(const std::string &parameter_file, std::ostream &out)
    {
      ParameterHandler prm;
      read_parameter_file(prm, parameter_file);
      const int dim = prm.get_integer("Dimension");
      prm.enter_subsection("Geometry");
      const int status =
        (dim == 2 ? mesh_info<2>(prm, out) : mesh_info<3>(prm, out));
      prm.leave_subsection();
      return status;
    }



    int
    run_simulation(const std::string &parameter_file,
                   const std::string &restart_folder)
    {
      ParameterHandler prm;
      read_parameter_file(prm, parameter_file);
      Solver::SimulationParameters parameters;
      parameters.parse_parameters(prm);
      Simulation::run_simulation(parameters,
                                 prm,
                                 MPI_COMM_WORLD,
                                 restart_folder);
      return 0;
    }
  } // namespace App
} // namespace InvertibleElasticity
