// The checks a parameter file passes before ParameterHandler reads it
// (include cycles, non-text files, duplicated entries, numbers a double
// cannot hold); see parameter_file.h.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/parameter_file.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace InvertibleElasticity
{
  namespace
  {
    bool
    is_word_character(const char c)
    {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
             c == '.';
    }



    std::string
    trim(const std::string &text)
    {
      const auto begin = text.find_first_not_of(" \t\r\n");
      if (begin == std::string::npos)
        return "";
      const auto end = text.find_last_not_of(" \t\r\n");
      return text.substr(begin, end - begin + 1);
    }



    /// @p text trimmed, tabs as spaces and runs of spaces as one.
    std::string
    normalize(std::string text)
    {
      std::replace(text.begin(), text.end(), '\t', ' ');
      text = trim(text);
      std::string result;
      for (const char c : text)
        if (!(c == ' ' && !result.empty() && result.back() == ' '))
          result += c;
      return result;
    }



    bool
    starts_with_keyword(const std::string &line,
                        const std::string &lower,
                        std::string       &rest)
    {
      std::string upper = lower;
      std::transform(upper.begin(), upper.end(), upper.begin(), [](char c) {
        return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      });
      for (const auto &keyword : {lower, upper})
        if (line.compare(0, keyword.size(), keyword) == 0 &&
            (line.size() == keyword.size() || line[keyword.size()] == ' '))
          {
            rest = trim(line.substr(keyword.size()));
            return true;
          }
      return false;
    }



    std::string
    lowercase(std::string text)
    {
      std::transform(text.begin(), text.end(), text.begin(), [](char c) {
        return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      });
      return text;
    }



    /// The parameter file @p filename as text, after checking that it is a
    /// regular, readable text file of at most @p max_bytes bytes.
    std::string
    read_text_file(const std::string   &filename,
                   const std::string   &what,
                   const std::uintmax_t max_bytes)
    {
      namespace fs = std::filesystem;
      std::error_code       error;
      const fs::path        path(filename);
      const fs::file_status status = fs::status(path, error);
      if (error || !fs::exists(status))
        throw InputError(what + "'" + filename + "' does not exist.");
      if (fs::is_directory(status))
        throw InputError(what + "'" + filename +
                         "' is a folder, not a parameter file.");
      if (!fs::is_regular_file(status))
        throw InputError(what + "'" + filename +
                         "' is not a regular file (a device, FIFO or "
                         "socket); give a parameter file.");
      const std::uintmax_t size = fs::file_size(path, error);
      if (error)
        throw InputError(what + "'" + filename +
                         "' cannot be read: " + error.message() + ".");
      if (size > max_bytes)
        throw InputError(what + "'" + filename + "' has " +
                         std::to_string(size) + " bytes, more than the " +
                         std::to_string(max_bytes) +
                         " a parameter file may have.");
      std::ifstream file(filename, std::ios::binary);
      if (!file)
        throw InputError(what + "'" + filename +
                         "' cannot be opened for reading.");
      std::ostringstream text;
      text << file.rdbuf();
      if (file.bad())
        throw InputError(what + "'" + filename + "' cannot be read.");
      const std::string content = text.str();
      unsigned int      line    = 1;
      for (const char c : content)
        {
          const auto byte = static_cast<unsigned char>(c);
          if (c == '\n')
            ++line;
          else if (byte < 0x20 && c != '\t' && c != '\r')
            throw InputError(
              filename + ":" + std::to_string(line) +
              ": holds the control byte " + std::to_string(byte) +
              (byte == 0 ? " (NUL)" : "") + ": not a text parameter file.");
          else if (byte == 0x7f)
            throw InputError(filename + ":" + std::to_string(line) +
                             ": holds the control byte 127 (DEL): not a "
                             "text parameter file.");
        }
      return content;
    }



    struct Location
    {
      std::string  file;
      unsigned int line;
    };



    class Scanner
    {
    public:
      explicit Scanner(const std::uintmax_t max_bytes)
        : max_bytes(max_bytes)
      {}

      ParameterFileIndex index;

      void
      scan(const std::string &filename, const std::string &what)
      {
        namespace fs = std::filesystem;
        std::error_code   error;
        const fs::path    canonical = fs::weakly_canonical(filename, error);
        const std::string key       = error ? filename : canonical.string();
        for (const auto &open : open_files)
          if (open == key)
            {
              std::string chain;
              for (const auto &f : include_chain)
                chain += f + " includes ";
              throw InputError(chain.substr(0, chain.size() - 1) + " '" +
                               filename + "': an include cycle.");
            }
        if (open_files.size() >= 16)
          throw InputError(filename +
                           ": includes nested deeper than 16 files.");
        const std::string content = read_text_file(filename, what, max_bytes);
        open_files.push_back(key);

        // Entries set in this file, for duplicates within the file.
        std::map<std::string, unsigned int> set_here;
        std::istringstream                  lines(content);
        std::string                         physical;
        unsigned int                        number = 0;
        while (std::getline(lines, physical))
          {
            ++number;
            const unsigned int first_line = number;
            std::string        line       = physical;
            // A trailing backslash continues the line.
            while (!trim(line).empty() && trim(line).back() == '\\' &&
                   std::getline(lines, physical))
              {
                ++number;
                line = trim(line);
                line.pop_back();
                line += physical;
              }
            const auto comment = line.find('#');
            if (comment != std::string::npos)
              line.erase(comment);
            line = normalize(line);
            if (line.empty())
              continue;
            const std::string where =
              filename + ":" + std::to_string(first_line) + ": ";

            std::string rest;
            auto        path_of = [&](const std::string &name) {
              std::string path;
              for (const auto &s : sections)
                path += (path.empty() ? "" : "/") + s;
              return name.empty() ? path : path + "/" + name;
            };
            if (starts_with_keyword(line, "subsection", rest))
              {
                sections.push_back(normalize(rest));
                index.entries[{filename, first_line}] = path_of("");
              }
            else if (starts_with_keyword(line, "end", rest))
              {
                if (!sections.empty())
                  sections.pop_back();
              }
            else if (starts_with_keyword(line, "set", rest))
              {
                const auto equal = rest.find('=');
                if (equal == std::string::npos)
                  continue; // ParameterHandler reports it
                const std::string name  = normalize(rest.substr(0, equal));
                const std::string value = trim(rest.substr(equal + 1));
                std::string       entry;
                for (const auto &s : sections)
                  entry += s + "/";
                entry += name;
                const auto previous = set_here.find(entry);
                if (previous != set_here.end())
                  throw InputError(where + entry +
                                   ": set twice in one file (first on line " +
                                   std::to_string(previous->second) +
                                   "); remove one of them.");
                set_here.emplace(entry, first_line);
                index.entries[{filename, first_line}] = entry;
                const std::string lower               = lowercase(name);
                if (lower.find("file") == std::string::npos &&
                    lower.find("folder") == std::string::npos &&
                    lower.find("name") == std::string::npos)
                  {
                    const std::string problem =
                      find_unrepresentable_number(value);
                    if (!problem.empty())
                      throw InputError(where + entry + ": " + problem);
                  }
              }
            else if (starts_with_keyword(line, "include", rest))
              {
                if (rest.empty())
                  throw InputError(where + "'include' names no file.");
                include_chain.push_back("'" + filename + "'");
                scan(rest, where + "the included file ");
                include_chain.pop_back();
              }
          }
        open_files.pop_back();
      }

    private:
      const std::uintmax_t     max_bytes;
      std::vector<std::string> open_files;
      std::vector<std::string> include_chain;
      std::vector<std::string> sections;
    };
  } // namespace



  std::string
  find_unrepresentable_number(const std::string &text)
  {
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n; ++i)
      {
        const bool starts =
          std::isdigit(static_cast<unsigned char>(text[i])) ||
          (text[i] == '.' && i + 1 < n &&
           std::isdigit(static_cast<unsigned char>(text[i + 1])));
        if (!starts || (i > 0 && is_word_character(text[i - 1])))
          continue;
        // C's hexadecimal floats ("0x1p3", "0X.8"), which strtod reads and
        // Patterns::Double does not: refused alike in every entry, whether
        // the program reads it with ParameterHandler, strtod or muParser.
        if (text[i] == '0' && i + 2 < n &&
            (text[i + 1] == 'x' || text[i + 1] == 'X') &&
            (std::isxdigit(static_cast<unsigned char>(text[i + 2])) ||
             text[i + 2] == '.'))
          {
            std::size_t j = i + 2;
            while (j < n && (is_word_character(text[j]) ||
                             ((text[j] == '+' || text[j] == '-') &&
                              (text[j - 1] == 'p' || text[j - 1] == 'P'))))
              ++j;
            return "the number " + text.substr(i, j - i) +
                   " is hexadecimal; write numbers in decimal.";
          }
        std::size_t j = i;
        while (j < n && std::isdigit(static_cast<unsigned char>(text[j])))
          ++j;
        if (j < n && text[j] == '.')
          {
            ++j;
            while (j < n && std::isdigit(static_cast<unsigned char>(text[j])))
              ++j;
          }
        if (j < n && (text[j] == 'e' || text[j] == 'E'))
          {
            std::size_t k = j + 1;
            if (k < n && (text[k] == '+' || text[k] == '-'))
              ++k;
            if (k < n && std::isdigit(static_cast<unsigned char>(text[k])))
              {
                j = k;
                while (j < n &&
                       std::isdigit(static_cast<unsigned char>(text[j])))
                  ++j;
              }
          }
        const std::string literal = text.substr(i, j - i);
        i                         = j;
        if (j < n && is_word_character(text[j]))
          {
            // Part of a word ("1st", "2x"): skip the rest of it.
            while (i < n && is_word_character(text[i]))
              ++i;
            continue;
          }
        errno                    = 0;
        const double x           = std::strtod(literal.c_str(), nullptr);
        const bool   range_error = (errno == ERANGE);
        if (std::isinf(x) || (range_error && std::abs(x) >= 1.))
          return "the number " + literal +
                 " overflows a double (the largest is 1.8e308).";
        const bool nonzero_digit =
          literal.substr(0, literal.find_first_of("eE"))
            .find_first_of("123456789") != std::string::npos;
        if (std::fpclassify(x) == FP_SUBNORMAL ||
            (nonzero_digit && (x == 0. || range_error)))
          return "the number " + literal +
                 " is subnormal or underflows (smaller in magnitude than "
                 "2.2e-308, the smallest normal double); write 0 or a "
                 "normal number.";
      }
    return "";
  }



  ParameterFileIndex
  check_parameter_file(const std::string   &filename,
                       const std::uintmax_t max_bytes)
  {
    Scanner scanner(max_bytes);
    scanner.scan(filename, "the parameter file ");
    return scanner.index;
  }



  std::string
  ParameterFileIndex::rewrite(const std::string &message) const
  {
    const std::string head = "Line <";
    const auto        at   = message.find(head);
    if (at == std::string::npos)
      return message;
    const auto line_end = message.find('>', at);
    if (line_end == std::string::npos ||
        message.compare(line_end + 1, 10, " of file <") != 0)
      return message;
    const auto file_end = message.find('>', line_end + 11);
    if (file_end == std::string::npos)
      return message;
    const std::string number =
      message.substr(at + head.size(), line_end - at - head.size());
    const std::string file =
      message.substr(line_end + 11, file_end - line_end - 11);
    std::string rest = message.substr(file_end + 1);
    while (!rest.empty() && (rest[0] == ':' || rest[0] == ' '))
      rest.erase(0, 1);
    unsigned long line = 0;
    try
      {
        line = std::stoul(number);
      }
    catch (const std::exception &)
      {
        return message;
      }
    const auto entry = entries.find({file, static_cast<unsigned int>(line)});
    return file + ":" + number + ": " +
           (entry != entries.end() ? entry->second + ": " : std::string()) +
           rest;
  }



  void
  check_regular_file(const std::string &filename, const std::string &entry)
  {
    namespace fs = std::filesystem;
    std::error_code       error;
    const fs::file_status status = fs::status(filename, error);
    if (error || !fs::exists(status))
      throw InputError(entry + ": '" + filename + "' does not exist.");
    if (!fs::is_regular_file(status))
      throw InputError(entry + ": '" + filename +
                       "' is not a regular file (a folder, device or FIFO).");
  }
} // namespace InvertibleElasticity
