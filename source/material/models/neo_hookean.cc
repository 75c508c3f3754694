// Compressible Neo-Hookean energy in principal stretches (paper §3.4):
// Psi = mu/2 (sum sigma_i^2 - d) - mu ln J + lambda/2 (ln J)^2.
#include <invertible_elasticity/material/principal_stretch_model.templates.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * \f$\hat\Psi = \frac{\mu}{2}(\sum_i\sigma_i^2 - d) - \mu\ln J
     * + \frac{\lambda}{2}(\ln J)^2\f$, defined for J > 0. With
     * \f$c = \lambda\ln J - \mu\f$: \f$\hat\Psi_i = \mu\sigma_i +
     * c/\sigma_i\f$, \f$m_{ij} = \mu - c/(\sigma_i\sigma_j)\f$, \f$p_{ij} = \mu
     * + c/(\sigma_i\sigma_j)\f$. Its stress is \f$\mu(F - F^{-T}) + \lambda\ln
     * J\,F^{-T}\f$.
     */
    template <int dim>
    class NeoHookean : public PrincipalStretchModel<NeoHookean<dim>, dim>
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
        using std::log;
        Number J = 1., I1 = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          {
            J *= sigma[i];
            I1 += sigma[i] * sigma[i];
          }
        const Number log_J = log(J);
        return 0.5 * mu * (I1 - double(dim)) - mu * log_J +
               0.5 * lambda * log_J * log_J;
      }

      template <typename Number>
      void
      gradient_and_hessian(const Tensor<1, dim, Number> &sigma,
                           Tensor<1, dim, Number>       &g,
                           Tensor<2, dim, Number>       &H) const
      {
        using std::log;
        Number J = 1.;
        for (unsigned int i = 0; i < dim; ++i)
          J *= sigma[i];
        const Number c = lambda * log(J) - mu;
        for (unsigned int i = 0; i < dim; ++i)
          {
            g[i]    = mu * sigma[i] + c / sigma[i];
            H[i][i] = mu + (lambda - c) / (sigma[i] * sigma[i]);
            for (unsigned int j = i + 1; j < dim; ++j)
              H[i][j] = H[j][i] = lambda / (sigma[i] * sigma[j]);
          }
      }

      // c = lambda ln J - mu recovered from the gradient,
      // c = sigma_0 (Psi_0 - mu sigma_0), saves a logarithm per point.
      void
      quotients(const Tensor<1, dim>                     &sigma,
                const Tensor<1, dim>                     &gradient,
                std::array<double, n_stretch_pairs<dim>> &m,
                std::array<double, n_stretch_pairs<dim>> &p) const
      {
        const double c = sigma[0] * (gradient[0] - mu * sigma[0]);
        for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
          {
            const auto   ij      = stretch_pair<dim>(k);
            const double product = sigma[ij[0]] * sigma[ij[1]];
            m[k]                 = mu - c / product;
            p[k]                 = mu + c / product;
          }
      }

      /// P = mu (F - F^-T) + lambda ln J F^-T, and its derivative
      /// mu d_ik d_jl + (mu - lambda ln J) F^-T_il F^-T_kj
      /// + lambda F^-T_ij F^-T_kl.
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
        const double         log_J   = std::log(J);
        const Tensor<2, dim> F_inv_T = transpose(invert(F));
        if (smallest_stretch * smallest_stretch *
              scalar_product(F_inv_T, F_inv_T) >
            1.)
          return false;
        psi = 0.5 * mu * (scalar_product(F, F) - dim) - mu * log_J +
              0.5 * lambda * log_J * log_J;
        P = mu * (F - F_inv_T) + lambda * log_J * F_inv_T;
        if (dPdF != nullptr)
          {
            const double a = mu - lambda * log_J;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int l = 0; l < dim; ++l)
                    (*dPdF)[i][j][k][l] =
                      (i == k && j == l ? mu : 0.) +
                      a * F_inv_T[i][l] * F_inv_T[k][j] +
                      lambda * F_inv_T[i][j] * F_inv_T[k][l];
          }
        return true;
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
