// Neo-Hookean energy with an isochoric-volumetric split:
// Psi = mu/2 (J^(-2/d) sum sigma_i^2 - d) + kappa/4 (J^2 - 1 - 2 ln J),
// kappa = lambda + 2 mu / d, so that it linearises to the same Lame moduli.
#include <invertible_elasticity/material/energy_registry.h>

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
     * \f$p_{ij} = \mu a - c/(\sigma_i\sigma_j)\f$.
     */
    template <int dim>
    class NeoHookeanIsochoric : public PrincipalStretchEnergy<dim>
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
        Number J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        return 0.5 * mu * (std::pow(J, -2. / dim) * I1 - double(dim)) +
               0.25 * kappa * (J * J - 1. - 2. * std::log(J));
      }

      double
      energy(const Tensor<1, dim> &sigma) const override
      {
        return value(sigma);
      }

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override
      {
        double J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        const double a     = std::pow(J, -2. / dim);
        const double c     = mu * a * I1 / dim - 0.5 * kappa * (J * J - 1.);
        const double cross = 2. * mu * a * I1 / (dim * dim) + kappa * J * J;
        d.psi              = value(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            const double si = sigma[i];
            d.gradient[i]   = mu * a * si - c / si;
            // H_ij = -(2 mu a/d)(s_i/s_j + s_j/s_i) + cross/(s_i s_j)
            //        + delta_ij (mu a + c/s_i^2).
            d.hessian[i][i] =
              -4. * mu * a / dim + cross / (si * si) + mu * a + c / (si * si);
            for (unsigned int j = i + 1; j < dim; ++j)
              {
                const double sj = sigma[j];
                d.hessian[i][j] =
                  -2. * mu * a / dim * (si / sj + sj / si) + cross / (si * sj);
              }
          }
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij          = stretch_pair<dim>(k);
            const double product     = sigma[ij[0]] * sigma[ij[1]];
            d.difference_quotient[k] = mu * a + c / product;
            d.sum_quotient[k]        = mu * a - c / product;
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
