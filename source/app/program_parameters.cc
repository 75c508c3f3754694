#include <invertible_elasticity/app/primary_contour.h>
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/parameter_file.h>
#include <invertible_elasticity/mesh/mesh_parameters.h>
#include <invertible_elasticity/simulation/simulation.h>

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
      Simulation::Parameters::declare_parameters(prm);
      ContourParameters::declare_parameters(prm);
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
      mesh_info(ParameterHandler &prm, std::ostream &out)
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
      return (dim == 2 ? mesh_info<2>(prm, out) : mesh_info<3>(prm, out));
    }



    int
    run_simulation(const std::string &parameter_file,
                   const std::string &restart_folder)
    {
      ParameterHandler prm;
      read_parameter_file(prm, parameter_file);
      Simulation::Parameters parameters;
      parameters.parse_parameters(prm, ContourParameters::free_on_restart());
      Simulation::run_simulation(parameters,
                                 prm,
                                 MPI_COMM_WORLD,
                                 restart_folder);
      return 0;
    }
  } // namespace App
} // namespace InvertibleElasticity
