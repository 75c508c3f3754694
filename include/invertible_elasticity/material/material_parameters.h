#ifndef invertible_elasticity_material_material_parameters_h
#define invertible_elasticity_material_material_parameters_h

#include <invertible_elasticity/material/principal_stretch_energy.h>

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace InvertibleElasticity
{
  namespace Material
  {
    /**
     * How the stress derivative is made usable for conjugate gradients
     * (paper §2): `none` keeps the exact \f$\partial P/\partial F\f$,
     * `blocks` clamps the negative eigenvalues of the 3x3 (2x2 in 2D) block
     * A and of each 2x2 block B_ij to zero, which makes it positive
     * semidefinite.
     */
    enum class TangentProjection
    {
      none,
      blocks
    };

    /**
     * How the energy is continued into (nearly) inverted configurations:
     * not at all, by the paper's C1 (§4.1) or C2 (§4.2) extension of the
     * energy, or by the stress-only extension of the invertible-FEM papers
     * (the paper's §5.1 baseline).
     */
    enum class Extension
    {
      none,
      c1,
      c2,
      ife
    };

    /**
     * The entries of `subsection Material`: the model's name, the elastic
     * moduli and the tangent projection.
     */
    struct MaterialParameters
    {
      std::string       model = "neo_hookean";
      ElasticModuli     moduli;
      TangentProjection tangent_projection = TangentProjection::none;
      /// `Tangent projection = adaptive`: tangent_projection is none, and a
      /// simulation falls back to the blocks projection where Newton needs
      /// it.
      bool      adaptive_projection = false;
      Extension extension           = Extension::none;
      /// The threshold epsilon (paper: 0.4 for c1, 0.9 for c2 and ife).
      double threshold = 0.;
      /// k/E, the stiffness of the C1 extension's quadratic term per Young's
      /// modulus (paper: 20).
      double c1_stiffness = 20.;
      /// Mass density in kg/m^3 (reference configuration).
      double density = 1000.;

      /// Declare the entries in the current subsection, including every
      /// registered model's own entries.
      static void
      declare_parameters(ParameterHandler &prm);

      /// Read the entries from the current subsection; throws InputError
      /// naming the entry (as "section/entry") for impossible values (E <= 0,
      /// nu outside [0, 0.5)).
      void
      parse_parameters(const ParameterHandler &prm,
                       const std::string      &section = "Material");
    };
  } // namespace Material
} // namespace InvertibleElasticity

#endif
