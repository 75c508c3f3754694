#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>
#include <invertible_elasticity/base/resources.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Solid
  {
    namespace
    {
      /// A reproducible pseudo-random number in [0, 1) from a 64-bit key
      /// (splitmix64 finalizer), so that a node's scattered position depends
      /// on its coordinates and the seed only, not on the partition.
      double
      hash_to_unit(std::uint64_t key)
      {
        key += 0x9e3779b97f4a7c15ULL;
        key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
        key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
        key = key ^ (key >> 31);
        return (key >> 11) * (1.0 / 9007199254740992.0);
      }
      /// Throw InputError naming @p entry if @p v has a non-finite entry on
      /// any rank.
      void
      check_finite(const VectorType &v, const std::string &entry)
      {
        bool finite = true;
        for (const auto x : v)
          finite = finite && std::isfinite(x);
        if (Utilities::MPI::min(finite ? 1 : 0, v.get_mpi_communicator()) == 0)
          throw InputError(entry + ": the expression is not finite at some "
                                   "node (a division by zero, an overflow?).");
      }
    } // namespace



    template <int dim>
    ElasticSolid<dim>::ElasticSolid(const SolidParameters &parameters,
                                    const bool             free_body,
                                    const double           end_time,
                                    ParameterHandler      &prm,
                                    const MPI_Comm         communicator)
      : communicator(communicator)
      , parameters(parameters)
      , free_body(free_body)
      , end_time(end_time)
    {
      make_mesh();
      material_table =
        std::make_unique<MaterialTable<dim>>(parameters.materials, prm);
      setup_system();
      check_rigid_motions_fixed();
      setup_loads();
    }



    template <int dim>
    void
    ElasticSolid<dim>::check_rigid_motions_fixed() const
    {
      if (free_body)
        return;
      // Orthonormalize the rigid motions, then measure how much of each
      // combination lies on constrained DoFs: the eigenvalues of the Gram
      // matrix of their constrained parts. A zero eigenvalue is a motion
      // that no Dirichlet value holds.
      std::vector<VectorType> modes = rigid_body_modes(nullptr);
      const unsigned int      n     = modes.size();
      for (unsigned int a = 0; a < n; ++a)
        {
          for (unsigned int b = 0; b < a; ++b)
            modes[a].add(-(modes[a] * modes[b]), modes[b]);
          const double norm = modes[a].l2_norm();
          if (norm > 0)
            modes[a] /= norm;
        }
      std::vector<double> gram(n * n, 0.);
      for (const auto dof : disc.locally_owned_dofs)
        if (disc.zero_constraints.is_constrained(dof))
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = 0; b < n; ++b)
              gram[a * n + b] += modes[a][dof] * modes[b][dof];
      Utilities::MPI::sum(gram, communicator, gram);
      LAPACKFullMatrix<double> g(n, n);
      for (unsigned int a = 0; a < n; ++a)
        for (unsigned int b = 0; b < n; ++b)
          g(a, b) = gram[a * n + b];
      g.compute_eigenvalues();
      unsigned int free = 0;
      for (unsigned int a = 0; a < n; ++a)
        free += (std::abs(g.eigenvalue(a)) < 1e-10);
      if (free == 0)
        return;
      // Name a free translation if there is one (its mode is the first
      // dim orthonormal ones, unchanged by the orthonormalization).
      std::string which;
      for (unsigned int c = 0; c < dim && which.empty(); ++c)
        if (gram[c * n + c] < 1e-10)
          which = std::string(" (the translation in ") + "xyz"[c] + ")";
      if (which.empty())
        which = " (a rotation)";
      throw InputError(
        "Boundary conditions: the Dirichlet boundaries leave " +
        std::to_string(free) + " rigid motion(s) of the body free" + which +
        ", so the static problem has no unique solution; prescribe more "
        "components or boundaries (a free body without any Dirichlet "
        "boundary gets Rigid body constraint = auto).");
    }



    template <int dim>
    ElasticSolid<dim>::~ElasticSolid()
    {
      disc.dof_handler.clear();
    }



    template <int dim>
    void
    ElasticSolid<dim>::reinit_vector(VectorType &v) const
    {
      v.reinit(disc.locally_owned_dofs, communicator);
    }



    template <int dim>
    void
    ElasticSolid<dim>::reinit_ghosted(VectorType &v) const
    {
      v.reinit(disc.locally_owned_dofs,
               disc.locally_relevant_dofs,
               communicator);
    }



    // The coarse mesh is built on every rank. Hexahedra go to p4est and are
    // refined there; simplices (which p4est cannot hold) are refined in
    // serial, partitioned with METIS and handed to a fully distributed
    // triangulation.
    template <int dim>
    void
    ElasticSolid<dim>::make_mesh()
    {
      Mesh::MeshParameters coarse_parameters = parameters.mesh;
      coarse_parameters.global_refinement    = 0;
      // No mesh smoothing: hexahedra are refined by p4est (with its own),
      // and deal.II 9.4 crashes refining simplices with
      // limit_level_difference_at_vertices.
      Triangulation<dim> serial;
      Mesh::create_mesh(coarse_parameters, serial);

      if (serial.all_reference_cells_are_hyper_cube())
        disc.simplex = false;
      else if (serial.all_reference_cells_are_simplex())
        disc.simplex = true;
      else
        throw InputError("Geometry/Mesh file: mixed cell types are not "
                         "supported; use only hexahedra (quadrilaterals) or "
                         "only tetrahedra (triangles).");

      // The memory the whole run will need, before refining: the mesh
      // (about 1 kB per cell) and, per unknown, the two sparsity patterns,
      // the matrix and the AMG hierarchy (about 36 bytes per coupling; a
      // Q1 hexahedral unknown couples to dim 3^dim others). Measured on
      // 12^3 and 32^3 Q1 boxes: 186 and 398 MB (/usr/bin/time -v), 2.2 kB
      // per unknown against the 2.9 kB this estimates.
      {
        const unsigned int p = parameters.finite_element.degree;
        const double       cells =
          serial.n_active_cells() *
          std::pow(2.,
                   static_cast<double>(dim *
                                       parameters.mesh.global_refinement));
        // Unknowns per cell: dim p^dim for hexahedra; simplices share their
        // vertices among about 5 (tetrahedra) or 2 (triangles) cells.
        const double unknowns = cells * dim * std::pow(p, dim) /
                                (disc.simplex ? (dim == 3 ? 5. : 2.) : 1.);
        const double couplings =
          dim * (disc.simplex ? (dim == 3 ? 15. : 7.) * std::pow(p, dim) :
                                std::pow(2. * p + 1., dim));
        Resources::check_memory(
          cells * 1024. + unknowns * couplings * 36.,
          "Geometry: the mesh of " + Resources::format_count(cells) +
            " cells with about " + Resources::format_count(unknowns) +
            " unknowns (Finite element/Polynomial degree = " +
            std::to_string(p) + ", Global refinement = " +
            std::to_string(parameters.mesh.global_refinement) + ")");
      }

      // Every boundary id a boundary condition names must exist.
      const std::vector<types::boundary_id> mesh_ids =
        serial.get_boundary_ids();
      auto check_ids = [&](const std::vector<types::boundary_id> &ids,
                           const std::string                     &entry) {
        for (const auto id : ids)
          if (std::find(mesh_ids.begin(), mesh_ids.end(), id) == mesh_ids.end())
            {
              std::string present;
              for (const auto m : mesh_ids)
                present += (present.empty() ? "" : ", ") + std::to_string(m);
              throw InputError(entry + ": the mesh has no boundary id " +
                               std::to_string(id) + " (it has " + present +
                               ").");
            }
      };
      for (unsigned int k = 0; k < parameters.boundary.dirichlet.size(); ++k)
        check_ids(parameters.boundary.dirichlet[k].boundary_ids,
                  "Boundary conditions/" +
                    parameters.boundary.dirichlet[k].section + "/Boundary ids");
      for (unsigned int k = 0; k < parameters.boundary.traction.size(); ++k)
        check_ids(parameters.boundary.traction[k].boundary_ids,
                  "Boundary conditions/" +
                    parameters.boundary.traction[k].section + "/Boundary ids");

      // Every material id a Material k subsection names must exist too.
      {
        std::set<types::material_id> present;
        for (const auto &cell : serial.active_cell_iterators())
          present.insert(cell->material_id());
        for (const auto &[id, index] : parameters.materials.material_of_id)
          if (present.count(id) == 0)
            {
              std::string ids;
              for (const auto m : present)
                ids += (ids.empty() ? "" : ", ") + std::to_string(m);
              throw InputError(
                parameters.materials.extra_material_sections[index] +
                "/Material ids: the mesh has no cell with "
                "material id " +
                std::to_string(id) + " (it has " + ids + ").");
            }
      }

      disc.volume = 0.;
      for (const auto &cell : serial.active_cell_iterators())
        disc.volume += cell->measure();
      disc.mean_cell_size =
        std::pow(disc.volume / serial.n_active_cells(), 1. / dim) /
        std::pow(2., static_cast<double>(parameters.mesh.global_refinement));
      // The closest two nodes of a cell: its shortest vertex distance over
      // the polynomial degree, halved by every global refinement.
      double shortest = std::numeric_limits<double>::max();
      for (const auto &cell : serial.active_cell_iterators())
        shortest = std::min(shortest, cell->minimum_vertex_distance());
      disc.smallest_node_spacing =
        shortest / std::max(1u, parameters.finite_element.degree) /
        std::pow(2., static_cast<double>(parameters.mesh.global_refinement));

      // The bodies: the connected parts of the coarse mesh (union-find
      // over the coarse cells' vertices), by the serial coarse cells'
      // index. Refinement connects no two.
      std::vector<unsigned int> body_of_coarse_index;
      {
        std::vector<unsigned int> parent(serial.n_vertices());
        for (unsigned int v = 0; v < parent.size(); ++v)
          parent[v] = v;
        const auto root = [&](unsigned int v) {
          while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
          return v;
        };
        for (const auto &cell : serial.cell_iterators_on_level(0))
          for (const unsigned int v : cell->vertex_indices())
            {
              const unsigned int a = root(cell->vertex_index(0)),
                                 b = root(cell->vertex_index(v));
              if (a != b)
                parent[std::max(a, b)] = std::min(a, b);
            }
        std::map<unsigned int, unsigned int> number;
        body_of_coarse_index.assign(serial.n_cells(0), 0);
        for (const auto &cell : serial.cell_iterators_on_level(0))
          body_of_coarse_index[cell->index()] =
            number.emplace(root(cell->vertex_index(0)), number.size())
              .first->second;
        disc.n_bodies = number.size();
      }

      if (!disc.simplex)
        {
          auto distributed =
            std::make_unique<parallel::distributed::Triangulation<dim>>(
              communicator);
          distributed->copy_triangulation(serial);
          distributed->refine_global(parameters.mesh.global_refinement);
          // The copy keeps the coarse cells' order (their index); their
          // ids are p4est's trees, a permutation of it.
          disc.body_of_coarse_cell.assign(body_of_coarse_index.size(), 0);
          for (const auto &cell : distributed->cell_iterators_on_level(0))
            disc.body_of_coarse_cell[cell->id().get_coarse_cell_id()] =
              body_of_coarse_index[cell->index()];
          disc.triangulation = std::move(distributed);
        }
      else
        {
          serial.refine_global(parameters.mesh.global_refinement);
          GridTools::partition_triangulation(
            Utilities::MPI::n_mpi_processes(communicator), serial);
          const auto description = TriangulationDescription::Utilities::
            create_description_from_triangulation(serial, communicator);
          auto distributed =
            std::make_unique<parallel::fullydistributed::Triangulation<dim>>(
              communicator);
          // The description holds the coarse cells and the refinement, not
          // the manifolds: without them the rebuilt levels' new vertices
          // lay on the coarse cells' straight faces (the simplex disc of
          // radius 1 refined twice kept its coarse area 3.0615 instead of
          // 3.1365, the regular 64-gon's).
          for (const auto id : serial.get_manifold_ids())
            if (id != numbers::flat_manifold_id)
              distributed->set_manifold(id, serial.get_manifold(id));
          distributed->create_triangulation(description);
          // The faces of the ghost layer that have no neighbour on this
          // rank are at the boundary of the local mesh, and the description
          // leaves them the default boundary id 0 (it names the ids of the
          // serial mesh's boundary faces only): VectorTools::
          // interpolate_boundary_values() then constrained the DoFs of
          // those faces as if they were on the body's boundary 0, on this
          // rank only. Those DoFs are on no locally owned cell, so the
          // cells' assembly never saw it, but the self-contact pairs that
          // couple them did (a tangent without those columns: 2 ranks
          // converged linearly where 1 converged quadratically). The zero
          // constraints are now the owners' in any case (setup_system());
          // these faces get the id of no boundary of the body, so that no
          // loop over the ghost cells' boundary faces takes them for the
          // body's.
          for (const auto &cell : distributed->active_cell_iterators())
            if (!cell->is_artificial())
              for (const unsigned int f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    !serial.create_cell_iterator(cell->id())
                       ->face(f)
                       ->at_boundary())
                  cell->face(f)->set_boundary_id(ghost_layer_boundary_id);
          // The description's coarse cell ids are the serial mesh's.
          disc.body_of_coarse_cell = body_of_coarse_index;
          disc.triangulation       = std::move(distributed);
        }
    }



    template <int dim>
    void
    ElasticSolid<dim>::setup_system()
    {
      const unsigned int degree = parameters.finite_element.degree;
      const unsigned int n_points =
        parameters.finite_element.quadrature_points > 0 ?
          parameters.finite_element.quadrature_points :
          degree + 1;
      // Fewer points under-integrate the stiffness: hourglass modes make
      // the tangent singular.
      const unsigned int needed = disc.simplex ? degree : degree + 1;
      if (n_points < needed)
        throw InputError(
          "Finite element/Quadrature points: " + std::to_string(n_points) +
          (disc.simplex ? " (QGaussSimplex order)" : " per direction") +
          " under-integrate(s) degree-" + std::to_string(degree) +
          " elements (hourglass modes, a singular tangent); use at least " +
          std::to_string(needed) + ", or 0 for the default.");
      if (disc.simplex && parameters.finite_element.gauss_lobatto)
        throw InputError("Finite element/Quadrature rule: gauss lobatto is "
                         "for tensor-product cells (quadrilaterals, "
                         "hexahedra); this mesh has simplices.");
      if (disc.simplex && n_points > 4)
        throw InputError("Finite element/Quadrature points: simplex meshes "
                         "take at most 4 (QGaussSimplex), got " +
                         std::to_string(n_points) + ".");
      if (disc.simplex)
        {
          disc.fe =
            std::make_unique<FESystem<dim>>(FE_SimplexP<dim>(degree), dim);
          disc.mapping = std::make_unique<MappingFE<dim>>(FE_SimplexP<dim>(1));
          disc.quadrature        = QGaussSimplex<dim>(n_points);
          disc.face_quadrature   = QGaussSimplex<dim - 1>(n_points);
          disc.center_quadrature = QGaussSimplex<dim>(1);
          disc.vertex_quadrature =
            Quadrature<dim>(FE_SimplexP<dim>(1).get_unit_support_points());
        }
      else
        {
          disc.fe = std::make_unique<FESystem<dim>>(FE_Q<dim>(degree), dim);
          disc.mapping = std::make_unique<MappingQ<dim>>(1);
          if (parameters.finite_element.gauss_lobatto)
            {
              disc.quadrature      = QGaussLobatto<dim>(n_points);
              disc.face_quadrature = QGaussLobatto<dim - 1>(n_points);
            }
          else
            {
              disc.quadrature      = QGauss<dim>(n_points);
              disc.face_quadrature = QGauss<dim - 1>(n_points);
            }
          disc.center_quadrature = QGauss<dim>(1);
          disc.vertex_quadrature =
            Quadrature<dim>(FE_Q<dim>(1).get_unit_support_points());
        }
      // The energy of a P1 cell is constant: one point is exact, where the
      // mass matrix needs the degree-2 rule. A rule the user chose is used
      // for every term.
      disc.elastic_quadrature =
        (disc.simplex && degree == 1 &&
         parameters.finite_element.quadrature_points == 0) ?
          Quadrature<dim>(QGaussSimplex<dim>(1)) :
          disc.quadrature;

      disc.dof_handler.reinit(*disc.triangulation);
      disc.dof_handler.distribute_dofs(*disc.fe);
      disc.locally_owned_dofs = disc.dof_handler.locally_owned_dofs();
      disc.locally_relevant_dofs =
        DoFTools::extract_locally_relevant_dofs(disc.dof_handler);

      disc.zero_constraints.clear();
      disc.zero_constraints.reinit(disc.locally_relevant_dofs);
      for (const auto &d : parameters.boundary.dirichlet)
        for (const auto id : d.boundary_ids)
          VectorTools::interpolate_boundary_values(*disc.mapping,
                                                   disc.dof_handler,
                                                   id,
                                                   Functions::ZeroFunction<dim>(
                                                     dim),
                                                   disc.zero_constraints,
                                                   ComponentMask(d.components));
      constrain_dirichlet_vertices();
      disc.zero_constraints.close();
      // The owners' constraints on every locally relevant DoF: a rank sees
      // the boundary faces of its own and its ghost cells only, and a ghost
      // DoF on a Dirichlet face of a cell beyond them (one that touches the
      // ghost layer at an edge or a vertex) is constrained by its owner
      // alone. The cells' assembly never reads such a DoF's line, but the
      // contact pairs couple DoFs of no common cell and need the owner's
      // answer on every rank. The lines are homogeneous, so the owners' set
      // of constrained DoFs is the whole of them.
      if (Utilities::MPI::n_mpi_processes(communicator) > 1)
        {
          VectorType owned(disc.locally_owned_dofs, communicator);
          for (const auto dof : disc.locally_owned_dofs)
            owned[dof] = disc.zero_constraints.is_constrained(dof) ? 1. : 0.;
          owned.compress(VectorOperation::insert);
          VectorType relevant(disc.locally_owned_dofs,
                              disc.locally_relevant_dofs,
                              communicator);
          relevant = owned;
          disc.zero_constraints.clear();
          disc.zero_constraints.reinit(disc.locally_relevant_dofs);
          for (const auto dof : disc.locally_relevant_dofs)
            if (relevant[dof] != 0.)
              disc.zero_constraints.add_line(dof);
          disc.zero_constraints.close();
        }

      disc.sparsity.reinit(disc.locally_owned_dofs,
                           disc.locally_owned_dofs,
                           disc.locally_relevant_dofs,
                           communicator);
      DoFTools::make_sparsity_pattern(disc.dof_handler,
                                      disc.sparsity,
                                      disc.zero_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        communicator));
      disc.sparsity.compress();
      disc.full_sparsity.reinit(disc.locally_owned_dofs,
                                disc.locally_owned_dofs,
                                disc.locally_relevant_dofs,
                                communicator);
      DoFTools::make_sparsity_pattern(disc.dof_handler,
                                      disc.full_sparsity,
                                      AffineConstraints<double>(),
                                      true,
                                      Utilities::MPI::this_mpi_process(
                                        communicator));
      disc.full_sparsity.compress();

      // The node table of set_nodal_values(): a node is found by its first
      // component's DoF; a later cell overwrites an earlier one's point,
      // as the cell loop it replaces overwrote the values.
      const Quadrature<dim> support(disc.fe->get_unit_support_points());
      FEValues<dim>         fe_values(*disc.mapping,
                              *disc.fe,
                              support,
                              update_quadrature_points);
      std::vector<types::global_dof_index> dofs(disc.fe->n_dofs_per_cell());
      std::vector<unsigned int> slot_of(disc.locally_owned_dofs.n_elements(),
                                        numbers::invalid_unsigned_int);
      disc.node_points.clear();
      disc.node_dofs.clear();
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                const auto [component, node] =
                  disc.fe->system_to_component_index(i);
                if (component != 0 ||
                    !disc.locally_owned_dofs.is_element(dofs[i]))
                  continue;
                unsigned int &slot =
                  slot_of[disc.locally_owned_dofs.index_within_set(dofs[i])];
                if (slot == numbers::invalid_unsigned_int)
                  {
                    slot = disc.node_points.size();
                    disc.node_points.emplace_back();
                    disc.node_dofs.emplace_back();
                  }
                disc.node_points[slot] = fe_values.quadrature_point(i);
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    const types::global_dof_index d =
                      dofs[disc.fe->component_to_system_index(c, node)];
                    AssertThrow(disc.locally_owned_dofs.is_element(d),
                                ExcInternalError());
                    disc.node_dofs[slot][c] = d;
                  }
              }
          }
      AssertThrow(disc.node_points.size() * dim ==
                    disc.locally_owned_dofs.n_elements(),
                  ExcInternalError());
    }



    template <int dim>
    std::pair<Point<dim>, Point<dim>>
    ElasticSolid<dim>::global_bounding_box() const
    {
      const auto box   = GridTools::compute_bounding_box(*disc.triangulation);
      Point<dim> lower = box.get_boundary_points().first;
      Point<dim> upper = box.get_boundary_points().second;
      for (unsigned int i = 0; i < dim; ++i)
        {
          lower[i] = Utilities::MPI::min(lower[i], communicator);
          upper[i] = Utilities::MPI::max(upper[i], communicator);
        }
      return {lower, upper};
    }



    template <int dim>
    void
    ElasticSolid<dim>::constrain_dirichlet_vertices()
    {
      const auto &dirichlet = parameters.boundary.dirichlet;
      vertex_dofs.assign(dirichlet.size(), {});
      bool any = false;
      for (const auto &d : dirichlet)
        any = any || !d.vertices.empty();
      if (!any)
        return;

      // The body's size (the diagonal of its bounding box) sets the
      // tolerance within which a point is a vertex.
      const auto   box       = global_bounding_box();
      const double tolerance = 1e-6 * box.first.distance(box.second);

      const auto name = [&](const unsigned int k, const unsigned int p) {
        std::ostringstream text;
        text << std::setprecision(10);
        for (unsigned int c = 0; c < dim; ++c)
          text << (c ? ", " : "") << dirichlet[k].vertices[p][c];
        return text.str();
      };
      const auto distance = [&](const unsigned int k,
                                const unsigned int p,
                                const Point<dim>  &x) {
        double sum = 0.;
        for (unsigned int c = 0; c < dim; ++c)
          sum += Utilities::fixed_power<2>(dirichlet[k].vertices[p][c] - x[c]);
        return std::sqrt(sum);
      };
      // Two subsections prescribing one component at one vertex: which one
      // wins would be an accident of the order.
      for (unsigned int k = 0; k < dirichlet.size(); ++k)
        for (unsigned int p = 0; p < dirichlet[k].vertices.size(); ++p)
          for (unsigned int l = 0; l < k; ++l)
            for (unsigned int q = 0; q < dirichlet[l].vertices.size(); ++q)
              {
                Point<dim> x;
                for (unsigned int c = 0; c < dim; ++c)
                  x[c] = dirichlet[l].vertices[q][c];
                if (distance(k, p, x) > 2 * tolerance)
                  continue;
                for (unsigned int c = 0; c < dim; ++c)
                  if (dirichlet[k].components[c] && dirichlet[l].components[c])
                    throw InputError("Boundary conditions/" +
                                     dirichlet[k].section + "/Vertices: '" +
                                     name(k, p) + "' with component " +
                                     std::string(1, "xyz"[c]) +
                                     " is already prescribed by Boundary "
                                     "conditions/" +
                                     dirichlet[l].section + "/Vertices.");
              }

      // Vertex DoFs come first in a cell's local numbering, dofs_per_vertex
      // per vertex.
      const unsigned int per_vertex = disc.fe->n_dofs_per_vertex();
      std::vector<types::global_dof_index> dofs(disc.fe->n_dofs_per_cell());
      for (unsigned int k = 0; k < dirichlet.size(); ++k)
        for (unsigned int p = 0; p < dirichlet[k].vertices.size(); ++p)
          {
            double nearest = std::numeric_limits<double>::max();
            for (const auto &cell : disc.dof_handler.active_cell_iterators())
              if (!cell->is_artificial())
                {
                  cell->get_dof_indices(dofs);
                  for (const unsigned int v : cell->vertex_indices())
                    {
                      const double r = distance(k, p, cell->vertex(v));
                      nearest        = std::min(nearest, r);
                      if (r > tolerance)
                        continue;
                      for (unsigned int j = 0; j < per_vertex; ++j)
                        {
                          const unsigned int i = v * per_vertex + j;
                          const unsigned int c =
                            disc.fe->system_to_component_index(i).first;
                          if (!dirichlet[k].components[c])
                            continue;
                          vertex_dofs[k][dofs[i]] = {c, cell->vertex(v)};
                          if (!disc.zero_constraints.is_constrained(dofs[i]))
                            disc.zero_constraints.add_line(dofs[i]);
                        }
                    }
                }
            nearest = Utilities::MPI::min(nearest, communicator);
            if (nearest > tolerance)
              {
                std::ostringstream message;
                message << "Boundary conditions/" << dirichlet[k].section
                        << "/Vertices: '" << name(k, p)
                        << "' is not a vertex of the mesh (the nearest vertex "
                           "is "
                        << std::setprecision(3) << nearest
                        << " m away; the tolerance is " << tolerance << " m).";
                throw InputError(message.str());
              }
          }
    }



    template <int dim>
    std::unique_ptr<FunctionParser<dim>>
    make_vector_function(const std::string &expression,
                         const std::string &entry)
    {
      auto f = std::make_unique<FunctionParser<dim>>(dim);
      f->initialize(expression_variables(dim),
                    split_vector_expression(expression, dim, entry),
                    expression_constants(),
                    true);
      return f;
    }



    /**
     * deal.II's FunctionParser with its evaluation at a time given with the
     * call: FunctionParser's own value() reads the time set with
     * set_time(), its base ParserImplementation (deal.II 9.4,
     * base/mu_parser_internal.h) evaluates at the time it is given, on
     * thread-local parsers.
     */
    template <int dim>
    class TimedParser : public FunctionParser<dim>
    {
    public:
      TimedParser()
        : FunctionParser<dim>(dim)
      {}

      double
      value_at(const Point<dim>  &p,
               const double       t,
               const unsigned int component) const
      {
        return this->do_value(p, t, component);
      }

      void
      vector_value_at(const Point<dim> &p,
                      const double      t,
                      Vector<double>   &values) const
      {
        ArrayView<double> view(values.begin(), values.size());
        this->do_all_values(p, t, view);
      }
    };



    template <int dim>
    ExpressionFunction<dim>::ExpressionFunction(const std::string &expression,
                                                const std::string &entry)
      : parser(std::make_unique<TimedParser<dim>>())
      , entry(entry)
    {
      const std::vector<std::string> parts =
        split_vector_expression(expression, dim, entry);
      parser->initialize(expression_variables(dim),
                         parts,
                         expression_constants(),
                         true);
      // Plain numbers (the defaults "0; 0; 0", a constant load) need no
      // parser per point: the loads evaluate them at every quadrature point
      // of every assembly.
      std::vector<double> numbers;
      for (const auto &part : parts)
        {
          const std::string text = Utilities::trim(part);
          char             *end  = nullptr;
          const double      x    = std::strtod(text.c_str(), &end);
          if (text.empty() || end != text.c_str() + text.size() ||
              !std::isfinite(x))
            return;
          numbers.push_back(x);
        }
      constant_values = numbers;
    }



    template <int dim>
    ExpressionFunction<dim>::~ExpressionFunction() = default;



    template <int dim>
    double
    ExpressionFunction<dim>::checked(const double       value,
                                     const Point<dim>  &p,
                                     const double       t,
                                     const unsigned int c) const
    {
      if (std::isfinite(value))
        return value;
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (first_failure.empty())
        {
          std::ostringstream text;
          text << std::setprecision(6) << entry << ": component " << c + 1
               << " is " << value << " at (";
          for (unsigned int i = 0; i < dim; ++i)
            text << (i > 0 ? ", " : "") << p[i];
          text << "), t = " << t
               << "; the expression must be finite wherever and whenever "
                  "it is used.";
          first_failure = text.str();
        }
      return 0.;
    }



    template <int dim>
    double
    ExpressionFunction<dim>::value(const Point<dim>  &p,
                                   const double       t,
                                   const unsigned int component) const
    {
      if (!constant_values.empty())
        return constant_values[component];
      return checked(parser->value_at(p, t, component), p, t, component);
    }



    template <int dim>
    void
    ExpressionFunction<dim>::vector_value(const Point<dim> &p,
                                          const double      t,
                                          Vector<double>   &values) const
    {
      if (!constant_values.empty())
        {
          for (unsigned int c = 0; c < values.size(); ++c)
            values[c] = constant_values[c];
          return;
        }
      parser->vector_value_at(p, t, values);
      for (unsigned int c = 0; c < values.size(); ++c)
        values[c] = checked(values[c], p, t, c);
    }



    template <int dim>
    ExpressionFunction<dim>::AtTime::AtTime(
      const ExpressionFunction &expression,
      const double              t)
      : Function<dim>(dim, t)
      , expression(expression)
      , t(t)
    {}



    template <int dim>
    double
    ExpressionFunction<dim>::AtTime::value(const Point<dim>  &p,
                                           const unsigned int component) const
    {
      return expression.value(p, t, component);
    }



    template <int dim>
    void
    ExpressionFunction<dim>::AtTime::vector_value(const Point<dim> &p,
                                                  Vector<double> &values) const
    {
      expression.vector_value(p, t, values);
    }



    template <int dim>
    bool
    ExpressionFunction<dim>::is_zero() const
    {
      if (constant_values.empty())
        return false;
      for (const double x : constant_values)
        if (x != 0.)
          return false;
      return true;
    }



    template <int dim>
    std::string
    ExpressionFunction<dim>::failure() const
    {
      std::lock_guard<std::mutex> lock(failure_mutex);
      return first_failure;
    }



    template <int dim>
    void
    ElasticSolid<dim>::check_expressions() const
    {
      std::string failure = loads_.body_force->failure();
      for (const auto &f : loads_.tractions)
        if (failure.empty())
          failure = f->failure();
      for (const auto &f : dirichlet_functions)
        if (failure.empty())
          failure = f->failure();
      throw_first_failure(failure);
    }



    template <int dim>
    void
    ElasticSolid<dim>::throw_first_failure(std::string failure) const
    {
      const unsigned int rank  = Utilities::MPI::this_mpi_process(communicator);
      const unsigned int first = Utilities::MPI::min(
        failure.empty() ? numbers::invalid_unsigned_int : rank, communicator);
      if (first == numbers::invalid_unsigned_int)
        return;
      failure = Utilities::MPI::broadcast(communicator, failure, first);
      throw InputError(failure);
    }



    template <int dim>
    void
    ElasticSolid<dim>::interpolate(const Function<dim> &f, VectorType &v) const
    {
      set_nodal_values([&f](const Point<dim> &X,
                            const Point<dim> &,
                            const unsigned int c) { return f.value(X, c); },
                       nullptr,
                       v);
    }



    template <int dim>
    void
    ElasticSolid<dim>::setup_loads()
    {
      auto make = [](const std::string &expression, const std::string &entry) {
        return std::make_unique<ExpressionFunction<dim>>(expression, entry);
      };
      loads_.body_force =
        make(parameters.loading.body_force, "Loading/Body force");
      for (unsigned int k = 0; k < parameters.boundary.traction.size(); ++k)
        {
          const auto &t = parameters.boundary.traction[k];
          loads_.tractions.push_back(
            make(t.traction, "Boundary conditions/" + t.section + "/Traction"));
          for (const auto id : t.boundary_ids)
            if (!loads_.traction_of_boundary.emplace(id, k).second)
              throw InputError("Boundary conditions/" + t.section +
                               "/Boundary ids: id " + std::to_string(id) +
                               " already carries a traction.");
        }
      for (const auto &d : parameters.boundary.dirichlet)
        dirichlet_functions.push_back(
          make(d.displacement,
               "Boundary conditions/" + d.section + "/Displacement"));

      for (unsigned int c = 0; c < dim; ++c)
        loads_.gravity[c] = parameters.loading.gravity[c];
    }



    template <int dim>
    void
    ElasticSolid<dim>::set_nodal_values(
      const std::function<
        double(const Point<dim> &, const Point<dim> &, const unsigned int)> &f,
      const VectorType *displacement,
      VectorType       &v) const
    {
      // Every DoF of an owned node is owned: the displacement needs no
      // ghosts (setup_system() checks).
      for (std::size_t n = 0; n < disc.node_points.size(); ++n)
        {
          const Point<dim> &X = disc.node_points[n];
          Point<dim>        x = X;
          if (displacement != nullptr)
            for (unsigned int c = 0; c < dim; ++c)
              x[c] += (*displacement)[disc.node_dofs[n][c]];
          for (unsigned int c = 0; c < dim; ++c)
            v[disc.node_dofs[n][c]] = f(X, x, c);
        }
      v.compress(VectorOperation::insert);
    }



    template <int dim>
    std::vector<VectorType>
    ElasticSolid<dim>::rigid_body_modes(const VectorType *displacement) const
    {
      std::vector<VectorType> modes;
      for (unsigned int c = 0; c < dim; ++c)
        {
          modes.emplace_back(disc.locally_owned_dofs, communicator);
          set_nodal_values(
            [c](const Point<dim> &, const Point<dim> &, const unsigned int k) {
              return k == c ? 1. : 0.;
            },
            nullptr,
            modes.back());
        }
      // The centroid of the nodes keeps the rotations well conditioned; the
      // translation c picks the c-th coordinates out of the positions.
      VectorType position(disc.locally_owned_dofs, communicator);
      set_nodal_values([](const Point<dim> &,
                          const Point<dim>  &x,
                          const unsigned int c) { return x[c]; },
                       displacement,
                       position);
      Point<dim> centroid;
      for (unsigned int c = 0; c < dim; ++c)
        centroid[c] = (position * modes[c]) / modes[c].l1_norm();

      // Rotation about axis a: e_a x (x - centroid); in 2D only a = z.
      const unsigned int n_rotations = (dim == 2 ? 1 : 3);
      for (unsigned int a = 0; a < n_rotations; ++a)
        {
          modes.emplace_back(disc.locally_owned_dofs, communicator);
          set_nodal_values(
            [a, &centroid](const Point<dim> &,
                           const Point<dim>  &x,
                           const unsigned int k) -> double {
              const Tensor<1, dim> r = x - centroid;
              if (dim == 2)
                return k == 0 ? -r[1] : r[0];
              // (e_a x r)_k = eps_{a j k} r_j
              const unsigned int j1 = (a + 1) % 3, j2 = (a + 2) % 3;
              if (k == j2)
                return r[j1];
              if (k == j1)
                return -r[j2];
              return 0.;
            },
            displacement,
            modes.back());
        }
      return modes;
    }



    template <int dim>
    void
    ElasticSolid<dim>::initial_displacement(VectorType &solution) const
    {
      const auto &initial = parameters.initial_state;
      if (initial.type == InitialStateType::rest)
        solution = 0.;
      else if (initial.type == InitialStateType::displacement)
        {
          const ExpressionFunction<dim> f(initial.displacement,
                                          "Initial state/Displacement");
          interpolate(f.at(0.), solution);
          throw_first_failure(f.failure());
        }
      else if (initial.type == InitialStateType::collapsed)
        {
          const std::vector<double> &p = initial.collapse_point;
          set_nodal_values([&p](const Point<dim> &X,
                                const Point<dim> &,
                                const unsigned int c) { return p[c] - X[c]; },
                           nullptr,
                           solution);
        }
      else
        {
          // The scatter box and a length scale for hashing the coordinates.
          Point<dim>       lower, upper;
          const auto       box       = global_bounding_box();
          const Point<dim> box_lower = box.first;
          const Point<dim> box_upper = box.second;
          for (unsigned int i = 0; i < dim; ++i)
            {
              lower[i] = initial.scatter_lower.empty() ?
                           box_lower[i] :
                           initial.scatter_lower[i];
              upper[i] = initial.scatter_upper.empty() ?
                           box_upper[i] :
                           initial.scatter_upper[i];
            }
          const double diameter = box_lower.distance(box_upper);
          // Positions far beyond the body's size make energies (J^2 and
          // more) overflow a double.
          for (unsigned int i = 0; i < dim; ++i)
            if (!(std::max(std::abs(lower[i] - box_lower[i]),
                           std::abs(upper[i] - box_upper[i])) <=
                  1e6 * diameter))
              {
                char size[32];
                std::snprintf(size, sizeof(size), "%.3g", diameter);
                throw InputError(
                  "Initial state/Scatter upper corner: the scatter box "
                  "reaches more than 1e6 times the body's size (" +
                  std::string(size) +
                  ") beyond the body, where energies overflow a double.");
              }
          const std::uint64_t seed = initial.seed;
          set_nodal_values(
            [&](const Point<dim> &X, const Point<dim> &, const unsigned int c) {
              std::uint64_t key = seed * 0x100000001b3ULL + c;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  const auto q = static_cast<std::int64_t>(
                    std::llround((X[i] - box_lower[i]) / diameter * 1e9));
                  key =
                    key * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(q);
                  key ^= key >> 29;
                }
              const double r = hash_to_unit(key);
              return lower[c] + r * (upper[c] - lower[c]) - X[c];
            },
            nullptr,
            solution);
        }
      apply_boundary_values(0., solution);
      check_finite(solution,
                   "Initial state (or a Dirichlet displacement at t = 0)");
    }



    template <int dim>
    std::string
    ElasticSolid<dim>::unresolved_displacement(const VectorType &u) const
    {
      // The gradients of u (the strains) and the differences of nodal
      // displacements (inertia, contact gaps) lose eps |u| of every value:
      // relative to the node spacing, that is the strain a double cannot
      // resolve.
      const double largest = Utilities::MPI::max(u.linfty_norm(), communicator);
      const double resolution =
        std::numeric_limits<double>::epsilon() * largest;
      if (!(resolution <= 1e-6 * disc.smallest_node_spacing))
        {
          char text[320];
          std::snprintf(text,
                        sizeof(text),
                        "the displacement reaches %.3g m, where doubles "
                        "resolve it only to %.3g m, more than 1e-6 of the "
                        "smallest node spacing (%.3g m): its strains would "
                        "be round-off",
                        largest,
                        resolution,
                        disc.smallest_node_spacing);
          return text;
        }
      return "";
    }



    template <int dim>
    void
    ElasticSolid<dim>::apply_boundary_values(const double t,
                                             VectorType  &u) const
    {
      for (const auto &[dof, value] : boundary_values(t))
        if (disc.locally_owned_dofs.is_element(dof))
          u[dof] = value;
      u.compress(VectorOperation::insert);
      check_expressions();
    }



    template <int dim>
    std::map<types::global_dof_index, double>
    ElasticSolid<dim>::boundary_values(const double t) const
    {
      std::map<types::global_dof_index, double> values;
      for (unsigned int k = 0; k < parameters.boundary.dirichlet.size(); ++k)
        {
          const auto &d    = parameters.boundary.dirichlet[k];
          const auto  at_t = dirichlet_functions[k]->at(t);
          for (const auto id : d.boundary_ids)
            VectorTools::interpolate_boundary_values(*disc.mapping,
                                                     disc.dof_handler,
                                                     id,
                                                     at_t,
                                                     values,
                                                     ComponentMask(
                                                       d.components));
        }
      // After every boundary: a vertex condition replaces them there.
      for (unsigned int k = 0; k < vertex_dofs.size(); ++k)
        for (const auto &[dof, vertex] : vertex_dofs[k])
          values[dof] =
            dirichlet_functions[k]->value(vertex.second, t, vertex.first);
      return values;
    }



    template <int dim>
    void
    ElasticSolid<dim>::apply_boundary_velocities(const double t,
                                                 VectorType  &v) const
    {
      // The expressions are evaluated on [0, End time] only: central where
      // t -+ h is inside, otherwise one-sided of the same order,
      // g'(t) = (-3 g(t) + 4 g(t + s h) - g(t + 2 s h)) / (2 s h).
      const double end = end_time;
      const double h   = std::min(1e-6 * std::max(1., std::abs(t)), end / 4);
      if (t - h >= 0. && t + h <= end)
        {
          const auto after  = boundary_values(t + h);
          auto       before = boundary_values(t - h);
          for (const auto &[dof, value] : after)
            if (disc.locally_owned_dofs.is_element(dof))
              v[dof] = (value - before[dof]) / (2 * h);
        }
      else
        {
          const double s   = (t + 2 * h <= end ? 1. : -1.);
          const auto   now = boundary_values(t);
          auto         one = boundary_values(t + s * h);
          auto         two = boundary_values(t + 2 * s * h);
          for (const auto &[dof, value] : now)
            if (disc.locally_owned_dofs.is_element(dof))
              v[dof] = (-3 * value + 4 * one[dof] - two[dof]) / (2 * s * h);
        }
      v.compress(VectorOperation::insert);
      check_expressions();
    }



    template <int dim>
    void
    ElasticSolid<dim>::apply_boundary_accelerations(const double t,
                                                    VectorType  &a) const
    {
      // h^2 against the round-off of g / h^2: 1e-4 balances them at ~1e-8.
      // Near an end of the time axis the one-sided second difference
      // g''(t) = (2 g(t) - 5 g(t + s h) + 4 g(t + 2 s h) - g(t + 3 s h)) / h^2.
      const double end = end_time;
      const double h   = std::min(1e-4 * std::max(1., std::abs(t)), end / 6);
      const auto   now = boundary_values(t);
      if (t - h >= 0. && t + h <= end)
        {
          auto after  = boundary_values(t + h);
          auto before = boundary_values(t - h);
          for (const auto &[dof, value] : now)
            if (disc.locally_owned_dofs.is_element(dof))
              a[dof] = (after[dof] - 2 * value + before[dof]) / (h * h);
        }
      else
        {
          const double s     = (t + 3 * h <= end ? 1. : -1.);
          auto         one   = boundary_values(t + s * h);
          auto         two   = boundary_values(t + 2 * s * h);
          auto         three = boundary_values(t + 3 * s * h);
          for (const auto &[dof, value] : now)
            if (disc.locally_owned_dofs.is_element(dof))
              a[dof] = (2 * value - 5 * one[dof] + 4 * two[dof] - three[dof]) /
                       (h * h);
        }
      a.compress(VectorOperation::insert);
      check_expressions();
    }



    template <int dim>
    void
    ElasticSolid<dim>::initial_velocity(VectorType &v) const
    {
      v                             = 0.;
      const std::string &expression = parameters.initial_state.velocity;
      if (!expression.empty())
        {
          const ExpressionFunction<dim> f(expression, "Initial state/Velocity");
          interpolate(f.at(0.), v);
          throw_first_failure(f.failure());
        }
      const auto &by_id = parameters.initial_state.velocity_by_material;
      if (!by_id.empty())
        {
          // Each owned DoF of a listed id's cell: the largest listed id of
          // its cells (the owned and ghost cells hold all cells of an owned
          // node) and its component.
          std::map<types::global_dof_index,
                   std::pair<unsigned int, unsigned int>>
                                               chosen;
          std::vector<types::global_dof_index> dofs(disc.fe->n_dofs_per_cell());
          for (const auto &cell : disc.dof_handler.active_cell_iterators())
            {
              if (cell->is_artificial())
                continue;
              const unsigned int id = cell->material_id();
              if (by_id.count(id) == 0)
                continue;
              cell->get_dof_indices(dofs);
              for (unsigned int i = 0; i < dofs.size(); ++i)
                if (disc.locally_owned_dofs.is_element(dofs[i]))
                  {
                    const auto [at, fresh] = chosen.emplace(
                      dofs[i],
                      std::make_pair(
                        id, disc.fe->system_to_component_index(i).first));
                    if (!fresh && at->second.first < id)
                      at->second.first = id;
                  }
            }
          std::set<unsigned int> ids;
          for (const auto &[id, value] : by_id)
            ids.insert(id);
          check_material_ids(ids, "Initial state/Velocity by material ids");
          for (const auto &[dof, id_component] : chosen)
            v[dof] = by_id.at(id_component.first)[id_component.second];
          v.compress(VectorOperation::insert);
        }
      apply_boundary_velocities(0., v);
      // The entries the velocity came from, for the messages.
      const std::string source =
        std::string("Initial state/") +
        (by_id.empty() ?
           "Velocity" :
           (expression.empty() ? "Velocity by material ids" :
                                 "Velocity (or Velocity by material ids)")) +
        " (or a Dirichlet rate at t = 0)";
      check_finite(v, source);
      // The kinetic energy density rho |v|^2 / 2 (and its square in the
      // norms) must stay far from the range of a double, as rho g does.
      const double speed = Utilities::MPI::max(v.linfty_norm(), communicator);
      const double max_density = material_table->max_density();
      if (!(max_density * speed * speed <= 1e100))
        {
          char text[32];
          std::snprintf(text,
                        sizeof(text),
                        "%.3g",
                        max_density * speed * speed);
          throw InputError(
            source + ": Density x |velocity|^2 = " +
            (std::isfinite(max_density * speed * speed) ? text :
                                                          "more than 1e308") +
            " J/m^3 exceeds 1e100, where the kinetic energy overflows a "
            "double; use other units.");
        }
    }



    template <int dim>
    void
    ElasticSolid<dim>::check_material_ids(const std::set<unsigned int> &ids,
                                          const std::string &entry) const
    {
      // (The ids come from the parameters: the same on every rank.)
      if (ids.empty())
        return;
      std::set<unsigned int> local;
      for (const auto &cell : disc.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          local.insert(cell->material_id());
      std::set<unsigned int> present;
      for (const auto &part :
           Utilities::MPI::all_gather(communicator,
                                      std::vector<unsigned int>(local.begin(),
                                                                local.end())))
        present.insert(part.begin(), part.end());
      for (const unsigned int id : ids)
        if (present.count(id) == 0)
          {
            std::string list;
            for (const auto m : present)
              list += (list.empty() ? "" : ", ") + std::to_string(m);
            throw InputError(entry +
                             ": the mesh has no cell with material "
                             "id " +
                             std::to_string(id) + " (it has " + list + ").");
          }
    }



    template class ExpressionFunction<2>;
    template class ExpressionFunction<3>;
    template class ElasticSolid<2>;
    template class ElasticSolid<3>;
    template std::unique_ptr<FunctionParser<2>>
    make_vector_function<2>(const std::string &, const std::string &);
    template std::unique_ptr<FunctionParser<3>>
    make_vector_function<3>(const std::string &, const std::string &);
  } // namespace Solid
} // namespace InvertibleElasticity
