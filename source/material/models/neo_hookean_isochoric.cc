// Neo-Hookean energy with an isochoric-volumetric split:
// Psi = mu/2 (J^(-2/d) sum sigma_i^2 - d) + kappa/4 (J^2 - 1 - 2 ln J),
// kappa = lambda + 2 mu / d, so that it linearises to the same Lame moduli.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \frac{\mu}{2}(J^{-2/d}I_1 - d)
     * + \frac{\kappa}{4}(J^2 - 1 - 2\ln J)\f$, \f$\kappa = \lambda + 2\mu/d\f$,
     * defined for J > 0. With \f$a = J^{-2/d}\f$ and
     * \f$c = \mu a I_1/d - \frac{\kappa}{2}(J^2-1)\f$ the gradient is
     * \f$\hat\Psi_i = \mu a\sigma_i - c/\sigma_i\f$, so
     * \f$m_{ij} = \mu a + c/(\sigma_i\sigma_j)\f$ and
     * \f$p_{ij} = \mu a - c/(\sigma_i\sigma_j)\f$; the Hessian is
     * \f$-\frac{2\mu a}{d}(\frac{\sigma_i}{\sigma_j} +
     * \frac{\sigma_j}{\sigma_i})
     * + \frac{2\mu a I_1/d^2 + \kappa J^2}{\sigma_i\sigma_j}
     * + \delta_{ij}(\mu a + c/\sigma_i^2)\f$.
     */
    template <int dim>
    class NeoHookeanIsochoric
      : public PrincipalStretchModel<NeoHookeanIsochoric<dim>, dim>
    {
    public:
      NeoHookeanIsochoric(const ElasticModuli &moduli, const ParameterHandler &)
        : mu(moduli.mu())
        , kappa(moduli.lambda() + 2. * moduli.mu() / dim)
      {}

      static void
      declare_parameters(ParameterHandler &)
      {}

      bool
      is_defined_at(const Tensor<1, dim> &sigma) const override
      {
        double J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        return J > 0;
      }

      std::string
      domain_description() const override
      {
        return "J > 0";
      }

      template <typename Number>
      Number
      value(const Tensor<1, dim, Number> &sigma) const
      {
        using std::log;
        using std::pow;
        Number J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        return 0.5 * mu * (pow(J, -2. / dim) * I1 - double(dim)) +
               0.25 * kappa * (J * J - 1. - 2. * log(J));
      }

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        using std::pow;
        Number J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        const Number a = pow(J, -2. / dim);
        const Number c = mu * a * I1 / double(dim) - 0.5 * kappa * (J * J - 1.);
        const Number cross =
          2. * mu * a * I1 / double(dim * dim) + kappa * J * J;
        for (unsigned int i = 0; i < dim; ++i)
          {
            const Number &si = sigma[i];
            g[i]             = mu * a * si - c / si;
            H[i][i] = -4. * mu * a / double(dim) + cross / (si * si) + mu * a +
                      c / (si * si);
            for (unsigned int j = i + 1; j < dim; ++j)
              {
                const Number &sj = sigma[j];
                H[i][j]          = H[j][i] =
                  -2. * mu * a / double(dim) * (si / sj + sj / si) +
                  cross / (si * sj);
              }
          }
      }

      void
      quotients(const Tensor<1, dim> &sigma,
                const Tensor<1, dim> &,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        double J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        const double a = std::pow(J, -2. / dim);
        const double c = mu * a * I1 / dim - 0.5 * kappa * (J * J - 1.);
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij      = stretch_pair<dim>(k);
            const double product = sigma[ij[0]] * sigma[ij[1]];
            m[k]                 = mu * a + c / product;
            p[k]                 = mu * a - c / product;
          }
      }

      /// With a = J^(-2/d), c = a I1/d, b = kappa (J^2 - 1)/2:
      /// P = mu a F + (b - mu c) F^-T, and
      /// dP_ij/dF_kl = mu a d_ik d_jl - (2 mu a/d)(F_ij F^-T_kl + F^-T_ij F_kl)
      ///   + (kappa J^2 + 2 mu c/d) F^-T_ij F^-T_kl - (b - mu c) F^-T_il
      ///   F^-T_kj.
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override
      {
        J = determinant(F);
        if (!(J > 0))
          return false;
        const double         I1      = scalar_product(F, F);
        const double         a       = std::pow(J, -2. / dim);
        const double         c       = a * I1 / dim;
        const double         b       = 0.5 * kappa * (J * J - 1.);
        const Tensor<2, dim> F_inv_T = transpose(invert(F));
        if (smallest_stretch * smallest_stretch *
              scalar_product(F_inv_T, F_inv_T) >
            1.)
          return false;
        psi = 0.5 * mu * (a * I1 - dim) +
              0.25 * kappa * (J * J - 1. - 2. * std::log(J));
        P = mu * a * F + (b - mu * c) * F_inv_T;
        if (dPdF != nullptr)
          {
            const double cross      = 2. * mu * a / dim;
            const double volumetric = kappa * J * J + 2. * mu * c / dim;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int l = 0; l < dim; ++l)
                    (*dPdF)[i][j][k][l] =
                      (i == k && j == l ? mu * a : 0.) -
                      cross *
                        (F[i][j] * F_inv_T[k][l] + F_inv_T[i][j] * F[k][l]) +
                      volumetric * F_inv_T[i][j] * F_inv_T[k][l] -
                      (b - mu * c) * F_inv_T[i][l] * F_inv_T[k][j];
          }
        return true;
      }

    private:
      const double mu;
      const double kappa;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      NeoHookeanIsochoric,
      "neo_hookean_isochoric",
      "Neo-Hookean with isochoric split, mu/2 (J^(-2/d) sum sigma_i^2 - d) + kappa/4 (J^2 - 1 - 2 ln J), kappa = lambda + 2 mu/d; J > 0 only")
  } // namespace Material
} // namespace InvertibleElasticity
