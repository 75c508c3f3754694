#ifndef invertible_elasticity_base_parameter_file_h
#define invertible_elasticity_base_parameter_file_h

#include <cstdint>
#include <map>
#include <string>
#include <utility>

namespace InvertibleElasticity
{
  /**
   * Checks a parameter file, and every file it includes, before deal.II's
   * ParameterHandler reads it, for what ParameterHandler either crashes on
   * or accepts silently. Throws InputError with one line naming the file,
   * the line and, where there is one, the entry as the user wrote it
   * ("Material/Young's modulus"):
   * - the file (or an included one) is missing, not a regular file (a
   *   folder, a device such as /dev/zero, a FIFO), larger than
   *   @p max_bytes, or holds a NUL or another control byte (not a text file);
   * - an `include` cycle (a file including itself, directly or through
   *   others: ParameterHandler recurses until the stack overflows), or
   *   includes nested deeper than 16 files;
   * - one entry set twice in one file (ParameterHandler keeps the last
   *   silently). An entry set in an included file may be set again after
   *   the `include` in the including file: that is how a case overrides a
   *   shared base file;
   * - a number that overflows a double (1e309) or is subnormal or
   *   underflows (1e-310): they would be read as inf, a denormal or 0;
   * - a C hexadecimal float (0x1p3, 0X.8): strtod reads it, deal.II's
   *   patterns do not, so without this check some entries took it as a
   *   number and others refused it with different messages. Every entry
   *   (selections, lists, expressions, entries declared later) is checked
   *   here alike.
   *   Entries whose names contain "file", "folder" or "name" hold names,
   *   not numbers, and are not searched for numbers.
   *
   * Lines are read as ParameterHandler reads them: a trailing backslash
   * joins the next line, '#' starts a comment, tabs are spaces, and
   * included files are opened relative to the working folder.
   */
  struct ParameterFileIndex;

  ParameterFileIndex
  check_parameter_file(const std::string &filename,
                       std::uintmax_t     max_bytes = 4u << 20);

  /**
   * What check_parameter_file() learnt of a file: the entry ("Material/
   * Young's modulus") or subsection ("Material 1") each line of each file
   * sets or opens, for messages of ParameterHandler that name only a line
   * and the bare entry name.
   */
  struct ParameterFileIndex
  {
    std::map<std::pair<std::string, unsigned int>, std::string> entries;

    /// ParameterHandler's message @p message ("Line <6> of file <a.prm>:
    /// The entry value nan for the entry named Young's modulus does not
    /// match ...") as "a.prm:6: Material/Young's modulus: The entry value
    /// nan ..."; unchanged if it names no known line.
    std::string
    rewrite(const std::string &message) const;
  };

  /**
   * Throws InputError (naming @p entry) unless @p filename is an existing
   * regular file: a folder, device or FIFO given as a mesh would be read
   * as garbage or block forever.
   */
  void
  check_regular_file(const std::string &filename, const std::string &entry);

  /**
   * The first number in @p text that overflows a double, is subnormal or
   * underflows to zero, or is a C hexadecimal float (0x1p3), with what is
   * wrong with it ("the number 1e-310 is subnormal ...", "the number 0x1p3
   * is hexadecimal; ..."); an empty string when there is none. Numbers are the
   * decimal literals that do not touch a letter, digit, '_' or '.' on
   * either side, so that "mesh_1e400.msh" or "x1" are no numbers.
   */
  std::string
  find_unrepresentable_number(const std::string &text);
} // namespace InvertibleElasticity

#endif
