#include <invertible_elasticity/base/errors.h>

#include <deal.II/base/utilities.h>

#include <cstdlib>
#include <sstream>

namespace InvertibleElasticity
{
  CaptureStandardError::CaptureStandardError()
    : original(std::cerr.rdbuf(captured.rdbuf()))
  {}



  CaptureStandardError::~CaptureStandardError()
  {
    std::cerr.rdbuf(original);
  }



  std::string
  single_line_message(const dealii::ExceptionBase &exception)
  {
    std::ostringstream text;
    exception.print_info(text);
    std::string        message, word;
    std::istringstream words(text.str());
    while (words >> word)
      message += (message.empty() ? "" : " ") + word;
    return message;
  }



  double
  parse_number(const std::string &text, const std::string &entry)
  {
    const std::string word = dealii::Utilities::trim(text);
    char             *end  = nullptr;
    const double      x    = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0')
      throw InputError(entry + ": '" + word + "' is not a number.");
    // strtod also reads C's hexadecimal floats ("0x1p3"): not ours.
    const std::size_t digit = word.find_first_not_of("+-");
    if (digit != std::string::npos && word.compare(digit, 1, "0") == 0 &&
        digit + 1 < word.size() &&
        (word[digit + 1] == 'x' || word[digit + 1] == 'X'))
      throw InputError(entry + ": '" + word +
                       "' is hexadecimal; write numbers in decimal.");
    return x;
  }



  std::vector<double>
  parse_numbers(const std::string &text, const std::string &entry)
  {
    std::vector<double> values;
    for (const auto &word : dealii::Utilities::split_string_list(text, ','))
      values.push_back(parse_number(word, entry));
    return values;
  }
} // namespace InvertibleElasticity
