#ifndef invertible_elasticity_mesh_gmsh_script_h
#define invertible_elasticity_mesh_gmsh_script_h

#include <string>

namespace InvertibleElasticity
{
  namespace Mesh
  {
    /**
     * Meshes the Gmsh geometry script @p file (a `.geo` file: points,
     * curves, surfaces and volumes, or OpenCASCADE solids, with physical
     * groups for the ids) with the Gmsh library in this process: first-order
     * triangles (@p dim = 2) or tetrahedra (@p dim = 3), element sizes
     * scaled by @p size_factor (Gmsh's Mesh.MeshSizeFactor). Returns the
     * mesh as MSH 2.2 ASCII text. Gmsh prints nothing; an error in the
     * script, or a script that yields no element of dimension @p dim,
     * throws InputError naming Geometry/Mesh file with Gmsh's message.
     */
    std::string
    mesh_geometry_script(const std::string &file,
                         const unsigned int dim,
                         const double       size_factor);
  } // namespace Mesh
} // namespace InvertibleElasticity

#endif
