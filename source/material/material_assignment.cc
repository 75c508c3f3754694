#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>
#include <invertible_elasticity/material/material_assignment.h>

#include <algorithm>

namespace InvertibleElasticity
{
  namespace Material
  {
    void
    MaterialAssignment::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      MaterialParameters::declare_parameters(prm);
      prm.leave_subsection();
      for (unsigned int k = 1; k <= max_extra_materials; ++k)
        {
          prm.enter_subsection("Material " + std::to_string(k));
          declare_id_list(prm,
                          "Material ids",
                          "Cells with these material ids use this "
                          "material; empty: the subsection is unused. "
                          "Cells with an id listed nowhere use subsection "
                          "Material.");
          MaterialParameters::declare_parameters(prm);
          prm.leave_subsection();
        }
    }



    std::vector<std::string>
    MaterialAssignment::free_on_restart()
    {
      std::vector<std::string> free = {"Material/Tangent projection"};
      for (unsigned int k = 1; k <= max_extra_materials; ++k)
        free.push_back("Material " + std::to_string(k) + "/Tangent projection");
      return free;
    }



    void
    MaterialAssignment::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      default_material.parse_parameters(prm, "Material");
      prm.leave_subsection();
      extra_materials.clear();
      extra_material_sections.clear();
      material_of_id.clear();
      for (unsigned int k = 1; k <= max_extra_materials; ++k)
        {
          const std::string section = "Material " + std::to_string(k);
          prm.enter_subsection(section);
          const auto ids =
            parse_id_list(prm.get("Material ids"), section + "/Material ids");
          if (!ids.empty())
            {
              MaterialParameters material;
              material.parse_parameters(prm, section);
              for (const auto id : ids)
                if (!material_of_id.emplace(id, extra_materials.size()).second)
                  throw InputError(section + "/Material ids: material id " +
                                   std::to_string(id) +
                                   " is listed in two subsections.");
              extra_materials.push_back(material);
              extra_material_sections.push_back(section);
            }
          else
            {
              // An unused subsection's values are checked too.
              MaterialParameters unused;
              unused.parse_parameters(prm, section);
            }
          prm.leave_subsection();
        }
    }



    bool
    MaterialAssignment::any_ife() const
    {
      bool any = (default_material.extension == Extension::ife);
      for (const auto &m : extra_materials)
        any = any || (m.extension == Extension::ife);
      return any;
    }



    double
    MaterialAssignment::max_density() const
    {
      double max = default_material.density;
      for (const auto &m : extra_materials)
        max = std::max(max, m.density);
      return max;
    }



    double
    MaterialAssignment::max_youngs_modulus() const
    {
      double max = default_material.moduli.youngs_modulus;
      for (const auto &m : extra_materials)
        max = std::max(max, m.moduli.youngs_modulus);
      return max;
    }
  } // namespace Material
} // namespace InvertibleElasticity
