// A fixed number of calls of one kernel, for repeatable instruction counts
// with valgrind --tool=callgrind (see instruction_counts.sh): the calls run
// inside run_kernel(), so counting only there and dividing by the number of
// calls gives instructions per call, independent of the machine's load.
//   kernel-loop KERNEL DIM [MODEL] [CALLS]
// KERNEL: signed_svd, eigen_svd, material (MODEL, projected), invariant,
// exact (MODEL with the exact tangent; MODEL may be "name:extension").
#include <invertible_elasticity/kinematics/signed_svd.h>

#include <cstdlib>
#include <iostream>

#include "benchmark_helpers.h"

using namespace dealii;
using namespace BenchmarkHelpers;

namespace
{
  volatile double sink;

  template <int dim>
  __attribute__((noinline)) void
  run_kernel(const std::string &kernel,
             const std::string &model,
             const unsigned int n_calls)
  {
    // SVDs: general matrices; projected material points: I + U(-0.3, 0.3);
    // exact tangents and the invariant baseline: the same with J >= 0.95,
    // where c1 and c2 leave the base model alone.
    const bool svd       = (kernel == "signed_svd" || kernel == "eigen_svd");
    const bool near_rest = (kernel == "exact" || kernel == "invariant");
    const auto matrices =
      random_matrices<dim>(svd ? 1. : 0.3, 7, near_rest ? 0.95 : -1e300);
    double sum = 0;
    if (kernel == "signed_svd")
      for (unsigned int n = 0; n < n_calls; ++n)
        sum += InvertibleElasticity::Kinematics::compute_signed_svd(
                 matrices[n & 1023])
                 .sigma[0];
    else if (kernel == "eigen_svd")
      for (unsigned int n = 0; n < n_calls; ++n)
        {
          const Eigen::JacobiSVD<Eigen::Matrix<double, dim, dim>> svd(
            to_eigen(matrices[n & 1023]),
            Eigen::ComputeFullU | Eigen::ComputeFullV);
          sum += svd.matrixU()(0, 0) + svd.matrixV()(0, 0);
        }
    else if (kernel == "material")
      {
        const auto material = make_material<dim>(model, "blocks");
        MaterialPointResponse<dim> r;
        for (unsigned int n = 0; n < n_calls; ++n)
          {
            material.evaluate(matrices[n & 1023], r);
            sum += r.dPdF[0][0][0][0];
          }
      }
    else if (kernel == "exact")
      {
        const auto colon    = model.find(':');
        const auto material = make_material<dim>(model.substr(0, colon),
                                                 "none",
                                                 colon == std::string::npos ?
                                                   "none" :
                                                   model.substr(colon + 1));
        MaterialPointResponse<dim> r;
        for (unsigned int n = 0; n < n_calls; ++n)
          {
            material.evaluate(matrices[n & 1023], r);
            sum += r.dPdF[0][0][0][0];
          }
      }
    else if (kernel == "invariant")
      {
        const ElasticModuli moduli{1e6, 0.3};
        Tensor<2, dim>      P;
        Tensor<4, dim>      C;
        for (unsigned int n = 0; n < n_calls; ++n)
          sum += invariant_neo_hookean(
                   matrices[n & 1023], moduli.mu(), moduli.lambda(), P, C) +
                 C[0][0][0][0];
      }
    else
      throw std::invalid_argument("unknown kernel " + kernel);
    sink = sum;
  }
} // namespace

int
main(int argc, char **argv)
{
  if (argc < 3)
    {
      std::cerr << "usage: kernel-loop KERNEL DIM [MODEL] [CALLS]\n";
      return 2;
    }
  const std::string  kernel  = argv[1];
  const int          dim     = std::atoi(argv[2]);
  const std::string  model   = argc > 3 ? argv[3] : "neo_hookean";
  const unsigned int n_calls = argc > 4 ? std::atoi(argv[4]) : 10000;
  if (dim == 2)
    run_kernel<2>(kernel, model, n_calls);
  else
    run_kernel<3>(kernel, model, n_calls);
}
