#ifndef invertible_elasticity_postprocessing_state_summary_h
#define invertible_elasticity_postprocessing_state_summary_h

#include <invertible_elasticity/base/columns.h>

#include <deal.II/lac/vector.h>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Postprocessing
  {
    using namespace dealii;

    /// Reduced quantities of a state, for the progress line, the
    /// statistics and the output.
    struct StateSummary
    {
      /// The stored energy (ElasticTerm's); NaN where it is not defined
      /// (Extension = ife below its threshold, an element the energy
      /// cannot evaluate).
      double elastic_energy = 0.;
      /// Cells with J <= 0 at a quadrature point.
      unsigned int inverted_cells = 0;
      /// Cells with J <= 0 at a vertex (a hexahedron can be inverted at a
      /// corner with J > 0 at all its Gauss points).
      unsigned int inverted_at_vertices = 0;
      unsigned int n_cells              = 0;
      double       min_J                = 0.;
      /// With contact: the barrier energy (part of the potential energy
      /// of the balance), and the contact part's own columns of
      /// statistics.csv (Contact::ContactModel::columns(): what it
      /// computes of the state, by name).
      bool    has_contact    = false;
      double  contact_energy = 0.;
      Columns contact_columns;
    };

    /// "3 of 64 cells are inverted at their quadrature points and 5 at a
    /// vertex".
    std::string
    inverted_verdict(const StateSummary &summary);

    /// The cell fields of the VTU output, by active cell index (entries of
    /// other ranks' cells are zero): at the cell's center J and the signed
    /// singular values, and the inverted flag (J <= 0 at a quadrature
    /// point), the mean energy density, the material id and the rank.
    struct CellFields
    {
      Vector<float>              J, inverted, energy_density, material_id, rank;
      std::vector<Vector<float>> singular_values;
    };

  } // namespace Postprocessing
} // namespace InvertibleElasticity

#endif
