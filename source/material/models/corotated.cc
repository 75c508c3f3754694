// Corotated energy in principal stretches (paper §3.3):
// Psi = mu sum (sigma_i - 1)^2 + lambda/2 (sum (sigma_i - 1))^2.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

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
    class Corotated : public PrincipalStretchModel<Corotated<dim>, dim>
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

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        Number trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          trace += sigma[i] - 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            g[i] = 2. * mu * (sigma[i] - 1.) + lambda * trace;
            for (unsigned int j = 0; j < dim; ++j)
              H[i][j] = (i == j ? 2. * mu : 0.) + lambda;
          }
      }

      // Psi_i + Psi_j = 2 mu (sigma_i + sigma_j) + 2 lambda trace - 4 mu:
      // only the constant part is singular at the kink.
      void
      quotients(const Tensor<1, dim> &sigma,
                const Tensor<1, dim> &,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        double trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          trace += sigma[i] - 1.;
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto ij = stretch_pair<dim>(k);
            m[k]          = 2. * mu;
            p[k]          = 2. * mu + (2. * lambda * trace - 4. * mu) *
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
