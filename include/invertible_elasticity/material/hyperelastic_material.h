#ifndef invertible_elasticity_material_hyperelastic_material_h
#define invertible_elasticity_material_hyperelastic_material_h

#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/material/material_parameters.h>
#include <invertible_elasticity/material/principal_stretch_energy.h>

#include <memory>

namespace InvertibleElasticity
{
  namespace Material
  {
    /// Everything one material point evaluation yields.
    template <int dim>
    struct MaterialPointResponse
    {
      /// Whether svd was computed: not where the energy's invariant form
      /// was used instead (see PrincipalStretchEnergy::evaluate_without_svd).
      bool                       has_svd = true;
      Kinematics::SignedSVD<dim> svd;
      /// \f$J = \det F = \sigma_1\cdots\sigma_d\f$.
      double J = 0.;
      /// Whether an energy is defined at F (not where the IFE extension
      /// extrapolates the stress).
      bool has_energy = true;
      /// Energy density \f$\Psi(F)\f$; NaN where has_energy is false.
      double psi = 0.;
      /// First Piola-Kirchhoff stress \f$P =
      /// U\,\mathrm{diag}(\hat\Psi_i)V^T\f$.
      Tensor<2, dim> P;
      /// \f$\partial P_{ij}/\partial F_{kl}\f$, projected if requested.
      Tensor<4, dim> dPdF;
    };

    /**
     * An isotropic hyperelastic material given by a principal-stretch energy:
     * energy density, first Piola-Kirchhoff stress and its derivative at a
     * deformation gradient, through the rotation-variant SVD (paper §2).
     */
    template <int dim>
    class HyperelasticMaterial
    {
    public:
      HyperelasticMaterial(
        std::shared_ptr<const PrincipalStretchEnergy<dim>> energy,
        const TangentProjection                            projection);

      /// The material described by @p parameters (model from the registry);
      /// @p prm is positioned in the Material subsection.
      static HyperelasticMaterial<dim>
      create(const MaterialParameters &parameters, const ParameterHandler &prm);

      /**
       * Evaluate at @p F. Returns false, leaving only `svd` and `J` set,
       * where the energy is not defined (e.g. J <= 0 for Neo-Hookean).
       * The tangent is computed only if @p compute_tangent. Where the
       * energy has an invariant form that applies at F, and no projected
       * tangent is asked for, no SVD is computed (has_svd is false); the
       * results agree with the SVD path to round-off.
       */
      bool
      evaluate(const Tensor<2, dim>       &F,
               MaterialPointResponse<dim> &response,
               const bool                  compute_tangent = true) const;

      const PrincipalStretchEnergy<dim> &
      get_energy() const;

      TangentProjection
      get_tangent_projection() const;

    private:
      std::shared_ptr<const PrincipalStretchEnergy<dim>> energy;
      TangentProjection                                  projection;
    };

    /**
     * \f$\partial P/\partial F\f$ from the SVD and the principal derivatives:
     * \f$\sum_{kl}A_{kl}D_k\otimes D_l + \sum_{i<j} m_{ij}T_{ij}\otimes T_{ij}
     * + p_{ij}L_{ij}\otimes L_{ij}\f$ with \f$D_k = u_kv_k^T\f$,
     * \f$T_{ij}, L_{ij} = (u_iv_j^T \pm u_jv_i^T)/\sqrt2\f$: the eigenvector
     * form of the block structure (paper §2).
     * With TangentProjection::blocks the negative eigenvalues of A and the
     * negative \f$m_{ij}, p_{ij}\f$ are replaced by zero. Every entry of
     * @p dPdF is written.
     */
    template <int dim>
    void
    principal_stress_derivative(const Kinematics::SignedSVD<dim>       &svd,
                                const PrincipalStretchDerivatives<dim> &d,
                                const TangentProjection projection,
                                Tensor<4, dim>         &dPdF);
  } // namespace Material
} // namespace InvertibleElasticity

#endif
