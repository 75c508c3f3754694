// Checks the rotation-variant SVD on >= 1e5 random and adversarial 2x2 and
// 3x3 matrices: U and V are rotations (orthogonality and det - 1 within
// 1e-13), U Sigma V^T reproduces F within 1e-13 |F|, |sigma| is sorted and
// only the last value may be negative, sign(J) = sign(det F), the
// magnitudes agree with Eigen's JacobiSVD within 1e-13 |F|, and no NaN
// appears. Scales run from 1e-12 to 1e12.

#include <invertible_elasticity/kinematics/signed_svd.h>

#include <Eigen/SVD>
#include <algorithm>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity::Kinematics;

template <int dim>
struct Statistics
{
  unsigned int n_matrices        = 0;
  unsigned int n_nan             = 0;
  unsigned int n_failed          = 0;
  double       max_orthogonality = 0;
  double       max_determinant   = 0;
  double       max_reconstruct   = 0;
  double       max_oracle        = 0;
  bool         sorted_and_signed = true;
};

template <int dim>
void
check(const Tensor<2, dim> &F, Statistics<dim> &stats, const std::string &kind)
{
  ++stats.n_matrices;
  const SignedSVD<dim> svd    = compute_signed_svd(F);
  const double         norm_F = F.norm();

  bool has_nan = false;
  for (unsigned int i = 0; i < dim; ++i)
    {
      has_nan |= !std::isfinite(svd.sigma[i]);
      for (unsigned int j = 0; j < dim; ++j)
        has_nan |= !std::isfinite(svd.U[i][j]) || !std::isfinite(svd.V[i][j]);
    }
  if (has_nan)
    {
      ++stats.n_nan;
      ++stats.n_failed;
      Testing::output() << "NaN for " << kind << " F = " << F << std::endl;
      return;
    }

  const Tensor<2, dim> I       = unit_symmetric_tensor<dim>();
  const double   orthogonality = std::max((transpose(svd.U) * svd.U - I).norm(),
                                        (transpose(svd.V) * svd.V - I).norm());
  const double   det_error     = std::max(std::abs(determinant(svd.U) - 1.),
                                    std::abs(determinant(svd.V) - 1.));
  Tensor<2, dim> S;
  for (unsigned int i = 0; i < dim; ++i)
    S[i][i] = svd.sigma[i];
  const double reconstruct =
    (svd.U * S * transpose(svd.V) - F).norm() / (norm_F > 0 ? norm_F : 1.);

  bool sorted = true;
  for (unsigned int i = 0; i + 1 < dim; ++i)
    sorted &=
      std::abs(svd.sigma[i]) >= std::abs(svd.sigma[i + 1]) && svd.sigma[i] >= 0;
  // The sign of J must be that of det F wherever det F is resolvable.
  double J = 1.;
  for (unsigned int i = 0; i < dim; ++i)
    J *= svd.sigma[i];
  const double det_F = determinant(F);
  if (std::abs(det_F) > 1e-10 * std::pow(norm_F, dim))
    sorted &= (J > 0) == (det_F > 0);

  // Oracle: Eigen's singular values (non-negative, sorted).
  Eigen::Matrix<double, dim, dim> M;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      M(i, j) = F[i][j];
  const Eigen::JacobiSVD<Eigen::Matrix<double, dim, dim>> oracle(M);
  double                                                  oracle_error = 0;
  for (unsigned int i = 0; i < dim; ++i)
    oracle_error =
      std::max(oracle_error,
               std::abs(std::abs(svd.sigma[i]) - oracle.singularValues()(i)));
  oracle_error /= (norm_F > 0 ? norm_F : 1.);

  stats.max_orthogonality = std::max(stats.max_orthogonality, orthogonality);
  stats.max_determinant   = std::max(stats.max_determinant, det_error);
  stats.max_reconstruct   = std::max(stats.max_reconstruct, reconstruct);
  stats.max_oracle        = std::max(stats.max_oracle, oracle_error);
  stats.sorted_and_signed &= sorted;

  const bool ok = orthogonality <= 1e-13 && det_error <= 1e-13 &&
                  reconstruct <= 1e-13 && oracle_error <= 1e-13 && sorted;
  if (!ok)
    {
      ++stats.n_failed;
      if (stats.n_failed <= 10)
        Testing::output() << "FAILED for " << kind << " F = " << F
                          << ": orthogonality " << orthogonality << ", det "
                          << det_error << ", reconstruction " << reconstruct
                          << ", oracle " << oracle_error << ", sorted/signed "
                          << sorted << std::endl;
    }
}

template <int dim>
void
run(const unsigned int n_random)
{
  Testing::Random      random(1234 + dim);
  Statistics<dim>      stats;
  const Tensor<2, dim> I = unit_symmetric_tensor<dim>();

  // Random entries at random scales from 1e-12 to 1e12.
  for (unsigned int n = 0; n < n_random; ++n)
    {
      const double   scale = std::pow(10., random.uniform(-12., 12.));
      Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = scale * random.uniform(-1., 1.);
      check(F, stats, "random");
    }

  // Prescribed singular values in random frames: repeated, nearly
  // repeated, rank-deficient, tiny, reflected (det < 0).
  const std::vector<std::vector<double>> spectra = {
    {1, 1, 1},          {1, 1, -1},       {2, 2, 0.5},
    {2, 0.5, 0.5},      {1, 1 - 1e-8, 1}, {1, 1, 1 - 1e-12},
    {1, 0, 0},          {1, 1, 0},        {1, 1e-8, 0},
    {1, 1e-8, 1e-8},    {1, 1e-8, -1e-8}, {1, 1e-16, 1e-16},
    {1, 1e-12, 1e-14},  {3, 2, -1},       {1e6, 1, 1e-6},
    {1, -1e-10, 1e-10}, {0.1, 0.1, -0.1}, {5, 1e-9, 1 + 1e-9},
    {0, 0, 0},          {1, 1, 1e-300}};
  for (const auto &spectrum : spectra)
    for (unsigned int n = 0; n < 250; ++n)
      {
        Tensor<1, dim> sigma;
        for (unsigned int i = 0; i < dim; ++i)
          sigma[i] = spectrum[i];
        const double         scale = std::pow(10., random.uniform(-12., 12.));
        const Tensor<2, dim> F =
          scale * Testing::matrix_with_singular_values(random.rotation<dim>(),
                                                       sigma,
                                                       random.rotation<dim>());
        check(F, stats, "prescribed spectrum");
      }

  // Structured matrices: exact zero, identity, -identity, reflections,
  // permutations, rank one u v^T, single entries, mixed-scale entries.
  check(Tensor<2, dim>(), stats, "zero");
  check(I, stats, "identity");
  check(-I, stats, "minus identity");
  for (unsigned int i = 0; i < dim; ++i)
    {
      Tensor<2, dim> R = I;
      R[i][i]          = -1;
      check(R, stats, "reflection");
      for (unsigned int j = 0; j < dim; ++j)
        {
          Tensor<2, dim> E;
          E[i][j] = 1.;
          check(E, stats, "single entry");
          check(1e-300 * E + I, stats, "identity plus denormal-scale entry");
          Tensor<2, dim> P = I;
          P[i][i] = P[j][j] = 0;
          P[i][j] = P[j][i] = 1;
          check(P, stats, "transposition");
        }
    }
  for (unsigned int n = 0; n < 1000; ++n)
    {
      Tensor<1, dim> u, v;
      for (unsigned int i = 0; i < dim; ++i)
        {
          u[i] = random.uniform(-1, 1);
          v[i] = random.uniform(-1, 1);
        }
      check(outer_product(u, v), stats, "rank one");
      Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = random.uniform(-1, 1) *
                    std::pow(10., 12. * std::floor(random.uniform(-1, 2)));
      check(F, stats, "entries of mixed scale");
      Tensor<2, dim> T;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          T[i][j] = (i == j ? 1. : random.uniform(-1e-9, 1e-9));
      check(T, stats, "nearly the identity");
    }

  auto &out = Testing::output();
  out << "dim = " << dim << ": " << stats.n_matrices << " matrices, "
      << stats.n_nan << " with NaN, " << stats.n_failed << " failed"
      << std::endl;
  out << "  orthogonality <= 1e-13: "
      << Testing::yes_no(stats.max_orthogonality <= 1e-13) << std::endl;
  out << "  det U, det V = 1 within 1e-13: "
      << Testing::yes_no(stats.max_determinant <= 1e-13) << std::endl;
  out << "  reconstruction <= 1e-13 |F|: "
      << Testing::yes_no(stats.max_reconstruct <= 1e-13) << std::endl;
  out << "  |sigma| = Eigen's within 1e-13 |F|: "
      << Testing::yes_no(stats.max_oracle <= 1e-13) << std::endl;
  out
    << "  sorted by magnitude, only the last negative, sign(J) = sign(det F): "
    << Testing::yes_no(stats.sorted_and_signed) << std::endl;
  std::cerr << "dim " << dim << " worst: orthogonality "
            << stats.max_orthogonality << ", det " << stats.max_determinant
            << ", reconstruction " << stats.max_reconstruct << ", oracle "
            << stats.max_oracle << std::endl;
}

int
main()
{
  run<2>(100000);
  run<3>(100000);
}
