// The materials of the body by material id, in every tangent variant.

#include <invertible_elasticity/solid/material_table.h>

#include <algorithm>

namespace InvertibleElasticity
{
  namespace Solid
  {
    template <int dim>
    MaterialTable<dim>::MaterialTable(
      const Material::MaterialAssignment &assignment,
      ParameterHandler                   &prm)
    {
      auto add = [&](const Material::MaterialParameters &m,
                     const std::string                  &section) {
        prm.enter_subsection(section);
        configured.push_back(
          Material::HyperelasticMaterial<dim>::create(m, prm));
        // The twin with the projected tangent, for Tangent projection =
        // adaptive (for the other settings it equals the material).
        Material::MaterialParameters blocks = m;
        if (m.adaptive_projection)
          blocks.tangent_projection = Material::TangentProjection::blocks;
        projected.push_back(
          Material::HyperelasticMaterial<dim>::create(blocks, prm));
        // The twin with the exact tangent, for the Newton's finish with
        // Tangent projection = blocks.
        Material::MaterialParameters none = m;
        none.tangent_projection           = Material::TangentProjection::none;
        exact.push_back(Material::HyperelasticMaterial<dim>::create(none, prm));
        prm.leave_subsection();
        any_blocks = any_blocks || m.tangent_projection ==
                                     Material::TangentProjection::blocks;
        any_adaptive = any_adaptive || m.adaptive_projection;
        all_energies = all_energies && m.extension != Material::Extension::ife;
        largest_modulus = std::max(largest_modulus, m.moduli.youngs_modulus);
        densities.push_back(m.density);
      };
      add(assignment.default_material, "Material");
      for (unsigned int k = 0; k < assignment.extra_materials.size(); ++k)
        add(assignment.extra_materials[k],
            assignment.extra_material_sections[k]);
      for (const auto &[id, k] : assignment.material_of_id)
        entry_of_id[id] = k + 1;
    }



    template <int dim>
    unsigned int
    MaterialTable<dim>::index(const types::material_id id) const
    {
      const auto entry = entry_of_id.find(id);
      return entry == entry_of_id.end() ? 0 : entry->second;
    }



    template <int dim>
    const Material::HyperelasticMaterial<dim> &
    MaterialTable<dim>::material(const types::material_id id,
                                 const TangentVariant     variant) const
    {
      const unsigned int k = index(id);
      switch (variant)
        {
          case TangentVariant::projected:
            return projected[k];
          case TangentVariant::exact:
            return exact[k];
          case TangentVariant::configured:
            break;
        }
      return configured[k];
    }



    template <int dim>
    double
    MaterialTable<dim>::density(const types::material_id id) const
    {
      return densities[index(id)];
    }



    template <int dim>
    double
    MaterialTable<dim>::max_density() const
    {
      return *std::max_element(densities.begin(), densities.end());
    }



    template class MaterialTable<2>;
    template class MaterialTable<3>;
  } // namespace Solid
} // namespace InvertibleElasticity
