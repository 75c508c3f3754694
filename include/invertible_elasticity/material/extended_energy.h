#ifndef invertible_elasticity_material_extended_energy_h
#define invertible_elasticity_material_extended_energy_h

#include <invertible_elasticity/material/principal_stretch_energy.h>

#include <memory>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * What the energy-based extensions share: the base model wherever the
     * threshold is not crossed (bit for bit), the extension's value,
     * gradient and Hessian where it is, and the pair quotients of the
     * extended gradient computed without cancellation.
     */
    template <int dim>
    class ExtendedEnergy : public PrincipalStretchEnergy<dim>
    {
    public:
      ExtendedEnergy(std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
                     const double threshold);

      std::string
      domain_description() const override;

      double
      energy(const Tensor<1, dim> &sigma) const override;

      void
      evaluate(const Tensor<1, dim>             &sigma,
               PrincipalStretchDerivatives<dim> &d) const override;

    protected:
      /// Whether @p sigma lies beyond the threshold.
      virtual bool
      is_extended(const Tensor<1, dim> &sigma) const = 0;

      /// Value, gradient and Hessian of the extension at @p sigma.
      virtual void
      extended(const Tensor<1, dim> &sigma,
               double               &psi,
               Tensor<1, dim>       &G,
               Tensor<2, dim>       &H) const = 0;

      std::shared_ptr<const PrincipalStretchEnergy<dim>> base;
      const double                                       epsilon;

    private:
      /// The Hessian at @p sigma, of the base or of the extension.
      Tensor<2, dim>
      hessian(const Tensor<1, dim> &sigma) const;
    };

    /**
     * The paper's C1 extension (§4.1, the box form): with
     * \f$S = \{i : \sigma_i < \varepsilon\}\f$, \f$\Delta_i = \sigma_i -
     * \varepsilon\f$ and \f$\sigma^c\f$ the stretches clamped to
     * \f$\varepsilon\f$,
     * \f$\hat\Psi_{ext}(\sigma) = \sum_{T\subseteq S}
     * \partial^{|T|}\hat\Psi/\prod_{i\in T}\partial\sigma_i(\sigma^c)
     * \prod_{i\in T}\Delta_i + \frac{k}{2}\sum_{i\in S}\Delta_i^2\f$.
     * Energy and stress are continuous across \f$\sigma_i = \varepsilon\f$,
     * the stress derivative jumps.
     */
    template <int dim>
    class ExtendedEnergyC1 : public ExtendedEnergy<dim>
    {
    public:
      ExtendedEnergyC1(std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
                       const double threshold,
                       const double stiffness);

      /// The base model's invariant form where \f$\sigma_{min} \ge
      /// \varepsilon\f$ is certified without an SVD (see the base class).
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override;

    protected:
      bool
      is_extended(const Tensor<1, dim> &sigma) const override;

      void
      extended(const Tensor<1, dim> &sigma,
               double               &psi,
               Tensor<1, dim>       &G,
               Tensor<2, dim>       &H) const override;

    private:
      const double k;
    };

    /**
     * The paper's C2 extension (§4.2): for \f$J < \varepsilon\f$, with
     * \f$d = \sigma - (1,\dots,1)\f$, s the smallest root in (0, 1] of
     * \f$\prod_i(1 + s d_i) = \varepsilon\f$ and \f$q = (1,\dots,1) + s d\f$
     * on the surface \f$J = \varepsilon\f$,
     * \f$\hat\Psi_{ext}(\sigma) = \hat\Psi(q) +
     * \nabla\hat\Psi(q)\cdot(\sigma-q)
     * + \frac12(\sigma-q)^T\nabla^2\hat\Psi(q)(\sigma-q)\f$ (the Taylor
     * polynomial about q: the paper's "+ h u.grad" with u pointing from
     * sigma towards (1, ..., 1) needs a minus, since sigma - q = -h u). Energy,
     * stress and stress derivative are continuous across \f$J = \varepsilon\f$.
     * The stress needs the third derivatives of \f$\hat\Psi\f$ at q and the
     * tangent the fourth, both by automatic differentiation of the model's
     * Hessian, and the first and second derivatives of s(\f$\sigma\f$) by
     * implicit differentiation.
     */
    template <int dim>
    class ExtendedEnergyC2 : public ExtendedEnergy<dim>
    {
    public:
      ExtendedEnergyC2(std::shared_ptr<const PrincipalStretchEnergy<dim>> base,
                       const double threshold);

      /// The base model's invariant form where J >= epsilon.
      bool
      evaluate_without_svd(const Tensor<2, dim> &F,
                           const double          smallest_stretch,
                           double               &J,
                           double               &psi,
                           Tensor<2, dim>       &P,
                           Tensor<4, dim>       *dPdF) const override;

    protected:
      bool
      is_extended(const Tensor<1, dim> &sigma) const override;

      void
      extended(const Tensor<1, dim> &sigma,
               double               &psi,
               Tensor<1, dim>       &G,
               Tensor<2, dim>       &H) const override;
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
