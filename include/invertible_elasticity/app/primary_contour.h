#ifndef invertible_elasticity_app_primary_contour_h
#define invertible_elasticity_app_primary_contour_h

#include <deal.II/base/parameter_handler.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace App
  {
    using namespace dealii;

    /// `subsection Primary contour`: the grid of principal stretches, the
    /// output folder and whether to plot.
    struct ContourParameters
    {
      double       minimum_stretch = -1.5;
      double       maximum_stretch = 2.5;
      unsigned int resolution      = 161;
      double       slice_stretch   = 1.5;
      std::string  folder          = "primary_contour";
      bool         plot            = true;

      /// Declare the entries of `subsection Primary contour`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);
      /// The entries a simulation's restart may change: all of them (the
      /// contour tool does not take part in a simulation).
      static std::vector<std::string>
      free_on_restart();
    };

    /**
     * `invertible-elasticity --primary-contour FILE.prm` (paper §3.2): on a
     * grid of principal stretches (the (sigma_1, sigma_2) plane in 2D, the
     * slice sigma_1 = const in 3D) evaluate g = grad Psi and the
     * eigenvector v of the Hessian with the largest |eigenvalue|, and trace
     * the primary contour v.g = 0 (marching squares). Writes grid.csv,
     * contour.csv and, with `set Plot = true`, primary_contour.png (through
     * scripts/plot_primary_contour.py and matplotlib) into the output folder,
     * and a summary to @p out. Off the sign convention's valid region the
     * energy is evaluated by symmetry (permutation and pair sign flips).
     * Returns the exit status.
     */
    int
    run_primary_contour(const std::string &parameter_file, std::ostream &out);

    /// Run the program arguments[0] (an absolute path) with the arguments
    /// that follow, as an argument vector (no shell sees them), and wait
    /// for it; an empty string if it exited with status 0, else what
    /// happened ("exit status 1", "killed by signal 9", "cannot start it").
    std::string
    run_program(const std::vector<std::string> &arguments);
  } // namespace App
} // namespace InvertibleElasticity

#endif
