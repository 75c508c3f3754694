// ns per material point for energy + stress + projected stress derivative
// of every registered model in 2D and 3D, against a hand-written invariant
// Neo-Hookean without an SVD (benchmark_helpers.h).
#include <benchmark/benchmark.h>
#include <stdexcept>

#include "benchmark_helpers.h"

using namespace dealii;
using namespace InvertibleElasticity::Material;
using namespace BenchmarkHelpers;

namespace
{
  template <int dim>
  void
  model_point(benchmark::State &state, const std::string &model)
  {
    const auto material = make_material<dim>(model, "blocks");
    // Uninverted deformation gradients near the identity, as in a solve.
    const auto                 matrices = random_matrices<dim>(0.3, 11);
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
    const auto          matrices = random_matrices<dim>(0.3, 11);

    // The baseline must compute what the model computes (unprojected).
    {
      const auto material = make_material<dim>("neo_hookean", "none");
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
