// Fixed corotated energy ("corotational correction", paper §3.3):
// Psi = mu sum (sigma_i - 1)^2 + lambda/2 (J - 1)^2.
#include <invertible_elasticity/material/energy_registry.h>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \mu\sum_i(\sigma_i-1)^2 + \frac{\lambda}{2}(J-1)^2\f$,
     * defined for every F. With \f$J_i = \partial J/\partial\sigma_i\f$ and
     * \f$J_{ij} = \partial^2 J/\partial\sigma_i\partial\sigma_j\f$ (1 in 2D,
     * the third stretch in 3D): \f$J_i - J_j = -(\sigma_i-\sigma_j)J_{ij}\f$
     * and \f$J_i + J_j = (\sigma_i+\sigma_j)J_{ij}\f$ give the quotients.
     */
    template <int dim>
    class FixedCorotated : public PrincipalStretchEnergy<dim>
    {
    public:
      FixedCorotated(const ElasticModuli &moduli, const ParameterHandler &)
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
        Number squares = 0., J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            squares += (sigma[i] - 1.) * (sigma[i] - 1.);
            J *= sigma[i];
          }
        return mu * squares + 0.5 * lambda * (J - 1.) * (J - 1.);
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
        // J_i and J_ij without dividing by sigma (which may vanish).
        Tensor<1, dim> J_i;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J_i[i] = 1.;
            for (unsigned int k = 0; k < dim; ++k)
              if (k != i)
                J_i[i] *= sigma[k];
          }
        const auto J_ij = [&](const unsigned int i, const unsigned int j) {
          return dim == 2 ? 1. : sigma[3 - i - j];
        };

        d.psi = value(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            d.gradient[i] =
              2. * mu * (sigma[i] - 1.) + lambda * (J - 1.) * J_i[i];
            d.hessian[i][i] = 2. * mu + lambda * J_i[i] * J_i[i];
            for (unsigned int j = i + 1; j < dim; ++j)
              d.hessian[i][j] =
                lambda * (J_i[i] * J_i[j] + (J - 1.) * J_ij(i, j));
          }
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij          = stretch_pair<dim>(k);
            const double c           = lambda * (J - 1.) * J_ij(ij[0], ij[1]);
            d.difference_quotient[k] = 2. * mu - c;
            d.sum_quotient[k] =
              2. * mu + c -
              4. * mu * clamped_inverse_sum(sigma[ij[0]], sigma[ij[1]]);
          }
      }

    private:
      const double mu;
      const double lambda;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      FixedCorotated,
      "fixed_corotated",
      "fixed corotated, mu sum (sigma_i - 1)^2 + lambda/2 (J - 1)^2")
  } // namespace Material
} // namespace InvertibleElasticity
