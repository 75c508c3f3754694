// Stable Neo-Hookean energy of Smith, de Goes and Kim, "Stable Neo-Hookean
// Flesh Simulation", ACM Trans. Graph. 37(2), 2018, in principal stretches:
// Psi = mu'/2 (I_C - d) - mu'/2 ln(I_C + 1) + lambda'/2 (J - alpha)^2,
// with I_C = sum sigma_i^2, J = prod sigma_i (minus its value at rest,
// so that Psi(I) = 0). It is finite for every F,
// inverted or not, and needs no extension.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \frac{\mu'}{2}(I_C - d) - \frac{\mu'}{2}\ln(I_C + 1) +
     * \frac{\lambda'}{2}(J - \alpha)^2\f$.
     *
     * The constants follow from two conditions (derived here for any
     * dimension d; the paper gives d = 3):
     * - rest stability, P(I) = 0: \f$\mu' - \mu'/(d+1) + \lambda'(1 -
     *   \alpha) = 0\f$, so \f$\alpha = 1 + \frac{d}{d+1}\frac{\mu'}
     *   {\lambda'}\f$ (3D: 1 + 3μ'/(4λ'));
     * - the linearization at F = I equals linear elasticity with the
     *   Lamé parameters μ, λ of Young's modulus and Poisson's ratio:
     *   expanding Ψ(I + εH) to second order gives \f$\frac{\mu'
     *   d}{4(d+1)}(|H|^2 + \mathrm{tr}H^2) + (\frac{\lambda'}{2} +
     *   \frac{\mu'}{(d+1)^2} - \frac{\mu' d}{2(d+1)})(\mathrm{tr}H)^2\f$, so
     *   \f$\mu' = \frac{d+1}{d}\mu\f$ and \f$\lambda' = \lambda +
     *   \frac{(d+2)(d-1)}{(d+1)^2}\mu'\f$ (3D: μ' = 4μ/3, λ' = λ + 5μ/6, the
     *   paper's values; 2D: μ' = 3μ/2, λ' = λ + 2μ/3).
     *
     * With \f$q = 1/(I_C+1)\f$, \f$J_i = \partial J/\partial\sigma_i\f$,
     * \f$J_{ij}\f$ (1 in 2D, the third stretch in 3D):
     * \f$\hat\Psi_i = \mu'(1-q)\sigma_i + \lambda'(J-\alpha)J_i\f$,
     * \f$\hat\Psi_{ii} = \mu'(1-q) + 2\mu' q^2\sigma_i^2 + \lambda' J_i^2\f$,
     * \f$\hat\Psi_{ij} = 2\mu' q^2\sigma_i\sigma_j + \lambda'(J_iJ_j +
     * (J-\alpha)J_{ij})\f$, and, from \f$J_i \mp J_j = \mp(\sigma_i \mp
     * \sigma_j)J_{ij}\f$, the quotients \f$m_{ij} = \mu'(1-q) -
     * \lambda'(J-\alpha)J_{ij}\f$, \f$p_{ij} = \mu'(1-q) +
     * \lambda'(J-\alpha)J_{ij}\f$, free of divisions.
     */
    template <int dim>
    class StableNeoHookean
      : public PrincipalStretchModel<StableNeoHookean<dim>, dim>
    {
    public:
      StableNeoHookean(const ElasticModuli &moduli, const ParameterHandler &)
        : mu((dim + 1.) / dim * moduli.mu())
        , lambda(moduli.lambda() +
                 (dim + 2.) * (dim - 1.) / ((dim + 1.) * (dim + 1.)) * mu)
        , alpha(1. + dim / (dim + 1.) * mu / lambda)
        , psi_at_rest(-0.5 * mu * std::log(dim + 1.) +
                      0.5 * lambda * (1. - alpha) * (1. - alpha))
      {}

      static void
      declare_parameters(ParameterHandler &)
      {}

      template <typename Number>
      Number
      value(const Tensor<1, dim, Number> &sigma) const
      {
        using std::log;
        Number I_C = 0., J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            I_C += sigma[i] * sigma[i];
            J *= sigma[i];
          }
        return 0.5 * mu * (I_C - double(dim)) - 0.5 * mu * log(I_C + 1.) +
               0.5 * lambda * (J - alpha) * (J - alpha) - psi_at_rest;
      }

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        Number I_C = 0., J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            I_C += sigma[i] * sigma[i];
            J *= sigma[i];
          }
        const Number                 q   = 1. / (I_C + 1.);
        const Tensor<1, dim, Number> J_i = volume_gradient(sigma);
        for (unsigned int i = 0; i < dim; ++i)
          {
            g[i]    = mu * (1. - q) * sigma[i] + lambda * (J - alpha) * J_i[i];
            H[i][i] = mu * (1. - q) + 2. * mu * q * q * sigma[i] * sigma[i] +
                      lambda * J_i[i] * J_i[i];
            for (unsigned int j = i + 1; j < dim; ++j)
              {
                const Number J_ij = volume_mixed_derivative(sigma, i, j);
                H[i][j]           = H[j][i] =
                  2. * mu * q * q * sigma[i] * sigma[j] +
                  lambda * (J_i[i] * J_i[j] + (J - alpha) * J_ij);
              }
          }
      }

      void
      quotients(const Tensor<1, dim> &sigma,
                const Tensor<1, dim> &,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        double I_C = 0., J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            I_C += sigma[i] * sigma[i];
            J *= sigma[i];
          }
        const double shear = mu * (1. - 1. / (I_C + 1.));
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij   = stretch_pair<dim>(k);
            const double J_ij = volume_mixed_derivative(sigma, ij[0], ij[1]);
            const double c    = lambda * (J - alpha) * J_ij;
            m[k]              = shear - c;
            p[k]              = shear + c;
          }
      }

    private:
      /// The paper's mu' and lambda' (see above), not those of E and nu.
      const double mu;
      const double lambda;
      const double alpha;
      /// Psi(I) of the formula, subtracted so that the rest state has zero
      /// energy like every other model (energies and balances compare).
      const double psi_at_rest;
    };

    INVERTIBLE_ELASTICITY_REGISTER_ENERGY(
      StableNeoHookean,
      "stable_neo_hookean",
      "stable Neo-Hookean (Smith, de Goes, Kim 2018), mu'/2 (I_C - d) - mu'/2 ln(I_C + 1) + lambda'/2 (J - alpha)^2 with mu', lambda' matching E and nu at rest; every F, no extension needed")
  } // namespace Material
} // namespace InvertibleElasticity
