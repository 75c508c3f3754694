#ifndef invertible_elasticity_output_output_parameters_h
#define invertible_elasticity_output_output_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Output
  {
    using namespace dealii;

    /// `subsection Output`.
    struct OutputParameters
    {
      std::string  folder    = "results";
      std::string  base_name = "solution";
      unsigned int interval  = 1;
      /// Write a checkpoint every this many steps (IDA: outputs); 0: never.
      unsigned int checkpoint_interval = 0;
      /// Write the fields every this much time instead (0: by steps).
      double time_interval = 0.;
      /// Points (reference coordinates, dim numbers each) whose
      /// displacement and velocity go to probes.csv every step.
      std::vector<std::vector<double>> probe_points;
      bool                             write_vtu = true;
      /// Optional exact displacement (dim expressions of x, y, (z,) t):
      /// the largest nodal error against it is printed at the end.
      std::string reference_displacement;
      bool        timer_summary = true;
      /// Output/Require no inverted elements: a run that ends with a cell
      /// inverted at a quadrature point or a vertex exits with status 6 and
      /// leaves its results in FOLDER.partial (not published).
      bool require_no_inverted = false;
      /// Output/Stability check: the final report says whether the final
      /// state is a strict local minimum of the discrete elastic energy.
      bool stability_check = false;

      /// Declare the entries of `subsection Output`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them (@p dim: the problem's dimension, for the
      /// probe points); throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);

      /// The entries a restart may change: all but Probe points and Base
      /// name (the probe rows and field files of the runs before and after
      /// the restart are one series).
      static std::vector<std::string>
      free_on_restart();
    };
  } // namespace Output
} // namespace InvertibleElasticity

#endif
