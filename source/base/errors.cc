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
        if (word.empty() || *end != '\0')
          throw InputError(entry + ": '" + word + "' is not a number.");
        values.push_back(x);
      }
    return values;
  }
} // namespace InvertibleElasticity
