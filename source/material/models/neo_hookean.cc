// Compressible Neo-Hookean energy in principal stretches (paper §3.4):
// Psi = mu/2 (sum sigma_i^2 - d) - mu ln J + lambda/2 (ln J)^2.
#include <invertible_elasticity/material/energy_registry.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \frac{\mu}{2}(\sum_i\sigma_i^2 - d) - \mu\ln J
     * + \frac{\lambda}{2}(\ln J)^2\f$, defined for J > 0. Its stress is
     * \f$\mu(F - F^{-T}) + \lambda\ln J\,F^{-T}\f$.
     */
    template <int dim>
    class NeoHookean : public PrincipalStretchEnergy<dim>
    {
    public:
      NeoHookean(const ElasticModuli &moduli, const ParameterHandler &)
        : mu(moduli.mu())
        , lambda(moduli.lambda())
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
        const Number log_J = std::log(J);
        return 0.5 * mu * (I1 - double(dim)) - mu * log_J +
               0.5 * lambda * log_J * log_J;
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
        double J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        const double log_J = std::log(J);
        const double c     = lambda * log_J - mu;
        d.psi              = value(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            d.gradient[i]   = mu * sigma[i] + c / sigma[i];
            d.hessian[i][i] = mu + (lambda - c) / (sigma[i] * sigma[i]);
            for (unsigned int j = i + 1; j < dim; ++j)
              d.hessian[i][j] = lambda / (sigma[i] * sigma[j]);
          }
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij          = stretch_pair<dim>(k);
            const double product     = sigma[ij[0]] * sigma[ij[1]];
            d.difference_quotient[k] = mu - c / product;
            d.sum_quotient[k]        = mu + c / product;
          }
      }

    private:
      const double mu;
      const double lambda;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      NeoHookean,
      "neo_hookean",
      "compressible Neo-Hookean, mu/2 (sum sigma_i^2 - d) - mu ln J + lambda/2 (ln J)^2; J > 0 only")
  } // namespace Material
} // namespace InvertibleElasticity
