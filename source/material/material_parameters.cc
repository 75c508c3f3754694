#include <invertible_elasticity/base/input_error.h>
#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/material_parameters.h>

namespace InvertibleElasticity
{
  namespace Material
  {
    void
    MaterialParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Model",
        "neo_hookean",
        Patterns::Selection(EnergyRegistry::selection_pattern()),
        "The energy density written in the principal stretches. "
        "The registered models:" +
          EnergyRegistry::documentation());
      prm.declare_entry("Young's modulus",
                        "1e6",
                        Patterns::Double(0),
                        "Young's modulus E of the material in Pa; must be "
                        "positive.");
      prm.declare_entry("Poisson's ratio",
                        "0.3",
                        Patterns::Double(0, 0.5),
                        "Poisson's ratio nu (dimensionless), 0 <= nu < 0.5. "
                        "The Lame parameters are mu = E/(2(1+nu)) and "
                        "lambda = E nu/((1+nu)(1-2nu)).");
      prm.declare_entry(
        "Tangent projection",
        "none",
        Patterns::Selection("none|blocks"),
        "none: the exact stress derivative dP/dF. blocks: clamp the negative "
        "eigenvalues of the blocks of dP/dF in the SVD frame to zero, which "
        "makes it positive semidefinite (for conjugate gradients).");
      EnergyRegistry::declare_parameters(prm);
    }



    void
    MaterialParameters::parse_parameters(const ParameterHandler &prm)
    {
      model                 = prm.get("Model");
      moduli.youngs_modulus = prm.get_double("Young's modulus");
      moduli.poissons_ratio = prm.get_double("Poisson's ratio");
      if (!(moduli.youngs_modulus > 0))
        throw InputError("Material/Young's modulus: must be positive, got " +
                         prm.get("Young's modulus") + ".");
      if (!(moduli.poissons_ratio >= 0 && moduli.poissons_ratio < 0.5))
        throw InputError(
          "Material/Poisson's ratio: must lie in [0, 0.5) (0.5 is "
          "incompressible, which these models cannot represent), got " +
          prm.get("Poisson's ratio") + ".");
      const std::string projection = prm.get("Tangent projection");
      tangent_projection = (projection == "blocks" ? TangentProjection::blocks :
                                                     TangentProjection::none);
    }
  } // namespace Material
} // namespace InvertibleElasticity
