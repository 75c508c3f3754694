#ifndef invertible_elasticity_base_columns_h
#define invertible_elasticity_base_columns_h

#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  /**
   * One row of a table of named columns (statistics.csv; the role of
   * ASPECT's TableHandler): each column is a name and its value, written
   * as text when it is added, so that the header and the row come from the
   * same list and cannot disagree. Doubles are written with a given number
   * of significant digits (12 by default, the shortest form: 1000 is
   * "1000"), counts as integers.
   */
  class Columns
  {
  public:
    void
    add(const std::string &name, const double value, const int digits = 12);

    void
    add(const std::string &name, const unsigned int value);

    /// The columns of @p other after these.
    void
    append(const Columns &other);

    /// The names, comma-separated.
    std::string
    header() const;

    /// The values, comma-separated.
    std::string
    row() const;

    std::size_t
    size() const
    {
      return columns.size();
    }

  private:
    std::vector<std::pair<std::string, std::string>> columns;
  };
} // namespace InvertibleElasticity

#endif
