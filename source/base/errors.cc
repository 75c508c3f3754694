#include <invertible_elasticity/base/errors.h>

#include <deal.II/base/utilities.h>

#include <cmath>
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



  std::string
  printable(const std::string &text)
  {
    std::string result;
    const auto  byte = [&](const std::size_t i) {
      return static_cast<unsigned char>(text[i]);
    };
    const auto quote = [&](const unsigned char c) {
      static const char digits[] = "0123456789abcdef";
      result += "\\x";
      result += digits[c >> 4];
      result += digits[c & 15];
    };
    for (std::size_t i = 0; i < text.size();)
      {
        const unsigned char c = byte(i);
        if (c < 0x20 || c == 0x7f)
          {
            quote(c);
            ++i;
            continue;
          }
        if (c == '\\' && i + 1 < text.size() && text[i + 1] == 'x')
          {
            result += "\\\\";
            ++i;
            continue;
          }
        if (c < 0x80)
          {
            result += static_cast<char>(c);
            ++i;
            continue;
          }
        // A UTF-8 sequence: a lead byte, then 1 to 3 bytes 10xxxxxx
        // (overlong forms and surrogates are not checked: a terminal
        // shows them as one replacement character, on the same line).
        const std::size_t length = (c >= 0xc2 && c <= 0xdf) ? 2 :
                                   (c >= 0xe0 && c <= 0xef) ? 3 :
                                   (c >= 0xf0 && c <= 0xf4) ? 4 :
                                                              0;
        bool              valid  = length > 0 && i + length <= text.size();
        for (std::size_t k = 1; valid && k < length; ++k)
          valid = (byte(i + k) & 0xc0) == 0x80;
        if (!valid)
          {
            quote(c);
            ++i;
            continue;
          }
        result += text.substr(i, length);
        i += length;
      }
    return result;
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



  void
  for_each_material_id_item(
    const std::string                                 &text,
    const unsigned int                                 n_ids,
    const unsigned int                                 n_values,
    const std::string                                 &entry,
    const std::string                                 &form,
    const std::function<void(const MaterialIdItem &)> &f)
  {
    for (const auto &item : dealii::Utilities::split_string_list(text, ';'))
      {
        if (item.empty())
          continue;
        const auto colon  = item.find(':');
        const auto ids    = colon == std::string::npos ?
                              std::vector<double>() :
                              parse_numbers(item.substr(0, colon), entry);
        const auto values = colon == std::string::npos ?
                              std::vector<double>() :
                              parse_numbers(item.substr(colon + 1), entry);
        if (ids.size() != n_ids || values.size() != n_values)
          throw InputError(entry + ": '" + item + "' is not " + form + ".");
        MaterialIdItem parsed{item, {}, values};
        for (const double id : ids)
          {
            if (!(id >= 0. && id <= 254.) || id != std::floor(id))
              throw InputError(entry + ": '" + item + "' has " +
                               dealii::Utilities::to_string(id) +
                               ", not a material id in [0, 254].");
            parsed.ids.push_back(static_cast<unsigned int>(id));
          }
        f(parsed);
      }
  }
} // namespace InvertibleElasticity
