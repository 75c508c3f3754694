#ifndef invertible_elasticity_contact_friction_term_h
#define invertible_elasticity_contact_friction_term_h

#include <invertible_elasticity/contact/barrier_term.h>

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
     * blocks are projected to positive semidefinite.
     */
    template <int dim>
    class FrictionTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      FrictionTerm(const ContactSurface<dim> &surface,
                   const ObstacleSet<dim>    &obstacles,
                   const BarrierTerm<dim>    &barrier,
                   const ContactParameters   &parameters);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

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
       * any; all ranks). Collective.
       */
      double
      update_lag(const VectorType &u0,
                 const double      t0,
                 const VectorType &u1,
                 const double      t1);

      /// The friction work of the step to @p u (the sum of mu lambda |slip|
      /// over the lagged pairs: the energy friction dissipates, J).
      /// Collective.
      double
      friction_work(const VectorType &u) const;

      /// At the contact points, in @p field (locally owned entries, not
      /// compressed), the lagged friction's force on the body per boundary
      /// area at @p u (Pa).
      void
      traction_field(const VectorType &u, VectorType &field) const;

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
      /// eps_v times the step.
      double eps = 0.;
      /// Per node and obstacle (node-major).
      std::vector<Lag> lags;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
