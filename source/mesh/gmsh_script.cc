#include <deal.II/base/config.h>

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/mesh/gmsh_script.h>

#ifdef DEAL_II_GMSH_WITH_API
#  include <gmsh.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

namespace InvertibleElasticity
{
  namespace Mesh
  {
#ifdef DEAL_II_GMSH_WITH_API
    namespace
    {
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
    } // namespace
#endif



    std::string
    mesh_geometry_script(const std::string &file,
                         const unsigned int dim,
                         const double       size_factor)
    {
      const std::string entry = "Geometry/Mesh file: ";
#ifndef DEAL_II_GMSH_WITH_API
      (void)dim;
      (void)size_factor;
      throw InputError(entry + "'" + file +
                       "' is a Gmsh geometry script, but deal.II was built "
                       "without the Gmsh API; mesh it with gmsh and give the "
                       ".msh file.");
#else
      // The mesh goes through a private temporary file: Gmsh writes only
      // to files.
      std::string name = (std::filesystem::temp_directory_path() /
                          "invertible-elasticity-XXXXXX")
                           .string();
      std::vector<char> buffer(name.begin(), name.end());
      buffer.push_back('\0');
      const int descriptor = mkstemp(buffer.data());
      if (descriptor < 0)
        throw OutputError("cannot create a temporary file in " +
                          std::filesystem::temp_directory_path().string() +
                          " for the Gmsh mesh of '" + file + "'.");
      close(descriptor);
      const std::string placeholder(buffer.data());
      const std::string msh = placeholder + ".msh";
      std::remove(placeholder.c_str());

      std::string text;
      {
        GmshSession session;
        try
          {
            gmsh::option::setNumber("Mesh.MeshSizeFactor", size_factor);
            gmsh::open(file);
            // A script may set these; the program reads first-order MSH 2.2.
            gmsh::option::setNumber("Mesh.ElementOrder", 1);
            gmsh::option::setNumber("Mesh.MshFileVersion", 2.2);
            gmsh::option::setNumber("Mesh.Binary", 0);
            gmsh::model::mesh::generate(static_cast<int>(dim));
            std::vector<int> types;
            gmsh::model::mesh::getElementTypes(types, static_cast<int>(dim));
            if (types.empty())
              throw InputError(
                entry + "the Gmsh script '" + file + "' yields no " +
                std::to_string(dim) +
                "D elements (Dimension = " + std::to_string(dim) + ").");
            gmsh::write(msh);
          }
        catch (const InputError &)
          {
            std::remove(msh.c_str());
            throw;
          }
        catch (...)
          {
            // Gmsh reports its errors by throwing values of its own.
            std::remove(msh.c_str());
            throw InputError(entry + "Gmsh cannot mesh '" + file +
                             "': " + session.last_error());
          }
        std::string error;
        gmsh::logger::getLastError(error);
        if (!error.empty())
          {
            std::remove(msh.c_str());
            throw InputError(entry + "Gmsh cannot mesh '" + file +
                             "': " + session.last_error());
          }
      }
      std::ifstream     in(msh);
      std::stringstream content;
      content << in.rdbuf();
      std::remove(msh.c_str());
      text = content.str();
      if (!in || text.empty())
        throw OutputError("cannot read the Gmsh mesh of '" + file +
                          "' back from " + msh + ".");
      return text;
#endif
    }
  } // namespace Mesh
} // namespace InvertibleElasticity
