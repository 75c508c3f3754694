// Rigid obstacles given by a triangulated surface: reading STL and Gmsh
// surface files.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/parameter_file.h>
#include <invertible_elasticity/contact/surface_obstacle.h>

#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// STL's triangles as corner coordinates, nine per triangle.
      std::vector<double>
      read_stl(const std::string &file, const std::string &entry)
      {
        std::ifstream in(file, std::ios::binary);
        if (!in)
          throw InputError(entry + ": cannot open '" + file + "'.");
        const std::string   bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        std::vector<double> corners;
        // Binary: an 80 byte header, the number of triangles (uint32) and
        // 50 bytes per triangle (normal, three corners as float32, an
        // attribute). An ASCII file starts with "solid", but so may a
        // binary one's header: the size decides.
        std::uint32_t n = 0;
        if (bytes.size() >= 84)
          std::memcpy(&n, bytes.data() + 80, 4);
        if (bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t(n))
          {
            for (std::size_t k = 0; k < n; ++k)
              for (unsigned int c = 0; c < 9; ++c)
                {
                  float value;
                  std::memcpy(&value,
                              bytes.data() + 84 + 50 * k + 12 + 4 * c,
                              4);
                  corners.push_back(value);
                }
            return corners;
          }
        if (bytes.compare(0, 5, "solid") != 0)
          throw InputError(entry + ": '" + file +
                           "' is neither an ASCII STL file (it does not "
                           "start with 'solid') nor a binary one (its size "
                           "is not 84 + 50 n bytes).");
        std::istringstream words(bytes);
        std::string        word;
        std::size_t        line_vertices = 0;
        while (words >> word)
          if (word == "vertex")
            {
              std::array<std::string, 3> text;
              for (auto &t : text)
                words >> t;
              for (const auto &t : text)
                {
                  char  *end   = nullptr;
                  double value = std::strtod(t.c_str(), &end);
                  if (t.empty() || *end != '\0')
                    throw InputError(entry + ": '" + file + "': vertex " +
                                     std::to_string(line_vertices + 1) +
                                     " has the coordinate '" + t +
                                     "', not a number.");
                  corners.push_back(value);
                }
              ++line_vertices;
            }
        if (corners.size() % 9 != 0)
          throw InputError(entry + ": '" + file + "' has " +
                           std::to_string(corners.size() / 3) +
                           " vertices, not three per facet.");
        return corners;
      }
    } // namespace



    template <int dim>
    void
    read_surface_mesh(const std::string                          &file,
                      const std::string                          &entry,
                      std::vector<Point<dim>>                    &points,
                      std::vector<std::array<unsigned int, dim>> &faces)
    {
      points.clear();
      faces.clear();
      check_regular_file(file, entry);
      const std::string extension = std::filesystem::path(file).extension();
      if (extension == ".stl" || extension == ".STL")
        {
          if (dim != 3)
            throw InputError(entry + ": '" + file +
                             "' is an STL file, a surface of triangles in "
                             "3D; in 2D give a Gmsh .msh file of lines.");
          const auto corners = read_stl(file, entry);
          // Equal coordinates are one vertex.
          std::map<std::array<double, 3>, unsigned int> index;
          for (std::size_t k = 0; k < corners.size(); k += 9)
            {
              std::array<unsigned int, dim> face;
              for (unsigned int v = 0; v < 3; ++v)
                {
                  const std::array<double, 3> x{{corners[k + 3 * v],
                                                 corners[k + 3 * v + 1],
                                                 corners[k + 3 * v + 2]}};
                  const auto [at, added] = index.emplace(x, points.size());
                  if (added)
                    {
                      Point<dim> p;
                      for (unsigned int c = 0; c < dim; ++c)
                        p[c] = x[c];
                      points.push_back(p);
                    }
                  face[v % dim] = at->second;
                }
              faces.push_back(face);
            }
        }
      else if (extension == ".msh")
        {
          Triangulation<dim - 1, dim> surface;
          GridIn<dim - 1, dim>        grid_in(surface);
          std::ifstream               in(file);
          if (!in)
            throw InputError(entry + ": cannot open '" + file + "'.");
          CaptureStandardError quiet;
          try
            {
              grid_in.read_msh(in);
            }
          catch (const ExceptionBase &e)
            {
              const std::string message = single_line_message(e);
              throw InputError(entry + ": cannot read '" + file + "' as a " +
                               (dim == 3 ? "surface of triangles and "
                                           "quadrilaterals" :
                                           "curve of lines") +
                               (message.empty() ? "." : ": " + message));
            }
          catch (const std::exception &e)
            {
              std::string        message, word;
              std::istringstream split(e.what());
              while (split >> word)
                message += (message.empty() ? "" : " ") + word;
              throw InputError(entry + ": cannot read '" + file +
                               "': " + message);
            }
          std::map<unsigned int, unsigned int> index;
          const auto vertex = [&](const unsigned int i) {
            const auto [at, added] = index.emplace(i, points.size());
            if (added)
              points.push_back(surface.get_vertices()[i]);
            return at->second;
          };
          for (const auto &cell : surface.active_cell_iterators())
            {
              if constexpr (dim == 2)
                faces.push_back({{vertex(cell->vertex_index(0)),
                                  vertex(cell->vertex_index(1))}});
              else if (cell->n_vertices() == 3)
                faces.push_back({{vertex(cell->vertex_index(0)),
                                  vertex(cell->vertex_index(1)),
                                  vertex(cell->vertex_index(2))}});
              else
                {
                  // deal.II's quadrilateral 0 1 / 2 3 (lexicographic): the
                  // triangles 0 1 3 and 0 3 2.
                  const unsigned int a = vertex(cell->vertex_index(0)),
                                     b = vertex(cell->vertex_index(1)),
                                     c = vertex(cell->vertex_index(2)),
                                     d = vertex(cell->vertex_index(3));
                  faces.push_back({{a, b, d}});
                  faces.push_back({{a, d, c}});
                }
            }
        }
      else
        throw InputError(entry + ": unknown format '" + extension + "' of '" +
                         file + "' (use an STL file .stl or a Gmsh .msh).");
      if (faces.empty())
        throw InputError(entry + ": '" + file + "' holds no " +
                         (dim == 3 ? "triangles." : "lines."));
      double size = 0.;
      for (const auto &p : points)
        for (unsigned int c = 0; c < dim; ++c)
          {
            if (!std::isfinite(p[c]))
              throw InputError(entry + ": '" + file +
                               "' has a coordinate that is not finite.");
            size = std::max(size, std::abs(p[c]));
          }
      for (unsigned int f = 0; f < faces.size(); ++f)
        {
          const auto &v       = faces[f];
          double      measure = 0.;
          if constexpr (dim == 2)
            measure = points[v[0]].distance(points[v[1]]);
          else
            // The square root of the doubled area: a length.
            measure = std::sqrt(cross_product_3d(points[v[1]] - points[v[0]],
                                                 points[v[2]] - points[v[0]])
                                  .norm());
          if (!(measure > 1e-10 * size))
            {
              std::ostringstream text;
              text << entry << ": '" << file
                   << "': " << (dim == 3 ? "triangle " : "line ") << f + 1
                   << " (at " << points[v[0]] << ") has no "
                   << (dim == 3 ? "area" : "length")
                   << "; remove it or merge its vertices.";
              throw InputError(text.str());
            }
        }
    }



    template void
    read_surface_mesh<2>(const std::string &,
                         const std::string &,
                         std::vector<Point<2>> &,
                         std::vector<std::array<unsigned int, 2>> &);
    template void
    read_surface_mesh<3>(const std::string &,
                         const std::string &,
                         std::vector<Point<3>> &,
                         std::vector<std::array<unsigned int, 3>> &);
  } // namespace Contact
} // namespace InvertibleElasticity
