// One part's named record in a checkpoint: its entries, written with 17
// digits and read back with the checks a damaged header needs.

#include <invertible_elasticity/base/checkpoint_record.h>
#include <invertible_elasticity/base/errors.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace
  {
    std::string
    shortened(const std::string &text)
    {
      return text.size() > 40 ? text.substr(0, 40) + "..." : text;
    }
  } // namespace



  bool
  CheckpointRecord::parse_number(const std::string &text, double &value)
  {
    if (text.empty() || text.find_first_of("xXpP") != std::string::npos ||
        std::isspace(static_cast<unsigned char>(text.front())))
      return false;
    char *end = nullptr;
    errno     = 0;
    value     = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno == 0 &&
           std::isfinite(value);
  }



  void
  CheckpointRecord::expect_only(const std::vector<std::string> &keys) const
  {
    for (const auto &line : lines)
      if (std::find(keys.begin(), keys.end(), line.first) == keys.end())
        fail(line.first, "is not one this program writes");
  }



  CheckpointRecord::CheckpointRecord(const std::string &name)
    : record_name(name)
  {}



  bool
  CheckpointRecord::valid_name(const std::string &name)
  {
    if (name.empty() || name.size() > 40 ||
        !std::islower(static_cast<unsigned char>(name.front())))
      return false;
    for (const char c : name)
      if (!(std::islower(static_cast<unsigned char>(c)) ||
            std::isdigit(static_cast<unsigned char>(c)) || c == '_'))
        return false;
    return true;
  }



  void
  CheckpointRecord::set(const std::string &key, const std::string &value)
  {
    for (auto &line : lines)
      if (line.first == key)
        {
          line.second = value;
          return;
        }
    add(key, value);
  }



  void
  CheckpointRecord::set_numbers(const std::string         &key,
                                const std::vector<double> &values)
  {
    std::ostringstream text;
    text << std::setprecision(17);
    for (std::size_t i = 0; i < values.size(); ++i)
      text << (i == 0 ? "" : " ") << values[i];
    set(key, text.str());
  }



  void
  CheckpointRecord::set(const std::string &key, const double value)
  {
    set_numbers(key, {value});
  }



  void
  CheckpointRecord::set_count(const std::string &key, const std::uint64_t value)
  {
    set(key, std::to_string(value));
  }



  void
  CheckpointRecord::add(const std::string &key, const std::string &value)
  {
    Assert(valid_name(key) && value.find('\n') == std::string::npos,
           dealii::ExcMessage(
             "a checkpoint entry is a lower-case key and one line"));
    lines.emplace_back(key, value);
  }



  void
  CheckpointRecord::set_source(const std::string &prefix,
                               const std::string &advice)
  {
    source_prefix = prefix;
    source_advice = advice;
  }



  void
  CheckpointRecord::fail(const std::string &key, const std::string &what) const
  {
    throw InputError(source_prefix + (source_prefix.empty() ? "" : ": ") +
                     "entry '" + record_name + "." + key + "' " + what +
                     source_advice);
  }



  const std::string &
  CheckpointRecord::text(const std::string &key) const
  {
    const std::string *found = nullptr;
    for (const auto &line : lines)
      if (line.first == key)
        {
          if (found != nullptr)
            fail(key, "is there twice");
          found = &line.second;
        }
    if (found == nullptr)
      fail(key, "is missing");
    return *found;
  }



  std::vector<std::string>
  CheckpointRecord::all(const std::string &key) const
  {
    std::vector<std::string> values;
    for (const auto &line : lines)
      if (line.first == key)
        values.push_back(line.second);
    return values;
  }



  std::vector<double>
  CheckpointRecord::numbers(const std::string &key, const unsigned int n) const
  {
    const std::string  &value = text(key);
    std::istringstream  in(value);
    std::string         word;
    std::vector<double> result;
    bool                valid = true;
    // Every word a finite number, exactly n of them (a word left over is
    // refused like a missing one).
    while (valid && (in >> word))
      {
        double x = 0.;
        valid    = result.size() < n && parse_number(word, x);
        result.push_back(x);
      }
    if (!valid || result.size() != n)
      fail(key,
           "is not " +
             (n == 1 ? std::string("a finite number") :
                       std::to_string(n) + " finite numbers") +
             " ('" + shortened(value) + "')");
    return result;
  }



  double
  CheckpointRecord::number(const std::string &key) const
  {
    return numbers(key, 1)[0];
  }



  std::uint64_t
  CheckpointRecord::count(const std::string &key) const
  {
    const std::string &value = text(key);
    if (value.empty() || value.size() > 19 ||
        value.find_first_not_of("0123456789") != std::string::npos)
      fail(key, "is not a count ('" + shortened(value) + "')");
    return std::strtoull(value.c_str(), nullptr, 10);
  }
} // namespace InvertibleElasticity
