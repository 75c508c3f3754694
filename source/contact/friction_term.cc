// Lagged smoothed Coulomb friction of the contact points against the
// rigid obstacles (IPC, Li et al. 2020, Sec. 5).

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/friction_term.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /**
       * IPC's smoothed Coulomb potential of the tangential slip @p slip
       * (normal to @p n) with the factor @p scale = mu lambda: its
       * @p energy, @p gradient and Hessian @p hessian (not projected;
       * positive semidefinite for scale > 0). The mollifier f0 (C1 at
       * y = eps): f0 = -y^3/(3 eps^2) + y^2/eps + eps/3 below eps, y above;
       * f1(y)/y = 2/eps - y/eps^2 below, 1/y above.
       */
      template <int dim>
      void
      smoothed_friction(const double             scale,
                        const Tensor<1, dim>    &n,
                        const Tensor<1, dim>    &slip,
                        const double             eps,
                        double                  &energy,
                        Tensor<1, dim>          &gradient,
                        SymmetricTensor<2, dim> &hessian)
      {
        const double            y = slip.norm();
        SymmetricTensor<2, dim> P = unit_symmetric_tensor<dim>();
        P -= symmetrize(outer_product(n, n));
        if (y < eps)
          {
            energy =
              scale * (-y * y * y / (3. * eps * eps) + y * y / eps + eps / 3.);
            const double f1_over_y = 2. / eps - y / (eps * eps);
            gradient               = scale * f1_over_y * slip;
            hessian                = scale * f1_over_y * P;
            if (y > 0.)
              hessian -= (scale / (eps * eps * y)) *
                         symmetrize(outer_product(slip, slip));
          }
        else
          {
            energy   = scale * y;
            gradient = (scale / y) * slip;
            hessian  = (scale / y) * P - (scale / (y * y * y)) *
                                          symmetrize(outer_product(slip, slip));
          }
      }
    } // namespace



    template <int dim>
    FrictionTerm<dim>::FrictionTerm(const ContactSurface<dim>  &surface,
                                    const ObstacleSet<dim>     &obstacles,
                                    const BarrierTerm<dim>     &barrier,
                                    const SelfContactTerm<dim> *self,
                                    const ContactParameters    &parameters)
      : surface(surface)
      , solid(surface.solid)
      , obstacles(obstacles.list())
      , set(obstacles)
      , barrier(barrier)
      , eps_v(parameters.friction_velocity)
      , max_lag_iterations(parameters.friction_iterations)
      , lag_tolerance(parameters.friction_tolerance)
      , self(self)
      , self_mu(parameters.self_friction)
      , body_mu(parameters.body_friction)
      , material_mu(parameters.material_friction)
    {
      // Friction by material ids names ids of the mesh.
      {
        std::set<unsigned int> ids;
        for (const auto &[pair, value] : material_mu)
          ids.insert({pair.first, pair.second});
        solid.check_material_ids(ids, "Contact/Friction by material ids");
      }
      for (const auto &o : parameters.obstacles)
        mu.push_back(o.friction);
      for (const auto &o : parameters.surface_obstacles)
        rigid_mu = rigid_mu || o.friction > 0.;
      lags.resize(surface.nodes().size() * this->obstacles.size());
    }



    template <int dim>
    std::string
    FrictionTerm<dim>::name() const
    {
      return "friction";
    }



    template <int dim>
    bool
    FrictionTerm<dim>::add_global(const Assembly::AssemblyRequest &request,
                                  const Assembly::AssemblyState   &state,
                                  double                          &local_energy,
                                  Assembly::AssemblyOutput        &output) const
    {
      set.check_motions(state.time);
      // The lag is the step's, from lag_start to lag_time: a state of a
      // time outside (the next step's predictor, before its lag) has no
      // friction, as after a restart. (Generalized-alpha's states are at
      // t1 - alpha_f dt, inside.)
      if (!(state.time > lag_start && state.time <= lag_time))
        return true;
      const VectorType       &u = *state.displacement;
      NodalContributions<dim> added(solid, request, output);
      // Lagged friction (begin_step()).
      for (unsigned int i = 0; i < surface.nodes().size(); ++i)
        for (unsigned int k = 0; k < obstacles.size(); ++k)
          {
            const Lag &lag = lags[i * obstacles.size() + k];
            if (!(lag.lambda > 0.))
              continue;
            const auto             &node   = surface.nodes()[i];
            double                  energy = 0.;
            Tensor<1, dim>          force;
            SymmetricTensor<2, dim> block;
            friction(
              lag, mu[k], surface.position(node, u), energy, force, block);
            if (request.energy)
              local_energy += energy;
            if (request.residual)
              added.add_force(node, force);
            if (request.tangent)
              added.add_block(node, block);
          }
      added.finish();
      if (!pair_friction())
        return true;
      // The collision surface's pairs: a point's pairs are one group.
      const auto         x = self->collision_surface().positions(u, state.time);
      PairGroup<dim>     group(self->collision_surface(), request, output);
      Vector<double>     gradient;
      FullMatrix<double> hessian;
      for (unsigned int l = 0; l < pair_lags.size(); ++l)
        {
          const PairLag &lag = pair_lags[l];
          if (l == 0 || lag.group != pair_lags[l - 1].group ||
              lag.group == numbers::invalid_unsigned_int)
            {
              group.finish(local_energy);
              group.start(lag.group != numbers::invalid_unsigned_int ?
                            lag.group :
                            lag.v[0]);
            }
          double                  energy = 0.;
          Tensor<1, dim>          g;
          SymmetricTensor<2, dim> h;
          smoothed_friction(
            lag.mu_lambda, lag.normal, pair_slip(lag, x), eps, energy, g, h);
          // The slip is linear in the points (beta fixed): the point k's
          // gradient is beta_k g, the block (k, l) beta_k beta_l h.
          const unsigned int n = lag.n * dim;
          gradient.reinit(n);
          hessian.reinit(n, n);
          for (unsigned int i = 0; i < n; ++i)
            {
              gradient[i] = lag.beta[i / dim] * g[i % dim];
              for (unsigned int j = 0; j < n; ++j)
                hessian(i, j) =
                  lag.beta[i / dim] * lag.beta[j / dim] * h[i % dim][j % dim];
            }
          group.add(lag.v, lag.n, energy, gradient, hessian);
        }
      group.finish(local_energy);
      group.compress();
      return true;
    }



    template <int dim>
    void
    FrictionTerm<dim>::couplings(
      const Assembly::AssemblyState &,
      const bool,
      std::vector<std::vector<types::global_dof_index>> &groups) const
    {
      if (!pair_friction())
        return;
      const auto &verts = self->collision_surface().vertices();
      for (unsigned int l = 0; l < pair_lags.size(); ++l)
        {
          const PairLag &lag = pair_lags[l];
          if (l == 0 || lag.group != pair_lags[l - 1].group ||
              lag.group == numbers::invalid_unsigned_int)
            groups.emplace_back();
          auto &group = groups.back();
          for (unsigned int k = 0; k < lag.n; ++k)
            for (unsigned int a = 0; a < dim; ++a)
              if (!self->collision_surface().is_rigid(lag.v[k]) &&
                  std::find(group.begin(),
                            group.end(),
                            verts[lag.v[k]].dofs[a]) == group.end())
                group.push_back(verts[lag.v[k]].dofs[a]);
        }
    }



    template <int dim>
    Tensor<1, dim>
    FrictionTerm<dim>::pair_slip(const PairLag                 &lag,
                                 const std::vector<Point<dim>> &x)
    {
      Tensor<1, dim> slip = -lag.start;
      for (unsigned int k = 0; k < lag.n; ++k)
        slip += lag.beta[k] * x[lag.v[k]];
      slip -= (slip * lag.normal) * lag.normal;
      return slip;
    }



    template <int dim>
    void
    FrictionTerm<dim>::lag_pairs(const std::vector<Point<dim>> &x,
                                 const std::vector<Point<dim>> &x0,
                                 std::vector<double>           &load)
    {
      const auto  &collision = self->collision_surface();
      const auto  &verts     = collision.vertices();
      const double d_hat     = barrier.activation_distance();
      pair_lags.clear();
      load.assign(verts.size(), 0.);
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      for (const auto &pair :
           collision.candidates(x, nullptr, d_hat, true, true))
        {
          const unsigned int n = PrimitiveDistance::n_points(pair.kind);
          // The pair's first vertex against its last: a surface
          // obstacle's coefficient, else by their material ids where
          // given, else one body or two.
          const auto &a = verts[pair.v[0]], &b = verts[pair.v[n - 1]];
          const auto  by_material =
            material_mu.find(std::minmax(a.material, b.material));
          const unsigned int rigid =
            std::min(a.rigid, b.rigid); // invalid_unsigned_int: none
          const double mu = rigid != numbers::invalid_unsigned_int ?
                              collision.rigid()[rigid].friction :
                              (by_material != material_mu.end() ?
                                 by_material->second :
                                 (a.body == b.body ? self_mu : body_mu));
          if (!(mu > 0.))
            continue;
          const auto   p = collision.points(pair, x);
          const auto   c = PrimitiveDistance::closest<dim>(pair.kind, p);
          const double lambda =
            PrimitiveDistance::normal_force<dim>(pair.kind,
                                                 c,
                                                 p,
                                                 pair.weight *
                                                   barrier.stiffness(),
                                                 d_hat,
                                                 pair.epsilon_x);
          if (lambda == 0.)
            continue;
          PairLag lag;
          lag.v = pair.v;
          lag.n = n;
          lag.beta =
            PrimitiveDistance::difference_coefficients<dim>(pair.kind, c, p);
          lag.mu_lambda = mu * lambda;
          lag.group     = pair.group;
          Tensor<1, dim> r;
          for (unsigned int k = 0; k < n; ++k)
            {
              r += lag.beta[k] * x[pair.v[k]];
              lag.start += lag.beta[k] * x0[pair.v[k]];
            }
          lag.normal = r / r.norm();
          if (collision.counter(pair.v, n) == rank)
            for (unsigned int k = 0; k < n; ++k)
              load[pair.v[k]] += std::abs(lag.mu_lambda * lag.beta[k]);
          pair_lags.push_back(lag);
        }
      Utilities::MPI::sum(load, solid.communicator, load);
    }



    template <int dim>
    void
    FrictionTerm<dim>::add_pair_forces(const std::vector<Point<dim>> &x,
                                       std::vector<Tensor<1, dim>> &force) const
    {
      if (!pair_friction())
        return;
      const auto        &collision = self->collision_surface();
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      for (const auto &lag : pair_lags)
        {
          double                  energy = 0.;
          Tensor<1, dim>          g;
          SymmetricTensor<2, dim> h;
          smoothed_friction(
            lag.mu_lambda, lag.normal, pair_slip(lag, x), eps, energy, g, h);
          // At a surface obstacle's vertex (owned by none) only the pairs
          // this rank counts.
          const bool counts = collision.counter(lag.v, lag.n) == rank;
          for (unsigned int k = 0; k < lag.n; ++k)
            if (counts || !collision.is_rigid(lag.v[k]))
              force[lag.v[k]] -= lag.beta[k] * g;
        }
    }



    template <int dim>
    unsigned int
    FrictionTerm<dim>::n_lagged_pairs() const
    {
      unsigned int       n = 0;
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      if (pair_friction())
        for (const auto &lag : pair_lags)
          if (self->collision_surface().counter(lag.v, lag.n) == rank)
            ++n;
      return Utilities::MPI::sum(n, solid.communicator);
    }



    template <int dim>
    void
    FrictionTerm<dim>::begin_step(const VectorType &u,
                                  const VectorType &start,
                                  const double      t0,
                                  const double      t1)
    {
      eps       = eps_v * (t1 - t0);
      lag_start = t0;
      lag_time  = t1;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          const PlacedObstacle<dim> at_start = obstacles[k].at(t0),
                                    at_end   = obstacles[k].at(t1);
          for (unsigned int i = 0; i < surface.nodes().size(); ++i)
            {
              const Point<dim> x = surface.position(surface.nodes()[i], u);
              lags[i * obstacles.size() + k] =
                lag_at(i,
                       k,
                       x,
                       at_start,
                       surface.position(surface.nodes()[i], start),
                       at_end,
                       x,
                       t0,
                       t1);
            }
        }
      // The pairs lagged at the converged state, their slips from it.
      if (pair_friction())
        {
          const auto x = self->collision_surface().positions(u, t0);
          lag_pairs(x, x, pair_load);
        }
    }



    template <int dim>
    typename FrictionTerm<dim>::Lag
    FrictionTerm<dim>::lag_at(const unsigned int         i,
                              const unsigned int         k,
                              const Point<dim>          &x,
                              const PlacedObstacle<dim> &at_x,
                              const Point<dim>          &x_normal,
                              const PlacedObstacle<dim> &at_normal,
                              const Point<dim>          &x0,
                              const double               t0,
                              const double               t1) const
    {
      Lag lag;
      if (!(mu[k] > 0.))
        return lag;
      const DistanceValue<dim> g = at_x.gap(x);
      if (!(g.value > 0.) || g.value >= barrier.activation_distance())
        return lag;
      lag.lambda = -surface.nodes()[i].weight * barrier.stiffness() *
                   barrier_derivative(g.value / barrier.activation_distance());
      const DistanceValue<dim> there = at_normal.gap(x_normal);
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
    FrictionTerm<dim>::update_lag(const VectorType &u0,
                                  const double      t0,
                                  const VectorType &u1,
                                  const double      t1)
    {
      set.check_motions(t0);
      double change = 0., largest = 0.;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          const PlacedObstacle<dim> at_end = obstacles[k].at(t1);
          for (unsigned int i = 0; i < surface.nodes().size(); ++i)
            {
              Lag             &lag = lags[i * obstacles.size() + k];
              const double     old = lag.lambda;
              const Point<dim> x1  = surface.position(surface.nodes()[i], u1);
              lag                  = lag_at(i,
                           k,
                           x1,
                           at_end,
                           x1,
                           at_end,
                           surface.position(surface.nodes()[i], u0),
                           t0,
                           t1);
              change  = std::max(change, std::abs(lag.lambda - old));
              largest = std::max(largest, std::max(lag.lambda, old));
            }
        }
      change          = Utilities::MPI::max(change, solid.communicator);
      largest         = Utilities::MPI::max(largest, solid.communicator);
      double relative = largest > 0. ? change / largest : 0.;
      // The pairs at the solution (the set may change: compared by the
      // load of each vertex, the same on all ranks).
      if (pair_friction())
        {
          const auto         &collision = self->collision_surface();
          std::vector<double> load;
          lag_pairs(collision.positions(u1, t1),
                    collision.positions(u0, t0),
                    load);
          double pair_change = 0., pair_largest = 0.;
          for (unsigned int v = 0; v < load.size(); ++v)
            {
              pair_change =
                std::max(pair_change, std::abs(load[v] - pair_load[v]));
              pair_largest =
                std::max(pair_largest, std::max(load[v], pair_load[v]));
            }
          pair_load.swap(load);
          if (pair_largest > 0.)
            relative = std::max(relative, pair_change / pair_largest);
        }
      return relative;
    }



    template <int dim>
    Tensor<1, dim>
    FrictionTerm<dim>::tangential_slip(const Lag &lag, const Point<dim> &x)
    {
      Tensor<1, dim> slip = x - lag.start - lag.obstacle_increment;
      slip -= (slip * lag.normal) * lag.normal;
      return slip;
    }



    template <int dim>
    void
    FrictionTerm<dim>::friction(const Lag               &lag,
                                const double             coefficient,
                                const Point<dim>        &x,
                                double                  &energy,
                                Tensor<1, dim>          &force,
                                SymmetricTensor<2, dim> &tangent) const
    {
      // The tangential slip relative to the obstacle, u = P (x - x_0 -
      // d_obs).
      SymmetricTensor<2, dim> H;
      smoothed_friction(coefficient * lag.lambda,
                        lag.normal,
                        tangential_slip(lag, x),
                        eps,
                        energy,
                        force,
                        H);
      tangent = SymmetricTensor<2, dim>();
      for (const auto &[value, v] : eigenvectors(H))
        if (value > 0.)
          tangent += value * symmetrize(outer_product(v, v));
    }



    template <int dim>
    double
    FrictionTerm<dim>::friction_work(const VectorType &u) const
    {
      double work = 0.;
      for (unsigned int i = 0; i < surface.nodes().size(); ++i)
        for (unsigned int k = 0; k < obstacles.size(); ++k)
          {
            const Lag &lag = lags[i * obstacles.size() + k];
            if (!(lag.lambda > 0.))
              continue;
            work +=
              mu[k] * lag.lambda *
              tangential_slip(lag, surface.position(surface.nodes()[i], u))
                .norm();
          }
      // (Before any lag, lag_time is not a time: no pairs to count. The
      // condition is the same on every rank: positions() is collective.)
      if (pair_friction() && std::isfinite(lag_time))
        {
          const auto        &collision = self->collision_surface();
          const auto         x         = collision.positions(u, lag_time);
          const unsigned int rank =
            Utilities::MPI::this_mpi_process(solid.communicator);
          for (const auto &lag : pair_lags)
            if (collision.counter(lag.v, lag.n) == rank)
              work += lag.mu_lambda * pair_slip(lag, x).norm();
        }
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    double
    FrictionTerm<dim>::rigid_work(const VectorType &u) const
    {
      // (The same on every rank: positions() is collective.)
      if (!pair_friction() || !std::isfinite(lag_time) ||
          !self->collision_surface().rigid_moves())
        return 0.;
      const auto        &collision = self->collision_surface();
      const auto         x1        = collision.positions(u, lag_time);
      auto               x0        = x1;
      const unsigned int rank =
        Utilities::MPI::this_mpi_process(solid.communicator);
      collision.place_rigid(lag_start, x0);
      // The lagged friction's gradient at the surface obstacles' vertices
      // (beta_k times its gradient in the slip) times their motion over
      // the step: the work their prescribed motion does through friction.
      double work = 0.;
      for (const auto &lag : pair_lags)
        {
          if (collision.counter(lag.v, lag.n) != rank)
            continue;
          Tensor<1, dim> moved;
          bool           rigid = false;
          for (unsigned int k = 0; k < lag.n; ++k)
            if (collision.is_rigid(lag.v[k]))
              {
                moved += lag.beta[k] * (x1[lag.v[k]] - x0[lag.v[k]]);
                rigid = true;
              }
          if (!rigid)
            continue;
          double                  energy = 0.;
          Tensor<1, dim>          g;
          SymmetricTensor<2, dim> h;
          smoothed_friction(
            lag.mu_lambda, lag.normal, pair_slip(lag, x1), eps, energy, g, h);
          work += g * moved;
        }
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    void
    FrictionTerm<dim>::traction_field(const VectorType &u,
                                      const double      t,
                                      VectorType       &field) const
    {
      const auto &nodes = surface.nodes();
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const auto      &node = nodes[i];
          const Point<dim> x    = surface.position(node, u);
          Tensor<1, dim>   traction;
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const Lag &lag = lags[i * obstacles.size() + k];
              if (!(lag.lambda > 0.))
                continue;
              double                  energy = 0.;
              Tensor<1, dim>          force;
              SymmetricTensor<2, dim> block;
              friction(lag, mu[k], x, energy, force, block);
              traction -= force / node.weight;
            }
          for (unsigned int c = 0; c < dim; ++c)
            field[node.dofs[c]] = traction[c];
        }
      // The pairs' friction on the collision surface's vertices this rank
      // owns (a rank holds every pair with a vertex of its own), per the
      // vertices' area.
      if (pair_friction())
        {
          const auto                 &collision = self->collision_surface();
          const auto                 &verts     = collision.vertices();
          const auto                  x         = collision.positions(u, t);
          std::vector<Tensor<1, dim>> force(verts.size());
          add_pair_forces(x, force);
          for (unsigned int v = 0; v < verts.size(); ++v)
            if (collision.owns(v) && verts[v].weight > 0.)
              for (unsigned int c = 0; c < dim; ++c)
                {
                  // (Read and set: an add would mix with the inserts.)
                  const double obstacles = field[verts[v].dofs[c]];
                  field[verts[v].dofs[c]] =
                    obstacles + force[v][c] / verts[v].weight;
                }
        }
    }



    template class FrictionTerm<2>;
    template class FrictionTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
