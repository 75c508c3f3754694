#ifndef invertible_elasticity_material_energy_registry_h
#define invertible_elasticity_material_energy_registry_h

#include <invertible_elasticity/material/principal_stretch_energy.h>

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Material
  {
    /// Creates a model for one dimension from the moduli and the parameters
    /// (positioned in the Material subsection).
    template <int dim>
    using EnergyFactory = std::function<
      std::unique_ptr<PrincipalStretchEnergy<dim>>(const ElasticModuli &,
                                                   const ParameterHandler &)>;

    /// One registered energy: its name in `set Model`, a description, the
    /// declaration of its own parameters (if any) and its factories.
    struct EnergyEntry
    {
      std::string                             name;
      std::string                             description;
      std::function<void(ParameterHandler &)> declare_parameters;
      EnergyFactory<2>                        create_2d;
      EnergyFactory<3>                        create_3d;
    };

    /**
     * The registry of principal-stretch energies, filled at load time by
     * INVERTIBLE_ELASTICITY_REGISTER_ENERGY (the pattern of ASPECT's plugin
     * registry): adding a model is writing one file.
     */
    namespace EnergyRegistry
    {
      /// Register a model; the name must be new. Returns true.
      bool
      register_energy(const EnergyEntry &entry);

      /// All registered models, sorted by name.
      std::vector<EnergyEntry>
      entries();

      /// "name1|name2|...", for Patterns::Selection.
      std::string
      selection_pattern();

      /// One line per model: "name: description".
      std::string
      documentation();

      /// Declare every model's own parameters in the current subsection.
      void
      declare_parameters(ParameterHandler &prm);

      /// Create the model called @p name; throws for an unknown name.
      template <int dim>
      std::unique_ptr<PrincipalStretchEnergy<dim>>
      create(const std::string      &name,
             const ElasticModuli    &moduli,
             const ParameterHandler &prm);
    } // namespace EnergyRegistry
  }   // namespace Material
} // namespace InvertibleElasticity

/**
 * Instantiate the class template @p classname for dim = 2 and 3 and register
 * it under @p name with @p description. The class needs a constructor
 * (const ElasticModuli &, const ParameterHandler &) and a static
 * declare_parameters(ParameterHandler &).
 */
#define INVERTIBLE_ELASTICITY_REGISTER_ENERGY(classname, name, description) \
  template class classname<2>;                                              \
  template class classname<3>;                                              \
  namespace                                                                 \
  {                                                                         \
    const bool classname##_is_registered =                                  \
      ::InvertibleElasticity::Material::EnergyRegistry::register_energy(    \
        {name,                                                              \
         description,                                                       \
         &classname<2>::declare_parameters,                                 \
         [](const ::InvertibleElasticity::Material::ElasticModuli &moduli,  \
            const ::dealii::ParameterHandler                      &prm) {                        \
           return std::unique_ptr<                                          \
             ::InvertibleElasticity::Material::PrincipalStretchEnergy<2>>(  \
             new classname<2>(moduli, prm));                                \
         },                                                                 \
         [](const ::InvertibleElasticity::Material::ElasticModuli &moduli,  \
            const ::dealii::ParameterHandler                      &prm) {                        \
           return std::unique_ptr<                                          \
             ::InvertibleElasticity::Material::PrincipalStretchEnergy<3>>(  \
             new classname<3>(moduli, prm));                                \
         }});                                                               \
  }

#endif
