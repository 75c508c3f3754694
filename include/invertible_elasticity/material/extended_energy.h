#ifndef invertible_elasticity_material_extended_energy_h
#define invertible_elasticity_material_extended_energy_h

#include <invertible_elasticity/material/principal_stretch_energy.h>

#include <memory>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * The paper's C1 extension (§4.1, the box form): with
     * \f$S = \{i : \sigma_i < \varepsilon\}\f$, \f$\Delta_i = \sigma_i -
     * \varepsilon\f$ and \f$\sigma^c\f$ the stretches clamped to
     * \f$\varepsilon\f$,
     * \f$\hat\Psi_{ext}(\sigma) = \sum_{T\subseteq S}
     * \partial^{|T|}\hat\Psi/\prod_{i\in T}\partial\sigma_i(\sigma^c)
     * \prod_{i\in T}\Delta_i + \frac{k}{2}\sum_{i\in S}\Delta_i^2\f$.
     * Energy and stress are continuous across \f$\sigma_i = \varepsilon\f$,
     * the stress derivative jumps. Where no stretch is below the threshold
     * the base energy is used unchanged.
     */
    template <int dim>
    class ExtendedEnergyC1 : public PrincipalStretchEnergy<dim>
    {
    public:
      ExtendedEnergyC1(std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
                       const double threshold,
                       const double stiffness);

      std::string
      domain_description() const override;

      double
      energy(const Tensor<1, dim> &sigma) const override;

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override;

      /// The base model's invariant form where \f$\sigma_{min} \ge
      /// \varepsilon\f$ is certified without an SVD: J > 0 and
      /// \f$J^2 \ge \varepsilon^2 I_1\f$ in 2D (\f$\sigma_{min} =
      /// J/\sigma_{max} \ge J/\sqrt{I_1}\f$), \f$J^2 \ge \varepsilon^2 I_2\f$
      /// in 3D (\f$\sigma_{min} = J/(\sigma_a\sigma_b) \ge J/\sqrt{I_2}\f$).
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override;

    private:
      /// Value, gradient and Hessian of the extended energy.
      void
      extended(const Tensor<1, dim> &sigma,
               double               &psi,
               Tensor<1, dim>       &g,
               Tensor<2, dim>       &H) const;

      std::shared_ptr<const PrincipalStretchEnergy<dim>> base;
      const double                                       epsilon;
      const double                                       k;
    };

    /**
     * The paper's C2 extension (§4.2): for \f$J < \varepsilon\f$, with
     * \f$d = \sigma - (1,\dots,1)\f$, s the smallest root in (0, 1] of
     * \f$\prod_i(1 + s d_i) = \varepsilon\f$ and \f$q = (1,\dots,1) + s d\f$
     * on the surface \f$J = \varepsilon\f$,
     * \f$\hat\Psi_{ext}(\sigma) = \hat\Psi(q) +
     * \nabla\hat\Psi(q)\cdot(\sigma-q)
     * + \frac12(\sigma-q)^T\nabla^2\hat\Psi(q)(\sigma-q)\f$ (note the sign:
     * ../shared/PAPER-NOTES.md). Energy, stress and stress derivative are
     * continuous across \f$J = \varepsilon\f$. The stress needs the third
     * derivatives of \f$\hat\Psi\f$ at q and the tangent the fourth, both by
     * automatic differentiation of the model's Hessian, and the first and
     * second derivatives of s(\f$\sigma\f$) by implicit differentiation.
     */
    template <int dim>
    class ExtendedEnergyC2 : public PrincipalStretchEnergy<dim>
    {
    public:
      ExtendedEnergyC2(std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
                       const double threshold);

      std::string
      domain_description() const override;

      double
      energy(const Tensor<1, dim> &sigma) const override;

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override;

      /// The base model's invariant form where J >= epsilon.
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override;

    private:
      void
      extended(const Tensor<1, dim> &sigma,
               double               &psi,
               Tensor<1, dim>       &g,
               Tensor<2, dim>       &H) const;

      std::shared_ptr<const PrincipalStretchEnergy<dim>> base;
      const double                                       epsilon;
    };

    /**
     * The stress-only extension of the invertible-FEM papers (Irving, Teran
     * and Fedkiw 2004; Teran et al. 2005), the baseline of the paper's §5.1,
     * on the same threshold surface \f$J = \varepsilon\f$ as the C2
     * extension: below it, with q the projection of \f$\sigma\f$ onto the
     * surface along the ray to the rest state,
     * \f$\hat P(\sigma) = \nabla\hat\Psi(q) + \nabla^2\hat\Psi(q)(\sigma -
     * q)\f$, and the stress derivative is that of the base at q ("derivative
     * clamping"). There is no energy below the surface: has_energy is false
     * and psi is NaN there.
     */
    template <int dim>
    class StressExtensionIFE : public PrincipalStretchEnergy<dim>
    {
    public:
      StressExtensionIFE(
        std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
        const double                                       threshold);

      std::string
      domain_description() const override;

      /// NaN where the stress is extrapolated (no energy is defined there).
      double
      energy(const Tensor<1, dim> &sigma) const override;

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override;

      /// The base model's invariant form where J >= epsilon.
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override;

    private:
      std::shared_ptr<const PrincipalStretchEnergy<dim>> base;
      const double                                       epsilon;
    };

    /**
     * The point q on the surface \f$J = \varepsilon\f$ along the ray from the
     * rest state (1, ..., 1) through @p sigma, q = 1 + s (sigma - 1), and s,
     * the smallest root in (0, 1] of \f$\prod_i(1 + s d_i) = \varepsilon\f$.
     * Requires J(sigma) < epsilon < 1.
     */
    template <int dim>
    double
    threshold_surface_parameter(const Tensor<1, dim> &sigma,
                                const double          epsilon);
  } // namespace Material
} // namespace InvertibleElasticity

#endif
