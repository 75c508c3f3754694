#ifndef invertible_elasticity_base_errors_h
#define invertible_elasticity_base_errors_h

#include <deal.II/base/exceptions.h>

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  /*
   * The program's exception scheme. Three kinds of failure are expected and
   * reported as one line with their own exit status (README): input the
   * user can fix (InputError, 1), a solve that does not converge
   * (SolverFailure, 4), a file that cannot be written (OutputError, 5).
   * Everything else (deal.II's Assert/AssertThrow, std::bad_alloc, ...) is a
   * bug and ends as an "internal error" (3). Solvers catch only
   * SolverFailure from the problems they call; no exception crosses a
   * SUNDIALS callback (each one records it and returns an error code).
   */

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

  /**
   * A solve that did not converge: a linear solver past its iteration
   * limit, a nonlinear solve that failed, a time step that failed after the
   * allowed step halvings. Recoverable inside a solver (a shorter step may
   * work); at the top it ends the run with exit status 4.
   */
  class SolverFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// A file or folder of the results that cannot be written, created or
  /// renamed; the message names it (exit status 5).
  class OutputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// A run that finished but whose result fails a requirement its
  /// parameter file states (Output/Require no inverted elements): the
  /// results are not published (they stay in FOLDER.partial, an earlier
  /// FOLDER is left as it was), the exit status is 6.
  class RequirementFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /// The value of @p choices named @p text (the value of a selection
  /// entry); throws InputError naming @p entry for any other text, so that
  /// no selection falls back to a default silently.
  template <typename Enum>
  Enum
  parse_selection(const std::string                               &text,
                  const std::vector<std::pair<std::string, Enum>> &choices,
                  const std::string                               &entry)
  {
    for (const auto &[name, value] : choices)
      if (text == name)
        return value;
    throw InputError(entry + ": unknown value '" + text + "'.");
  }

  /**
   * Captures what is written to std::cerr while it lives. deal.II's
   * FunctionParser prints muParser's five-line report of a syntax error to
   * std::cerr before it throws; the program reports the error itself, on
   * one line.
   */
  class CaptureStandardError
  {
  public:
    CaptureStandardError();
    ~CaptureStandardError();
    CaptureStandardError(const CaptureStandardError &) = delete;
    CaptureStandardError &
    operator=(const CaptureStandardError &) = delete;

  private:
    std::stringstream captured;
    std::streambuf   *original;
  };

  /// The "additional information" of a deal.II exception (e.g. a parse
  /// error of ParameterHandler or GridIn) on one line, for an InputError.
  std::string
  single_line_message(const dealii::ExceptionBase &exception);

  /// The number @p text (spaces around it allowed) as strtod reads it,
  /// but not a C hexadecimal float ("0x1p3"); throws InputError naming
  /// @p entry for trailing text or an empty @p text. "inf" and "nan" come
  /// back as such, for the caller's range check to name.
  double
  parse_number(const std::string &text, const std::string &entry);

  /// The comma-separated numbers of @p text (each as parse_number());
  /// throws InputError naming @p entry (e.g. "Geometry/Lower corner") at
  /// the first word that is not a number.
  std::vector<double>
  parse_numbers(const std::string &text, const std::string &entry);
} // namespace InvertibleElasticity

#endif
