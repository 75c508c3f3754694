#ifndef invertible_elasticity_material_principal_stretch_energy_h
#define invertible_elasticity_material_principal_stretch_energy_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <string>

namespace InvertibleElasticity
{
  namespace Material
  {
    using namespace dealii;

    /**
     * Young's modulus and Poisson's ratio with the Lamé parameters they
     * define: \f$\mu = E/(2(1+\nu))\f$, \f$\lambda = E\nu/((1+\nu)(1-2\nu))\f$.
     */
    struct ElasticModuli
    {
      double youngs_modulus = 1.;
      double poissons_ratio = 0.3;

      double
      mu() const
      {
        return youngs_modulus / (2. * (1. + poissons_ratio));
      }

      double
      lambda() const
      {
        return youngs_modulus * poissons_ratio /
               ((1. + poissons_ratio) * (1. - 2. * poissons_ratio));
      }
    };

    /// Number of pairs i < j of singular values: 1 in 2D, 3 in 3D.
    template <int dim>
    constexpr unsigned int n_stretch_pairs = dim *(dim - 1) / 2;

    /// The pair (i, j), i < j, of number @p k: (0,1) in 2D; (0,1), (0,2),
    /// (1,2) in 3D.
    template <int dim>
    constexpr std::array<unsigned int, 2>
    stretch_pair(const unsigned int k)
    {
      return dim == 2 ?
               std::array<unsigned int, 2>{{0, 1}} :
               (k == 0 ? std::array<unsigned int, 2>{{0, 1}} :
                         (k == 1 ? std::array<unsigned int, 2>{{0, 2}} :
                                   std::array<unsigned int, 2>{{1, 2}}));
    }

    /**
     * What the stress and the tangent need from \f$\hat\Psi(\sigma)\f$:
     * the value, the gradient \f$\hat\Psi_i\f$, the Hessian
     * \f$\hat\Psi_{ij}\f$, and per pair i < j the two quotients that make up
     * the 2x2 blocks of \f$\partial P/\partial F\f$ (paper §2):
     * \f$m_{ij} = (\hat\Psi_i - \hat\Psi_j)/(\sigma_i - \sigma_j)\f$, finite
     * at \f$\sigma_i = \sigma_j\f$, and
     * \f$p_{ij} = (\hat\Psi_i + \hat\Psi_j)/(\sigma_i + \sigma_j)\f$.
     */
    template <int dim>
    struct PrincipalStretchDerivatives
    {
      /// False where only a stress is defined (the IFE extrapolation):
      /// then psi is NaN and nothing energy-based may use it.
      bool                                     has_energy = true;
      double                                   psi        = 0.;
      Tensor<1, dim>                           gradient;
      SymmetricTensor<2, dim>                  hessian;
      std::array<double, n_stretch_pairs<dim>> difference_quotient{};
      std::array<double, n_stretch_pairs<dim>> sum_quotient{};
    };

    /**
     * All partial derivatives of \f$\hat\Psi\f$ up to order 4 at one point,
     * as symmetric tensors: what the C1 and C2 extensions need to build
     * their Taylor expansions and the derivatives of those.
     */
    template <int dim>
    struct PrincipalDerivativeTensors
    {
      double         psi = 0.;
      Tensor<1, dim> gradient;
      Tensor<2, dim> hessian;
      Tensor<3, dim> third;
      Tensor<4, dim> fourth;
    };

    /**
     * An isotropic hyperelastic energy density written in the signed
     * principal stretches, \f$\Psi(F) = \hat\Psi(\sigma)\f$ (paper §2).
     *
     * A model implements the value and all derivatives in closed form,
     * including \f$m_{ij}\f$ without dividing by \f$\sigma_i - \sigma_j\f$.
     * Models are registered with INVERTIBLE_ELASTICITY_REGISTER_ENERGY (see
     * energy_registry.h) and created by name.
     */
    template <int dim>
    class PrincipalStretchEnergy
    {
    public:
      virtual ~PrincipalStretchEnergy() = default;

      /**
       * Whether the energy is defined at @p sigma. Models with a logarithm of
       * J are defined only for J > 0; this is checked in Release builds too,
       * because inverted elements are the normal case in this program.
       */
      virtual bool
      is_defined_at(const Tensor<1, dim> &sigma) const;

      /// Where the model is defined, for messages ("J > 0").
      virtual std::string
      domain_description() const;

      /// \f$\hat\Psi(\sigma)\f$.
      virtual double
      energy(const Tensor<1, dim> &sigma) const = 0;

      /// Value, gradient, Hessian and the pair quotients at @p sigma.
      virtual void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &derivatives) const = 0;

      /**
       * Energy, stress and (if @p dPdF is not null) the exact stress
       * derivative straight from F, without an SVD, for models with an
       * invariant form (paper §4.1, "avoiding the SVD"); also J = det F.
       * With @p smallest_stretch > 0 the invariant form may only be used
       * where \f$\sigma_{min} \ge\f$ @p smallest_stretch is certified:
       * \f$\|F^{-1}\|_F \le 1/\f$smallest_stretch, since
       * \f$1/\sigma_{min} = \|F^{-1}\|_2 \le \|F^{-1}\|_F\f$ (in 2D this is
       * \f$J^2 \ge \varepsilon^2 I_1\f$, in 3D \f$J^2 \ge \varepsilon^2
       * I_2\f$). Returns false, computing nothing, where the energy cannot: no
       * invariant form, F outside the model's domain or the certificate not
       * met. The default returns false.
       */
      virtual bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const;

      /**
       * The derivatives up to order @p order (3 or 4) at @p sigma: the
       * model's analytic Hessian differentiated by automatic
       * differentiation (Sacado forward mode, nested for order 4), so that
       * no model has to write third or fourth derivatives by hand.
       */
      virtual void
      derivative_tensors(const Tensor<1, dim>            &sigma,
                         const unsigned int               order,
                         PrincipalDerivativeTensors<dim> &tensors) const;
    };

    /**
     * \f$1/(\sigma_i+\sigma_j)\f$ with \f$|\sigma_i+\sigma_j|\f$ clamped from
     * below by 1e-6, keeping its sign: the sum quotient \f$p_{ij}\f$ of an
     * energy with a kink at \f$\sigma_i = -\sigma_j\f$ (paper §3.1) is
     * unbounded there, and the clamp keeps it finite.
     */
    inline double
    clamped_inverse_sum(const double sigma_i, const double sigma_j)
    {
      constexpr double smallest = 1e-6;
      const double     sum      = sigma_i + sigma_j;
      return sum >= 0 ? 1. / std::max(sum, smallest) :
                        1. / std::min(sum, -smallest);
    }
  } // namespace Material
} // namespace InvertibleElasticity

#endif
