// The body's surface as a collider of its own: vertices, edges and faces of
// all ranks, their weights, positions and the broad phase.

#include <invertible_elasticity/contact/ccd.h>
#include <invertible_elasticity/contact/collision_surface.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/numerics/rtree.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      template <int dim>
      BoundingBox<dim>
      box_of(const std::vector<Point<dim>> &x,
             const std::vector<Point<dim>> *motion,
             const unsigned int            *v,
             const unsigned int             n,
             const double                   radius)
      {
        Point<dim> lower = x[v[0]], upper = x[v[0]];
        for (unsigned int k = 0; k < n; ++k)
          for (unsigned int c = 0; c < dim; ++c)
            {
              lower[c] = std::min(lower[c], x[v[k]][c]);
              upper[c] = std::max(upper[c], x[v[k]][c]);
              if (motion != nullptr)
                {
                  const double end = x[v[k]][c] + (*motion)[v[k]][c];
                  lower[c]         = std::min(lower[c], end);
                  upper[c]         = std::max(upper[c], end);
                }
            }
        for (unsigned int c = 0; c < dim; ++c)
          {
            lower[c] -= radius;
            upper[c] += radius;
          }
        return BoundingBox<dim>(std::make_pair(lower, upper));
      }
    } // namespace



    template <int dim>
    CollisionSurface<dim>::CollisionSurface(
      const ContactSurface<dim>               &surface,
      const std::vector<SurfaceObstacle<dim>> &rigid,
      const bool                               self_pairs)
      : solid(surface.solid)
      , rigid_parts(rigid)
      , self_pairs(self_pairs)
      , rank(Utilities::MPI::this_mpi_process(surface.solid.communicator))
    {
      const MPI_Comm comm = solid.communicator;
      // This rank's facets (of its owned cells: each boundary facet is on
      // exactly one rank), gathered on every rank.
      std::vector<types::global_dof_index> dofs;
      std::vector<double>                  coordinates;
      // Per facet its body and its material id.
      std::vector<unsigned int> bodies;
      for (const auto &facet : surface.facets())
        {
          bodies.push_back(facet.body);
          bodies.push_back(facet.material);
        }
      for (const auto &facet : surface.facets())
        for (unsigned int v = 0; v < dim; ++v)
          for (unsigned int c = 0; c < dim; ++c)
            {
              dofs.push_back(facet.dofs[v][c]);
              coordinates.push_back(facet.X[v][c]);
            }
      const auto all_dofs = Utilities::MPI::all_gather(comm, dofs);
      const auto all_coordinates =
        Utilities::MPI::all_gather(comm, coordinates);
      const auto all_bodies = Utilities::MPI::all_gather(comm, bodies);
      // The vertices by the DoF of their component 0, in its order.
      std::map<types::global_dof_index, unsigned int> index;
      for (unsigned int r = 0; r < all_dofs.size(); ++r)
        for (std::size_t k = 0; k < all_dofs[r].size(); k += dim)
          index.emplace(all_dofs[r][k], 0);
      vertex_list.resize(index.size());
      {
        unsigned int i = 0;
        for (auto &[dof, idx] : index)
          idx = i++;
      }
      for (unsigned int r = 0; r < all_dofs.size(); ++r)
        for (std::size_t k = 0; k < all_dofs[r].size(); k += dim * dim)
          {
            std::array<unsigned int, dim> face;
            for (unsigned int v = 0; v < dim; ++v)
              {
                const std::size_t  at     = k + v * dim;
                const unsigned int i      = index.at(all_dofs[r][at]);
                Vertex            &vertex = vertex_list[i];
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    vertex.dofs[c] = all_dofs[r][at + c];
                    vertex.X[c]    = all_coordinates[r][at + c];
                  }
                vertex.body = all_bodies[r][2 * (k / (dim * dim))];
                // At an interface of materials the smallest id, whatever
                // the partition.
                vertex.material =
                  std::min(vertex.material,
                           all_bodies[r][2 * (k / (dim * dim)) + 1]);
                face[v] = i;
              }
            face_list.push_back(face);
          }
      n_body = vertex_list.size();
      // Owners, and the weights from the faces' reference areas.
      std::vector<unsigned int> owners(vertex_list.size(), 0);
      for (unsigned int i = 0; i < vertex_list.size(); ++i)
        if (solid.discretization().locally_owned_dofs.is_element(
              vertex_list[i].dofs[0]))
          owners[i] = rank;
      MPI_Allreduce(MPI_IN_PLACE,
                    owners.data(),
                    owners.size(),
                    MPI_UNSIGNED,
                    MPI_MAX,
                    comm);
      // The surface obstacles' vertices and faces follow the bodies',
      // owned by no rank.
      const unsigned int n_body_faces = face_list.size();
      for (unsigned int k = 0; k < rigid_parts.size(); ++k)
        {
          const unsigned int first = vertex_list.size();
          for (const Point<dim> &y : rigid_parts[k].points)
            {
              Vertex vertex;
              for (auto &dof : vertex.dofs)
                dof = numbers::invalid_dof_index;
              vertex.X     = y;
              vertex.rigid = k;
              vertex.body  = solid.discretization().n_bodies + k;
              vertex_list.push_back(vertex);
              owners.push_back(numbers::invalid_unsigned_int);
            }
          for (const auto &face : rigid_parts[k].faces)
            {
              std::array<unsigned int, dim> f;
              for (unsigned int v = 0; v < dim; ++v)
                f[v] = first + face[v];
              face_list.push_back(f);
            }
        }
      std::map<std::array<unsigned int, 2>, double> edges;
      for (unsigned int f = 0; f < face_list.size(); ++f)
        {
          const auto &face = face_list[f];
          double      area = 0.;
          if constexpr (dim == 2)
            area = vertex_list[face[0]].X.distance(vertex_list[face[1]].X);
          else
            area =
              0.5 *
              cross_product_3d(vertex_list[face[1]].X - vertex_list[face[0]].X,
                               vertex_list[face[2]].X - vertex_list[face[0]].X)
                .norm();
          if (f < n_body_faces)
            total_area += area;
          for (unsigned int v = 0; v < dim; ++v)
            vertex_list[face[v]].weight += area / dim;
          if constexpr (dim == 3)
            for (unsigned int v = 0; v < 3; ++v)
              {
                const unsigned int a = face[v], b = face[(v + 1) % 3];
                edges[{{std::min(a, b), std::max(a, b)}}] += area / 3.;
              }
        }
      for (const auto &[edge, weight] : edges)
        {
          edge_list.push_back(edge);
          edge_weight.push_back(weight);
        }
      for (unsigned int i = 0; i < vertex_list.size(); ++i)
        {
          vertex_list[i].owner = owners[i];
          if (owners[i] == rank)
            own.push_back(i);
        }
    }



    template <int dim>
    bool
    CollisionSurface<dim>::rigid_moves() const
    {
      for (const auto &part : rigid_parts)
        if (part.moving)
          return true;
      return false;
    }



    template <int dim>
    void
    CollisionSurface<dim>::place_rigid(const double             t,
                                       std::vector<Point<dim>> &x) const
    {
      unsigned int i = n_body;
      for (const auto &part : rigid_parts)
        {
          const Placement<dim> p = part.motion(t);
          for (const Point<dim> &y : part.points)
            x[i++] = SurfaceObstacle<dim>::place(p, y);
        }
    }



    template <int dim>
    std::vector<Point<dim>>
    CollisionSurface<dim>::directions(const VectorType &d) const
    {
      // The bodies' vertices' values, each rank its own, summed.
      std::vector<double> values(n_body * dim, 0.);
      for (const unsigned int i : own)
        for (unsigned int c = 0; c < dim; ++c)
          values[i * dim + c] = d[vertex_list[i].dofs[c]];
      MPI_Allreduce(MPI_IN_PLACE,
                    values.data(),
                    values.size(),
                    MPI_DOUBLE,
                    MPI_SUM,
                    solid.communicator);
      std::vector<Point<dim>> x(vertex_list.size());
      for (unsigned int i = 0; i < n_body; ++i)
        for (unsigned int c = 0; c < dim; ++c)
          x[i][c] = values[i * dim + c];
      return x;
    }



    template <int dim>
    std::vector<Point<dim>>
    CollisionSurface<dim>::positions(const VectorType &u, const double t) const
    {
      std::vector<Point<dim>> x = directions(u);
      for (unsigned int i = 0; i < n_body; ++i)
        x[i] += vertex_list[i].X;
      place_rigid(t, x);
      return x;
    }



    template <int dim>
    PrimitiveDistance::PairPoints<dim>
    CollisionSurface<dim>::points(const Pair                    &pair,
                                  const std::vector<Point<dim>> &x) const
    {
      PrimitiveDistance::PairPoints<dim> p;
      for (unsigned int k = 0; k < PrimitiveDistance::n_points(pair.kind); ++k)
        p[k] = x[pair.v[k]];
      return p;
    }



    template <int dim>
    std::vector<typename CollisionSurface<dim>::Pair>
    CollisionSurface<dim>::candidates(const std::vector<Point<dim>> &x,
                                      const std::vector<Point<dim>> *motion,
                                      const double                   radius,
                                      const bool                     only_local,
                                      const bool corrections,
                                      const bool only_evaluated) const
    {
      const bool evaluated = only_local && only_evaluated;
      using Leaf           = std::pair<BoundingBox<dim>, unsigned int>;
      namespace bgi        = boost::geometry::index;
      std::vector<Pair> result;
      // Point-face pairs: the faces in a tree, each vertex's box queried.
      {
        std::vector<Leaf> boxes;
        boxes.reserve(face_list.size());
        for (unsigned int f = 0; f < face_list.size(); ++f)
          boxes.emplace_back(
            box_of<dim>(x, motion, face_list[f].data(), dim, 0.), f);
        const auto                tree = pack_rtree(boxes);
        std::vector<Leaf>         hits;
        std::vector<unsigned int> found;
        for (unsigned int v = 0; v < vertex_list.size(); ++v)
          {
            if (evaluated && !is_rigid(v) && !owns(v))
              continue;
            hits.clear();
            tree.query(bgi::intersects(box_of<dim>(x, motion, &v, 1, radius)),
                       std::back_inserter(hits));
            found.clear();
            bool local = owns(v);
            for (const auto &hit : hits)
              {
                const auto &face = face_list[hit.second];
                if (std::find(face.begin(), face.end(), v) != face.end())
                  continue;
                // A surface obstacle's point against its own faces (or
                // another's), or with no self pairs two bodies' primitives:
                // no pair. A face is one part's (body or obstacle) alone.
                if (is_rigid(v) ? is_rigid(face[0]) :
                                  !self_pairs && !is_rigid(face[0]))
                  continue;
                found.push_back(hit.second);
                for (const unsigned int w : face)
                  local = local || owns(w);
              }
            if (found.empty() || (only_local && !local))
              continue;
            // In the faces' order, so that the sums do not depend on the
            // tree.
            std::sort(found.begin(), found.end());
            const double weight = 0.5 * vertex_list[v].weight;
            for (const unsigned int f : found)
              {
                const auto &face = face_list[f];
                Pair        pair;
                pair.kind =
                  (dim == 3 ? PrimitiveDistance::PairKind::point_triangle :
                              PrimitiveDistance::PairKind::point_edge);
                pair.v      = {{v, face[0], face[1], face[dim - 1]}};
                pair.weight = weight;
                pair.group  = v;
                result.push_back(pair);
              }
            if (!corrections)
              continue;
            // The faces' edges (3D) and vertices, with the number of found
            // faces they belong to.
            std::map<std::array<unsigned int, 2>, int> n_faces;
            std::map<unsigned int, int>                k_faces;
            for (const unsigned int f : found)
              {
                const auto &face = face_list[f];
                for (unsigned int i = 0; i < dim; ++i)
                  ++k_faces[face[i]];
                if constexpr (dim == 3)
                  for (unsigned int i = 0; i < 3; ++i)
                    {
                      const unsigned int a = face[i], b = face[(i + 1) % 3];
                      ++n_faces[{{std::min(a, b), std::max(a, b)}}];
                    }
              }
            std::map<unsigned int, int> vertex_term;
            for (const auto &[q, k] : k_faces)
              vertex_term[q] = 1 - k;
            for (const auto &[edge, n] : n_faces)
              if (n > 1)
                {
                  Pair pair;
                  pair.kind       = PrimitiveDistance::PairKind::point_edge;
                  pair.v          = {{v, edge[0], edge[1], 0}};
                  pair.weight     = -(n - 1) * weight;
                  pair.group      = v;
                  pair.correction = true;
                  result.push_back(pair);
                  vertex_term[edge[0]] += n - 1;
                  vertex_term[edge[1]] += n - 1;
                }
            for (const auto &[q, c] : vertex_term)
              if (c != 0)
                {
                  Pair pair;
                  pair.kind       = PrimitiveDistance::PairKind::point_point;
                  pair.v          = {{v, q, 0, 0}};
                  pair.weight     = c * weight;
                  pair.group      = v;
                  pair.correction = true;
                  result.push_back(pair);
                }
          }
      }
      // Edge-edge pairs (3D).
      if (dim == 3 && !edge_list.empty())
        {
          std::vector<Leaf> boxes;
          boxes.reserve(edge_list.size());
          for (unsigned int e = 0; e < edge_list.size(); ++e)
            boxes.emplace_back(
              box_of<dim>(x, motion, edge_list[e].data(), 2, 0.), e);
          const auto        tree = pack_rtree(boxes);
          std::vector<Leaf> hits;
          for (unsigned int a = 0; a < edge_list.size(); ++a)
            {
              // Only the evaluated pairs: a body's edge a that the rank
              // owns (its first vertex) is queried, and a pair is kept by
              // the rank of its counting edge, listed first: of the two
              // edges lo < hi the lower where lo + hi is even, the higher
              // where it is odd (so that the pairs of two bodies on two
              // ranks are shared out), the body's where the other is a
              // surface obstacle's.
              if (evaluated &&
                  (is_rigid(edge_list[a][0]) || !owns(edge_list[a][0])))
                continue;
              hits.clear();
              tree.query(bgi::intersects(box_of<dim>(
                           x, motion, edge_list[a].data(), 2, radius)),
                         std::back_inserter(hits));
              // In the edges' order, not the tree's (which depends on the
              // positions): the pairs, and so the sums over them, come in
              // an order that the state does not change (nearby()).
              std::sort(hits.begin(),
                        hits.end(),
                        [](const Leaf &l, const Leaf &r) {
                          return l.second < r.second;
                        });
              const auto &ea = edge_list[a];
              for (const auto &hit : hits)
                {
                  const unsigned int b = hit.second;
                  if (evaluated ? b == a : b <= a)
                    continue;
                  const auto &eb = edge_list[b];
                  if (ea[0] == eb[0] || ea[0] == eb[1] || ea[1] == eb[0] ||
                      ea[1] == eb[1])
                    continue;
                  if (is_rigid(ea[0]) ? is_rigid(eb[0]) :
                                        !self_pairs && !is_rigid(eb[0]))
                    continue;
                  if (only_local && !owns(ea[0]) && !owns(ea[1]) &&
                      !owns(eb[0]) && !owns(eb[1]))
                    continue;
                  if (evaluated)
                    {
                      unsigned int counting =
                        (std::min(a, b) + std::max(a, b)) % 2 == 0 ?
                          std::min(a, b) :
                          std::max(a, b);
                      if (is_rigid(edge_list[counting][0]))
                        counting = (counting == a ? b : a);
                      if (counting != a)
                        continue;
                    }
                  Pair pair;
                  pair.kind   = PrimitiveDistance::PairKind::edge_edge;
                  pair.v      = {{ea[0], ea[1], eb[0], eb[1]}};
                  pair.weight = 0.25 * (edge_weight[a] + edge_weight[b]);
                  if constexpr (dim == 3)
                    pair.epsilon_x = PrimitiveDistance::mollifier_threshold(
                      {{vertex_list[ea[0]].X,
                        vertex_list[ea[1]].X,
                        vertex_list[eb[0]].X,
                        vertex_list[eb[1]].X}});
                  result.push_back(pair);
                }
            }
        }
      return result;
    }



    template <int dim>
    const std::vector<typename CollisionSurface<dim>::Pair> &
    CollisionSurface<dim>::nearby(const std::vector<Point<dim>> &x,
                                  const double                   radius,
                                  const bool                     only_local,
                                  const bool                     corrections,
                                  const bool only_evaluated) const
    {
      NearbyList &list =
        nearby_lists[{radius, only_local, corrections, only_evaluated}];
      // The largest move of a coordinate since the list was found: the
      // boxes at x inflated by radius lie within those at x0 inflated by
      // radius + 2 moved (and the same on every rank: x is).
      bool valid = list.x0.size() == x.size() && list.reach > radius;
      if (valid)
        {
          double moved  = 0.;
          bool   finite = true;
          for (unsigned int v = 0; v < x.size(); ++v)
            for (unsigned int c = 0; c < dim; ++c)
              {
                const double d = std::abs(x[v][c] - list.x0[v][c]);
                finite         = finite && std::isfinite(d);
                moved          = std::max(moved, d);
              }
          // Positions that are not finite: a new list, as candidates()
          // finds it.
          valid = finite && radius + 2. * moved <= list.reach;
        }
      if (!valid)
        {
          list.x0    = x;
          list.reach = 2. * radius;
          list.pairs = candidates(
            x, nullptr, list.reach, only_local, corrections, only_evaluated);
        }
      return list.pairs;
    }



    template <int dim>
    bool
    CollisionSurface<dim>::rigid_crossing(const std::vector<Point<dim>> &x,
                                          unsigned int                  &part,
                                          Point<dim> &where) const
    {
      if (rigid_parts.empty())
        return false;
      using Leaf    = std::pair<BoundingBox<dim>, unsigned int>;
      namespace bgi = boost::geometry::index;
      std::vector<Leaf> boxes;
      for (unsigned int f = 0; f < face_list.size(); ++f)
        boxes.emplace_back(
          box_of<dim>(x, nullptr, face_list[f].data(), dim, 0.), f);
      const auto tree = pack_rtree(boxes);
      // The segments: the edges in 3D, the faces in 2D.
      std::vector<std::array<unsigned int, 2>> segments;
      if constexpr (dim == 3)
        segments = edge_list;
      else
        for (const auto &f : face_list)
          segments.push_back({{f[0], f[1]}});
      std::vector<Leaf> hits;
      for (const auto &e : segments)
        {
          hits.clear();
          tree.query(bgi::intersects(box_of<dim>(x, nullptr, e.data(), 2, 0.)),
                     std::back_inserter(hits));
          for (const auto &hit : hits)
            {
              const auto &face = face_list[hit.second];
              // One side rigid, the other a body's.
              if (is_rigid(e[0]) == is_rigid(face[0]))
                continue;
              if (std::find(face.begin(), face.end(), e[0]) != face.end() ||
                  std::find(face.begin(), face.end(), e[1]) != face.end())
                continue;
              std::array<Point<dim>, dim> v;
              for (unsigned int i = 0; i < dim; ++i)
                v[i] = x[face[i]];
              double s = 0.;
              if (CCD::point_facet<dim>(x[e[0]], x[e[1]], v, v, s, 0.))
                {
                  part  = vertex_list[is_rigid(e[0]) ? e[0] : face[0]].rigid;
                  where = x[e[0]] + s * (x[e[1]] - x[e[0]]);
                  return true;
                }
            }
        }
      return false;
    }



    template class CollisionSurface<2>;
    template class CollisionSurface<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
