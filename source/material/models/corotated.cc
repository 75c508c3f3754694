// Corotated energy in principal stretches (paper §3.3):
// Psi = mu sum (sigma_i - 1)^2 + lambda/2 (sum (sigma_i - 1))^2.
#include <invertible_elasticity/material/energy_registry.h>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \mu\sum_i(\sigma_i-1)^2
     * + \frac{\lambda}{2}\left(\sum_i(\sigma_i-1)\right)^2\f$, defined for
     * every F, with a kink at \f$\sigma_{d-1} + \sigma_d = 0\f$ (§3.1). Its
     * stress is \f$2\mu(F-R) + \lambda\,\mathrm{tr}(R^TF-I)R\f$, R = UV^T.
     */
    template <int dim>
    class Corotated : public PrincipalStretchEnergy<dim>
    {
    public:
      Corotated(const ElasticModuli &moduli, const ParameterHandler &)
        : mu(moduli.mu())
        , lambda(moduli.lambda())
      {}

      static void
      declare_parameters(ParameterHandler &)
      {}

      template <typename Number>
      Number
      value(const Tensor<1, dim, Number> &sigma) const
      {
        Number squares = 0., trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            squares += (sigma[i] - 1.) * (sigma[i] - 1.);
            trace += sigma[i] - 1.;
          }
        return mu * squares + 0.5 * lambda * trace * trace;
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
        double trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          trace += sigma[i] - 1.;
        d.psi = value(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            d.gradient[i] = 2. * mu * (sigma[i] - 1.) + lambda * trace;
            for (unsigned int j = i; j < dim; ++j)
              d.hessian[i][j] = (i == j ? 2. * mu : 0.) + lambda;
          }
        // Psi_i + Psi_j = 2 mu (sigma_i + sigma_j) + 2 lambda trace - 4 mu:
        // only the constant part is singular at the kink.
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto ij            = stretch_pair<dim>(k);
            d.difference_quotient[k] = 2. * mu;
            d.sum_quotient[k] =
              2. * mu + (2. * lambda * trace - 4. * mu) *
                          clamped_inverse_sum(sigma[ij[0]], sigma[ij[1]]);
          }
      }

    private:
      const double mu;
      const double lambda;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      Corotated,
      "corotated",
      "corotated, mu sum (sigma_i - 1)^2 + lambda/2 (sum (sigma_i - 1))^2; kink at sigma_i + sigma_j = 0")
  } // namespace Material
} // namespace InvertibleElasticity
