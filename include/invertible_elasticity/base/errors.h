#ifndef invertible_elasticity_base_errors_h
#define invertible_elasticity_base_errors_h

#include <deal.II/base/exceptions.h>

#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  /*
   * The program's exception scheme. Every failure the program finds itself
   * is an Error, reported by main() as one line with the exit status of its
   * class (README): input the user can fix (InputError, 1), a solve that
   * does not converge (SolverFailure, 4), a file that cannot be written
   * (OutputError, 5), a result that fails its file's requirement
   * (RequirementFailure, 6), a state the code does not handle
   * (InternalError, 3). Anything else (deal.II's Assert/AssertThrow,
   * std::bad_alloc, ...) is a bug too and also ends as an "internal error"
   * (3). Solvers catch only SolverFailure from the problems they call; no
   * exception crosses a SUNDIALS callback (Solver::CallbackGuard,
   * solver/sundials_support.h).
   */

  /// @p text as a terminal shows it on one line: every byte that is not
  /// printable (a control character, DEL, or a byte above 127 that is no
  /// part of a valid UTF-8 sequence) written as \xHH, and a backslash as
  /// \\ where it starts such a quote. For error messages that carry a
  /// file's bytes (a binary mesh, a damaged header).
  std::string
  printable(const std::string &text);

  /// The base of the program's exceptions: a one-line message and the exit
  /// status main() ends with.
  class Error : public std::runtime_error
  {
  public:
    /// The message as printable() leaves it: one line, whatever bytes of
    /// a file it quotes (a binary mesh's NUL would otherwise end what()).
    explicit Error(const std::string &message)
      : std::runtime_error(printable(message))
    {}

    /// The program's exit status for this kind of failure.
    virtual int
    exit_status() const = 0;

    /// How main() introduces the message: "error", or "internal error"
    /// for a bug.
    virtual const char *
    kind() const
    {
      return "error";
    }
  };

  /**
   * An error the user caused and can fix: a bad parameter, a malformed input
   * line, a missing file. The program prints its message as one line and
   * exits with status 1; the message names the entry or the line.
   */
  class InputError : public Error
  {
  public:
    using Error::Error;
    int
    exit_status() const override
    {
      return 1;
    }
  };

  /**
   * A solve that did not converge: a linear solver past its iteration
   * limit, a nonlinear solve that failed, a time step that failed after the
   * allowed step halvings. Recoverable inside a solver (a shorter step may
   * work); at the top it ends the run with exit status 4.
   */
  class SolverFailure : public Error
  {
  public:
    using Error::Error;
    int
    exit_status() const override
    {
      return 4;
    }
  };

  /// A file or folder of the results that cannot be written, created or
  /// renamed; the message names it (exit status 5).
  class OutputError : public Error
  {
  public:
    using Error::Error;
    int
    exit_status() const override
    {
      return 5;
    }
  };

  /// A run that finished but whose result fails a requirement its
  /// parameter file states (Output/Require no inverted elements): the
  /// results are not published (they stay in FOLDER.partial, an earlier
  /// FOLDER is left as it was), the exit status is 6.
  class RequirementFailure : public Error
  {
  public:
    using Error::Error;
    int
    exit_status() const override
    {
      return 6;
    }
  };

  /// A bug the program finds itself (a case its code does not handle, an
  /// energy registered twice): reported as an internal error, exit status
  /// 3, like any exception that is not an Error.
  class InternalError : public Error
  {
  public:
    using Error::Error;
    int
    exit_status() const override
    {
      return 3;
    }
    const char *
    kind() const override
    {
      return "internal error";
    }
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

  /// An item "a, b: v1, v2" of a list keyed by material ids.
  struct MaterialIdItem
  {
    /// The item as written (for messages).
    std::string               text;
    std::vector<unsigned int> ids;
    std::vector<double>       values;
  };

  /// Calls @p f on each of the ';'-separated items "id, ...: value, ..."
  /// of @p text in turn (empty items skipped), each with @p n_ids material
  /// ids (integers in [0, 254]) and @p n_values numbers. Throws InputError
  /// naming @p entry and the item where an item has another shape (the
  /// message gives @p form, e.g. "'id: vx, vy' (a material id, 2 velocity
  /// components)") or an id out of range, before the next item is read;
  /// the values' ranges and repeated ids are @p f's.
  void
  for_each_material_id_item(
    const std::string                                 &text,
    const unsigned int                                 n_ids,
    const unsigned int                                 n_values,
    const std::string                                 &entry,
    const std::string                                 &form,
    const std::function<void(const MaterialIdItem &)> &f);
} // namespace InvertibleElasticity

#endif
