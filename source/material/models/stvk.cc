// Saint Venant-Kirchhoff energy in principal stretches:
// Psi = mu/4 sum (sigma_i^2 - 1)^2 + lambda/8 (sum (sigma_i^2 - 1))^2,
// i.e. mu |E|^2 + lambda/2 (tr E)^2 with E = (F^T F - I)/2.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \frac{\mu}{4}\sum_i(\sigma_i^2-1)^2
     * + \frac{\lambda}{8}\left(\sum_i(\sigma_i^2-1)\right)^2\f$, defined for
     * every F and smooth: a polynomial in \f$\sigma\f$ whose quotients are
     * polynomials too.
     */
    template <int dim>
    class StVenantKirchhoff
      : public PrincipalStretchModel<StVenantKirchhoff<dim>, dim>
    {
    public:
      StVenantKirchhoff(const ElasticModuli &moduli, const ParameterHandler &)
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
            const Number e = sigma[i] * sigma[i] - 1.;
            squares += e * e;
            trace += e;
          }
        return 0.25 * mu * squares + 0.125 * lambda * trace * trace;
      }

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        Number trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          trace += sigma[i] * sigma[i] - 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            const Number &si = sigma[i];
            g[i]    = mu * (si * si - 1.) * si + 0.5 * lambda * trace * si;
            H[i][i] = mu * (3. * si * si - 1.) + 0.5 * lambda * trace +
                      lambda * si * si;
            for (unsigned int j = i + 1; j < dim; ++j)
              H[i][j] = H[j][i] = lambda * si * sigma[j];
          }
      }

      void
      quotients(const Tensor<1, dim>                     &sigma,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        double trace = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          trace += sigma[i] * sigma[i] - 1.;
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij = stretch_pair<dim>(k);
            const double a = sigma[ij[0]], b = sigma[ij[1]];
            m[k] = mu * (a * a + a * b + b * b - 1.) + 0.5 * lambda * trace;
            p[k] = mu * (a * a - a * b + b * b - 1.) + 0.5 * lambda * trace;
          }
      }

    private:
      const double mu;
      const double lambda;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      StVenantKirchhoff,
      "stvk",
      "Saint Venant-Kirchhoff, mu/4 sum (sigma_i^2 - 1)^2 + lambda/8 (sum (sigma_i^2 - 1))^2")
  } // namespace Material
} // namespace InvertibleElasticity
