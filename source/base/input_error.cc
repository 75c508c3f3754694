#include <invertible_elasticity/base/input_error.h>

#include <sstream>

namespace InvertibleElasticity
{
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
} // namespace InvertibleElasticity
