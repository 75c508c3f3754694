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
      quotients(const Tensor<1, dim>                     &sigma,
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
