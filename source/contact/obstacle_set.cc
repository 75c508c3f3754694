// The rigid obstacles and what they do to the contact surface apart from
// the barrier: the feasible step, the sweep over a step, the core
// crossing, the check of the initial state.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/ccd.h>
#include <invertible_elasticity/contact/obstacle_set.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parallel.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// The vertices of @p cell at the displacement @p ghosted (its
      /// nodes of component 0 at the cell's vertices; @p dofs a buffer of
      /// the cell's DoF count).
      template <int dim>
      std::vector<Point<dim>>
      current_vertices(
        const Solid::ElasticSolid<dim>                       &solid,
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        const VectorType                                     &ghosted,
        std::vector<types::global_dof_index>                 &dofs)
      {
        const FiniteElement<dim> &fe = *solid.discretization().fe;
        cell->get_dof_indices(dofs);
        std::vector<Point<dim>> vertices(cell->n_vertices());
        for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
          {
            if (fe.system_to_component_index(i).first != 0)
              continue;
            const unsigned int base = fe.system_to_component_index(i).second;
            if (base >= cell->n_vertices())
              continue;
            auto [x, node_dofs] =
              ContactSurface<dim>::node_of(solid, cell, i, dofs);
            for (unsigned int c = 0; c < dim; ++c)
              x[c] += ghosted[node_dofs[c]];
            vertices[base] = x;
          }
        return vertices;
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

    } // namespace



    template <int dim>
    ObstacleSet<dim>::ObstacleSet(const ContactSurface<dim> &surface,
                                  const ContactParameters   &parameters,
                                  const double               d_hat)
      : surface(surface)
      , solid(surface.solid)
      , obstacles(parameters.make_obstacles<dim>())
      , d_hat(d_hat)
      , fraction(parameters.step_fraction)
    {}



    template <int dim>
    void
    ObstacleSet<dim>::check_scales() const
    {
      // A gap is computed in the obstacle's frame: its round-off is that
      // of the frame's coordinates and the shape's sizes, and must stay
      // well below d_hat for the barrier to see anything but noise.
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        check_placement(k, obstacles[k].placement(0.), 0.);
    }



    template <int dim>
    void
    ObstacleSet<dim>::check_placement(const unsigned int    k,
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
    void
    ObstacleSet<dim>::check_motions(const double t) const
    {
      for (const Obstacle<dim> &obstacle : obstacles)
        (void)obstacle.placement(t);
    }



    template <int dim>
    double
    ObstacleSet<dim>::feasible_step(const VectorType &u,
                                    const VectorType &d,
                                    const double      t) const
    {
      const auto  placed = place(obstacles, t);
      const auto &nodes  = surface.nodes();
      // On the threads of Finite element/Threads: each range of contact
      // points finds its own smallest step, and the smallest of those is
      // the same whatever the split (a minimum is exact).
      double     alpha = 1.;
      std::mutex alpha_mutex;
      parallel::apply_to_subranges(
        std::size_t(0),
        nodes.size(),
        [&](const std::size_t begin, const std::size_t end) {
          double range_alpha = 1.;
          for (std::size_t k = begin; k < end; ++k)
            {
              const auto    &node = nodes[k];
              Tensor<1, dim> step;
              for (unsigned int c = 0; c < dim; ++c)
                step[c] = d[node.dofs[c]];
              if (step.norm() == 0.)
                continue;
              const Point<dim> x = surface.position(node, u);
              for (const PlacedObstacle<dim> &obstacle : placed)
                {
                  if (!(obstacle.gap_value(x) > 0.))
                    {
                      range_alpha = 0.;
                      continue;
                    }
                  range_alpha =
                    std::min(range_alpha,
                             obstacle.feasible_step(x, step, fraction));
                }
            }
          std::lock_guard<std::mutex> lock(alpha_mutex);
          alpha = std::min(alpha, range_alpha);
        },
        64);
      return Utilities::MPI::min(alpha, solid.communicator);
    }



    template <int dim>
    std::vector<ObstacleSweep<dim>>
    ObstacleSet<dim>::step_sweeps(const VectorType &u0,
                                  const double      t0,
                                  const double      t1) const
    {
      check_motions(t0);
      check_motions(t1);
      // The box of the contact points (all ranks), for the radius about
      // each obstacle's frame that its sweep's refinement weighs turns by.
      Point<dim> lower, upper;
      surface.bounding_box(&u0, lower, upper);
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
    ObstacleSet<dim>::core_crossing(
      const VectorType                      &u0,
      const double                           t0,
      const VectorType                      &u1,
      const double                           t1,
      const std::vector<ObstacleSweep<dim>> &sweeps) const
    {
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
        for (const auto &facet : surface.facets())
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
    typename ObstacleSet<dim>::Carry
    ObstacleSet<dim>::carry(const VectorType                      &u0,
                            const VectorType                      &boundary,
                            const std::vector<ObstacleSweep<dim>> &sweeps,
                            const double                           t0,
                            const double                           t1,
                            VectorType &increment) const
    {
      increment          = 0.;
      unsigned int moved = 0;
      std::string  why;
      const auto   start = place(obstacles, t0);
      for (const auto &node : surface.nodes())
        {
          const Point<dim>      x0 = surface.position(node, u0);
          std::array<bool, dim> free;
          Tensor<1, dim>        own;
          for (unsigned int c = 0; c < dim; ++c)
            {
              free[c] = !solid.discretization().zero_constraints.is_constrained(
                node.dofs[c]);
              own[c] = free[c] ? 0. : boundary[node.dofs[c]] - u0[node.dofs[c]];
            }
          Point<dim>  x;
          std::string failure;
          if (!sweep_point(x0, own, free, sweeps, start, t0, t1, x, failure))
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
    ObstacleSet<dim>::sweep_point(const Point<dim>                      &x0,
                                  const Tensor<1, dim>                  &own,
                                  const std::array<bool, dim>           &free,
                                  const std::vector<ObstacleSweep<dim>> &sweeps,
                                  const std::vector<PlacedObstacle<dim>> &start,
                                  const double                            t0,
                                  const double                            t1,
                                  Point<dim>                             &x,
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
          const double g0 = start[k].gap_value(x0);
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
      // The obstacles held at t (the previous sub-step's end).
      std::vector<PlacedObstacle<dim>> now = start;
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
              const double g = now[k].gap_value(x);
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
          std::vector<PlacedObstacle<dim>> then = place(obstacles, next);
          for (unsigned int k = 0; k < n; ++k)
            {
              if (!follow[k])
                continue;
              const DistanceValue<dim> g = then[k].gap(x);
              if (!(g.value > level[k]))
                continue;
              Point<dim> pulled = x;
              if (!along(g.gradient, level[k] - g.value, pulled))
                continue;
              bool clear = true;
              for (unsigned int j = 0; j < n && clear; ++j)
                clear = (j == k || then[j].gap_value(pulled) >=
                                     std::min(level[j], then[j].gap_value(x)));
              if (clear)
                x = pulled;
            }
          for (unsigned int round = 0; round < 8; ++round)
            {
              bool changed = false;
              for (unsigned int k = 0; k < n; ++k)
                {
                  const DistanceValue<dim> g = then[k].gap(x);
                  if (g.value >= level[k] * (1. - 1e-12))
                    continue;
                  changed = along(g.gradient, level[k] - g.value, x) || changed;
                }
              if (!changed)
                break;
            }
          for (unsigned int k = 0; k < n; ++k)
            if (!(then[k].gap_value(x) > 0.))
              {
                why = "contact: the boundary point " + describe(x, next) +
                      " cannot be kept clear of Contact/Obstacle " +
                      std::to_string(k + 1) +
                      (pushable ? " (squeezed between obstacles, or held by "
                                  "a Dirichlet boundary in its way)" :
                                  " (held by a Dirichlet boundary)");
                return false;
              }
          t   = next;
          now = std::move(then);
        }
      return true;
    }



    template <int dim>
    void
    ObstacleSet<dim>::check_feasible(const VectorType &u, const double t) const
    {
      const auto placed = place(obstacles, t);
      // Every node of the mesh (not only the contact points: an obstacle
      // may enclose interior nodes), and a point of each obstacle's solid
      // against the body's cells (an obstacle that encloses no node).
      // The deepest node, on every rank: (gap, obstacle, coordinates).
      std::vector<double> worst(2 + dim, std::numeric_limits<double>::max());
      VectorType          ghosted;
      solid.reinit_ghosted(ghosted);
      ghosted                                 = u;
      const FiniteElement<dim>            &fe = *solid.discretization().fe;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<std::vector<Point<dim>>> inside(obstacles.size());
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        inside[k] = obstacles[k].core_points(t);
      // (obstacle + 1, coordinates) of an obstacle's point found in a cell.
      std::vector<double> enclosed(1 + dim, 0.);
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          cell->get_dof_indices(dofs);
          std::vector<Point<dim>> vertices(cell->n_vertices());
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (fe.system_to_component_index(i).first != 0)
                continue;
              auto [x, node_dofs] =
                ContactSurface<dim>::node_of(solid, cell, i, dofs);
              for (unsigned int c = 0; c < dim; ++c)
                x[c] += ghosted[node_dofs[c]];
              const unsigned int base = fe.system_to_component_index(i).second;
              if (base < cell->n_vertices())
                vertices[base] = x;
              for (unsigned int k = 0; k < obstacles.size(); ++k)
                {
                  const double g = placed[k].gap_value(x);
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
    void
    ObstacleSet<dim>::check_outside(
      const VectorType                                      &u,
      const std::vector<std::pair<std::string, Point<dim>>> &points) const
    {
      if (points.empty())
        return;
      VectorType ghosted;
      solid.reinit_ghosted(ghosted);
      ghosted                                 = u;
      const FiniteElement<dim>            &fe = *solid.discretization().fe;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      // The first of the points found in a cell (its index + 1).
      unsigned int found = 0;
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned() || found > 0)
            continue;
          const std::vector<Point<dim>> vertices =
            current_vertices(solid, cell, ghosted, dofs);
          for (unsigned int k = 0; k < points.size() && found == 0; ++k)
            if (cell_contains(vertices, points[k].second))
              found = k + 1;
        }
      // The smallest index found on any rank.
      unsigned int first = found == 0 ? numbers::invalid_unsigned_int : found;
      first              = Utilities::MPI::min(first, solid.communicator);
      if (first != numbers::invalid_unsigned_int)
        {
          std::ostringstream text;
          text << points[first - 1].first << ": its vertex ("
               << points[first - 1].second
               << ") lies inside the body at t = 0 (inside a cell; no edge "
                  "crosses a face: the part is inside the body): place it "
                  "outside the bodies.";
          throw InputError(text.str());
        }
    }



    template <int dim>
    std::vector<SurfaceMesh<dim>>
    ObstacleSet<dim>::surfaces(const double t) const
    {
      std::vector<SurfaceMesh<dim>> result;
      for (const Obstacle<dim> &obstacle : obstacles)
        result.push_back(
          obstacle.surface(t, surface.focus(), surface.extent()));
      return result;
    }



    template <int dim>
    void
    ObstacleSet<dim>::gap_field(const VectorType &u,
                                const double      t,
                                VectorType       &field) const
    {
      const auto                           placed = place(obstacles, t);
      const FiniteElement<dim>            &fe     = *solid.discretization().fe;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::vector<bool>                    done(
        solid.discretization().locally_owned_dofs.n_elements(), false);
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            {
              if (fe.system_to_component_index(i).first != 0 ||
                  !solid.discretization().locally_owned_dofs.is_element(
                    dofs[i]))
                continue;
              const auto local =
                solid.discretization().locally_owned_dofs.index_within_set(
                  dofs[i]);
              if (done[local])
                continue;
              done[local] = true;
              auto [x, node_dofs] =
                ContactSurface<dim>::node_of(solid, cell, i, dofs);
              for (unsigned int c = 0; c < dim; ++c)
                x[c] += u[node_dofs[c]];
              double gap = std::numeric_limits<double>::max();
              for (const PlacedObstacle<dim> &obstacle : placed)
                gap = std::min(gap, obstacle.gap_value(x));
              field[dofs[i]] = gap;
            }
        }
    }



    template class ObstacleSet<2>;
    template class ObstacleSet<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
