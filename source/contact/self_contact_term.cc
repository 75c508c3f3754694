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
      if (request.energy && surface.owns(group[0]))
        local_energy += energy;
      const unsigned int n = group.size() * dim;
      if (request.residual)
        for (unsigned int i = 0; i < n; ++i)
          {
            const unsigned int v   = group[i / dim];
            const auto         dof = verts[v].dofs[i % dim];
            if (surface.owns(v) && (!request.apply_constraints || free(dof)))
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
              const unsigned int v   = group[i / dim];
              const auto         dof = verts[v].dofs[i % dim];
              if (!surface.owns(v) || !free(dof))
                continue;
              columns.clear();
              row_values.clear();
              for (unsigned int j = 0; j < n; ++j)
                {
                  const auto column = verts[group[j / dim]].dofs[j % dim];
                  if (free(column))
                    {
                      columns.push_back(column);
                      row_values.push_back(H(i, j));
                    }
                }
              output.tangent->add(dof,
                                  columns.size(),
                                  columns.data(),
                                  row_values.data(),
                                  false,
                                  false);
            }
        }
      group.clear();
    }



    template <int dim>
    void
    PairGroup<dim>::compress()
    {
      if (request.residual)
        {
          output.residual->add(rows, values);
          output.residual->compress(VectorOperation::add);
        }
      if (request.tangent)
        output.tangent->compress(VectorOperation::add);
    }



    template <int dim>
    SelfContactTerm<dim>::SelfContactTerm(const ContactSurface<dim> &contact,
                                          const BarrierTerm<dim>    &barrier,
                                          const double step_fraction)
      : surface(contact)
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
      const auto   x     = surface.positions(*state.displacement);
      const auto   pairs = surface.candidates(x, nullptr, d_hat, true, true);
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
      for (const auto &pair : pairs)
        {
          if (pair.group != current ||
              pair.group == numbers::invalid_unsigned_int)
            {
              group.finish(local_energy);
              current = pair.group;
            }
          const auto   p  = surface.points(pair, x);
          const auto   c  = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2 = PrimitiveDistance::squared_distance<dim>(c, p);
          if (!(d2 > 0.))
            {
              defined = false;
              continue;
            }
          if (d2 >= d_hat * d_hat)
            continue;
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
            // pair's first), whose owner counts the energy.
            group.start(pair.group != numbers::invalid_unsigned_int ?
                          pair.group :
                          pair.v[0]);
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
      const auto   x      = surface.positions(*state.displacement);
      const auto  &verts  = surface.vertices();
      // A point's pairs with the surface are projected together
      // (add_global()): the DoFs of all its pairs within the radius are
      // coupled.
      unsigned int current = numbers::invalid_unsigned_int;
      for (const auto &pair : surface.candidates(x, nullptr, radius, true))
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
              if (std::find(group.begin(),
                            group.end(),
                            verts[pair.v[k]].dofs[a]) == group.end())
                group.push_back(verts[pair.v[k]].dofs[a]);
        }
    }



    template <int dim>
    double
    SelfContactTerm<dim>::feasible_step(const VectorType &u,
                                        const VectorType &d,
                                        const double      kept) const
    {
      const double least  = kept >= 0. ? kept : fraction;
      const auto   x      = surface.positions(u);
      const auto   motion = surface.positions(d, false);
      double       alpha  = 1.;
      for (const auto &pair : surface.candidates(x, &motion, 0., true))
        {
          PrimitiveDistance::PairPoints<dim> p  = surface.points(pair, x),
                                             dp = surface.points(pair, motion);
          alpha                                 = std::min(alpha,
                           PrimitiveDistance::additive_ccd<dim>(
                             pair.kind, p, dp, least, alpha));
        }
      return Utilities::MPI::min(alpha, solid.communicator);
    }



    template <int dim>
    typename SelfContactTerm<dim>::Summary
    SelfContactTerm<dim>::summary(const VectorType &u) const
    {
      Summary                       result;
      const double                  d_hat = barrier.activation_distance();
      const auto                    x     = surface.positions(u);
      PrimitiveDistance::PairEnergy e;
      // The smallest distance of the pairs within 10 d_hat, the energy and
      // the active pairs, each pair counted by the owner of its first
      // vertex.
      for (const auto &pair :
           surface.candidates(x, nullptr, 10. * d_hat, true, true))
        {
          if (!surface.owns(pair.v[0]))
            continue;
          const auto   p  = surface.points(pair, x);
          const auto   c  = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2 = PrimitiveDistance::squared_distance<dim>(c, p);
          if (!pair.correction)
            result.min_distance = std::min(result.min_distance, std::sqrt(d2));
          if (!(d2 < d_hat * d_hat))
            continue;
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
        }
      // The surfaces' force on each body: its owned vertices' forces.
      std::vector<Tensor<1, dim>> force(surface.vertices().size());
      std::vector<double>         distance;
      vertex_forces(x, force, distance);
      result.body_force.assign(solid.discretization().n_bodies,
                               Tensor<1, dim>());
      for (unsigned int v = 0; v < force.size(); ++v)
        if (surface.owns(v))
          result.body_force[surface.vertices()[v].body] += force[v];
      const MPI_Comm comm = solid.communicator;
      for (auto &f : result.body_force)
        f = Utilities::MPI::sum(f, comm);
      result.energy       = Utilities::MPI::sum(result.energy, comm);
      result.min_distance = Utilities::MPI::min(result.min_distance, comm);
      result.active       = Utilities::MPI::sum(result.active, comm);
      return result;
    }



    template <int dim>
    double
    SelfContactTerm<dim>::residual_noise(const VectorType &u) const
    {
      const double d_hat = barrier.activation_distance();
      const double kappa = barrier.stiffness();
      const auto   x     = surface.positions(u);
      double       sum   = 0.;
      for (const auto &pair : surface.candidates(x, nullptr, d_hat, true, true))
        {
          if (!surface.owns(pair.v[0]))
            continue;
          const auto   p  = surface.points(pair, x);
          const auto   c  = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2 = PrimitiveDistance::squared_distance<dim>(c, p);
          if (!(d2 > 0.) || !(d2 < d_hat * d_hat))
            continue;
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
        }
      return std::sqrt(Utilities::MPI::sum(sum, solid.communicator));
    }



    template <int dim>
    void
    SelfContactTerm<dim>::vertex_forces(const std::vector<Point<dim>> &x,
                                        std::vector<Tensor<1, dim>>   &force,
                                        std::vector<double> &distance) const
    {
      const double d_hat = barrier.activation_distance();
      distance.assign(x.size(), 10. * d_hat);
      PrimitiveDistance::PairEnergy e;
      // A rank holds every pair with a vertex it owns (candidates() with
      // only_local): its vertices' sums are complete.
      for (const auto &pair :
           surface.candidates(x, nullptr, 10. * d_hat, true, true))
        {
          const unsigned int n = PrimitiveDistance::n_points(pair.kind);
          const auto         p = surface.points(pair, x);
          const auto         c = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double d2      = PrimitiveDistance::squared_distance<dim>(c, p);
          if (!pair.correction)
            for (unsigned int k = 0; k < n; ++k)
              distance[pair.v[k]] =
                std::min(distance[pair.v[k]], std::sqrt(d2));
          if (!(d2 < d_hat * d_hat) || !(d2 > 0.))
            continue;
          PrimitiveDistance::pair_energy<dim>(pair.kind,
                                              c,
                                              p,
                                              pair.weight * barrier.stiffness(),
                                              d_hat,
                                              pair.epsilon_x,
                                              1,
                                              e);
          for (unsigned int k = 0; k < n; ++k)
            for (unsigned int a = 0; a < dim; ++a)
              force[pair.v[k]][a] -= e.gradient[k * dim + a];
        }
    }



    template <int dim>
    void
    SelfContactTerm<dim>::output_field(const VectorType &u,
                                       VectorType       &field) const
    {
      const double d_hat = barrier.activation_distance();
      for (const auto &dofs : solid.discretization().node_dofs)
        field[dofs[0]] = 10. * d_hat;
      const auto                  x     = surface.positions(u);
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
      double     closest = std::numeric_limits<double>::infinity();
      Point<dim> where_a, where_b;
      for (const auto &pair : surface.candidates(X, nullptr, d_hat, false))
        {
          const auto   p = surface.points(pair, X);
          const double d =
            std::sqrt(PrimitiveDistance::squared_distance<dim>(pair.kind, p));
          if (d < closest)
            {
              closest = d;
              where_a = p[0];
              where_b =
                p[pair.kind == PrimitiveDistance::PairKind::edge_edge ? 2 : 1];
            }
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
      if (feasible_step(rest, u, 1e-2) < 1.)
        throw InputError(
          "Initial state: the initial displacement (with the Dirichlet "
          "values of t = 0) brings the body's surface within 1 % of its "
          "distance at rest to itself, or through itself, on the way from "
          "the rest shape; self-contact cannot start from a surface that "
          "crosses itself.");
    }



    template class PairGroup<2>;
    template class PairGroup<3>;
    template class SelfContactTerm<2>;
    template class SelfContactTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
