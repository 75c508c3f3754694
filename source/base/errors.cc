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



  std::vector<double>
  parse_numbers(const std::string &text, const std::string &entry)
  {
    std::vector<double> values;
    for (const auto &word : dealii::Utilities::split_string_list(text, ','))
      {
        char        *end = nullptr;
        const double x   = std::strtod(word.c_str(), &end);
        // strtod also reads C's hexadecimal floats ("0x1p3"): not ours.
        if (word.empty() || *end != '\0' ||
            word.find_first_of("xX") != std::string::npos)
          throw InputError(entry + ": '" + word + "' is not a number.");
        values.push_back(x);
      }
    return values;
  }
} // namespace InvertibleElasticity
