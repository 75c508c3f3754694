#ifndef invertible_elasticity_solid_material_table_h
#define invertible_elasticity_solid_material_table_h

#include <invertible_elasticity/material/hyperelastic_material.h>
#include <invertible_elasticity/material/material_assignment.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solid
  {
    using namespace dealii;

    /**
     * Which tangent of a material a request asks for: the one its `Tangent
     * projection` entry configures, the blocks projection (`Tangent
     * projection = adaptive` once the Newton has seen an indefinite
     * tangent), or the exact one (the Newton's finish after the blocks
     * projection converged linearly). The nonlinear problem chooses
     * (TimeIntegration::IncrementalProblem, through the assembly request);
     * the table holds each material in every variant.
     */
    enum class TangentVariant
    {
      configured,
      projected,
      exact
    };

    /**
     * The materials of the body by material id: `subsection Material` for
     * every id no `Material k` names, each with its density and in every
     * TangentVariant, and what the program needs to know about all of
     * them together (whether every one has an energy, the largest Young's
     * modulus, the largest density, the projection settings).
     */
    template <int dim>
    class MaterialTable
    {
    public:
      /// The materials of @p assignment (@p prm holds the models' own
      /// entries).
      MaterialTable(const Material::MaterialAssignment &assignment,
                    ParameterHandler                   &prm);

      /// The material of the cells with material id @p id, with the
      /// tangent @p variant.
      const Material::HyperelasticMaterial<dim> &
      material(const types::material_id id,
               const TangentVariant variant = TangentVariant::configured) const;

      /// The density of the cells with material id @p id (kg/m^3).
      double
      density(const types::material_id id) const;

      /// The largest density of any material (kg/m^3).
      double
      max_density() const;

      /// The largest Young's modulus of any material (Pa): the scale of
      /// stresses for tolerances and the barrier's default stiffness.
      double
      max_youngs_modulus() const
      {
        return largest_modulus;
      }

      /// Whether every material has an energy (none is the stress-only
      /// IFE): the tangent is symmetric and the Newton minimizes.
      bool
      energy_defined() const
      {
        return all_energies;
      }

      /// Whether any material has `Tangent projection = adaptive`.
      bool
      adaptive_projection() const
      {
        return any_adaptive;
      }

      /// Whether any material has `Tangent projection = blocks`.
      bool
      blocks_projection() const
      {
        return any_blocks;
      }

    private:
      unsigned int
      index(const types::material_id id) const;

      /// Per entry (the default material first, then `Material k`): the
      /// material as configured, with the blocks projection, exact.
      std::vector<Material::HyperelasticMaterial<dim>> configured;
      std::vector<Material::HyperelasticMaterial<dim>> projected;
      std::vector<Material::HyperelasticMaterial<dim>> exact;
      std::vector<double>                              densities;
      std::map<types::material_id, unsigned int>       entry_of_id;
      bool                                             all_energies    = true;
      bool                                             any_adaptive    = false;
      bool                                             any_blocks      = false;
      double                                           largest_modulus = 0.;
    };
  } // namespace Solid
} // namespace InvertibleElasticity

#endif
