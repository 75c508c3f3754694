// Meshing a Gmsh geometry script without trusting it: a scan of its text,
// then Gmsh in a confined child process; see gmsh_script.h and
// doc/simulation.md ("the trust model of a .geo script").
#include <deal.II/base/config.h>

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/resources.h>
#include <invertible_elasticity/mesh/gmsh_script.h>

#ifdef DEAL_II_GMSH_WITH_API
#  include <gmsh.h>
#endif

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <linux/landlock.h>
#include <map>
#include <poll.h>
#include <set>
#include <sstream>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <tuple>
#include <unistd.h>
#include <vector>

namespace InvertibleElasticity
{
  namespace Mesh
  {
    namespace
    {
      namespace fs = std::filesystem;

      const std::string entry = "Geometry/Mesh file: ";

#ifdef DEAL_II_GMSH_WITH_API

      /// Gmsh may take this long (wall time and processor time) to mesh.
      constexpr int time_limit_seconds = 1800;

      /// A script or included file larger than this is not a mesh
      /// description.
      constexpr std::uintmax_t max_script_bytes = 64u << 20;

      /// Include depth beyond which a chain of includes is refused.
      constexpr unsigned int max_include_depth = 20;

      /// Gmsh's strings hold at most 1023 characters.
      constexpr std::size_t max_gmsh_string = 1000;



      /// The private folder of one meshing in TMPDIR, removed with
      /// everything in it at the end.
      class PrivateFolder
      {
      public:
        explicit PrivateFolder(const std::string &file)
        {
          fs::path temporary;
          try
            {
              temporary = fs::temp_directory_path();
            }
          catch (const fs::filesystem_error &)
            {
              const char *value = std::getenv("TMPDIR");
              throw OutputError("TMPDIR: '" + std::string(value ? value : "") +
                                "' is not a folder (the Gmsh mesh of '" + file +
                                "' is made in a private folder there).");
            }
          std::string name =
            (temporary / "invertible-elasticity-gmsh-XXXXXX").string();
          std::vector<char> buffer(name.begin(), name.end());
          buffer.push_back('\0');
          if (mkdtemp(buffer.data()) == nullptr)
            throw OutputError("TMPDIR: cannot create a folder in '" +
                              temporary.string() + "' for the Gmsh mesh of '" +
                              file + "': " + std::strerror(errno) + ".");
          path = fs::path(buffer.data());
        }
        ~PrivateFolder()
        {
          std::error_code error;
          fs::remove_all(path, error);
        }
        PrivateFolder(const PrivateFolder &) = delete;
        PrivateFolder &
        operator=(const PrivateFolder &) = delete;

        fs::path path;
      };



      // ------------------------------------------------------------------
      // The scan of a script's text. Gmsh's lexer (src/parser/Gmsh.l of
      // current Gmsh; the library here is 4.8) knows // and /* */ comments and
      // strings in " or ' without escapes; everything else that matters here is
      // a word.
      struct Token
      {
        enum Kind
        {
          word,
          string,
          number,
          other
        };
        Kind         kind;
        std::string  text;
        unsigned int line;
        // For a string: the offsets of its first and one past its last
        // character, without the quotes.
        std::size_t begin;
        std::size_t end;
        char        quote;
      };

      std::vector<Token>
      tokenize(const std::string &s)
      {
        std::vector<Token> tokens;
        unsigned int       line = 1;
        const std::size_t  n    = s.size();
        std::size_t        i    = 0;
        const auto         at   = [&](const std::size_t k) {
          return k < n ? s[k] : '\0';
        };
        while (i < n)
          {
            const char c = s[i];
            if (c == '\n')
              {
                ++line;
                ++i;
              }
            else if (std::isspace(static_cast<unsigned char>(c)))
              ++i;
            else if (c == '/' && at(i + 1) == '/')
              while (i < n && s[i] != '\n')
                ++i;
            else if (c == '/' && at(i + 1) == '*')
              {
                i += 2;
                while (i < n && !(s[i] == '*' && at(i + 1) == '/'))
                  {
                    if (s[i] == '\n')
                      ++line;
                    ++i;
                  }
                i = std::min(n, i + 2);
              }
            else if (c == '"' || c == '\'')
              {
                const unsigned int first_line = line;
                std::size_t        j          = i + 1;
                while (j < n && s[j] != c)
                  {
                    if (s[j] == '\n')
                      ++line;
                    ++j;
                  }
                tokens.push_back({Token::string,
                                  s.substr(i + 1, j - i - 1),
                                  first_line,
                                  i + 1,
                                  j,
                                  c});
                i = std::min(n, j + 1);
              }
            else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_')
              {
                std::size_t j = i;
                while (j < n &&
                       (std::isalnum(static_cast<unsigned char>(s[j])) ||
                        s[j] == '_'))
                  ++j;
                tokens.push_back(
                  {Token::word, s.substr(i, j - i), line, i, j, 0});
                i = j;
              }
            else if (std::isdigit(static_cast<unsigned char>(c)))
              {
                std::size_t j = i;
                while (j < n &&
                       (std::isdigit(static_cast<unsigned char>(s[j])) ||
                        s[j] == '.'))
                  ++j;
                if ((at(j) == 'e' || at(j) == 'E') &&
                    (std::isdigit(static_cast<unsigned char>(at(j + 1))) ||
                     ((at(j + 1) == '-' || at(j + 1) == '+') &&
                      std::isdigit(static_cast<unsigned char>(at(j + 2))))))
                  {
                    j += 2;
                    while (j < n &&
                           std::isdigit(static_cast<unsigned char>(s[j])))
                      ++j;
                  }
                tokens.push_back(
                  {Token::number, s.substr(i, j - i), line, i, j, 0});
                i = j;
              }
            else if (c == '>' && at(i + 1) == '>')
              {
                tokens.push_back({Token::other, ">>", line, i, i + 2, 0});
                i += 2;
              }
            else
              {
                tokens.push_back(
                  {Token::other, std::string(1, c), line, i, i + 1, 0});
                ++i;
              }
          }
        return tokens;
      }



      /// Words a script may not contain outside comments and strings, with
      /// what they do. From the Command, Printf and option rules of Gmsh's
      /// grammar (src/parser/Gmsh.y).
      const std::map<std::string, std::string> &
      refused_words()
      {
        static const std::map<std::string, std::string> words = {
          {"SystemCall", "runs a shell command"},
          {"System", "runs a shell command"},
          {"NonBlockingSystemCall", "runs a shell command"},
          {"OnelabRun", "runs a program"},
          {"OnelabAction", "drives a ONELAB client"},
          {"Plugin", "runs a Gmsh plugin"},
          {"SendToServer", "talks to a server"},
          {"Save", "writes a file"},
          {"Print", "writes a file"},
          {"CreateDir", "creates a folder"},
          {"Exit", "ends the program"},
          {"Abort", "stops the script without an error"},
          {"Sleep", "waits"},
          {"RefineMesh", "meshes in the script"},
          {"OptimizeMesh", "meshes in the script"},
          {"SetOrder", "meshes in the script"},
          {"PartitionMesh", "meshes in the script"},
          {"AdaptMesh", "meshes in the script"},
          {"CreateOverlaps", "meshes in the script"},
          {"General",
           "sets General options (only Mesh and Geometry options "
           "are allowed)"},
          {"Solver", "sets solver options (programs to run)"},
          {"PostProcessing", "sets post-processing options"},
          {"View", "makes or changes a post-processing view"}};
        return words;
      }



      /// What Gmsh reads: the filtered copies of a script and of the files
      /// it includes, in the private folder.
      class ScriptCopies
      {
      public:
        explicit ScriptCopies(const fs::path &folder)
          : folder(folder)
        {}

        /// Scans @p file (@p shown: its name in messages), writes its
        /// filtered copy and returns the copy's path.
        std::string
        copy(const fs::path &file, const std::string &shown)
        {
          return scan(file, shown, {});
        }

        /// @p message with the paths of the copies replaced by the names
        /// of the files.
        std::string
        rename(std::string message) const
        {
          for (const auto &[copy, shown] : shown_names)
            for (std::size_t at = message.find(copy); at != std::string::npos;
                 at             = message.find(copy, at + shown.size()))
              message.replace(at, copy.size(), shown);
          return message;
        }

      private:
        struct Frame
        {
          fs::path    canonical;
          std::string shown;
        };

        std::string
        scan(const fs::path           &file,
             const std::string        &shown,
             const std::vector<Frame> &chain)
        {
          std::error_code error;
          const fs::path  canonical = fs::weakly_canonical(file, error);
          const auto      known     = copies.find(canonical);
          if (known != copies.end())
            return known->second;

          const std::string  text   = read(file, shown);
          const auto         tokens = tokenize(text);
          std::vector<Frame> inner  = chain;
          inner.push_back({canonical, shown});

          // (offset, length, replacement) of the strings to rewrite.
          std::vector<std::tuple<std::size_t, std::size_t, std::string>>
                     rewrites;
          const auto where = [&](const Token &t) {
            return entry + shown + ":" + std::to_string(t.line) + ": ";
          };
          const auto token = [&](const std::size_t k) -> const Token * {
            return k < tokens.size() ? &tokens[k] : nullptr;
          };
          const auto is = [&](const std::size_t k, const char *what) {
            return token(k) && token(k)->kind != Token::string &&
                   token(k)->text == what;
          };

          for (std::size_t k = 0; k < tokens.size(); ++k)
            {
              const Token &t = tokens[k];
              if (t.kind != Token::word)
                continue;
              // An option or field of a category that is not refused
              // (Mesh.Algorithm) is a word after a dot.
              if (k > 0 && is(k - 1, "."))
                continue;
              const auto refused = refused_words().find(t.text);
              if (refused != refused_words().end())
                throw InputError(where(t) + "'" + t.text + "' " +
                                 refused->second +
                                 "; a .geo script may only describe "
                                 "geometry and its mesh sizes.");
              if (t.text == "Mesh" && !is(k + 1, ".") && !is(k + 1, "[") &&
                  !(k > 0 && tokens[k - 1].kind == Token::word &&
                    (tokens[k - 1].text == "Background" ||
                     tokens[k - 1].text == "Coherence")))
                throw InputError(where(t) +
                                 "'Mesh' meshes in the script; the program "
                                 "meshes it after its size checks.");
              if (t.text == "Printf")
                {
                  // Printf(...) > "file" and >> "file" write a file.
                  std::size_t j     = k + 1;
                  int         depth = 0;
                  for (; j < tokens.size(); ++j)
                    if (is(j, "("))
                      ++depth;
                    else if (is(j, ")") && --depth <= 0)
                      break;
                    else if (is(j, ";"))
                      break;
                  if (is(j, ")") && (is(j + 1, ">") || is(j + 1, ">>")))
                    throw InputError(where(t) + "'Printf(...) " +
                                     tokens[j + 1].text +
                                     "' writes a file; a .geo script may "
                                     "only describe geometry and its mesh "
                                     "sizes.");
                  continue;
                }
              const bool include = (t.text == "Include");
              const bool cad =
                (t.text == "Merge" || t.text == "MergeWithBoundingBox" ||
                 t.text == "ShapeFromFile");
              const bool list = (t.text == "ListFromFile");
              if (!include && !cad && !list)
                continue;
              // The file must be named by a literal string: the program
              // reads what Gmsh will read.
              std::size_t j = k + 1;
              if (!include &&
                  !(t.text == "Merge" || t.text == "MergeWithBoundingBox") &&
                  (is(j, "(") || is(j, "[")))
                ++j;
              const Token *name = token(j);
              if (!name || name->kind != Token::string ||
                  !(is(j + 1, ";") || is(j + 1, ")") || is(j + 1, "]")))
                throw InputError(where(t) + "'" + t.text +
                                 "' needs a file name in quotes (the "
                                 "program checks what Gmsh reads).");
              const fs::path named(name->text);
              const fs::path target =
                named.is_absolute() ? named : file.parent_path() / named;
              const std::string target_shown =
                named.is_absolute() ? name->text :
                                      (fs::path(shown).parent_path() / named)
                                        .lexically_normal()
                                        .string();
              if (cad)
                {
                  std::string extension = named.extension().string();
                  for (auto &c : extension)
                    c = static_cast<char>(
                      std::tolower(static_cast<unsigned char>(c)));
                  if (extension != ".step" && extension != ".stp" &&
                      extension != ".brep" && extension != ".iges" &&
                      extension != ".igs")
                    throw InputError(
                      where(t) + "'" + t.text + " \"" + name->text +
                      "\"': only CAD files (.step, .stp, .brep, .iges, "
                      ".igs) may be merged; include a script with "
                      "'Include'.");
                }
              const fs::file_status status = fs::status(target, error);
              if (error || !fs::exists(status))
                throw InputError(where(t) + "'" + t.text + " \"" + name->text +
                                 "\"': '" + target_shown + "' does not exist.");
              if (!fs::is_regular_file(status))
                throw InputError(where(t) + "'" + t.text + " \"" + name->text +
                                 "\"': '" + target_shown +
                                 "' is not a regular file.");
              std::string replacement;
              if (include)
                {
                  const fs::path target_canonical =
                    fs::weakly_canonical(target, error);
                  for (std::size_t f = 0; f < inner.size(); ++f)
                    if (inner[f].canonical == target_canonical)
                      {
                        std::string cycle;
                        for (std::size_t g = f; g < inner.size(); ++g)
                          cycle += inner[g].shown + " -> ";
                        throw InputError(where(t) + "'Include \"" + name->text +
                                         "\"' closes a cycle of includes (" +
                                         cycle + target_shown + ").");
                      }
                  if (inner.size() > max_include_depth)
                    throw InputError(where(t) + "'Include \"" + name->text +
                                     "\"' nests includes deeper than " +
                                     std::to_string(max_include_depth) + ".");
                  replacement = scan(target, target_shown, inner);
                }
              else
                replacement =
                  fs::absolute(target, error).lexically_normal().string();
              if (replacement.size() > max_gmsh_string ||
                  replacement.find(name->quote) != std::string::npos)
                throw InputError(where(t) + "'" + t.text + " \"" + name->text +
                                 "\"': the path of the file is too long or "
                                 "holds a quote.");
              rewrites.emplace_back(name->begin,
                                    name->end - name->begin,
                                    replacement);
            }

          // The copy keeps every line where it was: Gmsh's messages name
          // the lines of the user's files.
          std::string filtered = text;
          for (auto r = rewrites.rbegin(); r != rewrites.rend(); ++r)
            filtered.replace(std::get<0>(*r), std::get<1>(*r), std::get<2>(*r));
          const std::string copy_path =
            (folder / (std::to_string(copies.size()) + ".geo")).string();
          std::ofstream out(copy_path, std::ios::binary);
          out << filtered;
          out.close();
          if (!out)
            throw OutputError("cannot write the copy " + copy_path +
                              " of the Gmsh script '" + shown + "'.");
          copies[canonical]      = copy_path;
          shown_names[copy_path] = shown;
          return copy_path;
        }

        static std::string
        read(const fs::path &file, const std::string &shown)
        {
          std::error_code      error;
          const std::uintmax_t size = fs::file_size(file, error);
          if (error)
            throw InputError(entry + "cannot read '" + shown + "'.");
          if (size > max_script_bytes)
            throw InputError(entry + "'" + shown + "' has " +
                             Resources::format_bytes(size) +
                             "; a geometry script has at most " +
                             Resources::format_bytes(max_script_bytes) + ".");
          std::ifstream     in(file, std::ios::binary);
          std::stringstream text;
          text << in.rdbuf();
          if (!in)
            throw InputError(entry + "cannot read '" + shown + "'.");
          return text.str();
        }

        fs::path                           folder;
        std::map<fs::path, std::string>    copies;
        std::map<std::string, std::string> shown_names;
      };



      // ------------------------------------------------------------------
      // The child process.

      /// Lets this process write only below @p folder, execute no file,
      /// open no TCP connection and signal no process outside it (Linux
      /// Landlock, as far as the kernel's version has it). Returns whether
      /// the kernel enforces it.
      bool
      confine_to(const fs::path &folder)
      {
        const long abi = syscall(SYS_landlock_create_ruleset,
                                 nullptr,
                                 0,
                                 LANDLOCK_CREATE_RULESET_VERSION);
        if (abi < 1)
          return false;
        // The access rights and the ruleset attribute of the kernel's
        // ABI (linux/landlock.h of this system may be older).
        constexpr __u64 execute = 1ULL << 0, write_file = 1ULL << 1,
                        remove_dir = 1ULL << 4, remove_file = 1ULL << 5,
                        make_char = 1ULL << 6, make_dir = 1ULL << 7,
                        make_reg = 1ULL << 8, make_sock = 1ULL << 9,
                        make_fifo = 1ULL << 10, make_block = 1ULL << 11,
                        make_sym = 1ULL << 12, refer = 1ULL << 13,
                        truncate = 1ULL << 14;
        struct
        {
          __u64 handled_access_fs;
          __u64 handled_access_net;
          __u64 scoped;
        } attributes{};
        __u64 writes = write_file | remove_dir | remove_file | make_char |
                       make_dir | make_reg | make_sock | make_fifo |
                       make_block | make_sym;
        if (abi >= 2)
          writes |= refer;
        if (abi >= 3)
          writes |= truncate;
        attributes.handled_access_fs = writes | execute;
        std::size_t size             = sizeof(__u64);
        if (abi >= 4)
          {
            // Binding and connecting TCP ports.
            attributes.handled_access_net = (1ULL << 0) | (1ULL << 1);
            size                          = 2 * sizeof(__u64);
          }
        if (abi >= 6)
          {
            // Abstract Unix sockets and signals outside.
            attributes.scoped = (1ULL << 0) | (1ULL << 1);
            size              = 3 * sizeof(__u64);
          }
        const int ruleset = static_cast<int>(
          syscall(SYS_landlock_create_ruleset, &attributes, size, 0));
        if (ruleset < 0)
          return false;
        const int below = open(folder.c_str(), O_PATH | O_CLOEXEC);
        landlock_path_beneath_attr rule{};
        rule.allowed_access = writes;
        rule.parent_fd      = below;
        const bool ok       = below >= 0 &&
                        syscall(SYS_landlock_add_rule,
                                ruleset,
                                LANDLOCK_RULE_PATH_BENEATH,
                                &rule,
                                0) == 0 &&
                        prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 &&
                        syscall(SYS_landlock_restrict_self, ruleset, 0) == 0;
        if (below >= 0)
          close(below);
        close(ruleset);
        return ok;
      }



      /// The virtual memory this process maps now, in bytes.
      double
      mapped_memory()
      {
        std::ifstream statm("/proc/self/statm");
        double        pages = 0;
        statm >> pages;
        return pages * static_cast<double>(sysconf(_SC_PAGESIZE));
      }



      void
      limit(const int resource, const double value)
      {
        rlimit current{};
        getrlimit(resource, &current);
        rlim_t wanted =
          value >= 1.8e19 ? RLIM_INFINITY : static_cast<rlim_t>(value);
        if (current.rlim_max != RLIM_INFINITY)
          wanted = std::min(wanted, current.rlim_max);
        rlimit next{};
        next.rlim_cur = wanted;
        next.rlim_max = resource == RLIMIT_CPU && wanted != RLIM_INFINITY ?
                          std::min<rlim_t>(wanted + 10, current.rlim_max) :
                          wanted;
        setrlimit(resource, &next);
      }



      /// Gmsh's library state for one meshing: initialized quietly, with
      /// its log recorded, finalized on every way out.
      struct GmshSession
      {
        GmshSession()
        {
          gmsh::initialize(0, nullptr, false);
          gmsh::option::setNumber("General.Terminal", 0);
          gmsh::logger::start();
        }
        ~GmshSession()
        {
          gmsh::logger::stop();
          gmsh::finalize();
        }
        /// Gmsh's last error, or its last log line, for a message.
        std::string
        last_error() const
        {
          std::string error;
          gmsh::logger::getLastError(error);
          if (error.empty())
            {
              std::vector<std::string> log;
              gmsh::logger::get(log);
              if (!log.empty())
                error = log.back();
            }
          if (error.rfind("Error: ", 0) == 0)
            error = error.substr(7);
          std::string flat;
          for (const char c : error)
            flat += (c == '\n' ? ' ' : c);
          return flat.empty() ? "no message" : flat;
        }
      };



      /// The number of elements of dimension @p dim on entity @p tag.
      double
      count_elements(const int dim, const int tag)
      {
        std::vector<int>                      types;
        std::vector<std::vector<std::size_t>> tags, nodes;
        gmsh::model::mesh::getElements(types, tags, nodes, dim, tag);
        double n = 0;
        for (const auto &t : tags)
          n += static_cast<double>(t.size());
        return n;
      }



      /// The dim-1 entities bounding entity (@p dim, @p tag).
      std::vector<int>
      boundary(const int dim, const int tag)
      {
        gmsh::vectorpair out;
        gmsh::model::getBoundary({{dim, tag}}, out, false, false, false);
        std::vector<int> tags;
        for (const auto &[d, t] : out)
          tags.push_back(std::abs(t));
        std::sort(tags.begin(), tags.end());
        tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
        return tags;
      }



      /**
       * Estimates of the element counts of a quasi-uniform mesh from its
       * boundary. A plane region bounded by n segments of length h has
       * area at most (n h)^2 / (4 pi) (the isoperimetric inequality), so
       * about n^2 / (sqrt(3) pi) equilateral triangles of side h; a solid
       * bounded by m such triangles has volume at most S^(3/2) /
       * (6 sqrt(pi)) with S = m sqrt(3) h^2 / 4, and Gmsh fills a volume V
       * with about 5 V / h^3 tetrahedra (a unit cube at h = 0.1: 4994),
       * 0.6 times as many as regular ones of edge h. For a square these
       * estimate 1.3 times Gmsh's triangles, for a cube 2 times its
       * tetrahedra; graded sizes, or closed surfaces with hardly any
       * boundary curve (a sphere), can make them far too low: estimates,
       * not bounds (the count of the final mesh is checked too).
       */
      double
      triangles_from_segments(const double n)
      {
        return n * n / (std::sqrt(3.) * M_PI);
      }

      double
      tetrahedra_from_triangles(const double m)
      {
        return 0.6 * std::sqrt(2. / M_PI) *
               std::pow(std::sqrt(3.) * m / 4., 1.5);
      }



      /// The mesh of the script, in the child: the MSH 2.2 file @p msh.
      void
      mesh_in_child(
        const std::string                                      &script,
        const std::string                                      &shown,
        const std::string                                      &msh,
        const unsigned int                                      dim,
        const double                                            size_factor,
        const bool                                              tensor_product,
        const ScriptCopies                                     &copies,
        const std::function<void(double, const std::string &)> &check_size)
      {
        GmshSession session;
        const auto  gmsh_error = [&]() {
          return InputError(entry + "Gmsh cannot mesh '" + shown +
                            "': " + copies.rename(session.last_error()));
        };
        const int   d    = static_cast<int>(dim);
        const char *kind = tensor_product ?
                             (dim == 2 ? "quadrilaterals" : "hexahedra") :
                             (dim == 2 ? "triangles" : "tetrahedra");
        // Gmsh's subdivision splits each triangle into 3 quadrilaterals
        // and each tetrahedron into 4 hexahedra.
        const double per_simplex = tensor_product ? (dim == 2 ? 3. : 4.) : 1.;
        try
          {
            gmsh::option::setNumber("Mesh.MeshSizeFactor", size_factor);
            gmsh::open(script);
            {
              std::string error;
              gmsh::logger::getLastError(error);
              if (!error.empty())
                throw gmsh_error();
            }
            // A script may set these; the program reads first-order MSH
            // 2.2 with the elements of the physical groups.
            gmsh::option::setNumber("Mesh.ElementOrder", 1);
            gmsh::option::setNumber("Mesh.SubdivisionAlgorithm",
                                    tensor_product ? (dim == 2 ? 1 : 2) : 0);
            gmsh::option::setNumber("Mesh.RecombineAll", 0);
            // The subdivision's new nodes on the straight edges and flat
            // faces: placed on a curved surface, they fold thin cells at
            // the boundary (Jacobians < 0 at a vertex).
            gmsh::option::setNumber("Mesh.SecondOrderLinear",
                                    tensor_product ? 1 : 0);
            gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
            gmsh::option::setNumber("Mesh.Binary", 0);
            gmsh::option::setNumber("Mesh.SaveAll", 0);
            gmsh::option::setNumber("Mesh.SaveParametric", 0);
            gmsh::option::setNumber("Mesh.SaveElementTagType", 1);

            gmsh::vectorpair cells;
            gmsh::model::getEntities(cells, d);
            if (cells.empty())
              throw InputError(
                entry + "the Gmsh script '" + shown + "' yields no " +
                std::to_string(dim) +
                "D elements (Dimension = " + std::to_string(dim) + ").");
            // With physical groups, Gmsh writes only the elements in one:
            // an entity outside every group would be a hole in the body.
            gmsh::vectorpair groups;
            gmsh::model::getPhysicalGroups(groups, -1);
            if (!groups.empty())
              for (const auto &[cell_dim, tag] : cells)
                {
                  std::vector<int> physical;
                  gmsh::model::getPhysicalGroupsForEntity(cell_dim,
                                                          tag,
                                                          physical);
                  if (physical.empty())
                    throw InputError(
                      entry + "the Gmsh script '" + shown +
                      "': " + (dim == 2 ? "surface " : "volume ") +
                      std::to_string(tag) +
                      " has no physical group; the script has physical "
                      "groups, so Gmsh would leave its elements out (add "
                      "it to a Physical " +
                      (dim == 2 ? "Surface" : "Volume") + ").");
                }

            // 1D mesh, then an estimate of the 2D (and 3D) counts.
            gmsh::model::mesh::generate(1);
            std::map<int, double> surface_triangles;
            gmsh::vectorpair      surfaces;
            gmsh::model::getEntities(surfaces, 2);
            for (const auto &[surface_dim, s] : surfaces)
              {
                double segments = 0;
                for (const int c : boundary(surface_dim, s))
                  segments += count_elements(1, c);
                surface_triangles[s] = triangles_from_segments(segments);
              }
            const auto estimate = [&]() {
              double n = 0;
              if (dim == 2)
                for (const auto &[s, m] : surface_triangles)
                  n += m;
              else
                for (const auto &[cell_dim, v] : cells)
                  {
                    double m = 0;
                    for (const int s : boundary(cell_dim, v))
                      m += surface_triangles[s];
                    n += tetrahedra_from_triangles(m);
                  }
              return n;
            };
            const auto check_estimate = [&](const char *from) {
              const double n = per_simplex * estimate();
              check_size(n,
                         entry + "the Gmsh script '" + shown +
                           "' would make about " + Resources::format_count(n) +
                           " " + kind + " (estimated from its " + from +
                           " mesh; Geometry/Mesh size factor = " +
                           Resources::format_count(size_factor) + ")");
            };
            check_estimate("1D");
            if (dim == 3)
              {
                gmsh::model::mesh::generate(2);
                for (auto &[s, m] : surface_triangles)
                  m = count_elements(2, s);
                check_estimate("2D");
              }
            gmsh::model::mesh::generate(d);
            std::vector<int> types;
            gmsh::model::mesh::getElementTypes(types, d);
            if (types.empty())
              throw InputError(
                entry + "the Gmsh script '" + shown + "' yields no " +
                std::to_string(dim) +
                "D elements (Dimension = " + std::to_string(dim) + ").");
            double n = 0;
            for (const auto &[cell_dim, v] : cells)
              n += count_elements(cell_dim, v);
            check_size(n,
                       entry + "the Gmsh script '" + shown + "' makes " +
                         Resources::format_count(n) + " " + kind);
            gmsh::write(msh);
            std::string error;
            gmsh::logger::getLastError(error);
            if (!error.empty())
              throw gmsh_error();
          }
        catch (const Error &)
          {
            throw;
          }
        catch (const std::bad_alloc &)
          {
            throw;
          }
        catch (...)
          {
            // Gmsh reports its errors by throwing values of its own.
            throw gmsh_error();
          }
      }



      /// Writes all of @p text to @p fd.
      void
      write_all(const int fd, const std::string &text)
      {
        std::size_t done = 0;
        while (done < text.size())
          {
            const ssize_t n = write(fd, text.data() + done, text.size() - done);
            if (n < 0 && errno == EINTR)
              continue;
            if (n <= 0)
              return;
            done += static_cast<std::size_t>(n);
          }
      }
#endif
    } // namespace



    std::string
    mesh_geometry_script(
      const std::string                                      &file,
      const unsigned int                                      dim,
      const double                                            size_factor,
      const bool                                              tensor_product,
      const std::function<void(double, const std::string &)> &check_size)
    {
#ifndef DEAL_II_GMSH_WITH_API
      (void)dim;
      (void)size_factor;
      (void)tensor_product;
      (void)check_size;
      throw InputError(entry + "'" + file +
                       "' is a Gmsh geometry script, but deal.II was built "
                       "without the Gmsh API; mesh it with gmsh and give the "
                       ".msh file.");
#else
      PrivateFolder     folder(file);
      ScriptCopies      copies(folder.path);
      const std::string script = copies.copy(fs::path(file), file);
      const std::string msh    = (folder.path / "mesh.msh").string();

      // The limits of the child: the memory this machine has beyond what
      // the program maps already, and a mesh file of at most 200 bytes
      // per element of the largest mesh that would fit.
      const double memory = Resources::available_memory();
      std::fflush(nullptr);
      int channel[2];
      if (pipe2(channel, O_CLOEXEC) != 0)
        throw OutputError(std::string("cannot create a pipe for Gmsh: ") +
                          std::strerror(errno) + ".");
      const pid_t child = fork();
      if (child < 0)
        {
          close(channel[0]);
          close(channel[1]);
          throw OutputError(std::string("cannot start a process for Gmsh: ") +
                            std::strerror(errno) + ".");
        }
      if (child == 0)
        {
          // The child: never MPI, never the parent's exit handlers.
          close(channel[0]);
          std::string reply;
          try
            {
              const int null = open("/dev/null", O_RDWR);
              if (null >= 0)
                {
                  dup2(null, 0);
                  dup2(null, 1);
                  dup2(null, 2);
                  close(null);
                }
              if (chdir(folder.path.c_str()) != 0)
                throw OutputError("cannot enter " + folder.path.string() + ".");
              limit(RLIMIT_AS, mapped_memory() + memory);
              limit(RLIMIT_CPU, time_limit_seconds);
              limit(RLIMIT_FSIZE, std::max(1e8, 200. * memory / 1024.));
              limit(RLIMIT_CORE, 0);
              confine_to(folder.path);
              mesh_in_child(script,
                            file,
                            msh,
                            dim,
                            size_factor,
                            tensor_product,
                            copies,
                            check_size);
              reply = "O";
            }
          catch (const InputError &e)
            {
              reply = std::string("I") + e.what();
            }
          catch (const OutputError &e)
            {
              reply = std::string("W") + e.what();
            }
          catch (const std::bad_alloc &)
            {
              reply = "M";
            }
          catch (const std::exception &e)
            {
              reply = std::string("E") + e.what();
            }
          catch (...)
            {
              reply = "E";
            }
          write_all(channel[1], reply);
          close(channel[1]);
          _exit(0);
        }

      // The parent: the child's reply, within the time limit.
      close(channel[1]);
      std::string reply;
      bool        timed_out = false;
      const auto  deadline  = std::chrono::steady_clock::now() +
                            std::chrono::seconds(time_limit_seconds);
      while (true)
        {
          const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(
              deadline - std::chrono::steady_clock::now())
              .count();
          if (left <= 0)
            {
              timed_out = true;
              break;
            }
          pollfd    wait_for{channel[0], POLLIN, 0};
          const int ready =
            poll(&wait_for,
                 1,
                 static_cast<int>(std::min<long long>(left, 60000)));
          if (ready < 0 && errno == EINTR)
            continue;
          if (ready <= 0)
            continue;
          char          buffer[4096];
          const ssize_t n = read(channel[0], buffer, sizeof(buffer));
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0)
            break;
          reply.append(buffer, static_cast<std::size_t>(n));
        }
      close(channel[0]);
      if (timed_out)
        kill(child, SIGKILL);
      int status = 0;
      while (waitpid(child, &status, 0) < 0 && errno == EINTR)
        {}

      const std::string gmsh = entry + "Gmsh cannot mesh '" + file + "': ";
      if (timed_out)
        throw InputError(gmsh + "it took more than " +
                         std::to_string(time_limit_seconds) + " s.");
      if (WIFSIGNALED(status))
        {
          const int signal = WTERMSIG(status);
          if (signal == SIGXCPU)
            throw InputError(gmsh + "it took more than " +
                             std::to_string(time_limit_seconds) +
                             " s of processor time.");
          if (signal == SIGXFSZ)
            throw InputError(gmsh + "its mesh file grew beyond the limit.");
          if (signal == SIGKILL)
            throw InputError(gmsh + "Gmsh was killed (out of memory?).");
          throw InputError(gmsh + "Gmsh crashed (" + strsignal(signal) +
                           "; out of memory?).");
        }
      if (reply.empty())
        throw InputError(gmsh + "Gmsh ended with status " +
                         std::to_string(WEXITSTATUS(status)) +
                         " before it made the mesh.");
      const char        kind    = reply[0];
      const std::string message = reply.substr(1);
      if (kind == 'I')
        throw InputError(message);
      if (kind == 'W')
        throw OutputError(message);
      if (kind == 'M')
        throw InputError(gmsh + "Gmsh ran out of memory (" +
                         Resources::format_bytes(memory) + " available).");
      if (kind == 'E')
        throw InputError(gmsh + (message.empty() ? "no message" : message));

      std::ifstream     in(msh);
      std::stringstream content;
      content << in.rdbuf();
      const std::string text = content.str();
      if (!in || text.empty())
        throw OutputError("cannot read the Gmsh mesh of '" + file +
                          "' back from " + msh + ".");
      return text;
#endif
    }
  } // namespace Mesh
} // namespace InvertibleElasticity
