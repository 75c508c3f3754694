// The barrier of Incremental Potential Contact on the contact points
// against the rigid obstacles, and its adaptive stiffness.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/barrier_term.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parallel.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// The gap of every contact point to every obstacle, node by node
      /// (entry node * placed.size() + obstacle), on the threads of
      /// Finite element/Threads: each entry is computed alone, so the
      /// values are those of one thread; what is summed from them is summed
      /// afterwards in the nodes' order.
      template <int dim>
      std::vector<double>
      gap_values(const ContactSurface<dim>              &surface,
                 const std::vector<PlacedObstacle<dim>> &placed,
                 const VectorType                       &u)
      {
        const auto         &nodes = surface.nodes();
        const std::size_t   n     = placed.size();
        std::vector<double> gaps(nodes.size() * n);
        parallel::apply_to_subranges(
          std::size_t(0),
          nodes.size(),
          [&](const std::size_t begin, const std::size_t end) {
            for (std::size_t k = begin; k < end; ++k)
              {
                const Point<dim> x = surface.position(nodes[k], u);
                for (std::size_t j = 0; j < n; ++j)
                  gaps[k * n + j] = placed[j].gap_value(x);
              }
          },
          64);
        return gaps;
      }
    } // namespace



    template <int dim>
    BarrierTerm<dim>::BarrierTerm(const ContactSurface<dim> &surface,
                                  const ObstacleSet<dim>    &obstacles,
                                  const ContactParameters   &parameters,
                                  const double               d_hat)
      : surface(surface)
      , solid(surface.solid)
      , obstacles(obstacles.list())
      , set(obstacles)
      , kappa(parameters.barrier_stiffness > 0. ?
                parameters.barrier_stiffness :
                solid.materials().max_youngs_modulus())
      , d_hat(d_hat)
      , adaptive(parameters.adaptive_stiffness)
      , gap_fraction(parameters.adaptive_gap_fraction)
      , initial_kappa(kappa)
      , start_kappa(kappa)
      , maximum_kappa(parameters.maximum_barrier_stiffness > 0. ?
                        parameters.maximum_barrier_stiffness :
                        1e4 * kappa)
    {}



    template <int dim>
    std::string
    BarrierTerm<dim>::name() const
    {
      return "contact";
    }



    template <int dim>
    bool
    BarrierTerm<dim>::add_global(const Assembly::AssemblyRequest &request,
                                 const Assembly::AssemblyState   &state,
                                 double                          &local_energy,
                                 Assembly::AssemblyOutput        &output) const
    {
      const VectorType       &u       = *state.displacement;
      bool                    defined = true;
      NodalContributions<dim> added(solid, request, output);
      const auto              placed = place(obstacles, state.time);
      const auto              gaps   = gap_values(surface, placed, u);
      const auto             &nodes  = surface.nodes();
      for (std::size_t k = 0; k < nodes.size(); ++k)
        {
          const auto      &node = nodes[k];
          const Point<dim> x    = surface.position(node, u);
          for (std::size_t j = 0; j < placed.size(); ++j)
            {
              const PlacedObstacle<dim> &obstacle = placed[j];
              const double               g        = gaps[k * placed.size() + j];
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
              const DistanceValue<dim> gap = obstacle.gap(x);
              const double             b1  = barrier_derivative(s);
              if (request.residual)
                added.add_force(node,
                                (node.weight * kappa * b1) * gap.gradient);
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
                  added.add_block(node, projected);
                }
            }
        }
      added.finish();
      return defined;
    }



    template <int dim>
    double
    BarrierTerm<dim>::residual_noise(const VectorType &u, const double t) const
    {
      double      sum    = 0.;
      const auto  placed = place(obstacles, t);
      const auto  gaps   = gap_values(surface, placed, u);
      const auto &nodes  = surface.nodes();
      for (std::size_t k = 0; k < nodes.size(); ++k)
        {
          const auto      &node = nodes[k];
          const Point<dim> x    = surface.position(node, u);
          for (std::size_t j = 0; j < placed.size(); ++j)
            {
              const PlacedObstacle<dim> &obstacle = placed[j];
              const double               g        = gaps[k * placed.size() + j];
              if (!(g > 0.) || g >= d_hat)
                continue;
              const double stiffness = node.weight * kappa *
                                       barrier_second_derivative(g / d_hat) /
                                       d_hat;
              const double round_off = 4. *
                                       std::numeric_limits<double>::epsilon() *
                                       (x - obstacle.frame().centre).norm();
              sum += Utilities::fixed_power<2>(stiffness * round_off);
            }
        }
      return std::sqrt(Utilities::MPI::sum(sum, solid.communicator));
    }



    template <int dim>
    double
    BarrierTerm<dim>::obstacle_work(const VectorType &u0,
                                    const double      t0,
                                    const VectorType &u1,
                                    const double      t1) const
    {
      double work = 0.;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          if (!obstacles[k].moving())
            continue;
          // The barrier's power at (x, t): its force on the body times the
          // velocity of the obstacle's material point at x.
          const PlacedObstacle<dim> at_start = obstacles[k].at(t0),
                                    at_end   = obstacles[k].at(t1);
          const auto power = [&](const PlacedObstacle<dim> &obstacle,
                                 const Point<dim>          &x,
                                 const double               t,
                                 const double               stiffness) {
            const DistanceValue<dim> g = obstacle.gap(x);
            if (!(g.value > 0.) || g.value >= d_hat)
              return 0.;
            return -stiffness * barrier_derivative(g.value / d_hat) *
                   (g.gradient * obstacles[k].velocity(x, t));
          };
          for (const auto &node : surface.nodes())
            {
              const Point<dim> x0 = surface.position(node, u0),
                               x1 = surface.position(node, u1);
              // At the step's start the force of the kappa the state was
              // solved with: a kappa doubled at the start (Adaptive barrier
              // stiffness, its energy jump booked apart) pushes the body
              // off within the step, so that its force at the start is no
              // trapezoid's end (the balance was off by 3 % of the work).
              work += node.weight * 0.5 * (t1 - t0) *
                      (power(at_start, x0, t0, start_kappa) +
                       power(at_end, x1, t1, kappa));
            }
        }
      return Utilities::MPI::sum(work, solid.communicator);
    }



    template <int dim>
    typename BarrierTerm<dim>::Summary
    BarrierTerm<dim>::summary(const VectorType &u, const double t) const
    {
      Summary result;
      result.force.resize(obstacles.size());
      unsigned int active = 0;
      const auto   placed = place(obstacles, t);
      const auto   gaps   = gap_values(surface, placed, u);
      const auto  &nodes  = surface.nodes();
      for (std::size_t n = 0; n < nodes.size(); ++n)
        {
          const auto      &node = nodes[n];
          const Point<dim> x    = surface.position(node, u);
          for (unsigned int k = 0; k < obstacles.size(); ++k)
            {
              const double g = gaps[n * placed.size() + k];
              result.min_gap = std::min(result.min_gap, g);
              if (!(g > 0.) || g >= d_hat)
                continue;
              ++active;
              const double s = g / d_hat;
              result.energy += node.weight * kappa * d_hat * barrier(s);
              result.force[k] -= node.weight * kappa * barrier_derivative(s) *
                                 placed[k].gap(x).gradient;
            }
        }
      const MPI_Comm comm = solid.communicator;
      result.energy       = Utilities::MPI::sum(result.energy, comm);
      result.min_gap      = Utilities::MPI::min(result.min_gap, comm);
      result.active       = Utilities::MPI::sum(active, comm);
      for (auto &f : result.force)
        for (unsigned int c = 0; c < dim; ++c)
          f[c] = Utilities::MPI::sum(f[c], comm);
      return result;
    }



    template <int dim>
    double
    BarrierTerm<dim>::adapt_stiffness(const VectorType &u,
                                      const double      t,
                                      const double      other_energy,
                                      const double      other_min_gap)
    {
      start_kappa = kappa;
      if (!adaptive)
        return 0.;
      Summary now = summary(u, t);
      now.energy += other_energy;
      now.min_gap  = std::min(now.min_gap, other_min_gap);
      double added = 0.;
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
    BarrierTerm<dim>::restore_stiffness(const double stiffness,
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
    BarrierTerm<dim>::check_scales() const
    {
      if (kappa > 1e12 * solid.materials().max_youngs_modulus())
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
          else if (maximum_kappa >
                   1e12 * solid.materials().max_youngs_modulus())
            text << "Contact/Maximum barrier stiffness: " << maximum_kappa
                 << " Pa (0 stands for 1e4 times the barrier stiffness) is "
                    "more than 1e12 times the largest Young's modulus, which "
                    "makes the tangent singular to double precision.";
          if (!text.str().empty())
            throw InputError(text.str());
        }
      // The largest kappa the run may reach.
      const double top  = adaptive ? maximum_kappa : kappa;
      const double area = std::pow(surface.extent(), dim - 1.);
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
    }



    template <int dim>
    void
    BarrierTerm<dim>::pressure_field(const VectorType &u,
                                     const double      t,
                                     VectorType       &field) const
    {
      const auto placed = place(obstacles, t);
      for (const auto &node : surface.nodes())
        {
          const Point<dim> x        = surface.position(node, u);
          double           pressure = 0.;
          for (const PlacedObstacle<dim> &obstacle : placed)
            {
              const double g = obstacle.gap_value(x);
              if (g > 0. && g < d_hat)
                pressure -= kappa * barrier_derivative(g / d_hat);
            }
          field[node.dofs[1]] = pressure;
        }
    }



    template class BarrierTerm<2>;
    template class BarrierTerm<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
