// Self- and body-body contact: IPC's barrier between the collision
// surface's primitives, its couplings, its feasible step (additive CCD) and
// its report.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/self_contact_term.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Contact
  {
    template <int dim>
    PairGroup<dim>::PairGroup(const CollisionSurface<dim>     &surface,
                              const Assembly::AssemblyRequest &request,
                              Assembly::AssemblyOutput        &output)
      : surface(surface)
      , constraints(surface.solid.discretization().zero_constraints)
      , request(request)
      , output(output)
    {}



    template <int dim>
    void
    PairGroup<dim>::start(const unsigned int first)
    {
      group.assign(1, first);
      energy = 0.;
      g.reinit(0);
      H.reinit(0, 0);
    }



    template <int dim>
    bool
    PairGroup<dim>::evaluates(const unsigned int                 first,
                              const std::array<unsigned int, 4> &v,
                              const unsigned int                 n) const
    {
      // The group's vertices in finish()'s order: first, then the first
      // pair's (a face's vertices are a body's where the point is rigid).
      unsigned int counter = first;
      for (unsigned int k = 0; k < n && surface.is_rigid(counter); ++k)
        counter = v[k];
      return surface.owns(counter);
    }



    template <int dim>
    unsigned int
    PairGroup<dim>::index(const unsigned int v)
    {
      const auto at = std::find(group.begin(), group.end(), v);
      if (at != group.end())
        return at - group.begin();
      group.push_back(v);
      return group.size() - 1;
    }



    template <int dim>
    void
    PairGroup<dim>::add(const std::array<unsigned int, 4> &v,
                        const unsigned int                 n,
                        const double                       value,
                        const Vector<double>              &gradient,
                        const FullMatrix<double>          &hessian)
    {
      std::array<unsigned int, 4> at;
      for (unsigned int k = 0; k < n; ++k)
        at[k] = index(v[k]);
      const unsigned int size = group.size() * dim;
      if (g.size() < size)
        {
          Vector<double>     g2(size);
          FullMatrix<double> H2(size, size);
          for (unsigned int i = 0; i < g.size(); ++i)
            {
              g2[i] = g[i];
              for (unsigned int j = 0; j < g.size(); ++j)
                H2(i, j) = H(i, j);
            }
          g.swap(g2);
          H = H2;
        }
      energy += value;
      if (!request.residual && !request.tangent)
        return;
      for (unsigned int i = 0; i < n * dim; ++i)
        {
          const unsigned int I = at[i / dim] * dim + i % dim;
          g[I] += gradient[i];
          if (request.tangent)
            for (unsigned int j = 0; j < n * dim; ++j)
              H(I, at[j / dim] * dim + j % dim) += hessian(i, j);
        }
    }



    template <int dim>
    void
    PairGroup<dim>::finish(double &local_energy)
    {
      if (!active())
        return;
      const auto &verts = surface.vertices();
      const auto  free  = [&](const types::global_dof_index dof) {
        return !constraints.is_constrained(dof);
      };
      // The group's first vertex that is a body's (a surface obstacle's
      // point is owned by no rank) names the rank that evaluates it.
      {
        unsigned int first = 0;
        while (first + 1 < group.size() && surface.is_rigid(group[first]))
          ++first;
        if (!surface.owns(group[first]))
          {
            group.clear();
            return;
          }
        if (request.energy)
          local_energy += energy;
      }
      const unsigned int n = group.size() * dim;
      if (request.residual)
        for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int v = group[i / dim];
            if (surface.is_rigid(v))
              continue;
            const auto dof = verts[v].dofs[i % dim];
            if (!surface.owns(v))
              {
                // The owner applies its constraints.
                residual_rows_out[verts[v].owner].push_back(dof);
                residual_values_out[verts[v].owner].push_back(g[i]);
              }
            else if (!request.apply_constraints || free(dof))
              {
                rows.push_back(dof);
                values.push_back(g[i]);
              }
          }
      if (request.tangent)
        {
          // Projected, as IPC does, except for the exact tangent the
          // Newton iterations finish with near the minimum.
          if (!request.exact_tangent)
            PrimitiveDistance::project_to_psd(H);
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int v = group[i / dim];
              if (surface.is_rigid(v))
                continue;
              const auto dof  = verts[v].dofs[i % dim];
              const bool mine = surface.owns(v);
              if (mine && !free(dof))
                continue;
              columns.clear();
              row_values.clear();
              for (unsigned int j = 0; j < n; ++j)
                {
                  if (surface.is_rigid(group[j / dim]))
                    continue;
                  const auto column = verts[group[j / dim]].dofs[j % dim];
                  // The owner of another rank's row filters its columns.
                  if (!mine || free(column))
                    {
                      columns.push_back(column);
                      row_values.push_back(H(i, j));
                    }
                }
              if (mine)
                output.tangent->add(dof,
                                    columns.size(),
                                    columns.data(),
                                    row_values.data(),
                                    false,
                                    false);
              else
                {
                  auto &index = tangent_rows_out[verts[v].owner];
                  index.push_back(dof);
                  index.push_back(columns.size());
                  index.insert(index.end(), columns.begin(), columns.end());
                  auto &value = tangent_values_out[verts[v].owner];
                  value.insert(value.end(),
                               row_values.begin(),
                               row_values.end());
                }
            }
        }
      group.clear();
    }



    template <int dim>
    void
    PairGroup<dim>::compress()
    {
      const MPI_Comm communicator = surface.solid.communicator;
      if (Utilities::MPI::n_mpi_processes(communicator) > 1 &&
          (request.residual || request.tangent))
        {
          const auto free = [&](const types::global_dof_index dof) {
            return !constraints.is_constrained(dof);
          };
          if (request.residual)
            {
              const auto dofs =
                Utilities::MPI::some_to_some(communicator, residual_rows_out);
              const auto received =
                Utilities::MPI::some_to_some(communicator, residual_values_out);
              for (const auto &[rank, list] : dofs)
                {
                  const auto &v = received.at(rank);
                  for (unsigned int k = 0; k < list.size(); ++k)
                    if (!request.apply_constraints || free(list[k]))
                      {
                        rows.push_back(list[k]);
                        values.push_back(v[k]);
                      }
                }
            }
          if (request.tangent)
            {
              const auto index =
                Utilities::MPI::some_to_some(communicator, tangent_rows_out);
              const auto received =
                Utilities::MPI::some_to_some(communicator, tangent_values_out);
              for (const auto &[rank, list] : index)
                {
                  const auto  &v    = received.at(rank);
                  unsigned int at   = 0;
                  std::size_t  next = 0;
                  while (at < list.size())
                    {
                      const auto         row = list[at];
                      const unsigned int m   = list[at + 1];
                      columns.clear();
                      row_values.clear();
                      for (unsigned int k = 0; k < m; ++k)
                        if (free(list[at + 2 + k]))
                          {
                            columns.push_back(list[at + 2 + k]);
                            row_values.push_back(v[next + k]);
                          }
                      if (free(row))
                        output.tangent->add(row,
                                            columns.size(),
                                            columns.data(),
                                            row_values.data(),
                                            false,
                                            false);
                      at += 2 + m;
                      next += m;
                    }
                }
            }
        }
      if (request.residual)
        {
          output.residual->add(rows, values);
          output.residual->compress(VectorOperation::add);
        }
      if (request.tangent)
        output.tangent->compress(VectorOperation::add);
    }



    template <int dim>
    SelfContactTerm<dim>::SelfContactTerm(
      const ContactSurface<dim>               &contact,
      const BarrierTerm<dim>                  &barrier,
      const double                             step_fraction,
      const std::vector<SurfaceObstacle<dim>> &rigid,
      const bool                               self_pairs)
      : surface(contact, rigid, self_pairs)
      , barrier(barrier)
      , solid(contact.solid)
      , fraction(1. - step_fraction)
    {}



    template <int dim>
    std::string
    SelfContactTerm<dim>::name() const
    {
      return "self contact";
    }



    template <int dim>
    bool
    SelfContactTerm<dim>::add_global(const Assembly::AssemblyRequest &request,
                                     const Assembly::AssemblyState   &state,
                                     double                   &local_energy,
                                     Assembly::AssemblyOutput &output) const
    {
      const double d_hat = barrier.activation_distance();
      const double kappa = barrier.stiffness();
      const auto   x     = surface.positions(*state.displacement, state.time);
      // Only the groups this rank evaluates (PairGroup), through the
      // Verlet list of nearby(): the pairs beyond d_hat are skipped below.
      const auto        &pairs = surface.nearby(x, d_hat, true, true, true);
      const unsigned int derivatives =
        request.tangent ? 2 : (request.residual ? 1 : 0);
      bool                          defined = true;
      PrimitiveDistance::PairEnergy e;
      // The sum of a point's pairs with the surface (its point-face pairs
      // and their inclusion-exclusion terms, some of negative weight) is
      // one function of the point and the vertices near it: its Hessian is
      // projected as a whole, as an edge-edge pair's is.
      PairGroup<dim> group(surface, request, output);
      unsigned int   current = numbers::invalid_unsigned_int;
      bool           skip    = false;
      for (const auto &pair : pairs)
        {
          if (pair.group != current ||
              pair.group == numbers::invalid_unsigned_int)
            {
              group.finish(local_energy);
              current = pair.group;
              skip    = false;
            }
          const auto   p  = surface.points(pair, x);
          const auto   c  = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2 = PrimitiveDistance::squared_distance<dim>(c, p);
          if (!(d2 > 0.))
            {
              defined = false;
              continue;
            }
          if (d2 >= d_hat * d_hat || skip)
            continue;
          const unsigned int first =
            pair.group != numbers::invalid_unsigned_int ? pair.group :
                                                          pair.v[0];
          if (!group.active() &&
              !group.evaluates(first,
                               pair.v,
                               PrimitiveDistance::n_points(pair.kind)))
            {
              // Another rank's group (PairGroup): its distances are still
              // checked for contact above.
              skip = true;
              continue;
            }
          PrimitiveDistance::pair_energy<dim>(pair.kind,
                                              c,
                                              p,
                                              pair.weight * kappa,
                                              d_hat,
                                              pair.epsilon_x,
                                              derivatives,
                                              e);
          if (!group.active())
            // The group's first vertex is its point (or the edge-edge
            // pair's first), whose owner evaluates it (its first vertex
            // that is a body's: PairGroup::finish()).
            group.start(first);
          group.add(pair.v,
                    PrimitiveDistance::n_points(pair.kind),
                    e.value,
                    e.gradient,
                    e.hessian);
        }
      group.finish(local_energy);
      group.compress();
      return defined;
    }



    template <int dim>
    void
    SelfContactTerm<dim>::couplings(
      const Assembly::AssemblyState                     &state,
      const bool                                         margin,
      std::vector<std::vector<types::global_dof_index>> &groups) const
    {
      const double radius = (margin ? 2. : 1.) * barrier.activation_distance();
      const auto   x      = surface.positions(*state.displacement, state.time);
      const auto  &verts  = surface.vertices();
      // A point's pairs with the surface are projected together
      // (add_global()): the DoFs of all its pairs within the radius are
      // coupled.
      unsigned int current = numbers::invalid_unsigned_int;
      // (nearby(): the pairs beyond the radius are skipped.)
      for (const auto &pair : surface.nearby(x, radius, true, false))
        {
          const auto p = surface.points(pair, x);
          if (!(PrimitiveDistance::squared_distance<dim>(pair.kind, p) <
                radius * radius))
            continue;
          if (pair.group == numbers::invalid_unsigned_int ||
              pair.group != current || groups.empty())
            {
              groups.emplace_back();
              current = pair.group;
            }
          auto &group = groups.back();
          for (unsigned int k = 0; k < PrimitiveDistance::n_points(pair.kind);
               ++k)
            for (unsigned int a = 0; a < dim; ++a)
              if (!surface.is_rigid(pair.v[k]) &&
                  std::find(group.begin(),
                            group.end(),
                            verts[pair.v[k]].dofs[a]) == group.end())
                group.push_back(verts[pair.v[k]].dofs[a]);
        }
    }



    template <int dim>
    double
    SelfContactTerm<dim>::feasible_step(const VectorType &u,
                                        const VectorType &d,
                                        const double      t,
                                        const double      kept) const
    {
      const double least  = kept >= 0. ? kept : fraction;
      const auto   x      = surface.positions(u, t);
      const auto   motion = surface.directions(d);
      double       alpha  = 1.;
      // Each pair's step on the whole way (s_max = 1), not capped by the
      // smallest step so far: capped, a pair returns the cap wherever its
      // distance there is above the target, which another order of the
      // pairs (another partition: each rank takes its own pairs first)
      // would not, and 2 ranks started their line searches from other
      // lengths than 1. So the step is the smallest over the pairs of
      // their own steps, the same whatever the order and partition; each
      // pair's search stops at the smallest so far (past it, its own step
      // cannot change the minimum).
      // Every pair on one rank at least (the evaluated ones), the minimum
      // over the ranks.
      for (const auto &pair :
           surface.candidates(x, &motion, 0., true, false, true))
        {
          PrimitiveDistance::PairPoints<dim> p  = surface.points(pair, x),
                                             dp = surface.points(pair, motion);
          alpha                                 = std::min(alpha,
                           PrimitiveDistance::additive_ccd<dim>(
                             pair.kind, p, dp, least, 1., alpha));
        }
      return Utilities::MPI::min(alpha, solid.communicator);
    }



    template <int dim>
    template <typename Function>
    void
    SelfContactTerm<dim>::for_each_pair(const Pairs                   &pairs,
                                        const std::vector<Point<dim>> &x,
                                        const bool                     counted,
                                        const Function                &f) const
    {
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      for (const auto &pair : pairs)
        {
          if (counted &&
              surface.counter(pair.v, PrimitiveDistance::n_points(pair.kind)) !=
                rank)
            continue;
          const auto   p  = surface.points(pair, x);
          const auto   c  = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2 = PrimitiveDistance::squared_distance<dim>(c, p);
          f(pair, p, c, d2);
        }
    }



    template <int dim>
    typename SelfContactTerm<dim>::Summary
    SelfContactTerm<dim>::summary(const VectorType &u, const double t) const
    {
      Summary      result;
      const double d_hat = barrier.activation_distance();
      const auto   x     = surface.positions(u, t);
      const auto   pairs =
        surface.candidates(x, nullptr, 10. * d_hat, true, true);
      PrimitiveDistance::PairEnergy e;
      // The smallest distance of the pairs within 10 d_hat, the energy and
      // the active pairs, each pair counted by the owner of its first
      // vertex that is a body's.
      for_each_pair(
        pairs,
        x,
        true,
        [&](const auto &pair, const auto &p, const auto &c, const double d2) {
          if (!pair.correction)
            result.min_distance = std::min(result.min_distance, std::sqrt(d2));
          if (!(d2 < d_hat * d_hat))
            return;
          if (!pair.correction)
            ++result.active;
          PrimitiveDistance::pair_energy<dim>(pair.kind,
                                              c,
                                              p,
                                              pair.weight * barrier.stiffness(),
                                              d_hat,
                                              pair.epsilon_x,
                                              0,
                                              e);
          result.energy += e.value;
        });
      // The surfaces' force on each body: its owned vertices' forces.
      std::vector<Tensor<1, dim>> force(surface.vertices().size());
      std::vector<double>         distance;
      vertex_forces(pairs, x, force, distance);
      result.body_force.assign(solid.discretization().n_bodies,
                               Tensor<1, dim>());
      result.rigid_force.assign(surface.rigid().size(), Tensor<1, dim>());
      for (unsigned int v = 0; v < force.size(); ++v)
        if (surface.owns(v))
          result.body_force[surface.vertices()[v].body] += force[v];
        else if (surface.is_rigid(v))
          // vertex_forces() added at a surface obstacle's vertices only
          // the pairs this rank counts.
          result.rigid_force[surface.vertices()[v].rigid] -= force[v];
      const MPI_Comm comm = solid.communicator;
      for (auto &f : result.body_force)
        f = Utilities::MPI::sum(f, comm);
      for (auto &f : result.rigid_force)
        f = Utilities::MPI::sum(f, comm);
      result.energy       = Utilities::MPI::sum(result.energy, comm);
      result.min_distance = Utilities::MPI::min(result.min_distance, comm);
      result.active       = Utilities::MPI::sum(result.active, comm);
      return result;
    }



    template <int dim>
    double
    SelfContactTerm<dim>::residual_noise(const VectorType &u,
                                         const double      t) const
    {
      const double d_hat = barrier.activation_distance();
      const double kappa = barrier.stiffness();
      const auto   x     = surface.positions(u, t);
      double       sum   = 0.;
      // (nearby(): the pairs beyond d_hat are skipped.)
      for_each_pair(
        surface.nearby(x, d_hat, true, true),
        x,
        true,
        [&](const auto &pair, const auto &p, const auto &, const double d2) {
          if (!(d2 > 0.) || !(d2 < d_hat * d_hat))
            return;
          // E = 1/2 w kappa d_hat b(y) m, y = d^2 / d_hat^2: d^2E/dd^2 =
          // w kappa m (2 y b''(y) + b'(y)) / d_hat; the mollifier m <= 1 is
          // bounded by 1 here, and the barrier's derivatives are the
          // obstacles' (b of one argument).
          const double y = d2 / (d_hat * d_hat);
          const double stiffness =
            std::abs(pair.weight) * kappa *
            std::abs(2. * y * barrier_second_derivative(y) +
                     barrier_derivative(y)) /
            d_hat;
          double largest = 0.;
          for (unsigned int k = 0; k < PrimitiveDistance::n_points(pair.kind);
               ++k)
            for (unsigned int a = 0; a < dim; ++a)
              largest = std::max(largest, std::abs(p[k][a]));
          const double round_off =
            4. * std::numeric_limits<double>::epsilon() * largest;
          sum += Utilities::fixed_power<2>(stiffness * round_off);
        });
      return std::sqrt(Utilities::MPI::sum(sum, solid.communicator));
    }



    template <int dim>
    void
    SelfContactTerm<dim>::vertex_forces(const std::vector<Point<dim>> &x,
                                        std::vector<Tensor<1, dim>>   &force,
                                        std::vector<double> &distance) const
    {
      vertex_forces(surface.candidates(x,
                                       nullptr,
                                       10. * barrier.activation_distance(),
                                       true,
                                       true),
                    x,
                    force,
                    distance);
    }



    template <int dim>
    void
    SelfContactTerm<dim>::vertex_forces(const Pairs                   &pairs,
                                        const std::vector<Point<dim>> &x,
                                        std::vector<Tensor<1, dim>>   &force,
                                        std::vector<double> &distance) const
    {
      const double d_hat = barrier.activation_distance();
      distance.assign(x.size(), 10. * d_hat);
      PrimitiveDistance::PairEnergy e;
      const unsigned int            rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      // A rank holds every pair with a vertex it owns (candidates() with
      // only_local): its vertices' sums are complete. At a surface
      // obstacle's vertices (owned by none) it adds the pairs it counts.
      for_each_pair(
        pairs,
        x,
        false,
        [&](const auto &pair, const auto &p, const auto &c, const double d2) {
          const unsigned int n      = PrimitiveDistance::n_points(pair.kind);
          const bool         counts = surface.counter(pair.v, n) == rank;
          if (!pair.correction)
            for (unsigned int k = 0; k < n; ++k)
              distance[pair.v[k]] =
                std::min(distance[pair.v[k]], std::sqrt(d2));
          if (!(d2 < d_hat * d_hat) || !(d2 > 0.))
            return;
          PrimitiveDistance::pair_energy<dim>(pair.kind,
                                              c,
                                              p,
                                              pair.weight * barrier.stiffness(),
                                              d_hat,
                                              pair.epsilon_x,
                                              1,
                                              e);
          for (unsigned int k = 0; k < n; ++k)
            if (counts || !surface.is_rigid(pair.v[k]))
              for (unsigned int a = 0; a < dim; ++a)
                force[pair.v[k]][a] -= e.gradient[k * dim + a];
        });
    }



    template <int dim>
    void
    SelfContactTerm<dim>::output_field(const VectorType &u,
                                       const double      t,
                                       VectorType       &field) const
    {
      const double d_hat = barrier.activation_distance();
      for (const auto &dofs : solid.discretization().node_dofs)
        field[dofs[0]] = 10. * d_hat;
      const auto                  x     = surface.positions(u, t);
      const auto                 &verts = surface.vertices();
      std::vector<Tensor<1, dim>> force(verts.size());
      std::vector<double>         distance;
      vertex_forces(x, force, distance);
      for (unsigned int v = 0; v < verts.size(); ++v)
        if (surface.owns(v))
          {
            field[verts[v].dofs[0]] = distance[v];
            field[verts[v].dofs[1]] =
              verts[v].weight > 0. ? force[v].norm() / verts[v].weight : 0.;
          }
    }



    template <int dim>
    void
    SelfContactTerm<dim>::check_rest() const
    {
      const double            d_hat = barrier.activation_distance();
      std::vector<Point<dim>> X;
      for (const auto &v : surface.vertices())
        X.push_back(v.X);
      surface.place_rigid(0., X);
      double       closest = std::numeric_limits<double>::infinity();
      Point<dim>   where_a, where_b;
      unsigned int part = numbers::invalid_unsigned_int;
      // A surface obstacle's coordinates at t = 0 must resolve gaps of
      // d_hat (as an analytic obstacle's placement: the round-off of a
      // distance, 1e3 eps |x|_1, below d_hat).
      for (unsigned int v = surface.n_body_vertices(); v < X.size(); ++v)
        {
          double scale = 0.;
          for (unsigned int c = 0; c < dim; ++c)
            scale += std::abs(X[v][c]);
          if (!(1e3 * std::numeric_limits<double>::epsilon() * scale < d_hat))
            {
              std::ostringstream text;
              text << std::scientific << std::setprecision(3)
                   << surface.rigid()[surface.vertices()[v].rigid].name
                   << "/Surface file: its vertices at t = 0 (up to " << scale
                   << " m) are too large for gaps of the Activation "
                      "distance "
                   << d_hat
                   << " m to be resolved in double precision (the gap's "
                      "round-off must stay below 1e-3 d_hat).";
              throw InputError(text.str());
            }
        }
      // A surface obstacle may start within d_hat of a body (as an
      // analytic obstacle may), not on it or through it.
      {
        unsigned int k = 0;
        Point<dim>   where;
        if (surface.rigid_crossing(X, k, where))
          {
            std::ostringstream text;
            text << std::setprecision(6) << surface.rigid()[k].name
                 << "/Centre: at t = 0 the surface passes through the "
                    "body's surface (near "
                 << where
                 << "); place it clear of the body (the body may start "
                    "within d_hat of it).";
            throw InputError(text.str());
          }
      }
      for (const auto &pair : surface.candidates(X, nullptr, d_hat, false))
        {
          const auto   p = surface.points(pair, X);
          const double d =
            std::sqrt(PrimitiveDistance::squared_distance<dim>(pair.kind, p));
          bool rigid = false;
          for (unsigned int k = 0; k < PrimitiveDistance::n_points(pair.kind);
               ++k)
            rigid = rigid || surface.is_rigid(pair.v[k]);
          if (rigid && d > 0.)
            continue;
          if (d < closest)
            {
              closest = d;
              where_a = p[0];
              where_b =
                p[pair.kind == PrimitiveDistance::PairKind::edge_edge ? 2 : 1];
              part = numbers::invalid_unsigned_int;
              for (unsigned int k = 0;
                   k < PrimitiveDistance::n_points(pair.kind);
                   ++k)
                if (surface.is_rigid(pair.v[k]))
                  part = surface.vertices()[pair.v[k]].rigid;
            }
        }
      if (closest < d_hat && part != numbers::invalid_unsigned_int)
        {
          std::ostringstream text;
          text << std::setprecision(6) << surface.rigid()[part].name
               << "/Centre: at t = 0 the surface touches the body (near "
               << where_a << " and " << where_b
               << "); place it clear of the body (the body may start "
                  "within d_hat of it).";
          throw InputError(text.str());
        }
      if (closest < d_hat)
        {
          std::ostringstream text;
          text << std::setprecision(6)
               << "Contact/Activation distance: the body's surface comes "
                  "within "
               << closest << " m of itself at rest (near " << where_a << " and "
               << where_b << "), closer than d_hat = " << d_hat
               << " m, so self-contact would push it apart at rest; choose "
                  "a smaller Activation distance, or a mesh whose bodies "
                  "are apart.";
          throw InputError(text.str());
        }
    }



    template <int dim>
    void
    SelfContactTerm<dim>::check_initial(const VectorType &u) const
    {
      if (u.linfty_norm() == 0.)
        return;
      VectorType rest(u);
      rest = 0.;
      if (feasible_step(rest, u, 0., 1e-2) < 1.)
        throw InputError(
          "Initial state: the initial displacement (with the Dirichlet "
          "values of t = 0) brings the body's surface within 1 % of its "
          "distance at rest to itself or to a surface obstacle, or through "
          "one, on the way from the rest shape; contact cannot start from "
          "surfaces that cross.");
    }



    template <int dim>
    std::vector<std::vector<Placement<dim>>>
    SelfContactTerm<dim>::rigid_samples(const double         t0,
                                        const double         t1,
                                        std::vector<double> &times,
                                        bool                &straight) const
    {
      const double d_hat = barrier.activation_distance();
      const auto  &parts = surface.rigid();
      // The largest distance of a part's vertex from its frame's origin.
      std::vector<double> radius(parts.size(), 0.);
      for (unsigned int k = 0; k < parts.size(); ++k)
        for (const auto &y : parts[k].points)
          radius[k] = std::max(radius[k], y.norm());
      // Halved until every part's vertex strays from the chord of each
      // sub-interval by at most d_hat / 10 at its middle: |c_m - (c_a +
      // c_b) / 2| + r |R_m - (R_a + R_b) / 2| (Frobenius norm).
      unsigned int                             m = 1;
      std::vector<std::vector<Placement<dim>>> placements(parts.size());
      while (true)
        {
          times.resize(m + 1);
          for (unsigned int j = 0; j <= m; ++j)
            times[j] = t0 + (t1 - t0) * j / m;
          times[m] = t1;
          straight = true;
          for (unsigned int k = 0; k < parts.size(); ++k)
            {
              placements[k].resize(m + 1);
              for (unsigned int j = 0; j <= m; ++j)
                placements[k][j] = parts[k].moving ? parts[k].motion(times[j]) :
                                                     parts[k].motion(t1);
              if (!parts[k].moving)
                continue;
              for (unsigned int j = 0; j < m && straight; ++j)
                {
                  const Placement<dim> mid =
                    parts[k].motion(0.5 * (times[j] + times[j + 1]));
                  const auto  &a = placements[k][j], &b = placements[k][j + 1];
                  const double stray =
                    (mid.centre - 0.5 * (a.centre + b.centre)).norm() +
                    radius[k] *
                      (mid.rotation - 0.5 * (a.rotation + b.rotation)).norm();
                  straight = stray <= 0.1 * d_hat;
                }
            }
          if (straight || m >= 4096)
            return placements;
          m *= 2;
        }
    }



    template <int dim>
    double
    SelfContactTerm<dim>::feasible_jump(const VectorType &u0,
                                        const double      t0,
                                        const VectorType &u1,
                                        const double      t1,
                                        const double      kept) const
    {
      const bool moves = surface.rigid_moves() && t1 != t0;
      VectorType jump(u1);
      jump -= u0;
      if (!moves)
        return jump.linfty_norm() > 0. ? feasible_step(u0, jump, t1, kept) : 1.;
      // The bodies' vertices move on the straight line from u0 to u1, the
      // surface obstacles' along their motions, sampled (rigid_samples())
      // and taken on the chords between the samples: the additive CCD of
      // each sub-interval keeps every pair at kept of its distance at the
      // jump's start.
      std::vector<double> times;
      bool                straight   = true;
      const auto          placements = rigid_samples(t0, t1, times, straight);
      // A motion that 4096 chords do not follow to d_hat / 10: no step.
      if (!straight)
        return 0.;
      const unsigned int m     = times.size() - 1;
      const auto         x0    = surface.positions(u0, t0);
      const auto         dx    = surface.directions(jump);
      const auto        &verts = surface.vertices();
      const auto         at = [&](const unsigned int v, const unsigned int j) {
        if (!surface.is_rigid(v))
          return Point<dim>(x0[v] + (double(j) / m) * dx[v]);
        return SurfaceObstacle<dim>::place(placements[verts[v].rigid][j],
                                           verts[v].X);
      };
      // The pairs whose boxes over the whole jump meet: every vertex's box
      // over its samples.
      std::vector<Point<dim>> lower(x0), span(x0.size());
      {
        std::vector<Point<dim>> upper(x0);
        for (unsigned int v = 0; v < x0.size(); ++v)
          for (unsigned int j = 0; j <= m; ++j)
            {
              const Point<dim> x = at(v, j);
              for (unsigned int c = 0; c < dim; ++c)
                {
                  lower[v][c] = std::min(lower[v][c], x[c]);
                  upper[v][c] = std::max(upper[v][c], x[c]);
                }
            }
        for (unsigned int v = 0; v < x0.size(); ++v)
          span[v] = Point<dim>(upper[v] - lower[v]);
      }
      // The chords' stray (rigid_samples()) is covered by a radius.
      const double radius = 0.1 * barrier.activation_distance();
      double       alpha  = 1.;
      for (const auto &pair : surface.candidates(lower, &span, radius, true))
        {
          const unsigned int n = PrimitiveDistance::n_points(pair.kind);
          PrimitiveDistance::PairPoints<dim> p, dp;
          for (unsigned int k = 0; k < n; ++k)
            p[k] = at(pair.v[k], 0);
          const double d0 =
            std::sqrt(PrimitiveDistance::squared_distance<dim>(pair.kind, p));
          for (unsigned int j = 0; j < m && double(j) / m < alpha; ++j)
            {
              for (unsigned int k = 0; k < n; ++k)
                {
                  p[k]  = at(pair.v[k], j);
                  dp[k] = at(pair.v[k], j + 1) - p[k];
                }
              const double d = std::sqrt(
                PrimitiveDistance::squared_distance<dim>(pair.kind, p));
              if (!(d > kept * d0))
                {
                  alpha = std::min(alpha, double(j) / m);
                  break;
                }
              const double s = PrimitiveDistance::additive_ccd<dim>(
                pair.kind, p, dp, kept * d0 / d, 1.);
              if (s < 1.)
                {
                  alpha = std::min(alpha, (j + s) / m);
                  break;
                }
            }
        }
      return Utilities::MPI::min(alpha, solid.communicator);
    }



    template <int dim>
    unsigned int
    SelfContactTerm<dim>::carry(const VectorType &u,
                                const double      t0,
                                const double      t1,
                                VectorType       &increment) const
    {
      if (!surface.rigid_moves() || t1 == t0)
        return 0;
      const double d_hat = barrier.activation_distance();
      const auto   x     = surface.positions(u, t0);
      const auto  &verts = surface.vertices();
      const auto  &parts = surface.rigid();
      std::vector<std::pair<Placement<dim>, Placement<dim>>> ends;
      for (const auto &o : parts)
        ends.emplace_back(o.motion(t0), o.motion(t1));
      // The reach: d_hat and a bound of how far an obstacle's surface
      // moves along its sampled motion over the step (|dc| + r |dR| per
      // sub-interval, r its farthest vertex from its frame's origin), so
      // that a vertex the obstacle reaches within the step goes along.
      double reach = 0.;
      {
        std::vector<double> times;
        bool                straight   = true;
        const auto          placements = rigid_samples(t0, t1, times, straight);
        for (unsigned int k = 0; k < parts.size(); ++k)
          {
            double radius = 0.;
            for (const auto &y : parts[k].points)
              radius = std::max(radius, y.norm());
            double path = 0.;
            for (unsigned int j = 0; j + 1 < times.size(); ++j)
              path +=
                (placements[k][j + 1].centre - placements[k][j].centre).norm() +
                radius *
                  (placements[k][j + 1].rotation - placements[k][j].rotation)
                    .norm();
            reach = std::max(reach, path);
          }
      }
      const double radius = d_hat + reach;
      // Each of this rank's vertices' nearest pair with a moving surface
      // obstacle within the reach: its distance, the normal from the
      // obstacle's side to the body's (r = sum beta_k x_k, turned where
      // the pair's first primitive is the obstacle's) and the normal
      // motion of the obstacle's closest point (sum of |beta_k| x_k over
      // its points) over the step.
      struct Near
      {
        double         distance      = std::numeric_limits<double>::infinity();
        double         normal_motion = 0.;
        Tensor<1, dim> normal;
      };
      std::vector<Near> near(verts.size());
      for (const auto &pair : surface.candidates(x, nullptr, radius, true))
        {
          const unsigned int n = PrimitiveDistance::n_points(pair.kind);
          unsigned int       k = numbers::invalid_unsigned_int;
          for (unsigned int i = 0; i < n; ++i)
            if (surface.is_rigid(pair.v[i]))
              k = verts[pair.v[i]].rigid;
          if (k == numbers::invalid_unsigned_int || !parts[k].moving)
            continue;
          const auto   p = surface.points(pair, x);
          const auto   c = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d =
            std::sqrt(PrimitiveDistance::squared_distance<dim>(c, p));
          if (!(d < radius) || !(d > 0.))
            continue;
          const auto beta =
            PrimitiveDistance::difference_coefficients<dim>(pair.kind, c, p);
          Tensor<1, dim> r;
          Point<dim>     closest;
          for (unsigned int i = 0; i < n; ++i)
            {
              r += beta[i] * p[i];
              if (surface.is_rigid(pair.v[i]))
                closest += std::abs(beta[i]) * p[i];
            }
          const Tensor<1, dim> normal =
            (surface.is_rigid(pair.v[0]) ? -1. : 1.) * r / r.norm();
          const auto &[a, b] = ends[k];
          const Point<dim> y(transpose(a.rotation) * (closest - a.centre));
          const double     moved =
            (SurfaceObstacle<dim>::place(b, y) - closest) * normal;
          for (unsigned int i = 0; i < n; ++i)
            if (surface.owns(pair.v[i]) && d < near[pair.v[i]].distance)
              near[pair.v[i]] = {d, moved, normal};
        }
      // Only the obstacle's motion normal to its surface moves a vertex
      // (a spinning roller or a belt moves none: they act through
      // friction), pushed where it approaches, and within d_hat followed
      // where it recedes: the vertex's gap is kept both ways.
      const auto  &constraints = solid.discretization().zero_constraints;
      unsigned int moved       = 0;
      for (unsigned int v = 0; v < verts.size(); ++v)
        {
          const Near &m = near[v];
          if (!(m.distance < radius) ||
              !(m.normal_motion > 0. || m.distance < d_hat))
            continue;
          bool any = false;
          for (unsigned int c = 0; c < dim; ++c)
            if (!constraints.is_constrained(verts[v].dofs[c]))
              {
                increment[verts[v].dofs[c]] = m.normal_motion * m.normal[c];
                any                         = true;
              }
          moved += any ? 1 : 0;
        }
      increment.compress(VectorOperation::insert);
      return Utilities::MPI::sum(moved, solid.communicator);
    }



    template <int dim>
    double
    SelfContactTerm<dim>::rigid_work(const VectorType &u0,
                                     const double      t0,
                                     const double      kappa0,
                                     const VectorType &u1,
                                     const double      t1,
                                     const double      kappa1) const
    {
      if (!surface.rigid_moves() || t1 == t0)
        return 0.;
      const double d_hat = barrier.activation_distance();
      const auto  &verts = surface.vertices();
      // The barrier's power at (u, t): its gradient at the surface
      // obstacles' vertices times their velocities (central differences
      // of the motion, one-sided at t = 0), each pair's by the rank that
      // counts it.
      const auto power = [&](const VectorType &u,
                             const double      t,
                             const double      kappa) {
        const auto x = surface.positions(u, t);
        // (A step of at most 1e-3 of the time step: the velocity at t,
        // not an average over steps.)
        const double h =
          std::min(1e-6 * std::max(1., std::abs(t)), 1e-3 * std::abs(t1 - t0));
        const double ta = std::max(0., t - h), tb = t + h;
        std::vector<std::pair<Placement<dim>, Placement<dim>>> ends;
        for (const auto &o : surface.rigid())
          ends.emplace_back(o.motion(ta), o.motion(tb));
        PrimitiveDistance::PairEnergy e;
        double                        sum = 0.;
        for_each_pair(
          surface.candidates(x, nullptr, d_hat, true, true),
          x,
          true,
          [&](const auto &pair, const auto &p, const auto &c, const double d2) {
            const unsigned int n     = PrimitiveDistance::n_points(pair.kind);
            bool               rigid = false;
            for (unsigned int k = 0; k < n; ++k)
              rigid = rigid || surface.is_rigid(pair.v[k]);
            if (!rigid || !(d2 > 0.) || !(d2 < d_hat * d_hat))
              return;
            PrimitiveDistance::pair_energy<dim>(pair.kind,
                                                c,
                                                p,
                                                pair.weight * kappa,
                                                d_hat,
                                                pair.epsilon_x,
                                                1,
                                                e);
            for (unsigned int k = 0; k < n; ++k)
              if (surface.is_rigid(pair.v[k]))
                {
                  const auto &[a, b] = ends[verts[pair.v[k]].rigid];
                  const Tensor<1, dim> velocity =
                    (SurfaceObstacle<dim>::place(b, verts[pair.v[k]].X) -
                     SurfaceObstacle<dim>::place(a, verts[pair.v[k]].X)) /
                    (tb - ta);
                  for (unsigned int i = 0; i < dim; ++i)
                    sum += e.gradient[k * dim + i] * velocity[i];
                }
          });
        return sum;
      };
      const double work =
        0.5 * (t1 - t0) * (power(u0, t0, kappa0) + power(u1, t1, kappa1));
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    std::vector<std::pair<std::string, Point<dim>>>
    SelfContactTerm<dim>::rigid_probes(const double t) const
    {
      std::vector<std::pair<std::string, Point<dim>>> result;
      for (const auto &o : surface.rigid())
        {
          // Connected parts by a union-find over the faces' vertices.
          std::vector<unsigned int> root(o.points.size());
          for (unsigned int i = 0; i < root.size(); ++i)
            root[i] = i;
          const auto find = [&](unsigned int i) {
            while (root[i] != i)
              i = root[i] = root[root[i]];
            return i;
          };
          for (const auto &f : o.faces)
            for (unsigned int v = 1; v < dim; ++v)
              root[find(f[v])] = find(f[0]);
          const Placement<dim> p = o.motion(t);
          for (unsigned int i = 0; i < root.size(); ++i)
            if (find(i) == i)
              result.emplace_back(o.name + "/Centre",
                                  SurfaceObstacle<dim>::place(p, o.points[i]));
        }
      return result;
    }



    template <int dim>
    std::vector<SurfaceMesh<dim>>
    SelfContactTerm<dim>::rigid_surfaces(const double t) const
    {
      std::vector<SurfaceMesh<dim>> result;
      for (const auto &o : surface.rigid())
        {
          SurfaceMesh<dim>     mesh;
          const Placement<dim> p = o.motion(t);
          for (const auto &y : o.points)
            mesh.points.push_back(SurfaceObstacle<dim>::place(p, y));
          mesh.cells = o.faces;
          result.push_back(std::move(mesh));
        }
      return result;
    }



    template class PairGroup<2>;
    template class PairGroup<3>;
    template class SelfContactTerm<2>;
    template class SelfContactTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
