// For every registered energy in 2D and 3D, at >= 100 deformation gradients
// (uninverted, inverted where the model is defined there, nearly and exactly
// repeated singular values, large stretch):
// - P against central finite differences of Psi (relative error <= 1e-6),
// - dP/dF against central finite differences of P (relative error <= 1e-5),
// - the closed forms of the Neo-Hookean and corotated stresses (1e-12),
// - Psi(QF) = Psi(FQ) = Psi(F) for rotations Q (1e-12),
// - the projected tangent is symmetric with no eigenvalue below -1e-12 of
//   its norm, and equals the exact one wherever that is positive definite,
// - finite values at F = 0 and rank-1 F, and refusal outside the domain.

#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <Eigen/Eigenvalues>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;
using namespace InvertibleElasticity::Material;

template <int dim>
Eigen::Matrix<double, dim * dim, dim * dim>
as_matrix(const Tensor<4, dim> &C)
{
  Eigen::Matrix<double, dim * dim, dim * dim> M;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = 0; l < dim; ++l)
          M(i * dim + j, k * dim + l) = C[i][j][k][l];
  return M;
}


/// The test points: F = Q1 diag(sigma) Q2^T with the sigma of each family.
template <int dim>
std::vector<std::pair<std::string, Tensor<2, dim>>>
test_points(Testing::Random &random)
{
  std::vector<std::pair<std::string, Tensor<2, dim>>> points;
  const auto add = [&](const std::string &family, const Tensor<1, dim> &s) {
    points.emplace_back(family,
                        Testing::matrix_with_singular_values(
                          random.rotation<dim>(), s, random.rotation<dim>()));
  };
  Tensor<1, dim> s;
  for (unsigned int n = 0; n < 40; ++n)
    {
      for (unsigned int i = 0; i < dim; ++i)
        s[i] = random.uniform(0.3, 2.5);
      add("uninverted", s);
    }
  for (unsigned int n = 0; n < 30; ++n)
    {
      // The negative value has the smallest magnitude (the sign convention)
      // and stays away from the kink sigma_i + sigma_j = 0.
      double smallest = 1e300;
      for (unsigned int i = 0; i + 1 < dim; ++i)
        {
          s[i]     = random.uniform(0.4, 2.);
          smallest = std::min(smallest, s[i]);
        }
      s[dim - 1] = -random.uniform(0.05, 0.8) * smallest;
      add("inverted", s);
    }
  for (unsigned int n = 0; n < 20; ++n)
    {
      const double a = random.uniform(0.5, 1.5);
      for (unsigned int i = 0; i < dim; ++i)
        s[i] = a;
      if (n % 4 != 0) // every fourth point is exactly repeated
        s[n % dim] += random.uniform(-1e-8, 1e-8);
      if (n % 2 == 1)
        s[dim - 1] = random.uniform(0.5, 1.5);
      add("repeated", s);
    }
  for (unsigned int n = 0; n < 20; ++n)
    {
      for (unsigned int i = 0; i < dim; ++i)
        s[i] = random.uniform(0.5, 1.);
      s[n % dim] = random.uniform(3., 10.);
      add("large stretch", s);
    }
  return points;
}

template <int dim>
void
check_model(const EnergyEntry &entry)
{
  ParameterHandler prm;
  prm.enter_subsection("Material");
  MaterialParameters::declare_parameters(prm);
  prm.set("Model", entry.name);
  prm.set("Young's modulus", "1");
  prm.set("Poisson's ratio", "0.3");
  MaterialParameters parameters;
  parameters.parse_parameters(prm);
  const auto exact = HyperelasticMaterial<dim>::create(parameters, prm);
  parameters.tangent_projection = TangentProjection::blocks;
  const auto projected = HyperelasticMaterial<dim>::create(parameters, prm);
  prm.leave_subsection();
  const double mu = parameters.moduli.mu(), lambda = parameters.moduli.lambda();

  Testing::Random random(42 + dim);
  const auto      points = test_points<dim>(random);

  unsigned int n_points = 0, n_refused = 0, n_inverted = 0, n_indefinite = 0;
  double       max_stress_error = 0, max_tangent_error = 0, max_closed_form = 0,
         max_invariance = 0, max_asymmetry = 0, max_negative = 0,
         max_projection_change = 0;
  bool all_finite = true, refused_correctly = true;

  const auto psi = [&](const Tensor<2, dim> &F) {
    MaterialPointResponse<dim> r;
    return exact.evaluate(F, r, false) ?
             r.psi :
             std::numeric_limits<double>::quiet_NaN();
  };
  const auto stress = [&](const Tensor<2, dim> &F) {
    MaterialPointResponse<dim> r;
    exact.evaluate(F, r, false);
    return r.P;
  };

  for (const auto &[family, F] : points)
    {
      MaterialPointResponse<dim> r, rp;
      const bool                 defined = exact.evaluate(F, r);
      if (!defined)
        {
          ++n_refused;
          refused_correctly &= (determinant(F) <= 0);
          continue;
        }
      ++n_points;
      n_inverted += (r.J < 0);
      projected.evaluate(F, rp);
      all_finite &= Testing::is_finite(r) && Testing::is_finite(rp);

      // P against central differences of Psi, dP/dF against those of P.
      const double   h = 1e-6;
      Tensor<2, dim> P_fd;
      Tensor<4, dim> C_fd;
      Testing::central_differences(psi, stress, F, h, P_fd, C_fd);
      max_stress_error =
        std::max(max_stress_error,
                 (r.P - P_fd).norm() / std::max(r.P.norm(), mu));
      max_tangent_error =
        std::max(max_tangent_error,
                 (r.dPdF - C_fd).norm() / std::max(r.dPdF.norm(), mu));

      // Closed forms.
      if (entry.name == "neo_hookean")
        {
          const Tensor<2, dim> F_inv_T = transpose(invert(F));
          const Tensor<2, dim> P =
            mu * (F - F_inv_T) + lambda * std::log(determinant(F)) * F_inv_T;
          max_closed_form =
            std::max(max_closed_form, (r.P - P).norm() / P.norm());
        }
      if (entry.name == "corotated")
        {
          const Tensor<2, dim> R = r.svd.U * transpose(r.svd.V);
          const Tensor<2, dim> P =
            2 * mu * (F - R) + lambda * (trace(transpose(R) * F) - dim) * R;
          max_closed_form = std::max(max_closed_form,
                                     (r.P - P).norm() / std::max(P.norm(), mu));
        }

      // Isotropy and frame indifference.
      const Tensor<2, dim> Q = random.rotation<dim>();
      max_invariance         = std::max(
        {max_invariance,
                 std::abs(psi(Q * F) - r.psi) / std::max(std::abs(r.psi), mu),
                 std::abs(psi(F * Q) - r.psi) / std::max(std::abs(r.psi), mu)});

      // Symmetry of both tangents, semidefiniteness of the projected one,
      // and projection leaves a positive definite tangent alone.
      const auto   M = as_matrix(r.dPdF), Mp = as_matrix(rp.dPdF);
      const double norm = M.norm(), norm_p = Mp.norm();
      max_asymmetry = std::max({max_asymmetry,
                                (M - M.transpose()).norm() / norm,
                                (Mp - Mp.transpose()).norm() / norm_p});
      const Eigen::SelfAdjointEigenSolver<decltype(M)> eigen(M), eigen_p(Mp);
      max_negative =
        std::max(max_negative, -eigen_p.eigenvalues().minCoeff() / norm_p);
      n_indefinite += (eigen.eigenvalues().minCoeff() < -1e-10 * norm);
      if (eigen.eigenvalues().minCoeff() > 1e-10 * norm)
        max_projection_change =
          std::max(max_projection_change, (M - Mp).norm() / norm);
    }

  // F = 0 and rank-1 F: finite wherever the model is defined.
  bool special_finite = true;
  {
    MaterialPointResponse<dim> r;
    Tensor<1, dim>             u, v;
    for (unsigned int i = 0; i < dim; ++i)
      {
        u[i] = random.uniform(-1, 1);
        v[i] = random.uniform(-1, 1);
      }
    for (const Tensor<2, dim> &F : {Tensor<2, dim>(), outer_product(u, v)})
      {
        if (exact.evaluate(F, r))
          special_finite &= Testing::is_finite(r);
        if (projected.evaluate(F, r))
          special_finite &= Testing::is_finite(r);
      }
  }

  auto &out = Testing::output();
  out << entry.name << ", dim = " << dim << ": " << n_points << " points ("
      << n_inverted << " inverted), " << n_refused
      << " refused as outside the domain, " << n_indefinite
      << " with an indefinite exact tangent" << std::endl;
  out << "  refused only where det F <= 0: "
      << Testing::yes_no(refused_correctly) << std::endl;
  out << "  all values finite: " << Testing::yes_no(all_finite) << std::endl;
  out << "  P = dPsi/dF (finite differences) within 1e-6: "
      << Testing::yes_no(max_stress_error <= 1e-6) << std::endl;
  out << "  dP/dF = finite differences of P within 1e-5: "
      << Testing::yes_no(max_tangent_error <= 1e-5) << std::endl;
  if (entry.name == "neo_hookean" || entry.name == "corotated")
    out << "  closed-form stress within 1e-12: "
        << Testing::yes_no(max_closed_form <= 1e-12) << std::endl;
  out << "  Psi(QF) = Psi(FQ) = Psi(F) within 1e-12: "
      << Testing::yes_no(max_invariance <= 1e-12) << std::endl;
  out << "  tangents symmetric within 1e-12: "
      << Testing::yes_no(max_asymmetry <= 1e-12) << std::endl;
  out << "  projected tangent: no eigenvalue below -1e-12 |C|: "
      << Testing::yes_no(max_negative <= 1e-12) << std::endl;
  out << "  projection leaves a positive definite tangent unchanged: "
      << Testing::yes_no(max_projection_change <= 1e-12) << std::endl;
  out << "  finite at F = 0 and rank-1 F where defined: "
      << Testing::yes_no(special_finite) << std::endl;

  // At rest every model is stress free and its tangent is that of linear
  // elasticity with the Lame parameters of E and nu: mu (d_ik d_jl + d_il
  // d_jk) + lambda d_ij d_kl. Catches wrong constants (a rest-stability
  // shift, a reparameterization) that finite differences cannot.
  {
    MaterialPointResponse<dim> r;
    const bool ok             = exact.evaluate(unit_symmetric_tensor<dim>(), r);
    double     stress_at_rest = 0., tangent_at_rest = 0.;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        {
          stress_at_rest = std::max(stress_at_rest, std::abs(r.P[i][j]));
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = 0; l < dim; ++l)
              tangent_at_rest =
                std::max(tangent_at_rest,
                         std::abs(
                           r.dPdF[i][j][k][l] -
                           (mu * ((i == k && j == l) + (i == l && j == k)) +
                            lambda * (i == j && k == l))));
        }
    const double scale = 2 * mu + lambda;
    out << "  at rest: Psi = 0, P = 0 and dP/dF = linear elasticity with mu, "
           "lambda of E, nu (1e-12): "
        << Testing::yes_no(ok && std::abs(r.psi) < 1e-12 * scale &&
                           stress_at_rest < 1e-12 * scale &&
                           tangent_at_rest < 1e-12 * scale)
        << std::endl;
  }
  std::cerr << entry.name << " dim " << dim << ": stress " << max_stress_error
            << ", tangent " << max_tangent_error << ", closed form "
            << max_closed_form << ", invariance " << max_invariance
            << ", asymmetry " << max_asymmetry << ", negative " << max_negative
            << ", projection change " << max_projection_change << std::endl;
}

int
main()
{
  for (const auto &entry : EnergyRegistry::entries())
    {
      check_model<2>(entry);
      check_model<3>(entry);
    }
}
