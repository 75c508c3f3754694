#ifndef invertible_elasticity_tests_tests_h
#define invertible_elasticity_tests_tests_h

// Helpers shared by the .cc tests: the "output" file that ctest compares
// with the test's .output file (by numdiff), a reproducible random number
// generator, and random matrices built from prescribed singular values.

#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <deal.II/base/tensor.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <random>

namespace Testing
{
  using namespace dealii;

  /// The stream a test writes its results to: the file "output" in the
  /// test's working directory, at a fixed precision.
  inline std::ofstream &
  output()
  {
    static std::ofstream out("output");
    static bool          initialized = false;
    if (!initialized)
      {
        out << std::setprecision(6);
        initialized = true;
      }
    return out;
  }

  /// Deterministic random numbers: std::mt19937_64 is specified exactly by
  /// the standard, unlike the distributions, so the conversion is our own.
  class Random
  {
  public:
    explicit Random(const std::uint64_t seed = 20120729)
      : engine(seed)
    {}

    /// Uniform in [a, b).
    double
    uniform(const double a = 0., const double b = 1.)
    {
      return a + (b - a) * (static_cast<double>(engine() >> 11) * 0x1.0p-53);
    }

    /// A uniformly random rotation (as a random unit quaternion in 3D).
    template <int dim>
    Tensor<2, dim>
    rotation()
    {
      Tensor<2, dim> Q;
      if constexpr (dim == 2)
        {
          const double angle = uniform(-M_PI, M_PI);
          Q[0][0] = Q[1][1] = std::cos(angle);
          Q[1][0]           = std::sin(angle);
          Q[0][1]           = -Q[1][0];
        }
      else
        {
          double q[4], norm = 0;
          do
            {
              norm = 0;
              for (double &x : q)
                {
                  x = uniform(-1., 1.);
                  norm += x * x;
                }
          } while (norm > 1. || norm < 1e-4);
          norm           = std::sqrt(norm);
          const double w = q[0] / norm, x = q[1] / norm, y = q[2] / norm,
                       z = q[3] / norm;
          Q[0][0]        = 1 - 2 * (y * y + z * z);
          Q[0][1]        = 2 * (x * y - z * w);
          Q[0][2]        = 2 * (x * z + y * w);
          Q[1][0]        = 2 * (x * y + z * w);
          Q[1][1]        = 1 - 2 * (x * x + z * z);
          Q[1][2]        = 2 * (y * z - x * w);
          Q[2][0]        = 2 * (x * z - y * w);
          Q[2][1]        = 2 * (y * z + x * w);
          Q[2][2]        = 1 - 2 * (x * x + y * y);
        }
      return Q;
    }

    std::mt19937_64 engine;
  };

  /// F = Q1 diag(sigma) Q2^T.
  template <int dim>
  Tensor<2, dim>
  matrix_with_singular_values(const Tensor<2, dim> &Q1,
                              const Tensor<1, dim> &sigma,
                              const Tensor<2, dim> &Q2)
  {
    Tensor<2, dim> F;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        for (unsigned int k = 0; k < dim; ++k)
          F[i][j] += Q1[i][k] * sigma[k] * Q2[j][k];
    return F;
  }

  /// Whether energy (where defined), stress and tangent are all finite.
  template <int dim>
  bool
  is_finite(const InvertibleElasticity::Material::MaterialPointResponse<dim> &r)
  {
    bool finite = !r.has_energy || std::isfinite(r.psi);
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        {
          finite &= std::isfinite(r.P[i][j]);
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              finite &= std::isfinite(r.dPdF[i][j][k][l]);
        }
    return finite;
  }

  /**
   * Central differences with step h: P_fd[k][l] of the energy @p psi and
   * C_fd[i][j][k][l] of the stress @p stress, both functions of F.
   */
  template <int dim, typename Energy, typename Stress>
  void
  central_differences(const Energy         &psi,
                      const Stress         &stress,
                      const Tensor<2, dim> &F,
                      const double          h,
                      Tensor<2, dim>       &P_fd,
                      Tensor<4, dim>       &C_fd)
  {
    for (unsigned int k = 0; k < dim; ++k)
      for (unsigned int l = 0; l < dim; ++l)
        {
          Tensor<2, dim> dF;
          dF[k][l]                = h;
          P_fd[k][l]              = (psi(F + dF) - psi(F - dF)) / (2 * h);
          const Tensor<2, dim> dP = (stress(F + dF) - stress(F - dF)) / (2 * h);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              C_fd[i][j][k][l] = dP[i][j];
        }
  }

  /// "yes" or "NO", so that a failing check shows in the diff.
  inline const char *
  yes_no(const bool condition)
  {
    return condition ? "yes" : "NO";
  }
} // namespace Testing

#endif
