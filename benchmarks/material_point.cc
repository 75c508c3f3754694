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
  model_point(benchmark::State  &state,
              const std::string &model,
              const std::string &projection = "blocks",
              const std::string &extension  = "none")
  {
    const auto material = make_material<dim>(model, projection, extension);
    // Uninverted deformation gradients near the identity, as in a solve;
    // for the exact tangent (the SVD-avoidance cases) all with J >= 0.95,
    // where c1 and c2 leave the base model alone.
    const auto matrices =
      (projection == "none" ? random_matrices<dim>(0.3, 11, 0.95) :
                              random_matrices<dim>(0.3, 11));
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
  invariant_baseline(benchmark::State &state, const double min_J)
  {
    const ElasticModuli moduli{1e6, 0.3};
    const double        mu = moduli.mu(), lambda = moduli.lambda();
    const auto          matrices = random_matrices<dim>(0.3, 11, min_J);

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
    // SVD avoidance: uninverted points with the exact tangent take the
    // invariant form wherever the extension's certificate holds.
    for (const std::string extension : {"none", "c1", "c2"})
      for (const int dim : {2, 3})
        benchmark::RegisterBenchmark(
          ("MaterialPoint/" + std::to_string(dim) + "d/neo_hookean_" +
           extension + "/psi+P+exact_dPdF")
            .c_str(),
          [extension, dim](benchmark::State &state) {
            if (dim == 2)
              model_point<2>(state, "neo_hookean", "none", extension);
            else
              model_point<3>(state, "neo_hookean", "none", extension);
          });
    for (const int dim : {2, 3})
      for (const double min_J : {-1e300, 0.95})
        benchmark::RegisterBenchmark(("MaterialPoint/" + std::to_string(dim) +
                                      "d/invariant_neo_hookean_baseline" +
                                      (min_J > 0 ? "_J>=0.95" : ""))
                                       .c_str(),
                                     [dim, min_J](benchmark::State &state) {
                                       if (dim == 2)
                                         invariant_baseline<2>(state, min_J);
                                       else
                                         invariant_baseline<3>(state, min_J);
                                     });
    return true;
  }();
} // namespace
