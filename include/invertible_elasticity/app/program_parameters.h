#ifndef invertible_elasticity_app_program_parameters_h
#define invertible_elasticity_app_program_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace InvertibleElasticity
{
  namespace App
  {
    using namespace dealii;

    /// Declare every entry the program reads: the simulation's
    /// (Simulation::Parameters, from Dimension to Output) and `subsection
    /// Primary contour` (ContourParameters).
    void
    declare_program_parameters(ParameterHandler &prm);

    /**
     * Declare every entry in the fresh @p prm (declare_program_parameters)
     * and read @p filename into it. A missing file, an unknown entry or a
     * value that does not match its pattern throws InputError with a
     * one-line message naming the file, the line and the entry.
     */
    void
    read_parameter_file(ParameterHandler &prm, const std::string &filename);
    /**
     * `invertible-elasticity --mesh-info FILE.prm`: build the mesh of
     * `subsection Geometry` and print its cells, vertices, boundary and
     * material ids, bounding box and cell measures. Returns the exit status.
     */
    int
    run_mesh_info(const std::string &parameter_file, std::ostream &out);

    /**
     * `invertible-elasticity FILE.prm`: read and check every entry, build
     * the distributed mesh and the finite-element system, and run the
     * simulation (Simulation::run_simulation). Bad input throws InputError
     * before anything is written; a step that does not converge throws
     * SolverFailure, a result that cannot be written OutputError.
     * Collective over MPI_COMM_WORLD.
     */
    int
    run_simulation(const std::string &parameter_file,
                   const std::string &restart_folder = "");
  } // namespace App
} // namespace InvertibleElasticity

#endif
