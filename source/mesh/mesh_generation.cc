#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/parameter_file.h>
#include <invertible_elasticity/base/resources.h>
#include <invertible_elasticity/mesh/gmsh_script.h>
#include <invertible_elasticity/mesh/mesh_parameters.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/physics/transformations.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Mesh
  {



    void
    MeshParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      prm.declare_entry("Mesh source",
                        "generator",
                        Patterns::Selection("generator|file"),
                        "generator: one of deal.II's generators (entry "
                        "Generator); file: the file of entry Mesh file.");
      prm.declare_entry("Generator",
                        "box",
                        Patterns::Selection("box|ball|cylinder"),
                        "box: a subdivided rectangle or box between Lower "
                        "corner and Upper corner, boundary ids 2i and 2i+1 on "
                        "the faces x_i = lower and x_i = upper; ball: a ball "
                        "of the given Radius around the origin, boundary id "
                        "0; cylinder (3D): a cylinder along x of the given "
                        "Radius and Half length, ids 0 (mantle), 1 (x = -L), "
                        "2 (x = +L).");
      prm.declare_entry("Cell type",
                        "tensor product",
                        Patterns::Selection("tensor product|simplex"),
                        "tensor product: quadrilaterals or hexahedra; "
                        "simplex: triangles or tetrahedra (generated ones are "
                        "split from the tensor-product mesh).");
      prm.declare_entry("Lower corner",
                        "0, 0, 0",
                        Patterns::List(Patterns::Double(), 2, 3),
                        "box: the lower corner in m (the first dim values "
                        "are used).");
      prm.declare_entry("Upper corner",
                        "1, 1, 1",
                        Patterns::List(Patterns::Double(), 2, 3),
                        "box: the upper corner in m.");
      prm.declare_entry("Subdivisions",
                        "1, 1, 1",
                        Patterns::List(Patterns::Integer(1), 2, 3),
                        "box: the number of cells along each axis.");
      prm.declare_entry("Radius",
                        "1",
                        Patterns::Double(0),
                        "ball and cylinder: the radius in m.");
      prm.declare_entry("Half length",
                        "1",
                        Patterns::Double(0),
                        "cylinder: half its length in m.");
      prm.declare_entry(
        "Mesh file",
        "",
        Patterns::Anything(),
        "Mesh file source: a Gmsh (.msh), VTK (.vtk) or "
        "Abaqus (.inp) file, read by its extension, or a "
        "Gmsh geometry script (.geo), meshed with Gmsh at "
        "run time into triangles or tetrahedra; physical "
        "tags become boundary and material ids. A relative path is taken from the "
        "working folder.");
      prm.declare_entry("Mesh size factor",
                        "1",
                        Patterns::Double(0),
                        "For a Gmsh geometry script: the factor on its "
                        "element sizes (Gmsh's Mesh.MeshSizeFactor; 0.5 "
                        "halves them).");
      prm.declare_entry("Script cell type",
                        "simplex",
                        Patterns::Selection("simplex|tensor product"),
                        "For a Gmsh geometry script: simplex: triangles or "
                        "tetrahedra; tensor product: Gmsh subdivides each "
                        "triangle into 3 quadrilaterals and each "
                        "tetrahedron into 4 hexahedra (its "
                        "Mesh.SubdivisionAlgorithm), so the same script "
                        "gives a hexahedral mesh.");
      prm.declare_entry(
        "Copies",
        "",
        Patterns::Anything(),
        "More bodies from the same mesh: placements separated by ';', each "
        "'dx, dy' or 'dx, dy, angle' in 2D, 'dx, dy, dz' or 'dx, dy, dz, "
        "angle, ax, ay, az' in 3D: a copy of the mesh (after Scale) turned "
        "by angle (radians, counter-clockwise; in 3D about the axis (ax, "
        "ay, az) through the origin), then moved by (dx, dy, dz). Each copy "
        "keeps the mesh's boundary ids and is a body of its own (with Self "
        "contact, its surface touches the others'); copies must not "
        "overlap. Not with Generator = ball or cylinder (their curved "
        "boundaries are not copied). Empty: the mesh alone.");
      prm.declare_entry(
        "Copy material ids",
        "",
        Patterns::Anything(),
        "One material id in [0, 254] per copy (comma-separated) given to "
        "all its cells, so that Material k subsections can tell the bodies "
        "apart; empty: the copies keep the mesh's material ids.");
      prm.declare_entry("Global refinement",
                        "0",
                        Patterns::Integer(0, 12),
                        "Number of times every cell is refined.");
      prm.declare_entry("Scale",
                        "1",
                        Patterns::Double(0),
                        "Factor applied to all coordinates (e.g. 0.001 for a "
                        "file in mm); must be positive.");
      prm.leave_subsection();
    }



    void
    MeshParameters::parse_parameters(ParameterHandler  &prm,
                                     const unsigned int dim)
    {
      prm.enter_subsection("Geometry");
      source    = prm.get("Mesh source");
      generator = prm.get("Generator");
      cell_type = prm.get("Cell type");
      lower_corner =
        parse_numbers(prm.get("Lower corner"), "Geometry/Lower corner");
      upper_corner =
        parse_numbers(prm.get("Upper corner"), "Geometry/Upper corner");
      subdivisions.clear();
      for (const double x :
           parse_numbers(prm.get("Subdivisions"), "Geometry/Subdivisions"))
        subdivisions.push_back(static_cast<unsigned int>(x));
      radius            = prm.get_double("Radius");
      half_length       = prm.get_double("Half length");
      file              = prm.get("Mesh file");
      global_refinement = prm.get_integer("Global refinement");
      scale             = prm.get_double("Scale");
      mesh_size_factor  = prm.get_double("Mesh size factor");
      script_cell_type  = prm.get("Script cell type");
      if (!(mesh_size_factor >= 1e-3 && mesh_size_factor <= 1e3))
        throw InputError("Geometry/Mesh size factor: must lie in [1e-3, 1e3].");
      copies.clear();
      for (const auto &placement :
           Utilities::split_string_list(prm.get("Copies"), ';'))
        {
          if (placement.empty())
            continue;
          const auto values = parse_numbers(placement, "Geometry/Copies");
          const unsigned int turned = (dim == 2 ? 3 : 7);
          if (values.size() != dim && values.size() != turned)
            throw InputError("Geometry/Copies: '" + placement + "' has " +
                             std::to_string(values.size()) +
                             " numbers; a placement is " +
                             (dim == 2 ? "'dx, dy' or 'dx, dy, angle'" :
                                         "'dx, dy, dz' or 'dx, dy, dz, "
                                         "angle, ax, ay, az'") +
                             ".");
          for (const double v : values)
            if (!std::isfinite(v))
              throw InputError("Geometry/Copies: '" + placement +
                               "' is not finite.");
          if (dim == 3 && values.size() == 7 &&
              !(std::hypot(values[4], values[5], values[6]) > 0.))
            throw InputError("Geometry/Copies: '" + placement +
                             "' turns about the zero axis.");
          copies.push_back(values);
        }
      copy_material_ids.clear();
      for (const auto &id :
           Utilities::split_string_list(prm.get("Copy material ids"), ','))
        {
          const auto value = parse_numbers(id, "Geometry/Copy material ids");
          if (value.size() != 1 || !(value[0] >= 0. && value[0] <= 254.) ||
              value[0] != std::floor(value[0]))
            throw InputError("Geometry/Copy material ids: '" + id +
                             "' is not a material id in [0, 254].");
          copy_material_ids.push_back(static_cast<unsigned int>(value[0]));
        }
      if (!copy_material_ids.empty() &&
          copy_material_ids.size() != copies.size())
        throw InputError("Geometry/Copy material ids: " +
                         std::to_string(copy_material_ids.size()) +
                         " ids for " + std::to_string(copies.size()) +
                         " Copies; give one per copy, or none.");
      if (!copies.empty() && prm.get("Mesh source") == "generator" &&
          prm.get("Generator") != "box")
        throw InputError("Geometry/Copies: a " + prm.get("Generator") +
                         "'s curved boundary is not copied; mesh it from a "
                         "file (or a Gmsh script) to copy it.");

      if (!(scale > 0))
        throw InputError("Geometry/Scale: must be positive.");
      if (source == "generator")
        {
          if (generator == "box")
            {
              if (lower_corner.size() < dim || upper_corner.size() < dim ||
                  subdivisions.size() < dim)
                throw InputError("Geometry/Lower corner, Upper corner and "
                                 "Subdivisions: need " +
                                 std::to_string(dim) + " values each.");
              for (unsigned int i = 0; i < dim; ++i)
                if (!(upper_corner[i] > lower_corner[i]))
                  throw InputError("Geometry/Upper corner: must exceed Lower "
                                   "corner in every coordinate.");
            }
          if ((generator == "ball" || generator == "cylinder") && !(radius > 0))
            throw InputError("Geometry/Radius: must be positive.");
          if (generator == "cylinder" && dim != 3)
            throw InputError("Geometry/Generator: cylinder is a 3D mesh.");
          if (generator == "cylinder" && !(half_length > 0))
            throw InputError("Geometry/Half length: must be positive.");
        }
      else if (file.empty())
        throw InputError("Geometry/Mesh file: empty, but Mesh source = file.");
      prm.leave_subsection();
    }



    namespace
    {
      double
      refined_cells(const double       coarse_cells,
                    const unsigned int dim,
                    const unsigned int global_refinement)
      {
        return coarse_cells *
               std::pow(2., static_cast<double>(dim * global_refinement));
      }



      // A serial Triangulation holds about 0.8 kB per active 3D cell
      // (measured with --mesh-info on 64^3 and 8^3 boxes, /usr/bin/time -v:
      // 368 and 164 MB); 1 kB per cell with the coarser levels.
      constexpr double mesh_bytes_per_cell = 1024.;

      /// Refuses a mesh of @p coarse_cells that would not fit; @p source
      /// starts the message ("Geometry", or where an estimate comes from).
      void
      check_mesh_size(const double          coarse_cells,
                      const unsigned int    dim,
                      const MeshParameters &parameters,
                      const std::string    &source = "Geometry")
      {
        const double cells =
          refined_cells(coarse_cells, dim, parameters.global_refinement);
        Resources::check_memory(cells * mesh_bytes_per_cell,
                                source + ": a mesh of " +
                                  Resources::format_count(cells) + " cells (" +
                                  Resources::format_count(coarse_cells) +
                                  " coarse cells, Global refinement = " +
                                  std::to_string(parameters.global_refinement) +
                                  ")");
        // Cell and vertex numbers of deal.II's Triangulation are 32-bit.
        if (cells > 2e9)
          throw InputError(source + ": a mesh of " +
                           Resources::format_count(cells) +
                           " cells is more than deal.II's 2e9.");
      }



      template <int dim>
      double
      min_vertex_jacobian(
        const typename Triangulation<dim>::active_cell_iterator &cell)
      {
        // The Jacobian of the linear map of the cell at each of its vertices:
        // for a simplex the edges from vertex 0; for a quadrilateral or
        // hexahedron (lexicographic vertices) the edges from vertex v along
        // the reference axes, whose bit d of v tells the direction.
        double min_det = std::numeric_limits<double>::max();
        if (cell->reference_cell().is_simplex())
          {
            Tensor<2, dim> J;
            for (unsigned int d = 0; d < dim; ++d)
              for (unsigned int i = 0; i < dim; ++i)
                J[i][d] = cell->vertex(d + 1)[i] - cell->vertex(0)[i];
            return determinant(J);
          }
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          {
            Tensor<2, dim> J;
            for (unsigned int d = 0; d < dim; ++d)
              {
                const unsigned int w    = v ^ (1u << d);
                const double       sign = (v & (1u << d)) ? -1. : 1.;
                for (unsigned int i = 0; i < dim; ++i)
                  J[i][d] = sign * (cell->vertex(w)[i] - cell->vertex(v)[i]);
              }
            min_det = std::min(min_det, determinant(J));
          }
        return min_det;
      }



      template <int dim>
      void
      check_cells(const Triangulation<dim> &mesh, const std::string &what)
      {
        for (const auto &v : mesh.get_vertices())
          for (unsigned int i = 0; i < dim; ++i)
            {
              if (!std::isfinite(v[i]))
                throw InputError(what +
                                 ": a vertex has a non-finite coordinate.");
              // Volumes (h^dim) and energies must stay representable.
              if (std::abs(v[i]) > 1e100)
                throw InputError(what + ": a vertex coordinate of " +
                                 Utilities::to_string(v[i]) +
                                 " is beyond 1e100 (rescale with "
                                 "Geometry/Scale).");
            }
        for (const auto &cell : mesh.active_cell_iterators())
          {
            const double det = min_vertex_jacobian<dim>(cell);
            const double h   = cell->diameter();
            if (!(h > 1e-100))
              throw InputError(what + ": cell " +
                               std::to_string(cell->active_cell_index()) +
                               " has a diameter of " + Utilities::to_string(h) +
                               ", below 1e-100 (coincident nodes, or rescale "
                               "with Geometry/Scale).");
            if (!(det > 1e-12 * std::pow(h, dim)))
              throw InputError(
                what + ": cell " + std::to_string(cell->active_cell_index()) +
                " (first vertex at " +
                Utilities::to_string(cell->vertex(0)[0]) + ", ...) is " +
                (det < 0 ? "inverted (tangled or wrongly ordered nodes)" :
                           "degenerate (coincident or collinear nodes)") +
                ": its Jacobian at a vertex is " + Utilities::to_string(det) +
                ".");
          }
      }



      /// The simplex ball and cylinder come from converted hexahedral meshes
      /// and lose their manifolds: put the curved boundary back, so that
      /// refinement places new boundary vertices on the sphere or the
      /// cylinder (the interior stays flat).
      template <int dim>
      void
      curve_simplex_boundary(const MeshParameters &parameters,
                             Triangulation<dim>   &mesh)
      {
        const double half_length = parameters.half_length;
        for (const auto &cell : mesh.active_cell_iterators())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                (parameters.generator == "ball" ||
                 std::abs(cell->face(f)->center()[0]) <
                   half_length * (1. - 1e-10)))
              cell->face(f)->set_all_manifold_ids(0);
        if (parameters.generator == "ball")
          mesh.set_manifold(0, SphericalManifold<dim>(Point<dim>()));
        else if constexpr (dim == 3)
          mesh.set_manifold(0, CylindricalManifold<dim>(0));
      }
    } // namespace



    namespace
    {
      /// The mesh and its copies (Geometry/Copies) as one coarse mesh: each
      /// copy's vertices turned and moved, its cells with the mesh's
      /// material ids or the copy's, its boundary faces with the mesh's
      /// ids. (deal.II's merge_triangulations() keeps no boundary ids, and
      /// would merge the vertices of copies that touch.)
      template <int dim>
      void
      place_copies(const MeshParameters &parameters, Triangulation<dim> &mesh)
      {
        const auto                &original = mesh.get_vertices();
        std::vector<Point<dim>>    vertices;
        std::vector<CellData<dim>> cells;
        SubCellData                faces;
        for (unsigned int k = 0; k <= parameters.copies.size(); ++k)
          {
            const unsigned int base = vertices.size();
            // x -> R x + d.
            Tensor<2, dim> R = unit_symmetric_tensor<dim>();
            Tensor<1, dim> d;
            if (k > 0)
              {
                const auto &p = parameters.copies[k - 1];
                for (unsigned int i = 0; i < dim; ++i)
                  d[i] = p[i];
                if (p.size() > dim)
                  {
                    if constexpr (dim == 2)
                      R =
                        Physics::Transformations::Rotations::rotation_matrix_2d(
                          p[2]);
                    else
                      {
                        Tensor<1, 3> axis({p[4], p[5], p[6]});
                        R = Physics::Transformations::Rotations::
                          rotation_matrix_3d(Point<3>(axis / axis.norm()),
                                             p[3]);
                      }
                  }
              }
            for (const auto &v : original)
              vertices.push_back(Point<dim>(R * v + d));
            for (const auto &cell : mesh.active_cell_iterators())
              {
                CellData<dim> data(cell->n_vertices());
                for (unsigned int i = 0; i < cell->n_vertices(); ++i)
                  data.vertices[i] = base + cell->vertex_index(i);
                data.material_id =
                  (k > 0 && !parameters.copy_material_ids.empty()) ?
                    parameters.copy_material_ids[k - 1] :
                    cell->material_id();
                cells.push_back(data);
                for (const auto f : cell->face_indices())
                  if (cell->face(f)->at_boundary() &&
                      cell->face(f)->boundary_id() != 0)
                    {
                      CellData<dim - 1> face(cell->face(f)->n_vertices());
                      for (unsigned int i = 0; i < cell->face(f)->n_vertices();
                           ++i)
                        face.vertices[i] =
                          base + cell->face(f)->vertex_index(i);
                      face.boundary_id = cell->face(f)->boundary_id();
                      if constexpr (dim == 2)
                        faces.boundary_lines.push_back(face);
                      else
                        faces.boundary_quads.push_back(face);
                    }
              }
          }
        mesh.clear();
        mesh.create_triangulation(vertices, cells, faces);
      }
    } // namespace



    template <int dim>
    void
    create_mesh(const MeshParameters &parameters, Triangulation<dim> &mesh)
    {
      const bool simplex = (parameters.cell_type == "simplex");
      if (parameters.source == "file")
        {
          check_regular_file(parameters.file, "Geometry/Mesh file");
          std::ifstream file_in(parameters.file);
          if (!file_in)
            throw InputError("Geometry/Mesh file: cannot open '" +
                             parameters.file + "'.");
          const std::string file_extension =
            std::filesystem::path(parameters.file).extension().string();
          // A Gmsh geometry script is meshed now; its mesh is read as a
          // .msh file would be.
          const bool        script = (file_extension == ".geo");
          const std::string text =
            script ? mesh_geometry_script(
                       parameters.file,
                       dim,
                       parameters.mesh_size_factor,
                       parameters.script_cell_type == "tensor product",
                       [&](const double cells, const std::string &source) {
                         check_mesh_size(cells, dim, parameters, source);
                       }) :
                     std::string();
          std::istringstream text_in(text);
          std::istream     &in = script ? static_cast<std::istream &>(text_in) :
                                          static_cast<std::istream &>(file_in);
          const std::string extension = script ? ".msh" : file_extension;
          if (extension != ".msh" && extension != ".vtk" && extension != ".inp")
            throw InputError("Geometry/Mesh file: unknown format '" +
                             extension + "' of '" + parameters.file +
                             "' (use .msh, .vtk, .inp or a Gmsh geometry "
                             "script .geo).");
          if (!script && extension == ".msh")
            {
              // "$MeshFormat" and "version file-type data-size": file type
              // 1 is Gmsh's binary form, which GridIn reads as text.
              std::string first, version;
              int         file_type = 0;
              std::getline(file_in, first);
              file_in >> version >> file_type;
              if (first.rfind("$MeshFormat", 0) == 0 && file_type == 1)
                throw InputError("Geometry/Mesh file: '" + parameters.file +
                                 "' is a binary MSH file (file type 1); "
                                 "deal.II reads MSH as text: save it with "
                                 "Mesh.Binary = 0 (gmsh -save -bin 0).");
              file_in.clear();
              file_in.seekg(0);
            }
          GridIn<dim> grid_in(mesh);
          // GridIn's Abaqus reader prints a report with a stack trace to
          // std::cerr before it throws; the error is reported on one line.
          CaptureStandardError quiet;
          try
            {
              if (extension == ".msh")
                grid_in.read_msh(in);
              else if (extension == ".vtk")
                grid_in.read_vtk(in);
              else
                grid_in.read_abaqus(in);
            }
          catch (const Error &)
            {
              // Ours, already naming the entry: not wrapped again.
              throw;
            }
          catch (const ExceptionBase &e)
            {
              const std::string message = single_line_message(e);
              if (message.find("did not find any cells") != std::string::npos)
                throw InputError("Geometry/Mesh file: '" + parameters.file +
                                 "' holds no " + std::to_string(dim) +
                                 "D cells (a mesh of another dimension? "
                                 "Dimension = " +
                                 std::to_string(dim) + ").");
              throw InputError(
                "Geometry/Mesh file: cannot read '" + parameters.file + "': " +
                (message.empty() ? "not a valid " + extension + " mesh." :
                                   message));
            }
          catch (const std::exception &e)
            {
              // GridIn's readers also fail with std::exceptions (a number
              // that does not parse, a missing node) whose what() may span
              // lines.
              std::string        message, word;
              std::istringstream words(e.what());
              while (words >> word)
                message += (message.empty() ? "" : " ") + word;
              throw InputError("Geometry/Mesh file: cannot read '" +
                               parameters.file + "': " + message);
            }
          if (mesh.n_active_cells() == 0)
            throw InputError("Geometry/Mesh file: '" + parameters.file +
                             "' holds no " + std::to_string(dim) + "D cells.");
          // A 2D reader drops z: a mesh off the plane z = 0 (or a 3D
          // surface) would be flattened without a word.
          if constexpr (dim == 2)
            if (extension == ".msh" || extension == ".vtk")
              {
                Triangulation<2, 3> surface;
                GridIn<2, 3>        surface_in(surface);
                std::ifstream       again_file(parameters.file);
                std::istringstream  again_text(text);
                std::istream       &again =
                  script ? static_cast<std::istream &>(again_text) :
                                 static_cast<std::istream &>(again_file);
                CaptureStandardError quiet_again;
                try
                  {
                    if (extension == ".msh")
                      surface_in.read_msh(again);
                    else
                      surface_in.read_vtk(again);
                  }
                catch (...)
                  {
                    // The 2D read succeeded; nothing more to learn here.
                  }
                double z = 0.;
                for (const auto &v : surface.get_vertices())
                  z = std::max(z, std::abs(v[2]));
                if (z > 0.)
                  throw InputError(
                    "Geometry/Mesh file: '" + parameters.file +
                    "' has vertices off the plane z = 0 (|z| up to " +
                    Utilities::to_string(z) +
                    "); with Dimension = 2 they would be flattened.");
              }
          // The parameter file names ids in [0, 254]; a negative physical
          // tag arrives as a huge unsigned id.
          for (const auto &cell : mesh.active_cell_iterators())
            {
              if (cell->material_id() > 254)
                throw InputError(
                  "Geometry/Mesh file: '" + parameters.file +
                  "' gives a cell the material id (physical tag) " +
                  std::to_string(static_cast<int>(cell->material_id())) +
                  "; ids must lie in [0, 254] to be named in the parameter "
                  "file.");
              for (const auto f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    cell->face(f)->boundary_id() > 254 &&
                    cell->face(f)->boundary_id() !=
                      numbers::internal_face_boundary_id)
                  throw InputError(
                    "Geometry/Mesh file: '" + parameters.file +
                    "' gives a boundary face the id (physical tag) " +
                    std::to_string(
                      static_cast<int>(cell->face(f)->boundary_id())) +
                    "; ids must lie in [0, 254] to be named in the parameter "
                    "file.");
            }
        }
      else
        {
          Triangulation<dim>  tensor_product;
          Triangulation<dim> &target = simplex ? tensor_product : mesh;
          if (parameters.generator == "box")
            {
              double boxes = 1.;
              for (unsigned int i = 0; i < dim; ++i)
                boxes *= parameters.subdivisions[i];
              // Each box is split into at most 6 tetrahedra (2 triangles).
              check_mesh_size(boxes * (simplex ? (dim == 3 ? 6. : 2.) : 1.),
                              dim,
                              parameters);
              Point<dim>                lower, upper;
              std::vector<unsigned int> repetitions(dim);
              for (unsigned int i = 0; i < dim; ++i)
                {
                  lower[i]       = parameters.lower_corner[i];
                  upper[i]       = parameters.upper_corner[i];
                  repetitions[i] = parameters.subdivisions[i];
                }
              if (simplex)
                GridGenerator::subdivided_hyper_rectangle_with_simplices(
                  mesh, repetitions, lower, upper);
              else
                GridGenerator::subdivided_hyper_rectangle(mesh,
                                                          repetitions,
                                                          lower,
                                                          upper);
              // Boundary ids 2i / 2i+1 on the faces x_i = lower / upper, set
              // here for both cell types (deal.II 9.4 cannot colorize the
              // simplex box).
              for (const auto &cell : mesh.active_cell_iterators())
                for (const auto f : cell->face_indices())
                  if (cell->face(f)->at_boundary())
                    {
                      const Point<dim> center = cell->face(f)->center();
                      for (unsigned int i = 0; i < dim; ++i)
                        {
                          const double tolerance =
                            1e-10 * (upper[i] - lower[i]);
                          if (std::abs(center[i] - lower[i]) < tolerance)
                            cell->face(f)->set_boundary_id(2 * i);
                          else if (std::abs(center[i] - upper[i]) < tolerance)
                            cell->face(f)->set_boundary_id(2 * i + 1);
                        }
                    }
            }
          else
            {
              if (parameters.generator == "ball")
                GridGenerator::hyper_ball_balanced(target,
                                                   Point<dim>(),
                                                   parameters.radius);
              else
                GridGenerator::cylinder(target,
                                        parameters.radius,
                                        parameters.half_length);
              if (simplex)
                {
                  GridGenerator::convert_hypercube_to_simplex_mesh(
                    tensor_product, mesh);
                  curve_simplex_boundary(parameters, mesh);
                }
            }
        }
      if (parameters.scale != 1.)
        GridTools::scale(parameters.scale, mesh);
      if (!parameters.copies.empty())
        {
          check_mesh_size(mesh.n_active_cells() *
                            (parameters.copies.size() + 1.),
                          dim,
                          parameters);
          place_copies(parameters, mesh);
        }
      check_mesh_size(mesh.n_active_cells(), dim, parameters);
      check_cells(mesh,
                  parameters.source == "file" ?
                    "Geometry/Mesh file: '" + parameters.file + "'" :
                    std::string("Geometry"));
      mesh.refine_global(parameters.global_refinement);
    }



    template <int dim>
    void
    print_mesh_info(const Triangulation<dim> &mesh, std::ostream &out)
    {
      std::map<types::boundary_id, unsigned int> boundary_faces;
      std::map<types::material_id, unsigned int> material_cells;
      double min_measure = 1e300, max_measure = 0, total = 0;
      std::map<std::string, unsigned int> cell_kinds;
      for (const auto &cell : mesh.active_cell_iterators())
        {
          ++material_cells[cell->material_id()];
          ++cell_kinds[cell->reference_cell().to_string()];
          const double measure = cell->measure();
          min_measure          = std::min(min_measure, measure);
          max_measure          = std::max(max_measure, measure);
          total += measure;
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              ++boundary_faces[cell->face(f)->boundary_id()];
        }
      const auto box = GridTools::compute_bounding_box(mesh);
      out << "mesh: " << mesh.n_active_cells() << " cells (";
      for (const auto &[kind, n] : cell_kinds)
        out << n << " " << kind
            << (kind == cell_kinds.rbegin()->first ? "" : ", ");
      out << "), " << mesh.n_vertices() << " vertices, " << dim << "D"
          << std::endl;
      out << "  bounding box: [" << box.lower_bound(0) << ", "
          << box.upper_bound(0) << "]";
      for (unsigned int d = 1; d < dim; ++d)
        out << " x [" << box.lower_bound(d) << ", " << box.upper_bound(d)
            << "]";
      out << std::endl;
      out << "  cell measures: min " << min_measure << ", max " << max_measure
          << ", total " << total << std::endl;
      out << "  boundary faces per boundary id:";
      for (const auto &[id, n] : boundary_faces)
        out << " " << static_cast<unsigned int>(id) << ": " << n;
      out << std::endl << "  cells per material id:";
      for (const auto &[id, n] : material_cells)
        out << " " << static_cast<unsigned int>(id) << ": " << n;
      out << std::endl;
    }



    template void
    create_mesh(const MeshParameters &, Triangulation<2> &);
    template void
    create_mesh(const MeshParameters &, Triangulation<3> &);
    template void
    print_mesh_info(const Triangulation<2> &, std::ostream &);
    template void
    print_mesh_info(const Triangulation<3> &, std::ostream &);
  } // namespace Mesh
} // namespace InvertibleElasticity
