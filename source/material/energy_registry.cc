#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/registry.h>
#include <invertible_elasticity/material/energy_registry.h>

#include <algorithm>

namespace InvertibleElasticity
{
  namespace Material
  {
    namespace EnergyRegistry
    {
      namespace
      {
        using Registry = NamedRegistry<EnergyEntry>;
      } // namespace



      bool
      register_energy(const EnergyEntry &entry)
      {
        return Registry::add(entry, "energy");
      }



      std::vector<EnergyEntry>
      entries()
      {
        return Registry::entries();
      }



      std::string
      selection_pattern()
      {
        return Registry::selection_pattern();
      }



      std::string
      documentation()
      {
        std::string text;
        for (const auto &entry : Registry::entries())
          text += "\n" + entry.name + ": " + entry.description;
        return text;
      }



      void
      declare_parameters(ParameterHandler &prm)
      {
        for (const auto &entry : Registry::entries())
          entry.declare_parameters(prm);
      }



      template <int dim>
      std::unique_ptr<PrincipalStretchEnergy<dim>>
      create(const std::string      &name,
             const ElasticModuli    &moduli,
             const ParameterHandler &prm)
      {
        for (const auto &entry : Registry::entries())
          if (entry.name == name)
            {
              if constexpr (dim == 2)
                return entry.create_2d(moduli, prm);
              else
                return entry.create_3d(moduli, prm);
            }
        throw InputError("Material/Model: unknown model '" + name +
                         "'; the registered models are " + selection_pattern() +
                         ".");
      }

      template std::unique_ptr<PrincipalStretchEnergy<2>>
      create<2>(const std::string &,
                const ElasticModuli &,
                const ParameterHandler &);
      template std::unique_ptr<PrincipalStretchEnergy<3>>
      create<3>(const std::string &,
                const ElasticModuli &,
                const ParameterHandler &);
    } // namespace EnergyRegistry



    template <int dim>
    bool
    PrincipalStretchEnergy<dim>::is_defined_at(const Tensor<1, dim> &) const
    {
      return true;
    }



    template <int dim>
    std::string
    PrincipalStretchEnergy<dim>::domain_description() const
    {
      return "every F";
    }

    template <int dim>
    void
    PrincipalStretchEnergy<dim>::derivative_tensors(
      const Tensor<1, dim> &,
      const unsigned int,
      PrincipalDerivativeTensors<dim> &) const
    {
      // Only the registered base models have them; an extension of an
      // extension is not a configuration the program can build.
      throw InternalError("Third and fourth derivatives are available "
                          "for the registered base models only.");
    }

    template <int dim>
    bool
    PrincipalStretchEnergy<dim>::evaluate_without_svd(const Tensor<2, dim> &,
                                                      const double,
                                                      double &,
                                                      double &,
                                                      Tensor<2, dim> &,
                                                      Tensor<4, dim> *) const
    {
      return false;
    }

    template class PrincipalStretchEnergy<2>;
    template class PrincipalStretchEnergy<3>;
  } // namespace Material
} // namespace InvertibleElasticity
