#ifndef invertible_elasticity_base_input_error_h
#define invertible_elasticity_base_input_error_h

#include <deal.II/base/exceptions.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  /**
   * An error the user caused and can fix: a bad parameter, a malformed input
   * line, a missing file. The program prints its message as one line and
   * exits with a non-zero status; the message names the entry or the line.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The "additional information" of a deal.II exception (e.g. a parse
  /// error of ParameterHandler or GridIn) on one line, for an InputError.
  std::string
  single_line_message(const dealii::ExceptionBase &exception);

  /// The comma-separated numbers of @p text; throws InputError naming
  /// @p entry (e.g. "Geometry/Lower corner") at the first word that is not
  /// a number.
  std::vector<double>
  parse_numbers(const std::string &text, const std::string &entry);
} // namespace InvertibleElasticity

#endif
