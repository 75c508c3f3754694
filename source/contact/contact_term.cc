// Contact with rigid obstacles as a term of the assembler (issue 19): the
// barrier energy of Incremental Potential Contact on the boundary nodes,
// its feasible step, and the check of the initial state.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/ccd.h>
#include <invertible_elasticity/contact/contact_term.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// The node of the cell's shape function @p i (of component 0): its
      /// support point and the DoFs of every component there (@p dofs, the
      /// cell's DoF indices).
      template <int dim, typename CellIterator>
      std::pair<Point<dim>, std::array<types::global_dof_index, dim>>
      node_of(const Mapping<dim>                         &mapping,
              const FiniteElement<dim>                   &fe,
              const CellIterator                         &cell,
              const unsigned int                          i,
              const std::vector<types::global_dof_index> &dofs)
      {
        std::array<types::global_dof_index, dim> node_dofs;
        const unsigned int base = fe.system_to_component_index(i).second;
        for (unsigned int j = 0; j < fe.n_dofs_per_cell(); ++j)
          if (fe.system_to_component_index(j).second == base)
            node_dofs[fe.system_to_component_index(j).first] = dofs[j];
        return {mapping.transform_unit_to_real_cell(
                  cell, fe.get_unit_support_points()[i]),
                node_dofs};
      }

      /// Whether @p p lies in the cell with the (current) @p vertices, in
      /// deal.II's numbering: a simplex directly, a quadrilateral as two
      /// triangles and a hexahedron as the six tetrahedra about its
      /// diagonal from vertex 0 to 7 (exact for affine cells; a bilinear
      /// cell is told apart to the bulge of its faces).
      template <int dim>
      bool
      cell_contains(const std::vector<Point<dim>> &vertices,
                    const Point<dim>              &p)
      {
        std::vector<std::array<unsigned int, dim + 1>> simplices;
        if (vertices.size() == dim + 1)
          {
            std::array<unsigned int, dim + 1> all;
            for (unsigned int i = 0; i <= dim; ++i)
              all[i] = i;
            simplices.push_back(all);
          }
        else if constexpr (dim == 2)
          simplices = {{{0, 1, 3}}, {{0, 3, 2}}};
        else
          simplices = {{{0, 1, 3, 7}},
                       {{0, 1, 5, 7}},
                       {{0, 4, 5, 7}},
                       {{0, 2, 3, 7}},
                       {{0, 2, 6, 7}},
                       {{0, 4, 6, 7}}};
        for (const auto &s : simplices)
          {
            // p = v0 + A l: barycentric l, inside where all are >= 0.
            Tensor<2, dim> A;
            for (unsigned int j = 0; j < dim; ++j)
              for (unsigned int i = 0; i < dim; ++i)
                A[i][j] = vertices[s[j + 1]][i] - vertices[s[0]][i];
            const double volume = determinant(A);
            if (!(std::abs(volume) > 0.))
              continue;
            const Tensor<1, dim> l   = invert(A) * (p - vertices[s[0]]);
            double               sum = 0.;
            bool                 in  = true;
            for (unsigned int i = 0; i < dim; ++i)
              {
                in = in && l[i] >= 0.;
                sum += l[i];
              }
            if (in && sum <= 1.)
              return true;
          }
        return false;
      }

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
    ContactTerm<dim>::ContactTerm(const Solid::ElasticSolid<dim> &solid,
                                  const ContactParameters        &parameters)
      : solid(solid)
      , obstacles(parameters.make_obstacles<dim>())
      , kappa(parameters.barrier_stiffness > 0. ? parameters.barrier_stiffness :
                                                  solid.max_youngs_modulus)
      , d_hat(parameters.activation_distance > 0. ?
                parameters.activation_distance :
                1e-2 * solid.mean_cell_size)
      , adaptive(parameters.adaptive_stiffness)
      , gap_fraction(parameters.adaptive_gap_fraction)
      , initial_kappa(kappa)
      , start_kappa(kappa)
      , maximum_kappa(parameters.maximum_barrier_stiffness > 0. ?
                        parameters.maximum_barrier_stiffness :
                        1e4 * kappa)
      , fraction(parameters.step_fraction)
      , any_friction(parameters.friction())
      , eps_v(parameters.friction_velocity)
      , max_lag_iterations(parameters.friction_iterations)
      , lag_tolerance(parameters.friction_tolerance)
    {
      for (const auto &o : parameters.obstacles)
        mu.push_back(o.friction);
      const FiniteElement<dim>          &fe = *solid.fe;
      const std::set<types::boundary_id> ids(parameters.boundary_ids.begin(),
                                             parameters.boundary_ids.end());
      // Every id named must be one of the mesh's (as for Dirichlet): the
      // boundary ids of the locally owned cells, gathered from all ranks.
      {
        std::set<types::boundary_id> local;
        for (const auto &cell : solid.triangulation->active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                local.insert(cell->face(f)->boundary_id());
        std::set<types::boundary_id> present;
        for (const auto &part : Utilities::MPI::all_gather(
               solid.communicator,
               std::vector<types::boundary_id>(local.begin(), local.end())))
          present.insert(part.begin(), part.end());
        for (const auto id : parameters.boundary_ids)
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
      FEFaceValues<dim>                    face_values(*solid.mapping,
                                    fe,
                                    solid.face_quadrature,
                                    update_values | update_JxW_values);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      // The owned nodes, by the DoF of their component 0.
      std::map<types::global_dof_index, Node> found;
      std::vector<types::global_dof_index>    weight_rows;
      std::vector<double>                     weight_values;
      for (const auto &cell : solid.dof_handler.active_cell_iterators())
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
                      const auto [x, d] =
                        node_of(*solid.mapping, fe, cell, i, dofs);
                      X.push_back(x);
                      node_dofs.push_back(d);
                    }
                  std::vector<Point<dim>> vertices;
                  for (const unsigned int v : cell->face(f)->vertex_indices())
                    vertices.push_back(cell->face(f)->vertex(v));
                  for (const auto &piece : face_facets(X, vertices))
                    {
                      Facet facet;
                      for (unsigned int v = 0; v < dim; ++v)
                        {
                          facet.X[v]    = X[piece[v]];
                          facet.dofs[v] = node_dofs[piece[v]];
                        }
                      facets.push_back(facet);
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
                  if (!solid.locally_owned_dofs.is_element(dofs[i]) ||
                      found.count(dofs[i]) > 0)
                    continue;
                  Node node;
                  std::tie(node.X, node.dofs) =
                    node_of(*solid.mapping, fe, cell, i, dofs);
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
            nodes.push_back(node);
        }
      Point<dim> lower, upper;
      bounding_box(nullptr, lower, upper);
      if (n_points() > 0)
        {
          focus  = lower + 0.5 * (upper - lower);
          extent = std::max((upper - lower).norm(), 1e-300);
        }
      lags.resize(nodes.size() * obstacles.size());
    }



    template <int dim>
    void
    ContactTerm<dim>::begin_step(const VectorType &u,
                                 const VectorType &start,
                                 const double      t0,
                                 const double      t1)
    {
      check_motions(t0);
      check_motions(t1);
      eps = eps_v * (t1 - t0);
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        for (unsigned int i = 0; i < nodes.size(); ++i)
          {
            const Point<dim> x = position(nodes[i], u);
            lags[i * obstacles.size() + k] =
              lag_at(i, k, x, t0, position(nodes[i], start), t1, x, t0, t1);
          }
    }



    template <int dim>
    typename ContactTerm<dim>::Lag
    ContactTerm<dim>::lag_at(const unsigned int i,
                             const unsigned int k,
                             const Point<dim>  &x,
                             const double       t,
                             const Point<dim>  &x_normal,
                             const double       t_normal,
                             const Point<dim>  &x0,
                             const double       t0,
                             const double       t1) const
    {
      Lag lag;
      if (!(mu[k] > 0.))
        return lag;
      const DistanceValue<dim> g = obstacles[k].gap(x, t);
      if (!(g.value > 0.) || g.value >= d_hat)
        return lag;
      lag.lambda =
        -nodes[i].weight * kappa * barrier_derivative(g.value / d_hat);
      const DistanceValue<dim> there = obstacles[k].gap(x_normal, t_normal);
      lag.normal = there.value > 0. ? there.gradient : g.gradient;
      lag.start  = x0;
      // The obstacle's surface under x0 slides by its velocity times the
      // step (at the step's middle): not the chord of its material point,
      // which a turn of 2 pi maps onto itself.
      lag.obstacle_increment =
        (t1 - t0) * obstacles[k].velocity(x0, 0.5 * (t0 + t1));
      return lag;
    }



    template <int dim>
    double
    ContactTerm<dim>::update_lag(const VectorType &u0,
                                 const double      t0,
                                 const VectorType &u1,
                                 const double      t1)
    {
      check_motions(t0);
      check_motions(t1);
      double change = 0., largest = 0.;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        for (unsigned int i = 0; i < nodes.size(); ++i)
          {
            Lag             &lag = lags[i * obstacles.size() + k];
            const double     old = lag.lambda;
            const Point<dim> x1  = position(nodes[i], u1);
            lag = lag_at(i, k, x1, t1, x1, t1, position(nodes[i], u0), t0, t1);
            change  = std::max(change, std::abs(lag.lambda - old));
            largest = std::max(largest, std::max(lag.lambda, old));
          }
      change  = Utilities::MPI::max(change, solid.communicator);
      largest = Utilities::MPI::max(largest, solid.communicator);
      return largest > 0. ? change / largest : 0.;
    }



    template <int dim>
    Tensor<1, dim>
    ContactTerm<dim>::tangential_slip(const Lag &lag, const Point<dim> &x)
    {
      Tensor<1, dim> slip = x - lag.start - lag.obstacle_increment;
      slip -= (slip * lag.normal) * lag.normal;
      return slip;
    }



    template <int dim>
    void
    ContactTerm<dim>::friction(const Lag               &lag,
                               const double             coefficient,
                               const Point<dim>        &x,
                               double                  &energy,
                               Tensor<1, dim>          &force,
                               SymmetricTensor<2, dim> &tangent) const
    {
      // The tangential slip relative to the obstacle, u = P (x - x_0 -
      // d_obs), and IPC's mollifier f0 (C1 at y = eps):
      // f0 = -y^3/(3 eps^2) + y^2/eps + eps/3 below eps, y above;
      // f1(y)/y = 2/eps - y/eps^2 below, 1/y above.
      const Tensor<1, dim>    n     = lag.normal;
      const Tensor<1, dim>    slip  = tangential_slip(lag, x);
      const double            y     = slip.norm();
      const double            scale = coefficient * lag.lambda;
      SymmetricTensor<2, dim> P     = unit_symmetric_tensor<dim>();
      P -= symmetrize(outer_product(n, n));
      SymmetricTensor<2, dim> H;
      if (y < eps)
        {
          energy =
            scale * (-y * y * y / (3. * eps * eps) + y * y / eps + eps / 3.);
          const double f1_over_y = 2. / eps - y / (eps * eps);
          force                  = scale * f1_over_y * slip;
          H                      = scale * f1_over_y * P;
          if (y > 0.)
            H -=
              (scale / (eps * eps * y)) * symmetrize(outer_product(slip, slip));
        }
      else
        {
          energy = scale * y;
          force  = (scale / y) * slip;
          H      = (scale / y) * P -
              (scale / (y * y * y)) * symmetrize(outer_product(slip, slip));
        }
      tangent = SymmetricTensor<2, dim>();
      for (const auto &[value, v] : eigenvectors(H))
        if (value > 0.)
          tangent += value * symmetrize(outer_product(v, v));
    }



    template <int dim>
    double
    ContactTerm<dim>::obstacle_work(const VectorType &u0,
                                    const double      t0,
                                    const VectorType &u1,
                                    const double      t1) const
    {
      check_motions(t0);
      check_motions(t1);
      double work = 0.;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          if (!obstacles[k].moving())
            continue;
          // The barrier's power at (x, t): its force on the body times the
          // velocity of the obstacle's material point at x.
          const auto power =
            [&](const Point<dim> &x, const double t, const double stiffness) {
              const DistanceValue<dim> g = obstacles[k].gap(x, t);
              if (!(g.value > 0.) || g.value >= d_hat)
                return 0.;
              return -stiffness * barrier_derivative(g.value / d_hat) *
                     (g.gradient * obstacles[k].velocity(x, t));
            };
          for (const Node &node : nodes)
            {
              const Point<dim> x0 = position(node, u0), x1 = position(node, u1);
              // At the step's start the force of the kappa the state was
              // solved with: a kappa doubled at the start (Adaptive barrier
              // stiffness, its energy jump booked apart) pushes the body
              // off within the step, so that its force at the start is no
              // trapezoid's end (the balance was off by 3 % of the work).
              work += node.weight * 0.5 * (t1 - t0) *
                      (power(x0, t0, start_kappa) + power(x1, t1, kappa));
            }
        }
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    double
    ContactTerm<dim>::friction_work(const VectorType &u) const
    {
      double work = 0.;
      if (any_friction)
        for (unsigned int i = 0; i < nodes.size(); ++i)
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const Lag &lag = lags[i * obstacles.size() + k];
              if (!(lag.lambda > 0.))
                continue;
              work += mu[k] * lag.lambda *
                      tangential_slip(lag, position(nodes[i], u)).norm();
            }
      step_friction = Utilities::MPI::sum(work, solid.communicator);
      return step_friction;
    }



    template <int dim>
    std::vector<SurfaceMesh<dim>>
    ContactTerm<dim>::surfaces(const double t) const
    {
      std::vector<SurfaceMesh<dim>> result;
      for (const Obstacle<dim> &obstacle : obstacles)
        result.push_back(obstacle.surface(t, focus, extent));
      return result;
    }



    template <int dim>
    void
    ContactTerm<dim>::check_scales() const
    {
      if (kappa > 1e12 * solid.max_youngs_modulus)
        throw InputError("Contact/Barrier stiffness: more than 1e12 times "
                         "the largest Young's modulus makes the tangent "
                         "singular to double precision.");
      if (adaptive)
        {
          std::ostringstream text;
          text << std::scientific << std::setprecision(3);
          if (maximum_kappa < kappa)
            text << "Contact/Maximum barrier stiffness: " << maximum_kappa
                 << " Pa is below the barrier stiffness, " << kappa << " Pa.";
          else if (maximum_kappa > 1e12 * solid.max_youngs_modulus)
            text << "Contact/Maximum barrier stiffness: " << maximum_kappa
                 << " Pa (0 stands for 1e4 times the barrier stiffness) is "
                    "more than 1e12 times the largest Young's modulus, which "
                    "makes the tangent singular to double precision.";
          if (!text.str().empty())
            throw InputError(text.str());
        }
      // The largest kappa the run may reach.
      const double top  = adaptive ? maximum_kappa : kappa;
      const double area = std::pow(extent, dim - 1.);
      if (!(top * d_hat * area * 1e3 < 1e300))
        {
          std::ostringstream text;
          text << std::scientific << std::setprecision(3)
               << "Contact/Activation distance: kappa d_hat times the "
                  "boundary's area (about "
               << top * d_hat * area
               << " J) is out of the range of a double; choose a d_hat of "
                  "the size of the cells, or a smaller Barrier stiffness.";
          throw InputError(text.str());
        }
      // A gap is computed in the obstacle's frame: its round-off is that
      // of the frame's coordinates and the shape's sizes, and must stay
      // well below d_hat for the barrier to see anything but noise.
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        check_placement(k, obstacles[k].placement(0.), 0.);
    }



    template <int dim>
    void
    ContactTerm<dim>::check_placement(const unsigned int    k,
                                      const Placement<dim> &p,
                                      const double          t) const
    {
      // |c|_1 bounds |c| and does not overflow where |c|^2 would.
      double scale = obstacles[k].distance().size();
      for (unsigned int i = 0; i < dim; ++i)
        scale += std::abs(p.centre[i]);
      if (1e3 * std::numeric_limits<double>::epsilon() * scale < d_hat)
        return;
      std::ostringstream text;
      text << std::scientific << std::setprecision(3) << "Contact/Obstacle "
           << k + 1 << (t == 0. ? "" : "/Centre")
           << ": its sizes and centre (up to " << scale << " m";
      if (t != 0.)
        text << " at t = " << t;
      text << ") are too large for gaps of the Activation distance " << d_hat
           << " m to be resolved in double precision (the gap's round-off "
              "must stay below 1e-3 d_hat).";
      throw InputError(text.str());
    }



    template <int dim>
    std::string
    ContactTerm<dim>::name() const
    {
      return "contact";
    }



    template <int dim>
    unsigned int
    ContactTerm<dim>::n_points() const
    {
      return Utilities::MPI::sum(static_cast<unsigned int>(nodes.size()),
                                 solid.communicator);
    }



    template <int dim>
    void
    ContactTerm<dim>::bounding_box(const VectorType *u,
                                   Point<dim>       &lower,
                                   Point<dim>       &upper) const
    {
      for (unsigned int c = 0; c < dim; ++c)
        {
          lower[c] = std::numeric_limits<double>::max();
          upper[c] = -std::numeric_limits<double>::max();
        }
      for (const Node &node : nodes)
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
    Point<dim>
    ContactTerm<dim>::position(const Node &node, const VectorType &u) const
    {
      Point<dim> x = node.X;
      for (unsigned int c = 0; c < dim; ++c)
        x[c] += u[node.dofs[c]];
      return x;
    }



    template <int dim>
    void
    ContactTerm<dim>::check_motions(const double t) const
    {
      for (const Obstacle<dim> &obstacle : obstacles)
        (void)obstacle.placement(t);
    }



    template <int dim>
    bool
    ContactTerm<dim>::add_global(const Assembly::AssemblyRequest &request,
                                 const Assembly::AssemblyState   &state,
                                 double                          &local_energy,
                                 Assembly::AssemblyOutput        &output) const
    {
      check_motions(state.time);
      const VectorType                    &u       = *state.displacement;
      bool                                 defined = true;
      std::vector<types::global_dof_index> rows;
      std::vector<double>                  values;
      for (const Node &node : nodes)
        {
          const Point<dim> x = position(node, u);
          for (const Obstacle<dim> &obstacle : obstacles)
            {
              const double g = obstacle.gap_value(x, state.time);
              if (!(g > 0.))
                {
                  defined = false;
                  continue;
                }
              if (g >= d_hat)
                continue;
              const double s = g / d_hat;
              if (request.energy)
                local_energy += node.weight * kappa * d_hat * barrier(s);
              if (!request.residual && !request.tangent)
                continue;
              const DistanceValue<dim> gap = obstacle.gap(x, state.time);
              const double             b1  = barrier_derivative(s);
              if (request.residual)
                for (unsigned int c = 0; c < dim; ++c)
                  if (!request.apply_constraints ||
                      !solid.zero_constraints.is_constrained(node.dofs[c]))
                    {
                      rows.push_back(node.dofs[c]);
                      values.push_back(node.weight * kappa * b1 *
                                       gap.gradient[c]);
                    }
              if (request.tangent)
                {
                  SymmetricTensor<2, dim> H =
                    (node.weight * kappa * barrier_second_derivative(s) /
                     d_hat) *
                      symmetrize(outer_product(gap.gradient, gap.gradient)) +
                    (node.weight * kappa * b1) * gap.hessian;
                  // The positive semidefinite part (IPC projects each
                  // pair's Hessian the same way).
                  const auto              eigen = eigenvectors(H);
                  SymmetricTensor<2, dim> projected;
                  for (const auto &[lambda, v] : eigen)
                    if (lambda > 0.)
                      projected += lambda * symmetrize(outer_product(v, v));
                  for (unsigned int a = 0; a < dim; ++a)
                    for (unsigned int b = 0; b < dim; ++b)
                      if (!solid.zero_constraints.is_constrained(
                            node.dofs[a]) &&
                          !solid.zero_constraints.is_constrained(node.dofs[b]))
                        output.tangent->add(node.dofs[a],
                                            node.dofs[b],
                                            projected[a][b]);
                }
            }
        }
      // Lagged friction (begin_step()).
      if (any_friction)
        for (unsigned int i = 0; i < nodes.size(); ++i)
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const Lag &lag = lags[i * obstacles.size() + k];
              if (!(lag.lambda > 0.))
                continue;
              const Node             &node   = nodes[i];
              double                  energy = 0.;
              Tensor<1, dim>          force;
              SymmetricTensor<2, dim> block;
              friction(lag, mu[k], position(node, u), energy, force, block);
              if (request.energy)
                local_energy += energy;
              if (request.residual)
                for (unsigned int c = 0; c < dim; ++c)
                  if (!request.apply_constraints ||
                      !solid.zero_constraints.is_constrained(node.dofs[c]))
                    {
                      rows.push_back(node.dofs[c]);
                      values.push_back(force[c]);
                    }
              if (request.tangent)
                for (unsigned int a = 0; a < dim; ++a)
                  for (unsigned int b = 0; b < dim; ++b)
                    if (!solid.zero_constraints.is_constrained(node.dofs[a]) &&
                        !solid.zero_constraints.is_constrained(node.dofs[b]))
                      output.tangent->add(node.dofs[a],
                                          node.dofs[b],
                                          block[a][b]);
            }
      // Collective on every rank, also where nothing was added.
      if (request.residual)
        {
          output.residual->add(rows, values);
          output.residual->compress(VectorOperation::add);
        }
      if (request.tangent)
        output.tangent->compress(VectorOperation::add);
      return defined;
    }



    template <int dim>
    double
    ContactTerm<dim>::feasible_step(const VectorType &u,
                                    const VectorType &d,
                                    const double      t) const
    {
      check_motions(t);
      double alpha = 1.;
      for (const Node &node : nodes)
        {
          Tensor<1, dim> step;
          for (unsigned int c = 0; c < dim; ++c)
            step[c] = d[node.dofs[c]];
          if (step.norm() == 0.)
            continue;
          const Point<dim> x = position(node, u);
          for (const Obstacle<dim> &obstacle : obstacles)
            {
              if (!(obstacle.gap_value(x, t) > 0.))
                {
                  alpha = 0.;
                  continue;
                }
              alpha =
                std::min(alpha, obstacle.feasible_step(x, step, t, fraction));
            }
        }
      return Utilities::MPI::min(alpha, solid.communicator);
    }



    template <int dim>
    std::vector<ObstacleSweep<dim>>
    ContactTerm<dim>::obstacle_sweeps(const VectorType &u0,
                                      const double      t0,
                                      const double      t1) const
    {
      // The box of the contact points (all ranks), for the radius about
      // each obstacle's frame that its sweep's refinement weighs turns by.
      Point<dim> lower, upper;
      bounding_box(&u0, lower, upper);
      std::vector<ObstacleSweep<dim>> result;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          const Point<dim> c      = obstacles[k].placement(t0).centre;
          double           radius = 0.;
          for (unsigned int c_ = 0; c_ < dim; ++c_)
            radius +=
              Utilities::fixed_power<2>(std::max(std::abs(lower[c_] - c[c_]),
                                                 std::abs(upper[c_] - c[c_])));
          result.push_back(
            obstacles[k].sweep(t0, t1, std::sqrt(radius), 1e-3 * d_hat));
          // Every placement of the step resolves gaps of d_hat (an
          // obstacle that runs away is named, not followed).
          for (unsigned int j = 0; j < result[k].times.size(); ++j)
            check_placement(k, result[k].placements[j], result[k].times[j]);
        }
      return result;
    }



    template <int dim>
    std::string
    ContactTerm<dim>::core_crossing(const VectorType &u0,
                                    const double      t0,
                                    const VectorType &u1,
                                    const double      t1) const
    {
      check_motions(t0);
      check_motions(t1);
      const std::vector<ObstacleSweep<dim>> sweeps =
        obstacle_sweeps(u0, t0, t1);
      VectorType ghosted0, ghosted1;
      solid.reinit_ghosted(ghosted0);
      solid.reinit_ghosted(ghosted1);
      ghosted0 = u0;
      ghosted1 = u1;
      // Each obstacle's core points at its sweep's sample times, and the
      // box of their paths.
      struct Core
      {
        unsigned int            obstacle;
        std::vector<Point<dim>> path;
        BoundingBox<dim>        box;
      };
      const auto overlap = [](const BoundingBox<dim> &a,
                              const BoundingBox<dim> &b) {
        for (unsigned int c = 0; c < dim; ++c)
          if (a.get_boundary_points().first[c] >
                b.get_boundary_points().second[c] ||
              b.get_boundary_points().first[c] >
                a.get_boundary_points().second[c])
            return false;
        return true;
      };
      std::vector<Core> cores;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          const std::vector<Point<dim>> local =
            obstacles[k].frame_core_points();
          for (const Point<dim> &y : local)
            {
              Core core;
              core.obstacle = k;
              for (const Placement<dim> &p : sweeps[k].placements)
                core.path.push_back(p.centre + p.rotation * y);
              core.box = BoundingBox<dim>(core.path);
              cores.push_back(core);
            }
        }
      // The first meeting on this rank: (time, obstacle, point).
      std::vector<double> first(2 + dim, std::numeric_limits<double>::max());
      if (!cores.empty())
        for (const Facet &facet : facets)
          {
            std::array<Point<dim>, dim> x0, x1;
            std::vector<Point<dim>>     corners;
            for (unsigned int v = 0; v < dim; ++v)
              {
                x0[v] = x1[v] = facet.X[v];
                for (unsigned int c = 0; c < dim; ++c)
                  {
                    x0[v][c] += ghosted0[facet.dofs[v][c]];
                    x1[v][c] += ghosted1[facet.dofs[v][c]];
                  }
                corners.push_back(x0[v]);
                corners.push_back(x1[v]);
              }
            // The facet's vertices move on straight lines: its sweep lies
            // in the box of their ends.
            const BoundingBox<dim> box(corners);
            for (const Core &core : cores)
              {
                if (!overlap(box, core.box))
                  continue;
                const ObstacleSweep<dim> &sweep = sweeps[core.obstacle];
                for (unsigned int j = 0; j + 1 < sweep.times.size(); ++j)
                  {
                    const double ta = sweep.times[j], tb = sweep.times[j + 1];
                    if (ta >= first[0])
                      break;
                    const BoundingBox<dim> chord(
                      std::vector<Point<dim>>{core.path[j], core.path[j + 1]});
                    if (!overlap(box, chord))
                      continue;
                    const double                fa = (ta - t0) / (t1 - t0);
                    const double                fb = (tb - t0) / (t1 - t0);
                    std::array<Point<dim>, dim> va, vb;
                    for (unsigned int v = 0; v < dim; ++v)
                      {
                        va[v] = x0[v] + fa * (x1[v] - x0[v]);
                        vb[v] = x0[v] + fb * (x1[v] - x0[v]);
                      }
                    double s = 0.;
                    if (CCD::point_facet<dim>(
                          core.path[j], core.path[j + 1], va, vb, s))
                      {
                        const double t = ta + s * (tb - ta);
                        if (t < first[0])
                          {
                            first[0] = t;
                            first[1] = core.obstacle;
                            const Point<dim> p =
                              core.path[j] +
                              s * (core.path[j + 1] - core.path[j]);
                            for (unsigned int c = 0; c < dim; ++c)
                              first[2 + c] = p[c];
                          }
                        break;
                      }
                  }
              }
          }
      const auto all = Utilities::MPI::all_gather(solid.communicator, first);
      const auto earliest = std::min_element(all.begin(),
                                             all.end(),
                                             [](const auto &a, const auto &b) {
                                               return a[0] < b[0];
                                             });
      if (earliest == all.end() ||
          (*earliest)[0] == std::numeric_limits<double>::max())
        return "";
      std::ostringstream text;
      text << "Contact/Obstacle "
           << static_cast<unsigned int>((*earliest)[1]) + 1
           << " passes between the contact points: its core point (";
      for (unsigned int c = 0; c < dim; ++c)
        text << (c > 0 ? ", " : "") << (*earliest)[2 + c];
      text << ") meets the contact surface at t = " << (*earliest)[0]
           << " (the barrier keeps the nodes clear, not the faces between "
              "them; cells on Contact/Boundary ids smaller than the "
              "obstacle, or smaller steps, may keep it out)";
      return text.str();
    }



    template <int dim>
    typename ContactTerm<dim>::Carry
    ContactTerm<dim>::carry(const VectorType &u0,
                            const VectorType &boundary,
                            const double      t0,
                            const double      t1,
                            VectorType       &increment) const
    {
      check_motions(t0);
      check_motions(t1);
      increment = 0.;
      const std::vector<ObstacleSweep<dim>> sweeps =
        obstacle_sweeps(u0, t0, t1);
      unsigned int moved = 0;
      std::string  why;
      for (const Node &node : nodes)
        {
          const Point<dim>      x0 = position(node, u0);
          std::array<bool, dim> free;
          Tensor<1, dim>        own;
          for (unsigned int c = 0; c < dim; ++c)
            {
              free[c] = !solid.zero_constraints.is_constrained(node.dofs[c]);
              own[c] = free[c] ? 0. : boundary[node.dofs[c]] - u0[node.dofs[c]];
            }
          Point<dim>  x;
          std::string failure;
          if (!sweep_point(x0, own, free, sweeps, t0, t1, x, failure))
            {
              if (why.empty())
                why = failure;
              continue;
            }
          bool any = false;
          for (unsigned int c = 0; c < dim; ++c)
            if (free[c] && x[c] != x0[c])
              {
                increment[node.dofs[c]] = x[c] - x0[c];
                any                     = true;
              }
          moved += any ? 1 : 0;
        }
      increment.compress(VectorOperation::insert);
      Carry result;
      result.moved = Utilities::MPI::sum(moved, solid.communicator);
      for (const std::string &w :
           Utilities::MPI::all_gather(solid.communicator, why))
        if (!w.empty())
          {
            result.infeasible = w;
            break;
          }
      return result;
    }



    template <int dim>
    bool
    ContactTerm<dim>::sweep_point(const Point<dim>                      &x0,
                                  const Tensor<1, dim>                  &own,
                                  const std::array<bool, dim>           &free,
                                  const std::vector<ObstacleSweep<dim>> &sweeps,
                                  const double                           t0,
                                  const double                           t1,
                                  Point<dim>                            &x,
                                  std::string &why) const
    {
      const unsigned int n          = obstacles.size();
      const double       span       = t1 - t0;
      const double       own_length = own.norm();
      x                             = x0 + own;
      const auto describe           = [&](const Point<dim> &p, const double t) {
        std::ostringstream text;
        text << std::setprecision(6) << "(";
        for (unsigned int c = 0; c < dim; ++c)
          text << (c > 0 ? ", " : "") << p[c];
        text << ") at t = " << t;
        return text.str();
      };
      // The level each obstacle keeps the point at, whether the point
      // follows it both ways, and whether any can reach it in the step.
      std::vector<double> level(n);
      std::vector<bool>   follow(n);
      bool                near = false;
      for (unsigned int k = 0; k < n; ++k)
        {
          const double g0 = obstacles[k].gap_value(x0, t0);
          if (!(g0 > 0.))
            {
              why = "contact: the boundary point " + describe(x0, t0) +
                    " is on or past Contact/Obstacle " + std::to_string(k + 1) +
                    " at the step's start";
              return false;
            }
          level[k]  = std::min(g0, d_hat);
          follow[k] = (g0 < d_hat && sweeps[k].moves());
          const double reach =
            sweeps[k].motion_bound(x0, t0, t1) + own_length + d_hat;
          near =
            near || (g0 <= reach && (sweeps[k].moves() || own_length > 0.));
        }
      if (!near)
        return true;
      bool pushable = false;
      for (unsigned int c = 0; c < dim; ++c)
        pushable = pushable || free[c];
      const double own_speed = own_length / span;
      // Moves the point's free components by s m; false where they cannot
      // move along m (a normal in the constrained directions).
      const auto along = [&](const Tensor<1, dim> &gradient,
                             const double          change,
                             Point<dim>           &p) {
        Tensor<1, dim> m;
        for (unsigned int c = 0; c < dim; ++c)
          m[c] = free[c] ? gradient[c] : 0.;
        const double mm = m * m;
        if (!(mm > 1e-12))
          return false;
        p += (change / mm) * m;
        return true;
      };
      double       t        = t0;
      unsigned int substeps = 0;
      x                     = x0;
      while (t < t1)
        {
          if (++substeps > 100000)
            {
              why = "contact: the obstacles move too fast for 100000 "
                    "sub-steps of the sweep at the boundary point " +
                    describe(x, t);
              return false;
            }
          // The sub-step: within it the point moves (by its own motion and
          // the pushes of the obstacles, which are at most their surfaces'
          // motion) and every obstacle's surface near it moves by less in
          // all than the smallest budget of the obstacles: the point's gap
          // above its level plus half of the level and the obstacle's
          // thickness (a point it then pushes in is less than half its
          // thickness deep, nearest to the side it came from; a point
          // pushed by one obstacle cannot jump over another). A point that
          // cannot be pushed may close half its gap per sub-step
          // (conservative advancement). The budget is split evenly among
          // the moving obstacles.
          double       budget = std::numeric_limits<double>::infinity();
          unsigned int moving = 0;
          for (unsigned int k = 0; k < n; ++k)
            {
              // A point that neither moves nor is pushed keeps its gap to
              // an obstacle that does not move either.
              if (!pushable && own_length == 0. && !sweeps[k].moves())
                continue;
              const double g = obstacles[k].gap_value(x, t);
              if (!pushable && g < 1e-6 * d_hat)
                {
                  why = "contact: the boundary point " + describe(x, t) +
                        ", held by a Dirichlet boundary, meets "
                        "Contact/Obstacle " +
                        std::to_string(k + 1);
                  return false;
                }
              budget =
                std::min(budget,
                         pushable ?
                           std::max(g - level[k], 0.) +
                             0.5 * (level[k] + obstacles[k].thickness()) :
                           0.5 * g);
              moving += sweeps[k].moves() ? 1 : 0;
            }
          double next = t1;
          for (unsigned int k = 0; k < n; ++k)
            if (sweeps[k].moves() || (own_length > 0. && k == 0))
              next = std::min(next,
                              sweeps[k].advance(x,
                                                t,
                                                budget / std::max(moving, 1u),
                                                own_speed));
          if (!(next > t))
            next = std::min(t1, t + 1e-9 * span);
          for (unsigned int c = 0; c < dim; ++c)
            if (!free[c])
              x[c] = x0[c] + own[c] * ((next - t0) / span);
          // Followed obstacles (within d_hat at t0) pull the point back to
          // its level where they recede, unless that takes it below the
          // level of another; then every obstacle pushes it out to its
          // level, in rounds (two obstacles may push it back and forth).
          for (unsigned int k = 0; k < n; ++k)
            {
              if (!follow[k])
                continue;
              const DistanceValue<dim> g = obstacles[k].gap(x, next);
              if (!(g.value > level[k]))
                continue;
              Point<dim> pulled = x;
              if (!along(g.gradient, level[k] - g.value, pulled))
                continue;
              bool clear = true;
              for (unsigned int j = 0; j < n && clear; ++j)
                clear = (j == k ||
                         obstacles[j].gap_value(pulled, next) >=
                           std::min(level[j], obstacles[j].gap_value(x, next)));
              if (clear)
                x = pulled;
            }
          for (unsigned int round = 0; round < 8; ++round)
            {
              bool changed = false;
              for (unsigned int k = 0; k < n; ++k)
                {
                  const DistanceValue<dim> g = obstacles[k].gap(x, next);
                  if (g.value >= level[k] * (1. - 1e-12))
                    continue;
                  changed = along(g.gradient, level[k] - g.value, x) || changed;
                }
              if (!changed)
                break;
            }
          for (unsigned int k = 0; k < n; ++k)
            if (!(obstacles[k].gap_value(x, next) > 0.))
              {
                why = "contact: the boundary point " + describe(x, next) +
                      " cannot be kept clear of Contact/Obstacle " +
                      std::to_string(k + 1) +
                      (pushable ? " (squeezed between obstacles, or held by "
                                  "a Dirichlet boundary in its way)" :
                                  " (held by a Dirichlet boundary)");
                return false;
              }
          t = next;
        }
      return true;
    }



    template <int dim>
    double
    ContactTerm<dim>::residual_noise(const VectorType &u, const double t) const
    {
      check_motions(t);
      double sum = 0.;
      for (const Node &node : nodes)
        {
          const Point<dim> x = position(node, u);
          for (const Obstacle<dim> &obstacle : obstacles)
            {
              const double g = obstacle.gap_value(x, t);
              if (!(g > 0.) || g >= d_hat)
                continue;
              const double stiffness = node.weight * kappa *
                                       barrier_second_derivative(g / d_hat) /
                                       d_hat;
              const double round_off =
                4. * std::numeric_limits<double>::epsilon() *
                (x - obstacle.placement(t).centre).norm();
              sum += Utilities::fixed_power<2>(stiffness * round_off);
            }
        }
      return std::sqrt(Utilities::MPI::sum(sum, solid.communicator));
    }



    template <int dim>
    void
    ContactTerm<dim>::check_feasible(const VectorType &u, const double t) const
    {
      check_motions(t);
      // Every node of the mesh (not only the contact points: an obstacle
      // may enclose interior nodes), and a point of each obstacle's solid
      // against the body's cells (an obstacle that encloses no node).
      // The deepest node, on every rank: (gap, obstacle, coordinates).
      std::vector<double> worst(2 + dim, std::numeric_limits<double>::max());
      VectorType          ghosted;
      solid.reinit_ghosted(ghosted);
      ghosted                                 = u;
      const FiniteElement<dim>            &fe = *solid.fe;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<std::vector<Point<dim>>> inside(obstacles.size());
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        inside[k] = obstacles[k].core_points(t);
      // (obstacle + 1, coordinates) of an obstacle's point found in a cell.
      std::vector<double> enclosed(1 + dim, 0.);
      for (const auto &cell : solid.dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          cell->get_dof_indices(dofs);
          std::vector<Point<dim>> vertices(cell->n_vertices());
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (fe.system_to_component_index(i).first != 0)
                continue;
              auto [x, node_dofs] = node_of(*solid.mapping, fe, cell, i, dofs);
              for (unsigned int c = 0; c < dim; ++c)
                x[c] += ghosted[node_dofs[c]];
              const unsigned int base = fe.system_to_component_index(i).second;
              if (base < cell->n_vertices())
                vertices[base] = x;
              for (unsigned int k = 0; k < obstacles.size(); ++k)
                {
                  const double g = obstacles[k].gap_value(x, t);
                  if (g < worst[0])
                    {
                      worst[0] = g;
                      worst[1] = k;
                      for (unsigned int c = 0; c < dim; ++c)
                        worst[2 + c] = x[c];
                    }
                }
            }
          for (unsigned int k = 0; k < obstacles.size() && enclosed[0] == 0.;
               ++k)
            for (const Point<dim> &p : inside[k])
              if (enclosed[0] == 0. && cell_contains(vertices, p))
                {
                  enclosed[0] = k + 1;
                  for (unsigned int c = 0; c < dim; ++c)
                    enclosed[1 + c] = p[c];
                }
        }
      const auto all = Utilities::MPI::all_gather(solid.communicator, worst);
      const auto deepest = std::min_element(all.begin(),
                                            all.end(),
                                            [](const auto &a, const auto &b) {
                                              return a[0] < b[0];
                                            });
      if (deepest != all.end() && (*deepest)[0] <= 0.)
        {
          std::ostringstream text;
          text << "Contact/Obstacle "
               << static_cast<unsigned int>((*deepest)[1]) + 1
               << ": the node (";
          for (unsigned int c = 0; c < dim; ++c)
            text << (c > 0 ? ", " : "") << (*deepest)[2 + c];
          text << ") is " << ((*deepest)[0] == 0. ? "on" : "inside")
               << " the obstacle at t = " << t << " (gap " << (*deepest)[0]
               << " m): the body must start clear of every obstacle.";
          throw InputError(text.str());
        }
      for (const auto &found :
           Utilities::MPI::all_gather(solid.communicator, enclosed))
        if (found[0] > 0.)
          {
            std::ostringstream text;
            text << "Contact/Obstacle " << static_cast<unsigned int>(found[0])
                 << ": lies inside the body at t = " << t << " (its point (";
            for (unsigned int c = 0; c < dim; ++c)
              text << (c > 0 ? ", " : "") << found[1 + c];
            text << ") is inside a cell, between the nodes): the body must "
                    "start clear of every obstacle.";
            throw InputError(text.str());
          }
    }



    template <int dim>
    typename ContactTerm<dim>::Summary
    ContactTerm<dim>::summary(const VectorType &u, const double t) const
    {
      check_motions(t);
      Summary result;
      result.force.resize(obstacles.size());
      unsigned int active = 0;
      for (const Node &node : nodes)
        {
          const Point<dim> x = position(node, u);
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const double g = obstacles[k].gap_value(x, t);
              result.min_gap = std::min(result.min_gap, g);
              if (!(g > 0.) || g >= d_hat)
                continue;
              ++active;
              const double s = g / d_hat;
              result.energy += node.weight * kappa * d_hat * barrier(s);
              result.force[k] -= node.weight * kappa * barrier_derivative(s) *
                                 obstacles[k].gap(x, t).gradient;
            }
        }
      const MPI_Comm comm        = solid.communicator;
      result.energy              = Utilities::MPI::sum(result.energy, comm);
      result.min_gap             = Utilities::MPI::min(result.min_gap, comm);
      result.active              = Utilities::MPI::sum(active, comm);
      result.kappa               = kappa;
      result.clipped             = clipped_searches;
      result.friction_work       = step_friction;
      result.friction_iterations = lag_updates;
      for (auto &f : result.force)
        for (unsigned int c = 0; c < dim; ++c)
          f[c] = Utilities::MPI::sum(f[c], comm);
      return result;
    }



    template <int dim>
    double
    ContactTerm<dim>::adapt_stiffness(const VectorType &u, const double t)
    {
      start_kappa = kappa;
      if (!adaptive)
        return 0.;
      const Summary now   = summary(u, t);
      double        added = 0.;
      if (now.min_gap < gap_fraction * d_hat && now.min_gap < last_min_gap &&
          kappa < maximum_kappa)
        {
          const double doubled = std::min(2 * kappa, maximum_kappa);
          // The barrier energy is linear in kappa.
          added = (doubled / kappa - 1.) * now.energy;
          kappa = doubled;
        }
      last_min_gap = now.min_gap;
      return added;
    }



    template <int dim>
    void
    ContactTerm<dim>::restore_stiffness(const double stiffness,
                                        const double min_gap)
    {
      // kappa = initial 2^n, or the maximum, with the option.
      bool reachable = (stiffness == initial_kappa);
      if (adaptive)
        {
          reachable = reachable || (stiffness == maximum_kappa);
          for (double k = initial_kappa; !reachable && k < maximum_kappa;
               k        = std::min(2 * k, maximum_kappa))
            reachable = (stiffness == k);
        }
      if (!reachable || !(min_gap == -1. || min_gap >= 0.))
        {
          std::ostringstream text;
          text << std::setprecision(17)
               << "the checkpoint's barrier stiffness (" << stiffness
               << " Pa) or smallest gap (" << min_gap
               << " m) is not one this Contact section can reach (barrier "
                  "stiffness "
               << initial_kappa << " Pa"
               << (adaptive ? ", doubled up to the maximum" : "") << ")";
          throw InputError(text.str());
        }
      kappa       = stiffness;
      start_kappa = stiffness;
      last_min_gap =
        (min_gap == -1. ? std::numeric_limits<double>::infinity() : min_gap);
    }



    template <int dim>
    void
    ContactTerm<dim>::output_fields(const VectorType &u,
                                    const double      t,
                                    VectorType       &scalars,
                                    VectorType       &friction_field) const
    {
      check_motions(t);
      solid.reinit_vector(scalars);
      solid.reinit_vector(friction_field);
      // The gap at every owned node (component 0's DoF), from the
      // locally owned cells, which hold every owned DoF.
      const FiniteElement<dim>            &fe = *solid.fe;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<bool> done(solid.locally_owned_dofs.n_elements(), false);
      for (const auto &cell : solid.dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (fe.system_to_component_index(i).first != 0 ||
                  !solid.locally_owned_dofs.is_element(dofs[i]))
                continue;
              const auto local =
                solid.locally_owned_dofs.index_within_set(dofs[i]);
              if (done[local])
                continue;
              done[local]         = true;
              auto [x, node_dofs] = node_of(*solid.mapping, fe, cell, i, dofs);
              for (unsigned int c = 0; c < dim; ++c)
                x[c] += u[node_dofs[c]];
              double gap = std::numeric_limits<double>::max();
              for (const Obstacle<dim> &obstacle : obstacles)
                gap = std::min(gap, obstacle.gap_value(x, t));
              scalars[dofs[i]] = gap;
            }
        }
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const Node      &node     = nodes[i];
          const Point<dim> x        = position(node, u);
          double           pressure = 0.;
          Tensor<1, dim>   traction;
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const double g = obstacles[k].gap_value(x, t);
              if (g > 0. && g < d_hat)
                pressure -= kappa * barrier_derivative(g / d_hat);
              const Lag &lag = lags[i * obstacles.size() + k];
              if (!any_friction || !(lag.lambda > 0.))
                continue;
              double                  energy = 0.;
              Tensor<1, dim>          force;
              SymmetricTensor<2, dim> block;
              friction(lag, mu[k], x, energy, force, block);
              // `force` is the friction potential's gradient.
              traction -= force / node.weight;
            }
          scalars[node.dofs[1]] = pressure;
          for (unsigned int c = 0; c < dim; ++c)
            friction_field[node.dofs[c]] = traction[c];
        }
      scalars.compress(VectorOperation::insert);
      friction_field.compress(VectorOperation::insert);
    }



    template class ContactTerm<2>;
    template class ContactTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
