#ifndef invertible_elasticity_contact_obstacle_set_h
#define invertible_elasticity_contact_obstacle_set_h

#include <invertible_elasticity/contact/contact_parameters.h>
#include <invertible_elasticity/contact/contact_surface.h>
#include <invertible_elasticity/contact/obstacle.h>

#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * The rigid obstacles of `subsection Contact` with their motions, and
     * what they do to the contact surface (ContactSurface) apart from the
     * barrier: the largest feasible step along a Newton direction, the
     * sweep that carries the contact points through the obstacles' motion
     * over a step (continuous collision), the check that no obstacle's
     * core passes between the contact points, the check of the initial
     * state, the scale check of their placements and their surfaces for
     * the output. The barrier (BarrierTerm) and friction (FrictionTerm)
     * read the obstacles' gaps through it.
     */
    template <int dim>
    class ObstacleSet
    {
    public:
      /// The obstacles of @p parameters against @p surface, with the
      /// activation distance @p d_hat (the level the sweep keeps, the
      /// resolution of placements) and `Step fraction`.
      ObstacleSet(const ContactSurface<dim> &surface,
                  const ContactParameters   &parameters,
                  const double               d_hat);

      const std::vector<Obstacle<dim>> &
      list() const
      {
        return obstacles;
      }

      unsigned int
      size() const
      {
        return obstacles.size();
      }

      /// Every obstacle's placement at @p t exists (its motion's
      /// expressions are finite there; InputError naming the entry). Where
      /// the obstacles are placed at @p t anyway (place()), that checks
      /// the same.
      void
      check_motions(const double t) const;

      /**
       * The largest alpha in (0, 1] such that no contact point closes
       * more than `Step fraction` of its gap to any obstacle along u +
       * a d, a in [0, alpha], the obstacles held at time @p t
       * (Obstacle::feasible_step()); the minimum over the ranks.
       * Collective.
       */
      double
      feasible_step(const VectorType &u,
                    const VectorType &d,
                    const double      t) const;

      /// The sweeps of the obstacles over the step [@p t0, @p t1] (their
      /// motions checked at both ends), refined for the contact points' box
      /// at @p u0, every placement checked (check_placement()): what
      /// carry() and core_crossing() of the step share, computed once.
      /// Collective.
      std::vector<ObstacleSweep<dim>>
      step_sweeps(const VectorType &u0, const double t0, const double t1) const;

      /// What carry() found: the number of contact points it moved (all
      /// ranks), and why the step cannot be made (empty where it can): a
      /// point the obstacles' sweep cannot keep clear.
      struct Carry
      {
        unsigned int moved = 0;
        std::string  infeasible;
      };

      /**
       * The obstacles' sweep over a step from @p t0 to @p t1 (continuous
       * collision): every obstacle exists at every time of the step, not
       * only at its ends. Each contact point starts at its position in
       * @p u0 (the converged state at t0); its Dirichlet components move
       * on the straight line to their values in @p boundary (u0 with the
       * Dirichlet values of t1), its free ones only where an obstacle
       * pushes them. Over sub-steps within which no obstacle's surface
       * near the point can move farther than the point's gap above its
       * level plus half of (the level and the obstacle's thickness()),
       * bounded by ObstacleSweep, the point is projected along the
       * obstacle's normal back onto the level set g = level at the
       * sub-step's end where the gap fell below the level (pushed). The
       * level is the point's gap at t0, at most d_hat; a point within
       * d_hat at t0 also follows a receding obstacle's surface (its gap
       * kept both ways). Only the surface's motion normal to itself moves
       * a point: a spinning disc moves none, its tangential motion acts
       * through friction alone. @p increment (zero elsewhere and at
       * constrained DoFs) receives the free components' displacement.
       * A point that cannot be kept clear (fixed by a Dirichlet boundary
       * in the obstacle's way, squeezed between two obstacles, or a
       * motion too fast for 10^5 sub-steps) makes the step infeasible:
       * Carry::infeasible says which, the same on every rank. @p sweeps
       * are step_sweeps() of (@p u0, @p t0, @p t1). Collective.
       */
      Carry
      carry(const VectorType                      &u0,
            const VectorType                      &boundary,
            const std::vector<ObstacleSweep<dim>> &sweeps,
            const double                           t0,
            const double                           t1,
            VectorType                            &increment) const;

      /**
       * The obstacles' cores against the contact surface over the step
       * from (@p u0, @p t0) to (@p u1, @p t1), continuous collision of the
       * nodes' gaps' blind spot: the barrier keeps the contact points (the
       * nodes) clear, not the faces between them, so an obstacle smaller
       * than the cells can pass between two nodes. No core point of an
       * obstacle (Obstacle::core_points(), deep in its solid) may meet a
       * facet of the contact surface (ContactSurface::facets()), the body
       * moving on the straight line from u0 to u1 (the trajectory the
       * barrier's CCD assumes too), the obstacle along its sweep
       * (ObstacleSweep, its core points on the chords of its
       * sub-intervals). Returns, the same on every rank, empty where no
       * core point meets one, else which obstacle, where and when first
       * (the stepper then halves the step and, where that does not help,
       * fails the run as infeasible). @p sweeps are step_sweeps() of
       * (@p u0, @p t0, @p t1). Collective.
       */
      std::string
      core_crossing(const VectorType                      &u0,
                    const double                           t0,
                    const VectorType                      &u1,
                    const double                           t1,
                    const std::vector<ObstacleSweep<dim>> &sweeps) const;

      /// Throws InputError, on every rank, naming the obstacle and the
      /// point, where a node of the mesh (any node: an obstacle may
      /// enclose interior ones) at @p u and time @p t is on or past an
      /// obstacle, or where a point of an obstacle's solid
      /// (Obstacle::core_points()) lies in a cell of the body (an
      /// obstacle inside it between the nodes). Collective.
      void
      check_feasible(const VectorType &u, const double t) const;

      /// Throws InputError, on every rank, naming the entry of @p points
      /// (entry, point) whose point lies in a cell of the body at @p u (a
      /// surface obstacle's vertex inside the body, where no edge crosses
      /// a face: the whole part inside). Collective.
      void
      check_outside(
        const VectorType                                      &u,
        const std::vector<std::pair<std::string, Point<dim>>> &points) const;

      /// Every obstacle's placement at t = 0 resolves gaps of d_hat
      /// (check_placement()).
      void
      check_scales() const;

      /// At every node of the mesh, in component 0 of @p field (the
      /// solid's layout, locally owned entries, not compressed), the
      /// smallest gap to any obstacle at @p u and time @p t (m; negative
      /// past one).
      void
      gap_field(const VectorType &u, const double t, VectorType &field) const;

      /// The obstacles' surfaces at @p t for the output, about the contact
      /// surface's reference box.
      std::vector<SurfaceMesh<dim>>
      surfaces(const double t) const;

    private:
      /// One contact point's sweep (carry()): from @p x0, its Dirichlet
      /// components moving by @p own, the others (@p free) pushed; @p start
      /// the obstacles held at @p t0.
      bool
      sweep_point(const Point<dim>                       &x0,
                  const Tensor<1, dim>                   &own,
                  const std::array<bool, dim>            &free,
                  const std::vector<ObstacleSweep<dim>>  &sweeps,
                  const std::vector<PlacedObstacle<dim>> &start,
                  const double                            t0,
                  const double                            t1,
                  Point<dim>                             &x,
                  std::string                            &why) const;

      /// Throws InputError, naming Contact/Obstacle k (and its Centre at
      /// t > 0), where the placement @p p of obstacle @p k at @p t is too
      /// large for gaps of d_hat to be resolved in double precision.
      void
      check_placement(const unsigned int    k,
                      const Placement<dim> &p,
                      const double          t) const;

      const ContactSurface<dim>      &surface;
      const Solid::ElasticSolid<dim> &solid;
      std::vector<Obstacle<dim>>      obstacles;
      const double                    d_hat;
      /// `Step fraction`: the share of a gap a line search may close.
      const double fraction;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
