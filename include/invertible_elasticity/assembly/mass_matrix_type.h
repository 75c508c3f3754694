#ifndef invertible_elasticity_assembly_mass_matrix_type_h
#define invertible_elasticity_assembly_mass_matrix_type_h

namespace InvertibleElasticity
{
  namespace Assembly
  {
    /// `Time integration/Mass matrix`: how the mass matrix is integrated.
    enum class MassMatrixType
    {
      /// Diagonal, by HRZ scaling of the consistent diagonal (positive for
      /// every element, quadratic ones included).
      lumped,
      consistent
    };
  } // namespace Assembly
} // namespace InvertibleElasticity

#endif
