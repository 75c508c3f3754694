// ns per SVD: the rotation-variant SVD of this project against Eigen's
// JacobiSVD (full U and V), on 1024 random matrices cycled through.
#include <invertible_elasticity/kinematics/signed_svd.h>

#include <benchmark/benchmark.h>

#include "benchmark_helpers.h"

using namespace dealii;
using namespace BenchmarkHelpers;

namespace
{
  template <int dim>
  void
  signed_svd(benchmark::State &state)
  {
    const auto   matrices = random_matrices<dim>(1., 7);
    unsigned int n        = 0;
    for (auto _ : state)
      {
        auto svd = InvertibleElasticity::Kinematics::compute_signed_svd(
          matrices[n++ & 1023]);
        benchmark::DoNotOptimize(svd);
      }
  }

  template <int dim>
  void
  eigen_jacobi_svd(benchmark::State &state)
  {
    std::vector<Eigen::Matrix<double, dim, dim>> eigen_matrices;
    for (const auto &F : random_matrices<dim>(1., 7))
      eigen_matrices.push_back(to_eigen(F));
    unsigned int n = 0;
    for (auto _ : state)
      {
        Eigen::JacobiSVD<Eigen::Matrix<double, dim, dim>> svd(
          eigen_matrices[n++ & 1023],
          Eigen::ComputeFullU | Eigen::ComputeFullV);
        benchmark::DoNotOptimize(svd.matrixU());
        benchmark::DoNotOptimize(svd.matrixV());
      }
  }
} // namespace

BENCHMARK(signed_svd<2>)->Name("SVD/2x2/signed_svd");
BENCHMARK(eigen_jacobi_svd<2>)->Name("SVD/2x2/Eigen_JacobiSVD");
BENCHMARK(signed_svd<3>)->Name("SVD/3x3/signed_svd");
BENCHMARK(eigen_jacobi_svd<3>)->Name("SVD/3x3/Eigen_JacobiSVD");
