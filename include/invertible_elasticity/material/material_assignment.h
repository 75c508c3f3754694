#ifndef invertible_elasticity_material_material_assignment_h
#define invertible_elasticity_material_material_assignment_h

#include <invertible_elasticity/material/material_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Material
  {
    using namespace dealii;

    /**
     * Which material each cell has: `subsection Material` for every
     * material id listed nowhere else, and `subsection Material k`
     * (k = 1..max_extra_materials) for the ids of its `Material ids`.
     */
    struct MaterialAssignment
    {
      /// Largest number of extra `Material k` subsections.
      static constexpr unsigned int max_extra_materials = 3;

      /// The material of every id not in material_of_id.
      MaterialParameters default_material;
      /// Index into extra_materials of each listed material id.
      std::map<types::material_id, unsigned int> material_of_id;
      std::vector<MaterialParameters>            extra_materials;
      /// The subsection ("Material k") each of extra_materials comes from.
      std::vector<std::string> extra_material_sections;

      /// Declare `subsection Material` and `subsection Material k`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them (an unused `Material k` is checked too);
      /// throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);

      /// The entries a restart may change (Parameters::physics): every
      /// section's `Tangent projection`, which changes the Newton
      /// directions but not the equilibria.
      static std::vector<std::string>
      free_on_restart();

      /// Whether any material uses `Extension = ife` (no energy).
      bool
      any_ife() const;
      /// The largest density and Young's modulus of the materials.
      double
      max_density() const;
      double
      max_youngs_modulus() const;
    };
  } // namespace Material
} // namespace InvertibleElasticity

#endif
