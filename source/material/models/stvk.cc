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
      quotients(const Tensor<1, dim> &sigma,
                const Tensor<1, dim> &,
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

      /// E = (F^T F - I)/2, S = lambda tr E I + 2 mu E, P = F S, and
      /// dP_ij/dF_kl = d_ik S_lj + lambda F_ij F_kl + mu F_il F_kj
      ///   + mu (F F^T)_ik d_jl. Defined for every F.
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override
      {
        J = determinant(F);
        if (smallest_stretch > 0)
          {
            if (!(J > 0))
              return false;
            const Tensor<2, dim> F_inv = invert(F);
            if (smallest_stretch * smallest_stretch *
                  scalar_product(F_inv, F_inv) >
                1.)
              return false;
          }
        const Tensor<2, dim> I       = unit_symmetric_tensor<dim>();
        const Tensor<2, dim> E       = 0.5 * (transpose(F) * F - I);
        const double         trace_E = trace(E);
        const Tensor<2, dim> S       = lambda * trace_E * I + 2. * mu * E;
        psi = mu * scalar_product(E, E) + 0.5 * lambda * trace_E * trace_E;
        P   = F * S;
        if (dPdF != nullptr)
          {
            const Tensor<2, dim> B = F * transpose(F);
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                for (unsigned int k = 0; k < dim; ++k)
                  for (unsigned int l = 0; l < dim; ++l)
                    (*dPdF)[i][j][k][l] =
                      (i == k ? S[l][j] : 0.) + lambda * F[i][j] * F[k][l] +
                      mu * F[i][l] * F[k][j] + (j == l ? mu * B[i][k] : 0.);
          }
        return true;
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
