#ifndef invertible_elasticity_mesh_mesh_parameters_h
#define invertible_elasticity_mesh_mesh_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Mesh
  {
    using namespace dealii;

    /**
     * `subsection Geometry`: where the coarse mesh comes from (a deal.II
     * generator or a file in Gmsh, VTK or Abaqus format), its cell type,
     * scaling and global refinement.
     */
    struct MeshParameters
    {
      std::string               source    = "generator";
      std::string               generator = "box";
      std::string               cell_type = "tensor product";
      std::vector<double>       lower_corner, upper_corner;
      std::vector<unsigned int> subdivisions;
      double                    radius      = 1.;
      double                    half_length = 1.;
      std::string               file;
      unsigned int              global_refinement = 0;
      double                    scale             = 1.;
      /// Gmsh's Mesh.MeshSizeFactor for a geometry script (.geo).
      double mesh_size_factor = 1.;
      /// For a Gmsh script: "simplex" or "tensor product" (subdivided).
      std::string script_cell_type = "simplex";
      /// Geometry/Copies: per copy its offset (dim values) and, where
      /// turned, the angle (2D) or the angle and the axis (3D).
      std::vector<std::vector<double>> copies;
      /// Geometry/Copy material ids: one per copy, or none.
      std::vector<unsigned int> copy_material_ids;

      /// Declare the entries of `subsection Geometry`.
      static void
      declare_parameters(ParameterHandler &prm);

      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);
    };

    /**
     * Build the (serial, globally refined) mesh that @p parameters describe,
     * with its Copies.
     * Boundary ids: the generators' colorized ids (box: 2i and 2i+1 for the
     * faces x_i = lower and upper; ball: 0; cylinder: 0 mantle, 1 and 2 the
     * ends), or the file's physical tags. A missing or unreadable file
     * throws InputError.
     */
    template <int dim>
    void
    create_mesh(const MeshParameters &parameters, Triangulation<dim> &mesh);

    /// Counts of cells, vertices, boundary faces per id, cells per material
    /// id, the bounding box and the range of cell measures, for
    /// `--mesh-info`.
    template <int dim>
    void
    print_mesh_info(const Triangulation<dim> &mesh, std::ostream &out);
  } // namespace Mesh
} // namespace InvertibleElasticity

#endif
