// The body's side of contact: its boundary nodes with their area weights
// and the facets of its boundary faces through their nodes.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/contact_surface.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /**
       * The flat facets (segments in 2D, triangles in 3D) of a face through
       * its nodes, at reference positions @p X, as indices into @p X: each
       * node's place (i, j) in the face's grid of degree p, from its
       * coordinates along the face's edges from its vertex 0 (@p vertices
       * in deal.II's order: a quadrilateral's v1 - v0 and v2 - v0, a
       * triangle's likewise, a line's v1 - v0); a grid cell makes one
       * segment, two triangles (a quadrilateral's) or one (a triangle's
       * upright ones and the inverted ones between). A face whose nodes
       * make no such grid is split through its vertices alone.
       */
      template <int dim>
      std::vector<std::array<unsigned int, dim>>
      face_facets(const std::vector<Point<dim>> &X,
                  const std::vector<Point<dim>> &vertices)
      {
        const unsigned int n       = X.size();
        const bool         simplex = (dim == 3 && vertices.size() == 3);
        // The degree p of the face's grid.
        int p = -1;
        if constexpr (dim == 2)
          p = static_cast<int>(n) - 1;
        else
          for (int q = 1; q <= 8; ++q)
            if (static_cast<unsigned int>(simplex ? (q + 1) * (q + 2) / 2 :
                                                    (q + 1) * (q + 1)) == n)
              p = q;
        // (i, j) -> node, -1 where none.
        const auto place = [&](const Point<dim> &x, int &i, int &j) {
          const Tensor<1, dim> q = x - vertices[0];
          double               a = 0., b = 0.;
          if constexpr (dim == 2)
            {
              const Tensor<1, dim> e = vertices[1] - vertices[0];
              a                      = (q * e) / e.norm_square();
            }
          else
            {
              const Tensor<1, dim> e1  = vertices[1] - vertices[0];
              const Tensor<1, dim> e2  = vertices[2] - vertices[0];
              const double         g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
              const double         d = g11 * g22 - g12 * g12;
              a                      = (g22 * (e1 * q) - g12 * (e2 * q)) / d;
              b                      = (g11 * (e2 * q) - g12 * (e1 * q)) / d;
            }
          i = static_cast<int>(std::lround(a * p));
          j = static_cast<int>(std::lround(b * p));
        };
        std::map<std::pair<int, int>, unsigned int> grid;
        bool                                        complete = (p >= 1);
        for (unsigned int k = 0; k < n && complete; ++k)
          {
            int i = 0, j = 0;
            place(X[k], i, j);
            const bool in_range = i >= 0 && j >= 0 && i <= p &&
                                  j <= (dim == 2 ? 0 : p) &&
                                  (!simplex || i + j <= p);
            complete = in_range && grid.emplace(std::make_pair(i, j), k).second;
          }
        if (!complete)
          {
            // Through the vertices: the nodes nearest to them.
            grid.clear();
            p = 1;
            for (unsigned int v = 0; v < vertices.size(); ++v)
              {
                unsigned int nearest = 0;
                for (unsigned int k = 1; k < n; ++k)
                  if (X[k].distance(vertices[v]) <
                      X[nearest].distance(vertices[v]))
                    nearest = k;
                grid[{v % 2, v / 2}] = nearest;
              }
            if (simplex)
              grid.erase({1, 1});
          }
        const auto node = [&](const int i, const int j) {
          return grid.at({i, j});
        };
        std::vector<std::array<unsigned int, dim>> result;
        if constexpr (dim == 2)
          for (int i = 0; i < p; ++i)
            result.push_back({{node(i, 0), node(i + 1, 0)}});
        else
          for (int i = 0; i < p; ++i)
            for (int j = 0; j < p; ++j)
              if (!simplex)
                {
                  result.push_back(
                    {{node(i, j), node(i + 1, j), node(i + 1, j + 1)}});
                  result.push_back(
                    {{node(i, j), node(i + 1, j + 1), node(i, j + 1)}});
                }
              else if (i + j < p)
                {
                  result.push_back(
                    {{node(i, j), node(i + 1, j), node(i, j + 1)}});
                  if (i + j + 1 < p)
                    result.push_back(
                      {{node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}});
                }
        return result;
      }
    } // namespace



    template <int dim>
    ContactSurface<dim>::ContactSurface(
      const Solid::ElasticSolid<dim>        &solid,
      const std::vector<types::boundary_id> &boundary_ids)
      : solid(solid)
    {
      const FiniteElement<dim>          &fe = *solid.discretization().fe;
      const std::set<types::boundary_id> ids(boundary_ids.begin(),
                                             boundary_ids.end());
      // Every id named must be one of the mesh's (as for Dirichlet): the
      // boundary ids of the locally owned cells, gathered from all ranks.
      {
        std::set<types::boundary_id> local;
        for (const auto &cell :
             solid.discretization().triangulation->active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                local.insert(cell->face(f)->boundary_id());
        std::set<types::boundary_id> present;
        for (const auto &part : Utilities::MPI::all_gather(
               solid.communicator,
               std::vector<types::boundary_id>(local.begin(), local.end())))
          present.insert(part.begin(), part.end());
        for (const auto id : boundary_ids)
          if (present.count(id) == 0)
            {
              std::string list;
              for (const auto m : present)
                list += (list.empty() ? "" : ", ") + std::to_string(m);
              throw InputError("Contact/Boundary ids: the mesh has no "
                               "boundary id " +
                               std::to_string(id) + " (it has " + list + ").");
            }
      }
      // The nodes' area weights: HRZ lumping of each touching face's scalar
      // mass matrix (component 0), summed over the locally owned cells and
      // sent to the owners of the DoFs.
      VectorType weights;
      solid.reinit_vector(weights);
      FEFaceValues<dim> face_values(*solid.discretization().mapping,
                                    fe,
                                    solid.discretization().face_quadrature,
                                    update_values | update_JxW_values);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      // The owned nodes, by the DoF of their component 0.
      std::map<types::global_dof_index, Node> found;
      std::vector<types::global_dof_index>    weight_rows;
      std::vector<double>                     weight_values;
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned() && !cell->is_ghost())
            continue;
          for (const unsigned int f : cell->face_indices())
            {
              if (!cell->face(f)->at_boundary() ||
                  (!ids.empty() &&
                   ids.count(cell->face(f)->boundary_id()) == 0))
                continue;
              cell->get_dof_indices(dofs);
              face_values.reinit(cell, f);
              // The shape functions of component 0 that do not vanish on
              // the face. has_support_on_face() may not tell: for simplex
              // elements it answers true for every shape function, and a
              // tetrahedron's fourth vertex, whose function vanishes on
              // the face up to round-off, became a contact point of weight
              // 5e-37 m^2 (measured) that stalled the line search (the
              // feasible step held it, no barrier pushed it).
              std::vector<unsigned int> face_nodes;
              for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                if (fe.system_to_component_index(i).first == 0 &&
                    fe.has_support_on_face(i, f))
                  {
                    double largest = 0.;
                    for (unsigned int q = 0;
                         q < face_values.n_quadrature_points;
                         ++q)
                      largest =
                        std::max(largest,
                                 std::abs(face_values.shape_value(i, q)));
                    if (largest > 1e-8)
                      face_nodes.push_back(i);
                  }
              if (cell->is_locally_owned())
                {
                  // The face's facets for core_crossing().
                  std::vector<Point<dim>> X;
                  std::vector<std::array<types::global_dof_index, dim>>
                    node_dofs;
                  for (const unsigned int i : face_nodes)
                    {
                      const auto [x, d] = node_of(solid, cell, i, dofs);
                      X.push_back(x);
                      node_dofs.push_back(d);
                    }
                  std::vector<Point<dim>> vertices;
                  for (const unsigned int v : cell->face(f)->vertex_indices())
                    vertices.push_back(cell->face(f)->vertex(v));
                  for (const auto &piece : face_facets(X, vertices))
                    {
                      Facet facet;
                      facet.body     = solid.discretization().body(cell);
                      facet.material = cell->material_id();
                      for (unsigned int v = 0; v < dim; ++v)
                        {
                          facet.X[v]    = X[piece[v]];
                          facet.dofs[v] = node_dofs[piece[v]];
                        }
                      facet_list.push_back(facet);
                    }
                  double              area = 0., sum = 0.;
                  std::vector<double> diagonal(face_nodes.size(), 0.);
                  for (unsigned int q = 0; q < face_values.n_quadrature_points;
                       ++q)
                    {
                      area += face_values.JxW(q);
                      for (unsigned int k = 0; k < face_nodes.size(); ++k)
                        {
                          const double phi =
                            face_values.shape_value(face_nodes[k], q);
                          diagonal[k] += phi * phi * face_values.JxW(q);
                        }
                    }
                  for (const double m : diagonal)
                    sum += m;
                  for (unsigned int k = 0; k < face_nodes.size(); ++k)
                    {
                      weight_rows.push_back(dofs[face_nodes[k]]);
                      weight_values.push_back(area * diagonal[k] / sum);
                    }
                }
              for (const unsigned int i : face_nodes)
                {
                  if (!solid.discretization().locally_owned_dofs.is_element(
                        dofs[i]) ||
                      found.count(dofs[i]) > 0)
                    continue;
                  Node node;
                  std::tie(node.X, node.dofs) = node_of(solid, cell, i, dofs);
                  found.emplace(dofs[i], node);
                }
            }
        }
      weights.add(weight_rows, weight_values);
      weights.compress(VectorOperation::add);
      for (auto &[dof, node] : found)
        {
          node.weight = weights[dof];
          if (node.weight > 0.)
            node_list.push_back(node);
        }
      Point<dim> lower, upper;
      bounding_box(nullptr, lower, upper);
      if (n_points() > 0)
        {
          box_centre   = lower + 0.5 * (upper - lower);
          box_diagonal = std::max((upper - lower).norm(), 1e-300);
        }
    }



    template <int dim>
    std::pair<Point<dim>, std::array<types::global_dof_index, dim>>
    ContactSurface<dim>::node_of(
      const Solid::ElasticSolid<dim>                       &solid,
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    i,
      const std::vector<types::global_dof_index>           &dofs)
    {
      const FiniteElement<dim>                &fe = *solid.discretization().fe;
      std::array<types::global_dof_index, dim> node_dofs;
      const unsigned int base = fe.system_to_component_index(i).second;
      for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
        if (fe.system_to_component_index(j).second == base)
          node_dofs[fe.system_to_component_index(j).first] = dofs[j];
      return {solid.discretization().mapping->transform_unit_to_real_cell(
                cell, fe.get_unit_support_points()[i]),
              node_dofs};
    }



    template <int dim>
    Point<dim>
    ContactSurface<dim>::position(const Node &node, const VectorType &u)
    {
      Point<dim> x = node.X;
      for (unsigned int c = 0; c < dim; ++c)
        x[c] += u[node.dofs[c]];
      return x;
    }



    template <int dim>
    Point<dim>
    ContactSurface<dim>::position(const Facet       &facet,
                                  const unsigned int v,
                                  const VectorType  &u)
    {
      Point<dim> x = facet.X[v];
      for (unsigned int c = 0; c < dim; ++c)
        x[c] += u[facet.dofs[v][c]];
      return x;
    }



    template <int dim>
    unsigned int
    ContactSurface<dim>::n_points() const
    {
      return Utilities::MPI::sum(static_cast<unsigned int>(node_list.size()),
                                 solid.communicator);
    }



    template <int dim>
    void
    ContactSurface<dim>::bounding_box(const VectorType *u,
                                      Point<dim>       &lower,
                                      Point<dim>       &upper) const
    {
      for (unsigned int c = 0; c < dim; ++c)
        {
          lower[c] = std::numeric_limits<double>::max();
          upper[c] = -std::numeric_limits<double>::max();
        }
      for (const Node &node : node_list)
        {
          const Point<dim> x = u != nullptr ? position(node, *u) : node.X;
          for (unsigned int c = 0; c < dim; ++c)
            {
              lower[c] = std::min(lower[c], x[c]);
              upper[c] = std::max(upper[c], x[c]);
            }
        }
      for (unsigned int c = 0; c < dim; ++c)
        {
          lower[c] = Utilities::MPI::min(lower[c], solid.communicator);
          upper[c] = Utilities::MPI::max(upper[c], solid.communicator);
        }
    }



    template <int dim>
    NodalContributions<dim>::NodalContributions(
      const Solid::ElasticSolid<dim>  &solid,
      const Assembly::AssemblyRequest &request,
      Assembly::AssemblyOutput        &output)
      : solid(solid)
      , request(request)
      , output(output)
    {}



    template <int dim>
    void
    NodalContributions<dim>::add_force(
      const typename ContactSurface<dim>::Node &node,
      const Tensor<1, dim>                     &force)
    {
      for (unsigned int c = 0; c < dim; ++c)
        if (!request.apply_constraints ||
            !solid.discretization().zero_constraints.is_constrained(
              node.dofs[c]))
          {
            rows.push_back(node.dofs[c]);
            values.push_back(force[c]);
          }
    }



    template <int dim>
    void
    NodalContributions<dim>::add_block(
      const typename ContactSurface<dim>::Node &node,
      const SymmetricTensor<2, dim>            &block)
    {
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          if (!solid.discretization().zero_constraints.is_constrained(
                node.dofs[a]) &&
              !solid.discretization().zero_constraints.is_constrained(
                node.dofs[b]))
            output.tangent->add(node.dofs[a], node.dofs[b], block[a][b]);
    }



    template <int dim>
    void
    NodalContributions<dim>::finish()
    {
      if (request.residual)
        {
          output.residual->add(rows, values);
          output.residual->compress(VectorOperation::add);
        }
      if (request.tangent)
        output.tangent->compress(VectorOperation::add);
    }



    template class ContactSurface<2>;
    template class ContactSurface<3>;
    template class NodalContributions<2>;
    template class NodalContributions<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
