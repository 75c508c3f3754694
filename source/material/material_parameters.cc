#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/material_parameters.h>

#include <cmath>
#include <cstdlib>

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
        Patterns::Selection("none|blocks|adaptive"),
        "none: the exact stress derivative dP/dF. blocks: clamp the negative "
        "eigenvalues of the blocks of dP/dF in the SVD frame to zero, which "
        "makes it positive semidefinite (for conjugate gradients). "
        "adaptive (simulations with Method = newton): the exact derivative, "
        "and the projected one only for a Newton iteration whose direction "
        "is not a descent direction or whose linear solve fails; elsewhere "
        "as none.");
      prm.declare_entry(
        "Extension",
        "none",
        Patterns::Selection("none|c1|c2|ife"),
        "How the energy continues into inverted configurations. none: the "
        "model as it is (the Neo-Hookean models are undefined for J <= 0). "
        "c1: the paper's C1 extension (sec. 4.1), a Taylor expansion in every "
        "principal stretch below the threshold plus k/2 (stretch - "
        "threshold)^2; energy and stress continuous. c2: the paper's C2 "
        "extension (sec. 4.2), the second-order Taylor expansion from the "
        "surface J = threshold along the ray to the rest state; energy, "
        "stress and stress derivative continuous. ife: the stress-only "
        "extension of the invertible-FEM papers on the surface J = "
        "threshold (the paper's sec. 5.1 baseline); no energy below it.");
      prm.declare_entry(
        "Threshold",
        "default",
        Patterns::Anything(),
        "The threshold epsilon of the extension, a number in [1e-6, 1): a "
        "principal stretch for c1, a volume ratio J for c2 and ife (below "
        "1e-6 the base energy's derivatives there leave the range where "
        "the extension can be evaluated in double precision). "
        "default: the paper's values, 0.4 for c1 and 0.9 for c2 and ife.");
      prm.declare_entry("C1 stiffness",
                        "20",
                        Patterns::Double(0),
                        "k / E, the stiffness of the quadratic term of the C1 "
                        "extension as a multiple of Young's modulus "
                        "(dimensionless; the paper uses 20).");
      prm.declare_entry("Density",
                        "1000",
                        Patterns::Double(0),
                        "Mass density in kg/m^3 in the reference "
                        "configuration (inertia, gravity); must be positive.");
      EnergyRegistry::declare_parameters(prm);
    }



    void
    MaterialParameters::parse_parameters(const ParameterHandler &prm,
                                         const std::string      &section)
    {
      model                 = prm.get("Model");
      moduli.youngs_modulus = prm.get_double("Young's modulus");
      moduli.poissons_ratio = prm.get_double("Poisson's ratio");
      if (!(moduli.youngs_modulus > 0))
        throw InputError(section + "/Young's modulus: must be positive, got " +
                         prm.get("Young's modulus") + ".");
      // Energies, stresses and their squares (norms) must stay far from
      // the range of a double; no material in any unit system comes near.
      if (!(moduli.youngs_modulus >= 1e-100 && moduli.youngs_modulus <= 1e100))
        throw InputError(section +
                         "/Young's modulus: " + prm.get("Young's modulus") +
                         " lies outside [1e-100, 1e100], where energies and "
                         "stiffnesses overflow or underflow a double; use "
                         "other units.");
      if (!(moduli.poissons_ratio >= 0 && moduli.poissons_ratio < 0.5))
        throw InputError(
          section +
          "/Poisson's ratio: must lie in [0, 0.5) (0.5 is "
          "incompressible, which these models cannot represent), got " +
          prm.get("Poisson's ratio") + ".");
      const std::string extension_name = prm.get("Extension");
      extension = parse_selection<Extension>(extension_name,
                                             {{"none", Extension::none},
                                              {"c1", Extension::c1},
                                              {"c2", Extension::c2},
                                              {"ife", Extension::ife}},
                                             section + "/Extension");
      const std::string threshold_text = prm.get("Threshold");
      if (threshold_text == "default")
        threshold = (extension == Extension::c1 ? 0.4 : 0.9);
      else
        {
          bool number = true;
          try
            {
              threshold = parse_number(threshold_text, section + "/Threshold");
            }
          catch (const InputError &)
            {
              // Reported below, with what the entry may hold.
              number = false;
            }
          if (!number || !(threshold >= 1e-6 && threshold < 1))
            throw InputError(section +
                             "/Threshold: must be 'default' or a "
                             "number in [1e-6, 1), got '" +
                             threshold_text + "'.");
        }
      c1_stiffness = prm.get_double("C1 stiffness");
      if (extension == Extension::c1 &&
          !(c1_stiffness * moduli.youngs_modulus <= 1e100))
        throw InputError(section + "/C1 stiffness: " + prm.get("C1 stiffness") +
                         " x Young's modulus exceeds 1e100, where the "
                         "extension's energy overflows a double.");
      density = prm.get_double("Density");
      if (!(density > 0) || !std::isfinite(density))
        throw InputError(section + "/Density: must be positive, got " +
                         prm.get("Density") + ".");
      if (!(density >= 1e-100 && density <= 1e100))
        throw InputError(section + "/Density: " + prm.get("Density") +
                         " lies outside [1e-100, 1e100], where masses and "
                         "loads overflow or underflow a double; use other "
                         "units.");
      const std::string projection = prm.get("Tangent projection");
      if (projection != "none" && projection != "blocks" &&
          projection != "adaptive")
        throw InputError(section + "/Tangent projection: unknown value '" +
                         projection + "'.");
      tangent_projection = (projection == "blocks" ? TangentProjection::blocks :
                                                     TangentProjection::none);
      adaptive_projection = (projection == "adaptive");
    }
  } // namespace Material
} // namespace InvertibleElasticity
