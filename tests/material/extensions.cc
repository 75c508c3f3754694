// The invertible extensions (c1, c2, ife) of every registered model in 2D
// and 3D:
// - inactive: bit-for-bit the base energy where the threshold is not
//   crossed, and where the SVD is avoided (models with an invariant form)
//   the same answer as the SVD path within 1e-12;
// - continuity across the threshold surfaces (c1: sigma_i = 0.4, c2 and ife:
//   J = 0.9), measured along random lines through points on them: the jump
//   f(x + h e) - f(x - h e) shrinks like h^order; the orders (minimum over
//   the lines, h = 1e-4 and 1e-5) are printed, rounded, for Psi, P and
//   dP/dF: 1 for a continuous quantity, 0 for one that jumps;
// - P against finite differences of Psi and dP/dF against finite differences
//   of P (c1, c2) at random inverted F, near the kink sigma_i + sigma_j = 0,
//   near F = 0 and near rank-1 F; at F = 0 and rank-1 F themselves the
//   energy has a kink, so there only finiteness is checked;
// - symmetry under permutations and pair sign flips of sigma;
// - no NaN or Inf over 1e5 random F with det F <= 0 per extension and
//   dimension (the models in turn);
// - the energy along F = diag(1, ..., 1, t), t from 1 to -1.
// It also checks the third and fourth derivatives that the extensions get
// from automatic differentiation against finite differences.

#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;
using namespace InvertibleElasticity::Material;

template <int dim>
HyperelasticMaterial<dim>
make(const std::string &model, const std::string &extension)
{
  ParameterHandler prm;
  prm.enter_subsection("Material");
  MaterialParameters::declare_parameters(prm);
  prm.set("Model", model);
  prm.set("Young's modulus", "1");
  prm.set("Poisson's ratio", "0.3");
  prm.set("Extension", extension);
  MaterialParameters parameters;
  parameters.parse_parameters(prm);
  return HyperelasticMaterial<dim>::create(parameters, prm);
}


template <int dim>
Tensor<1, dim>
unit_vector(Testing::Random &random)
{
  Tensor<1, dim> e;
  for (unsigned int i = 0; i < dim; ++i)
    e[i] = random.uniform(-1, 1);
  return e / e.norm();
}

/// Third and fourth derivative tensors against finite differences.
template <int dim>
void
check_derivative_tensors(const EnergyEntry &entry, Testing::Random &random)
{
  const ElasticModuli moduli{1., 0.3};
  ParameterHandler    prm;
  auto   base   = EnergyRegistry::create<dim>(entry.name, moduli, prm);
  double error3 = 0, error4 = 0;
  for (unsigned int n = 0; n < 20; ++n)
    {
      Tensor<1, dim> sigma;
      for (unsigned int i = 0; i < dim; ++i)
        sigma[i] = random.uniform(0.5, 1.5);
      PrincipalDerivativeTensors<dim> D, Dp, Dm;
      base->derivative_tensors(sigma, 4, D);
      const double h = 1e-5;
      for (unsigned int k = 0; k < dim; ++k)
        {
          Tensor<1, dim> dk;
          dk[k] = h;
          base->derivative_tensors(sigma + dk, 4, Dp);
          base->derivative_tensors(sigma - dk, 4, Dm);
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              {
                const double t =
                  (Dp.hessian[i][j] - Dm.hessian[i][j]) / (2 * h);
                error3 = std::max(error3,
                                  std::abs(t - D.third[i][j][k]) /
                                    std::max(1., std::abs(D.third[i][j][k])));
                for (unsigned int l = 0; l < dim; ++l)
                  {
                    const double q =
                      (Dp.third[i][j][l] - Dm.third[i][j][l]) / (2 * h);
                    error4 =
                      std::max(error4,
                               std::abs(q - D.fourth[i][j][l][k]) /
                                 std::max(1., std::abs(D.fourth[i][j][l][k])));
                  }
              }
        }
    }
  Testing::output() << entry.name << ", dim = " << dim
                    << ": third and fourth derivatives (AD) = finite "
                       "differences within 1e-6: "
                    << Testing::yes_no(error3 <= 1e-6 && error4 <= 1e-6)
                    << std::endl;
  std::cerr << entry.name << " dim " << dim << " AD: third " << error3
            << ", fourth " << error4 << std::endl;
}

template <int dim>
void
check(const EnergyEntry &entry,
      const std::string &extension,
      Testing::Random   &random)
{
  const auto   material = make<dim>(entry.name, extension);
  const auto   base     = make<dim>(entry.name, "none");
  const double mu = 1. / 2.6, epsilon = (extension == "c1" ? 0.4 : 0.9);
  auto        &out = Testing::output();
  out << entry.name << ", dim = " << dim << ", extension = " << extension << ":"
      << std::endl;

  const auto at = [&](const Tensor<1, dim> &sigma,
                      const Tensor<2, dim> &Q1,
                      const Tensor<2, dim> &Q2) {
    return Testing::matrix_with_singular_values(Q1, sigma, Q2);
  };

  // 1. Inactive away from the threshold: bit for bit the base energy; and
  // where the material skips the SVD (invariant form), the same answer as
  // the SVD path.
  bool         identical          = true;
  unsigned int n_avoided          = 0;
  double       max_svd_difference = 0;
  for (unsigned int n = 0; n < 50; ++n)
    {
      Tensor<1, dim> sigma;
      for (unsigned int i = 0; i < dim; ++i)
        sigma[i] = (extension == "c1" ? random.uniform(0.45, 2.) :
                                        random.uniform(0.98, 1.6));
      PrincipalStretchDerivatives<dim> a, b;
      material.get_energy().evaluate(sigma, a);
      base.get_energy().evaluate(sigma, b);
      identical &= (a.psi == b.psi) && (a.gradient == b.gradient) &&
                   (a.hessian == b.hessian) &&
                   (a.difference_quotient == b.difference_quotient) &&
                   (a.sum_quotient == b.sum_quotient);

      const Tensor<2, dim> F =
        at(sigma, random.rotation<dim>(), random.rotation<dim>());
      MaterialPointResponse<dim> r;
      material.evaluate(F, r);
      if (!r.has_svd)
        {
          ++n_avoided;
          const auto svd = Kinematics::compute_signed_svd(F);
          PrincipalStretchDerivatives<dim> c;
          material.get_energy().evaluate(svd.sigma, c);
          Tensor<2, dim> P;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              for (unsigned int k = 0; k < dim; ++k)
                P[i][j] += svd.U[i][k] * c.gradient[k] * svd.V[j][k];
          Tensor<4, dim> C;
          principal_stress_derivative(svd, c, TangentProjection::none, C);
          max_svd_difference =
            std::max({max_svd_difference,
                      std::abs(r.psi - c.psi) / std::max(std::abs(c.psi), mu),
                      (r.P - P).norm() / std::max(P.norm(), mu),
                      (r.dPdF - C).norm() / C.norm()});
        }
    }
  std::cerr << entry.name << " " << extension << " dim " << dim
            << ": SVD-free difference " << max_svd_difference << std::endl;
  out << "  bit-for-bit the base energy where inactive: "
      << Testing::yes_no(identical) << std::endl;
  out << "  SVD avoided at " << n_avoided
      << " of 50 such points; equal to the SVD path within 1e-12: "
      << Testing::yes_no(max_svd_difference <= 1e-12) << std::endl;

  // 2. Continuity across the threshold surface.
  double min_order[3] = {1e300, 1e300, 1e300}; // Psi, P, dP/dF
  for (unsigned int n = 0; n < 20; ++n)
    {
      Tensor<1, dim> sigma;
      if (extension == "c1")
        {
          for (unsigned int i = 0; i < dim; ++i)
            sigma[i] = random.uniform(0.6, 1.8);
          sigma[n % dim] = epsilon; // on the face sigma_i = epsilon
        }
      else
        {
          double J = 1.;
          for (unsigned int i = 0; i + 1 < dim; ++i)
            {
              sigma[i] = random.uniform(0.7, 1.3);
              J *= sigma[i];
            }
          sigma[dim - 1] = epsilon / J; // on the surface J = epsilon
        }
      // A direction with a clear normal component: along the surface the
      // jump would be of higher order than the step for any function.
      Tensor<1, dim> normal;
      if (extension == "c1")
        normal[n % dim] = 1.;
      else
        for (unsigned int i = 0; i < dim; ++i)
          normal[i] = epsilon / sigma[i]; // grad J
      Tensor<1, dim> e = unit_vector<dim>(random) + 2. * normal / normal.norm();
      e /= e.norm();
      const Tensor<2, dim> Q1 = random.rotation<dim>(),
                           Q2 = random.rotation<dim>();
      double       jumps[2][3];
      const double steps[2] = {1e-3, 1e-4};
      for (unsigned int s = 0; s < 2; ++s)
        {
          MaterialPointResponse<dim> plus, minus;
          material.evaluate(at(sigma + steps[s] * e, Q1, Q2), plus);
          material.evaluate(at(sigma - steps[s] * e, Q1, Q2), minus);
          jumps[s][0] =
            (extension == "ife" ? 0. : std::abs(plus.psi - minus.psi));
          jumps[s][1] = (plus.P - minus.P).norm();
          jumps[s][2] = (plus.dPdF - minus.dPdF).norm();
        }
      for (unsigned int q = 0; q < 3; ++q)
        {
          // A jump at round-off level counts as continuous (order 1).
          const double order =
            std::max(0.,
                     jumps[1][q] < 1e-13 ? 1. :
                                           std::log(jumps[0][q] / jumps[1][q]) /
                                             std::log(steps[0] / steps[1]));
          min_order[q] = std::min(min_order[q], order);
        }
    }
  out << std::fixed << std::setprecision(0);
  if (extension != "ife")
    out << "  order of the jump across the threshold: Psi " << min_order[0]
        << ", ";
  else
    out << "  order of the jump across the threshold: ";
  out << "P " << min_order[1] << ", dP/dF " << min_order[2] << std::endl;
  out << std::defaultfloat << std::setprecision(6);

  // 3. Finite differences (energy-consistent extensions only).
  if (extension != "ife")
    {
      const auto psi = [&](const Tensor<2, dim> &F) {
        MaterialPointResponse<dim> r;
        material.evaluate(F, r, false);
        return r.psi;
      };
      const auto stress = [&](const Tensor<2, dim> &F) {
        MaterialPointResponse<dim> r;
        material.evaluate(F, r, false);
        return r.P;
      };
      std::vector<std::pair<std::string, Tensor<1, dim>>> points;
      for (unsigned int n = 0; n < 30; ++n)
        {
          Tensor<1, dim> sigma;
          double         smallest = 1e300;
          for (unsigned int i = 0; i + 1 < dim; ++i)
            {
              sigma[i] = random.uniform(0.05, 2.);
              smallest = std::min(smallest, sigma[i]);
            }
          sigma[dim - 1] = -random.uniform(0.05, 0.9) * smallest;
          points.emplace_back("inverted", sigma);
        }
      for (unsigned int n = 0; n < 10; ++n)
        {
          Tensor<1, dim> sigma;
          for (unsigned int i = 0; i < dim; ++i)
            sigma[i] = random.uniform(0.3, 1.5);
          sigma[dim - 1] = -(sigma[dim - 2] - 0.02); // near the kink
          points.emplace_back("near the kink", sigma);
          for (unsigned int i = 0; i < dim; ++i)
            sigma[i] = 0.01 * random.uniform(0.5, 1.);
          points.emplace_back("near F = 0", sigma);
          sigma    = Tensor<1, dim>();
          sigma[0] = random.uniform(0.5, 2.);
          for (unsigned int i = 1; i < dim; ++i)
            sigma[i] = random.uniform(0.02, 0.06) / i;
          points.emplace_back("near rank 1", sigma);
        }
      double max_stress = 0, max_tangent = 0;
      for (const auto &[family, sigma] : points)
        {
          // Keep the difference stencil off the threshold, where the c1
          // tangent jumps.
          bool   near_threshold = false;
          double J              = 1.;
          for (unsigned int i = 0; i < dim; ++i)
            {
              near_threshold |=
                (extension == "c1" && std::abs(sigma[i] - epsilon) < 1e-3);
              J *= sigma[i];
            }
          near_threshold |= (extension == "c2" && std::abs(J - epsilon) < 1e-3);
          if (near_threshold)
            continue;
          const Tensor<2, dim> F =
            at(sigma, random.rotation<dim>(), random.rotation<dim>());
          MaterialPointResponse<dim> r;
          material.evaluate(F, r);
          const double   h = 1e-7 * std::max(1e-2, F.norm());
          Tensor<2, dim> P_fd;
          Tensor<4, dim> C_fd;
          Testing::central_differences(psi, stress, F, h, P_fd, C_fd);
          const double stress_error =
            (r.P - P_fd).norm() / std::max(r.P.norm(), mu);
          const double tangent_error =
            (r.dPdF - C_fd).norm() / std::max(r.dPdF.norm(), mu);
          if (stress_error > 1e-5 || tangent_error > 1e-4)
            std::cerr << "  FD failure (" << family << ") sigma = " << sigma
                      << ": stress " << stress_error << ", tangent "
                      << tangent_error << std::endl;
          max_stress  = std::max(max_stress, stress_error);
          max_tangent = std::max(max_tangent, tangent_error);
        }
      out << "  P = dPsi/dF (finite differences) within 1e-5: "
          << Testing::yes_no(max_stress <= 1e-5) << std::endl;
      out << "  dP/dF = finite differences of P within 1e-4: "
          << Testing::yes_no(max_tangent <= 1e-4) << std::endl;
      std::cerr << entry.name << " " << extension << " dim " << dim
                << ": FD stress " << max_stress << ", tangent " << max_tangent
                << std::endl;
    }
  {
    MaterialPointResponse<dim> r;
    Tensor<1, dim> u = unit_vector<dim>(random), v = unit_vector<dim>(random);
    bool ok = material.evaluate(Tensor<2, dim>(), r) && Testing::is_finite(r);
    ok &= material.evaluate(outer_product(u, v), r) && Testing::is_finite(r);
    out << "  finite at F = 0 and rank-1 F: " << Testing::yes_no(ok)
        << std::endl;
  }

  // 4. Symmetry: sigma permuted and with a pair of signs flipped, in other
  // frames, describes the same state.
  double max_asymmetry = 0;
  for (unsigned int n = 0; n < 30; ++n)
    {
      Tensor<1, dim> sigma, image;
      for (unsigned int i = 0; i < dim; ++i)
        sigma[i] = random.uniform(-1.5, 1.5);
      for (unsigned int i = 0; i < dim; ++i)
        image[i] = sigma[(i + 1) % dim];
      image[0] = -image[0];
      image[1] = -image[1];
      MaterialPointResponse<dim> a, b;
      material.evaluate(
        at(sigma, random.rotation<dim>(), random.rotation<dim>()), a);
      material.evaluate(
        at(image, random.rotation<dim>(), random.rotation<dim>()), b);
      const double scale = std::max({std::abs(a.psi), a.P.norm(), mu});
      max_asymmetry =
        std::max({max_asymmetry,
                  (extension == "ife" ? 0. : std::abs(a.psi - b.psi) / scale),
                  std::abs(a.P.norm() - b.P.norm()) / scale,
                  std::abs(a.dPdF.norm() - b.dPdF.norm()) /
                    std::max(a.dPdF.norm(), mu)});
    }
  out << "  symmetric under permutations and pair sign flips (1e-10): "
      << Testing::yes_no(max_asymmetry <= 1e-10) << std::endl;
}

template <int dim>
void
no_nan(const std::string &extension, Testing::Random &random)
{
  std::vector<HyperelasticMaterial<dim>> materials;
  for (const auto &entry : EnergyRegistry::entries())
    materials.push_back(make<dim>(entry.name, extension));
  unsigned int               n_bad = 0;
  MaterialPointResponse<dim> r;
  for (unsigned int n = 0; n < 100000; ++n)
    {
      Tensor<2, dim> F;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          F[i][j] = random.uniform(-2, 2);
      if (determinant(F) > 0)
        F[0] = -F[0];
      if (n % 1000 == 0)
        F = Tensor<2, dim>();
      n_bad += !(materials[n % materials.size()].evaluate(F, r) &&
                 Testing::is_finite(r));
    }
  Testing::output() << "dim = " << dim << ", extension = " << extension
                    << ": NaN or Inf at " << n_bad
                    << " of 100000 random F with det F <= 0" << std::endl;
}

template <int dim>
void
inversion_curve(const std::string &model)
{
  const std::vector<std::string> extensions = {"none", "c1", "c2"};
  auto                          &out        = Testing::output();
  out << model << ", dim = " << dim
      << ": Psi along F = diag(1, ..., 1, t) for none, c1, c2" << std::endl;
  std::vector<double> previous(3, -1e300);
  bool                grows = true;
  for (int n = 0; n <= 10; ++n)
    {
      const double   t    = 1. - 0.2 * n;
      Tensor<2, dim> F    = unit_symmetric_tensor<dim>();
      F[dim - 1][dim - 1] = t;
      out << "  t = " << std::setw(4) << t;
      for (unsigned int e = 0; e < 3; ++e)
        {
          const auto                 material = make<dim>(model, extensions[e]);
          MaterialPointResponse<dim> r;
          if (material.evaluate(F, r))
            {
              out << "  " << std::setw(12) << r.psi;
              if (e > 0)
                grows &= (r.psi >= previous[e]);
              previous[e] = r.psi;
            }
          else
            out << "  " << std::setw(12) << "undefined";
        }
      out << std::endl;
    }
  out << "  c1 and c2 energies grow as the element inverts: "
      << Testing::yes_no(grows) << std::endl;
}

int
main()
{
  Testing::Random random(2012);
  for (const auto &entry : EnergyRegistry::entries())
    {
      check_derivative_tensors<2>(entry, random);
      check_derivative_tensors<3>(entry, random);
    }
  for (const std::string extension : {"c1", "c2", "ife"})
    for (const auto &entry : EnergyRegistry::entries())
      {
        check<2>(entry, extension, random);
        check<3>(entry, extension, random);
      }
  for (const std::string extension : {"c1", "c2", "ife"})
    {
      no_nan<2>(extension, random);
      no_nan<3>(extension, random);
    }
  inversion_curve<2>("neo_hookean");
  inversion_curve<3>("neo_hookean");
  inversion_curve<3>("fixed_corotated");
}
