#ifndef invertible_elasticity_contact_friction_term_h
#define invertible_elasticity_contact_friction_term_h

#include <invertible_elasticity/contact/barrier_term.h>
#include <invertible_elasticity/contact/self_contact_term.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * Lagged smoothed Coulomb friction against the rigid obstacles (IPC,
     * Li et al. 2020, Sec. 5) as a term of the one assembler: each contact
     * point within d_hat of an obstacle with a friction coefficient mu
     * (`Contact/Obstacle k/Friction coefficient`) has, for the step, a
     * lagged normal force lambda = -w kappa b'(s) of the BarrierTerm and a
     * normal n, and the step's energy has the friction potential
     * \f$\sum \mu\lambda f_0(|P(x - x_0 - d_{obs})|)\f$, P = I - n n^T,
     * f_0 IPC's mollified |y| with eps = eps_v (t1 - t0) (`Friction
     * velocity`), x_0 the point's position at the step's start and d_obs
     * the obstacle surface's slide under it over the step. Its tangent
     * blocks are projected to positive semidefinite. The lag of a step
     * acts at states of the step's times only, (t0, t1]: the next step's
     * predictor, assembled before its lag, has none, as after a restart.
     *
     * With self-contact (@p self) and a coefficient for it (`Self friction
     * coefficient` between two parts of one body, `Body-body friction
     * coefficient` between two bodies: the bodies of the surface's
     * vertices; before them `Friction by material ids`, by the material
     * ids of the pair's first and last vertices), each pair of the collision
     * surface within d_hat at the lag has the same potential on its relative
     * slip: with beta the coefficients of its closest points' difference r
     * (PrimitiveDistance::difference_coefficients(), at the lag) and n =
     * r/|r|, the slip of the pair's points x is \f$P(\sum_k \beta_k (x_k -
     * x_{0,k}))\f$, P = I - n n^T (IPC's tangent bases span that plane, for
     * every pair type), and lambda = PrimitiveDistance::normal_force() (the
     * inclusion-exclusion terms with their negative weights, so a point over
     * an edge or a vertex has the normal force of one face). The friction of a
     * point's pairs is one group (PairGroup: its Hessian projected as a
     * whole, assembled by the owners of the rows), an edge-edge pair's
     * another.
     */
    template <int dim>
    class FrictionTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      /// @p self: self-contact, or null.
      FrictionTerm(const ContactSurface<dim>  &surface,
                   const ObstacleSet<dim>     &obstacles,
                   const BarrierTerm<dim>     &barrier,
                   const SelfContactTerm<dim> *self,
                   const ContactParameters    &parameters);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

      /// The DoFs of the lagged pairs of the collision surface (their
      /// groups, as add_global() assembles them; the lag's, whatever the
      /// state).
      void
      couplings(const Assembly::AssemblyState                     &state,
                const bool                                         margin,
                std::vector<std::vector<types::global_dof_index>> &groups)
        const override;

      /**
       * The lag of the step from @p t0 to @p t1 from the state @p u
       * (collective): each pair's normal force and normal (at its
       * position in @p start, the step's first state, at t1: the normal of
       * the surface the point slides on during the step), its position
       * x_0 and the obstacle's displacement d_obs of that point over the
       * step, (t1 - t0) times the velocity of the obstacle's material
       * point at x_0 at the step's middle (a spinning disc's surface
       * slides by omega r (t1 - t0) under it, whatever the angle it turns
       * by).
       */
      void
      begin_step(const VectorType &u,
                 const VectorType &start,
                 const double      t0,
                 const double      t1);

      /**
       * The lagging loop of friction (IPC, Sec. 5; PolyFEM's friction
       * iterations): the normal force and normal of every pair taken
       * again at the step's solution @p u1 at @p t1 (pairs that came into
       * contact during the step gain friction), the slip still measured
       * from the step's start @p u0 at @p t0. Returns the largest change
       * of a normal force relative to the largest normal force (0 without
       * any; all ranks); for the collision surface's pairs, whose set may
       * change, of the sum of mu lambda |beta_k| at a vertex relative to
       * the largest such sum, the larger of the two. Collective.
       */
      double
      update_lag(const VectorType &u0,
                 const double      t0,
                 const VectorType &u1,
                 const double      t1);

      /// The friction work of the step to @p u (the sum of mu lambda |slip|
      /// over the lagged pairs, at the lag's end time: the energy friction
      /// dissipates, J).
      /// Collective.
      double
      friction_work(const VectorType &u) const;

      /// The work the surface obstacles' prescribed motion does through
      /// the lagged pairs' friction over the step to @p u (J): the friction
      /// energy's gradient at their vertices at the step's end times their
      /// motion over the step (a conveyor's belt accelerating a block puts
      /// in its kinetic energy and the dissipation). Collective.
      double
      rigid_work(const VectorType &u) const;

      /// At the contact points, in @p field (locally owned entries, not
      /// compressed), the lagged friction's force on the body per boundary
      /// area at @p u and time @p t (Pa). Collective.
      void
      traction_field(const VectorType &u,
                     const double      t,
                     VectorType       &field) const;

      /// Per vertex of the collision surface at the positions @p x, the
      /// lagged pairs' friction force on it (N), added to @p force:
      /// complete at the vertices this rank owns; at a surface obstacle's
      /// vertices the pairs this rank counts (CollisionSurface::counter()).
      void
      add_pair_forces(const std::vector<Point<dim>> &x,
                      std::vector<Tensor<1, dim>>   &force) const;

      /// The number of lagged pairs of the collision surface (self- and
      /// body-body friction; all ranks). Collective.
      unsigned int
      n_lagged_pairs() const;

      /// Friction iterations per step and their tolerance (Contact/
      /// Friction iterations, Friction tolerance).
      unsigned int
      iterations() const
      {
        return max_lag_iterations;
      }
      double
      tolerance() const
      {
        return lag_tolerance;
      }

    private:
      /// A pair's lag: its normal force, normal, start and the obstacle
      /// surface's slide over the step.
      struct Lag
      {
        double         lambda = 0.;
        Tensor<1, dim> normal;
        Point<dim>     start;
        Tensor<1, dim> obstacle_increment;
      };

      /// The lag of node @p i and obstacle @p k at @p x (the obstacle held
      /// at its time: @p at_x), its normal at @p x_normal (@p at_normal),
      /// the slide from @p x0 over [@p t0, @p t1].
      Lag
      lag_at(const unsigned int         i,
             const unsigned int         k,
             const Point<dim>          &x,
             const PlacedObstacle<dim> &at_x,
             const Point<dim>          &x_normal,
             const PlacedObstacle<dim> &at_normal,
             const Point<dim>          &x0,
             const double               t0,
             const double               t1) const;

      /// P (x - x_0 - d_obs).
      static Tensor<1, dim>
      tangential_slip(const Lag &lag, const Point<dim> &x);

      /// The friction potential of @p lag with coefficient @p mu at @p x,
      /// its force (the residual's part) and its projected tangent block.
      void
      friction(const Lag               &lag,
               const double             mu,
               const Point<dim>        &x,
               double                  &energy,
               Tensor<1, dim>          &force,
               SymmetricTensor<2, dim> &tangent) const;

      /// A pair of the collision surface's lag: its vertices, the
      /// coefficients of its closest points' difference, its normal, that
      /// difference at the step's start, its normal force (negative for
      /// an inclusion-exclusion term) times mu, and the first vertex of
      /// its group (PairGroup).
      struct PairLag
      {
        std::array<unsigned int, 4> v;
        unsigned int                n = 0;
        std::array<double, 4>       beta;
        Tensor<1, dim>              normal;
        Tensor<1, dim>              start;
        double                      mu_lambda = 0.;
        unsigned int                group     = 0;
      };

      /// The pairs' lags at the positions @p x, their slips measured from
      /// @p x0; per collision-surface vertex, the sum of |mu lambda beta|
      /// of the pairs whose group this rank counts, in @p load (to compare
      /// two lags, update_lag()).
      void
      lag_pairs(const std::vector<Point<dim>> &x,
                const std::vector<Point<dim>> &x0,
                std::vector<double>           &load);

      /// Whether pairs of the collision surface have friction.
      bool
      pair_friction() const
      {
        bool by_material = false;
        for (const auto &[ids, mu] : material_mu)
          by_material = by_material || mu > 0.;
        return self != nullptr &&
               (self_mu > 0. || body_mu > 0. || by_material || rigid_mu);
      }

      /// Whether a surface obstacle has a friction coefficient above 0.
      bool rigid_mu = false;

      /// A lagged pair's relative slip at @p x.
      static Tensor<1, dim>
      pair_slip(const PairLag &lag, const std::vector<Point<dim>> &x);

      const ContactSurface<dim>        &surface;
      const Solid::ElasticSolid<dim>   &solid;
      const std::vector<Obstacle<dim>> &obstacles;
      const ObstacleSet<dim>           &set;
      const BarrierTerm<dim>           &barrier;
      /// Per obstacle.
      std::vector<double> mu;
      const double        eps_v;
      const unsigned int  max_lag_iterations;
      const double        lag_tolerance;
      /// eps_v times the step, and the step's times (add_global() adds
      /// friction at states of times in (lag_start, lag_time] only).
      double eps       = 0.;
      double lag_start = std::numeric_limits<double>::quiet_NaN();
      double lag_time  = std::numeric_limits<double>::quiet_NaN();
      /// Per node and obstacle (node-major).
      std::vector<Lag> lags;
      /// Self-contact (or null), its coefficients of one body and of two.
      const SelfContactTerm<dim> *self;
      const double                self_mu;
      const double                body_mu;
      /// Friction by material ids (ContactParameters::material_friction).
      const std::map<std::pair<unsigned int, unsigned int>, double> material_mu;
      /// The lagged pairs of this rank (those with a vertex it owns), a
      /// point's pairs one after another.
      std::vector<PairLag> pair_lags;
      /// Per collision-surface vertex, the lag's sum of |mu lambda beta|
      /// (all ranks').
      std::vector<double> pair_load;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
