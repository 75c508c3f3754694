#ifndef invertible_elasticity_app_material_point_driver_h
#define invertible_elasticity_app_material_point_driver_h

#include <iosfwd>
#include <string>

namespace InvertibleElasticity
{
  namespace App
  {
    /**
     * `invertible-elasticity --material-point FILE.prm`: evaluate the
     * material of FILE.prm at deformation gradients read from @p in, one per
     * line as dim^2 numbers in row-major order (blank lines and lines
     * starting with '#' are skipped), and write one JSON object per good
     * line to @p out:
     * `{"psi": ..., "P": [dim^2], "dPdF": [dim^4], "sigma": [dim], "J": ...}`
     * with dPdF entry ((i dim + j) dim + k) dim + l = dP_ij/dF_kl.
     *
     * A malformed line, or an F where the model is not defined, gives a
     * message with its line number on @p err; the other lines are still
     * answered. Returns the exit status: 0 if every line was answered.
     */
    int
    run_material_point_driver(const std::string &parameter_file,
                              std::istream      &in,
                              std::ostream      &out,
                              std::ostream      &err);
  } // namespace App
} // namespace InvertibleElasticity

#endif
