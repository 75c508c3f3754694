#ifndef invertible_elasticity_simulation_simulation_h
#define invertible_elasticity_simulation_simulation_h

#include <invertible_elasticity/simulation/parameters.h>

#include <deal.II/base/mpi.h>

namespace InvertibleElasticity
{
  namespace Simulation
  {
    using namespace dealii;

    /**
     * Build the parts of a simulation from checked @p parameters and run
     * it: the elastic solid, the assembler with its terms (elastic,
     * external load; inertia and damping for the dynamic schemes; the
     * rigid-body penalty of a static free body), the tangent solver, the
     * results writer, and the stepper of `Time integration/Scheme`.
     * Collective over @p communicator. Throws InputError for input the mesh
     * contradicts (before anything is written), SolverFailure when a step
     * fails for good, OutputError when a result cannot be written. With
     * @p restart_folder, continue from the checkpoint there (written by a
     * run of the same parameter file on as many ranks).
     */
    void
    run_simulation(const Parameters  &parameters,
                   ParameterHandler  &prm,
                   const MPI_Comm     communicator,
                   const std::string &restart_folder = "");
  } // namespace Simulation
} // namespace InvertibleElasticity

#endif
