// ns per material point for energy + stress + projected stress derivative
// of every registered model in 3D (and 2D), against a hand-written
// invariant Neo-Hookean without an SVD:
//   P = mu (F - F^-T) + lambda ln J F^-T,
//   dP_ij/dF_kl = mu d_ik d_jl + (mu - lambda ln J) F^-T_il F^-T_kj
//                 + lambda F^-T_ij F^-T_kl.
#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <benchmark/benchmark.h>
#include <random>
#include <stdexcept>
#include <vector>

using namespace dealii;
using namespace InvertibleElasticity::Material;

namespace
{
  /// Uninverted deformation gradients near the identity, as in a solve.
  template <int dim>
  std::vector<Tensor<2, dim>>
  deformation_gradients()
  {
    std::mt19937_64                        engine(11);
    std::uniform_real_distribution<double> uniform(-0.3, 0.3);
    std::vector<Tensor<2, dim>>            matrices(1024);
    for (auto &F : matrices)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = uniform(engine) + (i == j ? 1. : 0.);
    return matrices;
  }

  template <int dim>
  HyperelasticMaterial<dim>
  make_material(const std::string &model)
  {
    ParameterHandler prm;
    prm.enter_subsection("Material");
    MaterialParameters::declare_parameters(prm);
    prm.set("Model", model);
    prm.set("Tangent projection", "blocks");
    MaterialParameters parameters;
    parameters.parse_parameters(prm);
    return HyperelasticMaterial<dim>::create(parameters, prm);
  }

  template <int dim>
  double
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
  void
  model_point(benchmark::State &state, const std::string &model)
  {
    const auto                 material = make_material<dim>(model);
    const auto                 matrices = deformation_gradients<dim>();
    MaterialPointResponse<dim> response;
    unsigned int               n = 0;
    for (auto _ : state)
      {
        material.evaluate(matrices[n++ & 1023], response);
        benchmark::DoNotOptimize(response);
      }
  }

  template <int dim>
  void
  invariant_baseline(benchmark::State &state)
  {
    const ElasticModuli moduli{1e6, 0.3};
    const double        mu = moduli.mu(), lambda = moduli.lambda();
    const auto          matrices = deformation_gradients<dim>();

    // The baseline must compute what the model computes (unprojected).
    {
      ParameterHandler prm;
      prm.enter_subsection("Material");
      MaterialParameters::declare_parameters(prm);
      MaterialParameters parameters;
      parameters.parse_parameters(prm);
      const auto material = HyperelasticMaterial<dim>::create(parameters, prm);
      MaterialPointResponse<dim> r;
      Tensor<2, dim>             P;
      Tensor<4, dim>             C;
      material.evaluate(matrices[0], r);
      const double psi = invariant_neo_hookean(matrices[0], mu, lambda, P, C);
      if (std::abs(psi - r.psi) > 1e-9 * std::abs(psi) ||
          (P - r.P).norm() > 1e-9 * P.norm() ||
          (C - r.dPdF).norm() > 1e-9 * C.norm())
        throw std::runtime_error(
          "invariant baseline disagrees with neo_hookean");
    }

    Tensor<2, dim> P;
    Tensor<4, dim> C;
    unsigned int   n = 0;
    for (auto _ : state)
      {
        const double psi =
          invariant_neo_hookean(matrices[n++ & 1023], mu, lambda, P, C);
        benchmark::DoNotOptimize(psi);
        benchmark::DoNotOptimize(P);
        benchmark::DoNotOptimize(C);
      }
  }

  const bool registered = [] {
    for (const auto &entry : EnergyRegistry::entries())
      for (const int dim : {2, 3})
        benchmark::RegisterBenchmark(
          ("MaterialPoint/" + std::to_string(dim) + "d/" + entry.name +
           "/psi+P+projected_dPdF")
            .c_str(),
          [name = entry.name, dim](benchmark::State &state) {
            if (dim == 2)
              model_point<2>(state, name);
            else
              model_point<3>(state, name);
          });
    benchmark::RegisterBenchmark(
      "MaterialPoint/2d/invariant_neo_hookean_baseline", invariant_baseline<2>);
    benchmark::RegisterBenchmark(
      "MaterialPoint/3d/invariant_neo_hookean_baseline", invariant_baseline<3>);
    return true;
  }();
} // namespace
