// A row of named columns (statistics.csv).

#include <invertible_elasticity/base/columns.h>

#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  void
  Columns::add(const std::string &name, const double value, const int digits)
  {
    std::ostringstream text;
    text << std::setprecision(digits) << value;
    columns.emplace_back(name, text.str());
  }



  void
  Columns::add(const std::string &name, const unsigned int value)
  {
    columns.emplace_back(name, std::to_string(value));
  }



  void
  Columns::append(const Columns &other)
  {
    columns.insert(columns.end(), other.columns.begin(), other.columns.end());
  }



  std::string
  Columns::header() const
  {
    std::string text;
    for (const auto &column : columns)
      text += (text.empty() ? "" : ",") + column.first;
    return text;
  }



  std::string
  Columns::row() const
  {
    std::string text;
    for (std::size_t i = 0; i < columns.size(); ++i)
      text += (i == 0 ? "" : ",") + columns[i].second;
    return text;
  }
} // namespace InvertibleElasticity
