#ifndef invertible_elasticity_material_principal_stretch_model_templates_h
#define invertible_elasticity_material_principal_stretch_model_templates_h

// Included only by the model files in source/material/models/: it brings in
// Sacado, whose templates are expensive to compile.

#include <invertible_elasticity/material/energy_registry.h>

#include <deal.II/differentiation/ad/sacado_math.h>
#include <deal.II/differentiation/ad/sacado_number_types.h>
#include <deal.II/differentiation/ad/sacado_product_types.h>

#include <Sacado.hpp>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * The derivatives of J = prod sigma_k that models in J use (fixed
     * corotated, Stable Neo-Hookean), without dividing by a stretch (which
     * may vanish): J_i = prod_{k != i} sigma_k, and J_ij (i != j) = 1 in
     * 2D, the third stretch in 3D.
     */
    template <int dim, typename Number>
    Tensor<1, dim, Number>
    volume_gradient(const Tensor<1, dim, Number> &sigma)
    {
      Tensor<1, dim, Number> J_i;
      for (unsigned int i = 0; i < dim; ++i)
        {
          J_i[i] = 1.;
          for (unsigned int k = 0; k < dim; ++k)
            if (k != i)
              J_i[i] *= sigma[k];
        }
      return J_i;
    }

    /// See volume_gradient(); @p i != @p j.
    template <int dim, typename Number>
    Number
    volume_mixed_derivative(const Tensor<1, dim, Number> &sigma,
                            const unsigned int            i,
                            const unsigned int            j)
    {
      return dim == 2 ? Number(1.) : sigma[3 - i - j];
    }

    /**
     * The part of every principal-stretch model that follows from three
     * functions the model writes (the curiously recurring template pattern):
     *
     * - `template <typename Number> Number value(const Tensor<1, dim, Number>
     * &)`,
     * - `template <typename Number> void gradient_and_hessian(const
     *   Tensor<1, dim, Number> &, Tensor<1, dim, Number> &, Tensor<2, dim,
     *   Number> &)`, the analytic first and second derivatives,
     * - `void quotients(const Tensor<1, dim> &, std::array<double,
     *   n_stretch_pairs<dim>> &m, std::array<double, n_stretch_pairs<dim>>
     * &p)`, the pair quotients in closed form.
     *
     * The analytic functions are templates so that Sacado can differentiate
     * the Hessian once (order 3) or twice (order 4).
     */
    template <typename Model, int dim>
    class PrincipalStretchModel : public PrincipalStretchEnergy<dim>
    {
    public:
      double
      energy(const Tensor<1, dim> &sigma) const override
      {
        return model().value(sigma);
      }

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override
      {
        Tensor<2, dim> H;
        d.has_energy = true;
        d.psi        = model().value(sigma);
        model().gradient_and_hessian(sigma, d.gradient, H);
        d.hessian = symmetrize(H);
        model().quotients(sigma,
                          d.gradient,
                          d.difference_quotient,
                          d.sum_quotient);
      }

      void
      derivative_tensors(const Tensor<1, dim>            &sigma,
                         const unsigned int               order,
                         PrincipalDerivativeTensors<dim> &D) const override
      {
        D.psi = model().value(sigma);
        if (order <= 3)
          {
            using AD1 = Sacado::Fad::SFad<double, dim>;
            Tensor<1, dim, AD1> s, g;
            Tensor<2, dim, AD1> H;
            for (unsigned int i = 0; i < dim; ++i)
              s[i] = AD1(dim, i, sigma[i]);
            model().gradient_and_hessian(s, g, H);
            D.fourth = Tensor<4, dim>();
            for (unsigned int i = 0; i < dim; ++i)
              {
                D.gradient[i] = g[i].val();
                for (unsigned int j = 0; j < dim; ++j)
                  {
                    D.hessian[i][j] = H[i][j].val();
                    for (unsigned int k = 0; k < dim; ++k)
                      D.third[i][j][k] = H[i][j].dx(k);
                  }
              }
          }
        else
          {
            using AD1 = Sacado::Fad::SFad<double, dim>;
            using AD2 = Sacado::Fad::SFad<AD1, dim>;
            Tensor<1, dim, AD2> s, g;
            Tensor<2, dim, AD2> H;
            for (unsigned int i = 0; i < dim; ++i)
              s[i] = AD2(dim, i, AD1(dim, i, sigma[i]));
            model().gradient_and_hessian(s, g, H);
            for (unsigned int i = 0; i < dim; ++i)
              {
                D.gradient[i] = g[i].val().val();
                for (unsigned int j = 0; j < dim; ++j)
                  {
                    D.hessian[i][j] = H[i][j].val().val();
                    for (unsigned int k = 0; k < dim; ++k)
                      {
                        D.third[i][j][k] = H[i][j].dx(k).val();
                        for (unsigned int l = 0; l < dim; ++l)
                          D.fourth[i][j][k][l] = H[i][j].dx(k).dx(l);
                      }
                  }
              }
          }
      }

    private:
      const Model &
      model() const
      {
        return static_cast<const Model &>(*this);
      }
    };
  } // namespace Material
} // namespace InvertibleElasticity

#endif
