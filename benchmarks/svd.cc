// ns per SVD: the rotation-variant SVD of this project against Eigen's
// JacobiSVD (full U and V), on 1024 random matrices cycled through.
#include <invertible_elasticity/kinematics/signed_svd.h>

#include <Eigen/SVD>
#include <benchmark/benchmark.h>
#include <random>
#include <vector>

using namespace dealii;

namespace
{
  template <int dim>
  std::vector<Tensor<2, dim>>
  random_matrices()
  {
    std::mt19937_64                        engine(7);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    std::vector<Tensor<2, dim>>            matrices(1024);
    for (auto &F : matrices)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = uniform(engine) + (i == j ? 1. : 0.);
    return matrices;
  }

  template <int dim>
  void
  signed_svd(benchmark::State &state)
  {
    const auto   matrices = random_matrices<dim>();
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
    const auto matrices = random_matrices<dim>();
    std::vector<Eigen::Matrix<double, dim, dim>> eigen_matrices;
    for (const auto &F : matrices)
      {
        Eigen::Matrix<double, dim, dim> M;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            M(i, j) = F[i][j];
        eigen_matrices.push_back(M);
      }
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
