// Inputs and reference kernels shared by the benchmark programs.
#ifndef invertible_elasticity_benchmarks_helpers_h
#define invertible_elasticity_benchmarks_helpers_h

#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <Eigen/SVD>
#include <random>
#include <string>
#include <vector>

namespace BenchmarkHelpers
{
  using namespace dealii;
  using namespace InvertibleElasticity::Material;

  /// 1024 matrices I + uniform(-amplitude, amplitude) entries, redrawn
  /// until det F >= min_J (if given).
  template <int dim>
  std::vector<Tensor<2, dim>>
  random_matrices(const double       amplitude,
                  const unsigned int seed,
                  const double       min_J = -1e300)
  {
    std::mt19937_64                        engine(seed);
    std::uniform_real_distribution<double> uniform(-amplitude, amplitude);
    std::vector<Tensor<2, dim>>            matrices(1024);
    for (auto &F : matrices)
      do
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            F[i][j] = uniform(engine) + (i == j ? 1. : 0.);
      while (determinant(F) < min_J);
    return matrices;
  }

  /// The material of @p model with E = 1e6, nu = 0.3, the given projection
  /// and extension.
  template <int dim>
  HyperelasticMaterial<dim>
  make_material(const std::string &model,
                const std::string &projection,
                const std::string &extension = "none")
  {
    ParameterHandler prm;
    prm.enter_subsection("Material");
    MaterialParameters::declare_parameters(prm);
    prm.set("Model", model);
    prm.set("Tangent projection", projection);
    prm.set("Extension", extension);
    MaterialParameters parameters;
    parameters.parse_parameters(prm);
    return HyperelasticMaterial<dim>::create(parameters, prm);
  }

  /**
   * The hand-written invariant Neo-Hookean without an SVD:
   * P = mu (F - F^-T) + lambda ln J F^-T,
   * dP_ij/dF_kl = mu d_ik d_jl + (mu - lambda ln J) F^-T_il F^-T_kj
   *               + lambda F^-T_ij F^-T_kl.
   */
  template <int dim>
  inline double
  invariant_neo_hookean(const Tensor<2, dim> &F,
                        const double          mu,
                        const double          lambda,
                        Tensor<2, dim>       &P,
                        Tensor<4, dim>       &C)
  {
    const double         J       = determinant(F);
    const double         log_J   = std::log(J);
    const Tensor<2, dim> F_inv_T = transpose(invert(F));
    P              = mu * (F - F_inv_T) + lambda * log_J * F_inv_T;
    const double a = mu - lambda * log_J;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int l = 0; l < dim; ++l)
            C[i][j][k][l] = (i == k && j == l ? mu : 0.) +
                            a * F_inv_T[i][l] * F_inv_T[k][j] +
                            lambda * F_inv_T[i][j] * F_inv_T[k][l];
    return 0.5 * mu * (scalar_product(F, F) - dim) - mu * log_J +
           0.5 * lambda * log_J * log_J;
  }

  template <int dim>
  Eigen::Matrix<double, dim, dim>
  to_eigen(const Tensor<2, dim> &F)
  {
    Eigen::Matrix<double, dim, dim> M;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        M(i, j) = F[i][j];
    return M;
  }
} // namespace BenchmarkHelpers

#endif
