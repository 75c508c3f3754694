#ifndef invertible_elasticity_base_expressions_h
#define invertible_elasticity_base_expressions_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  using namespace dealii;

  /**
   * @name The parsing helpers the parts' parameter structs share: muParser
   * vector expressions of x, y, (z,) t, id lists and points. Every failure
   * is an InputError naming the entry.
   */
  /// @{

  /// The constants the expressions know: pi.
  std::map<std::string, double>
  expression_constants();

  /// "x,y,t" or "x,y,z,t": the variables of the expressions.
  std::string
  expression_variables(const unsigned int dim);

  /// Split a vector expression at ';' into exactly @p n_components parts;
  /// throws InputError naming @p entry otherwise.
  std::vector<std::string>
  split_vector_expression(const std::string &expression,
                          const unsigned int n_components,
                          const std::string &entry);

  /// Compile the vector expression (dim components) once, so that a typo
  /// is reported now, naming @p entry, and not in the middle of a run.
  void
  check_vector_expression(const std::string &expression,
                          const unsigned int dim,
                          const std::string &entry);

  /// The vector expression of entry @p name of the current subsection,
  /// checked (when @p check) and reported as @p entry. The declared default
  /// "0; 0; 0" names three components; in 2D it stands for "0; 0".
  std::string
  get_vector_expression(const ParameterHandler &prm,
                        const std::string      &name,
                        const unsigned int      dim,
                        const std::string      &entry,
                        const bool              check = true);

  /// Declare an entry "Boundary ids" or "Material ids": a list of ids in
  /// [0, 254], empty meaning that the subsection is unused.
  void
  declare_id_list(ParameterHandler  &prm,
                  const std::string &name,
                  const std::string &documentation);

  /// The ids of such a list (each once).
  std::vector<types::boundary_id>
  parse_id_list(const std::string &text, const std::string &entry);

  /// A point of @p dim coordinates ("0, 0, 1"); in 2D a third coordinate
  /// may be given as 0 (the 3D default text).
  std::vector<double>
  parse_point(const std::string &text,
              const unsigned int dim,
              const std::string &entry);

  /// @}
} // namespace InvertibleElasticity

#endif
