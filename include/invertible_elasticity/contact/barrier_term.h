#ifndef invertible_elasticity_contact_barrier_term_h
#define invertible_elasticity_contact_barrier_term_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/contact/contact_parameters.h>
#include <invertible_elasticity/contact/obstacle_set.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * The barrier of contact with rigid obstacles as a term of the one
     * assembler: the barrier energy of Incremental Potential Contact (Li et
     * al. 2020),
     * \f$B(u) = \sum_i \sum_k w_i \kappa \hat d\, b(g_k(x_i)/\hat d)\f$,
     * over the contact points x_i = X_i + u_i of the ContactSurface (with
     * its area weights w_i) and the obstacles k of the ObstacleSet, with
     * the gaps g_k of Obstacle::gap() at the state's time.
     *
     * The residual at node i is \f$w_i \kappa b'(s) \nabla g\f$, s =
     * g/d_hat; its tangent block \f$w_i \kappa (b''(s)/\hat d\, \nabla g
     * \nabla g^T + b'(s) \nabla^2 g)\f$ is projected to positive
     * semidefinite (its negative eigenvalues clamped: b' < 0, so a convex
     * obstacle's curvature makes the second part negative), so that the
     * tangent stays SPD for CG and AMG. Nothing is added at constrained
     * DoFs. The term is undefined (the assembler reports it) where a point
     * is on or past an obstacle; the line search never goes there
     * (ObstacleSet::feasible_step()).
     *
     * The barrier stiffness kappa is the term's state: `Adaptive barrier
     * stiffness` doubles it between steps (adapt_stiffness(), called by
     * the contact step hook), and a checkpoint keeps it.
     */
    template <int dim>
    class BarrierTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      BarrierTerm(const ContactSurface<dim> &surface,
                  const ObstacleSet<dim>    &obstacles,
                  const ContactParameters   &parameters,
                  const double               d_hat);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

      /// The barrier at a state.
      struct Summary
      {
        double       energy  = 0.;
        double       min_gap = std::numeric_limits<double>::infinity();
        unsigned int active  = 0;
        /// The barrier's force of each obstacle on the body (N; normal
        /// to the obstacle, friction not included).
        std::vector<Tensor<1, dim>> force;
      };

      /// Collective.
      Summary
      summary(const VectorType &u, const double t) const;

      /// The work the moving obstacles did on the body over the step from
      /// (@p u0, @p t0) to (@p u1, @p t1): the power of the barrier's
      /// force on each node, moving with the obstacle's material point
      /// there (F . v_obs = dB/dt at fixed x: only the surface's normal
      /// motion does work, a frictionless spinning disc none), by the
      /// trapezoidal rule over the step's two ends (zero for fixed
      /// obstacles, whose barrier energy is a potential of x alone; a
      /// force that jumps within a step, an impact, is integrated only to
      /// first order). Collective.
      double
      obstacle_work(const VectorType &u0,
                    const double      t0,
                    const VectorType &u1,
                    const double      t1) const;

      /// The round-off of the barrier's part of the residual at @p u and
      /// time @p t (N, all ranks): each active point's barrier stiffness
      /// w kappa b''(s) / d_hat times the round-off of its gap, 4 eps |y|
      /// (y the point in the obstacle's frame), summed in the l2 sense.
      /// Collective.
      double
      residual_noise(const VectorType &u, const double t) const;

      /// At the contact points, in component 1 of @p field (locally owned
      /// entries, not compressed), the contact pressure: the barrier's
      /// normal force per boundary area, the sum of kappa (-b'(g/d_hat))
      /// over the obstacles within d_hat (Pa; positive exactly where the
      /// point is active).
      void
      pressure_field(const VectorType &u,
                     const double      t,
                     VectorType       &field) const;

      double
      stiffness() const
      {
        return kappa;
      }

      /// kappa at the start of the current step, before adapt_stiffness().
      double
      step_start_stiffness() const
      {
        return start_kappa;
      }

      double
      activation_distance() const
      {
        return d_hat;
      }

      /**
       * `Adaptive barrier stiffness` at the start of a step from the
       * accepted state (@p u, @p t): kappa doubles (to at most the
       * maximum) where the smallest gap of @p u is below `Adaptive gap
       * fraction` times d_hat and below the smallest gap of the state of
       * the call before (IPC, Li et al. 2020, Sec. 4.3: there between
       * Newton iterations, here between steps, so that every step
       * minimizes one energy; a step retried from the same state finds no
       * smaller gap). Returns the barrier energy the doubling added at
       * @p u (J; 0 without one), work done on the body for the energy
       * balance. Nothing without the option. With self-contact, its
       * barrier energy at @p u @p other_energy and its smallest distance
       * @p other_min_gap count as the obstacles' do (one kappa for both).
       * Collective.
       */
      double
      adapt_stiffness(
        const VectorType &u,
        const double      t,
        const double      other_energy = 0.,
        const double other_min_gap = std::numeric_limits<double>::infinity());

      /// The smallest gap of the state of the last adapt_stiffness() (-1:
      /// none yet), for checkpoints.
      double
      previous_min_gap() const
      {
        return std::isfinite(last_min_gap) ? last_min_gap : -1.;
      }

      /// A restart's kappa and previous_min_gap(): throws InputError where
      /// @p stiffness is not one the run could have reached (the initial
      /// kappa without the option; a doubling of it up to the maximum with
      /// it).
      void
      restore_stiffness(const double stiffness, const double min_gap);

      /// Throws InputError where kappa (or the maximum of the adaptive
      /// one) makes the tangent singular in double precision or kappa
      /// d_hat times the surface's area overflows.
      void
      check_scales() const;

    private:
      const ContactSurface<dim>        &surface;
      const Solid::ElasticSolid<dim>   &solid;
      const std::vector<Obstacle<dim>> &obstacles;
      const ObstacleSet<dim>           &set;
      double                            kappa = 0.;
      const double                      d_hat;
      const bool                        adaptive;
      const double                      gap_fraction;
      const double                      initial_kappa;
      /// kappa at the start of the step (before adapt_stiffness()): the
      /// force the state was solved with, for obstacle_work().
      double       start_kappa;
      const double maximum_kappa;
      double       last_min_gap = std::numeric_limits<double>::infinity();
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
