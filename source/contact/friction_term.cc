// Lagged smoothed Coulomb friction of the contact points against the
// rigid obstacles (IPC, Li et al. 2020, Sec. 5).

#include <invertible_elasticity/contact/friction_term.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>

namespace InvertibleElasticity
{
  namespace Contact
  {
    template <int dim>
    FrictionTerm<dim>::FrictionTerm(const ContactSurface<dim> &surface,
                                    const ObstacleSet<dim>    &obstacles,
                                    const BarrierTerm<dim>    &barrier,
                                    const ContactParameters   &parameters)
      : surface(surface)
      , solid(surface.solid)
      , obstacles(obstacles.list())
      , set(obstacles)
      , barrier(barrier)
      , eps_v(parameters.friction_velocity)
      , max_lag_iterations(parameters.friction_iterations)
      , lag_tolerance(parameters.friction_tolerance)
    {
      for (const auto &o : parameters.obstacles)
        mu.push_back(o.friction);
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
      return true;
    }



    template <int dim>
    void
    FrictionTerm<dim>::begin_step(const VectorType &u,
                                  const VectorType &start,
                                  const double      t0,
                                  const double      t1)
    {
      eps = eps_v * (t1 - t0);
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
      change  = Utilities::MPI::max(change, solid.communicator);
      largest = Utilities::MPI::max(largest, solid.communicator);
      return largest > 0. ? change / largest : 0.;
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
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    void
    FrictionTerm<dim>::traction_field(const VectorType &u,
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
    }



    template class FrictionTerm<2>;
    template class FrictionTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
