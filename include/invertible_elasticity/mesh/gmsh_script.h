#ifndef invertible_elasticity_mesh_gmsh_script_h
#define invertible_elasticity_mesh_gmsh_script_h

#include <functional>
#include <string>

namespace InvertibleElasticity
{
  namespace Mesh
  {
    /**
     * Meshes the Gmsh geometry script @p file (a `.geo` file: points,
     * curves, surfaces and volumes, or OpenCASCADE solids, with physical
     * groups for the ids) with the Gmsh library: first-order triangles
     * (@p dim = 2) or tetrahedra (@p dim = 3), element sizes scaled by
     * @p size_factor (Gmsh's Mesh.MeshSizeFactor); with @p tensor_product
     * Gmsh subdivides every triangle into 3 quadrilaterals and every
     * tetrahedron into 4 hexahedra (Mesh.SubdivisionAlgorithm). Returns
     * the mesh as MSH 2.2 ASCII text.
     *
     * A script is a mesh description, not a program (doc/simulation.md,
     * "the trust model of a .geo script"):
     * - its text and that of every file it includes is scanned first:
     *   commands that write files, run programs, talk to servers, wait, end
     *   the program or mesh by themselves, and options outside the Mesh and
     *   Geometry categories, are refused naming FILE:LINE; `Include` is
     *   resolved relative to the including file (cycles and a depth beyond
     *   20 refused); Gmsh reads filtered copies in a private folder;
     * - Gmsh runs in a child process (fork, never MPI) that can write only
     *   into that folder and execute nothing (Landlock, where the kernel
     *   has it), with limits on memory, processor time, file size and wall
     *   time; its crash, exit or runaway becomes an InputError;
     * - before each meshing stage the element count is estimated from the
     *   previous one and handed to @p check_size (which throws InputError
     *   when the run would not fit: its arguments are the estimated or
     *   counted cells and a description of where the number comes from);
     * - with physical groups, a surface (2D) or volume (3D) without one is
     *   refused by name: Gmsh would drop its elements.
     *
     * Gmsh prints nothing. Every refusal is an InputError naming Geometry/
     * Mesh file; a TMPDIR that is not a folder is an OutputError naming it.
     */
    std::string
    mesh_geometry_script(
      const std::string                                      &file,
      const unsigned int                                      dim,
      const double                                            size_factor,
      const bool                                              tensor_product,
      const std::function<void(double, const std::string &)> &check_size);
  } // namespace Mesh
} // namespace InvertibleElasticity

#endif
