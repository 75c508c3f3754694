// Fixed corotated energy ("corotational correction", paper §3.3):
// Psi = mu sum (sigma_i - 1)^2 + lambda/2 (J - 1)^2.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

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
    class FixedCorotated
      : public PrincipalStretchModel<FixedCorotated<dim>, dim>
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

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        Number J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        const Tensor<1, dim, Number> J_i = volume_gradient(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            g[i]    = 2. * mu * (sigma[i] - 1.) + lambda * (J - 1.) * J_i[i];
            H[i][i] = 2. * mu + lambda * J_i[i] * J_i[i];
            for (unsigned int j = i + 1; j < dim; ++j)
              {
                const Number J_ij = volume_mixed_derivative(sigma, i, j);
                H[i][j]           = H[j][i] =
                  lambda * (J_i[i] * J_i[j] + (J - 1.) * J_ij);
              }
          }
      }

      void
      quotients(const Tensor<1, dim> &sigma,
                const Tensor<1, dim> &,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        double J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij   = stretch_pair<dim>(k);
            const double J_ij = volume_mixed_derivative(sigma, ij[0], ij[1]);
            const double c    = lambda * (J - 1.) * J_ij;
            m[k]              = 2. * mu - c;
            p[k]              = 2. * mu + c -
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
