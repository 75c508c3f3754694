#ifndef invertible_elasticity_contact_contact_term_h
#define invertible_elasticity_contact_contact_term_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/contact/contact_parameters.h>
#include <invertible_elasticity/contact/obstacle.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solid
  {
    template <int dim>
    class ElasticSolid;
  }

  namespace Contact
  {
    using VectorType = TrilinosWrappers::MPI::Vector;

    /**
     * Contact with rigid obstacles as a term of the one assembler: the
     * barrier energy of Incremental Potential Contact (Li et al. 2020),
     * \f$B(u) = \sum_i \sum_k w_i \kappa \hat d\, b(g_k(x_i)/\hat d)\f$,
     * over the contact points x_i = X_i + u_i (the support points of the
     * boundary's nodes, `Contact/Boundary ids`) and the obstacles k, with
     * the gaps g_k of Obstacle::gap() at the state's time. The weights w_i
     * are the nodes' shares of the boundary area: each boundary face's area
     * split in proportion to the diagonal of its face mass matrix (the
     * lumping of Hinton, Rock and Zienkiewicz 1976), positive for every
     * Lagrange element here (Q1, Q2, P1, P2: the diagonal entries of a mass
     * matrix are integrals of squares), so every node of a touching face
     * feels the barrier, P2's vertices included (whose row sums vanish).
     *
     * The residual at node i is \f$w_i \kappa b'(s) \nabla g\f$, s =
     * g/d_hat; its tangent block \f$w_i \kappa (b''(s)/\hat d\, \nabla g
     * \nabla g^T + b'(s) \nabla^2 g)\f$ is projected to positive
     * semidefinite (its negative eigenvalues clamped: b' < 0, so a convex
     * obstacle's curvature makes the second part negative), so that the
     * tangent stays SPD for CG and AMG. Nothing is added at constrained
     * DoFs. The term is undefined (the assembler reports it) where a point
     * is on or past an obstacle; the line search never goes there
     * (feasible_step()).
     */
    template <int dim>
    class ContactTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      ContactTerm(const Solid::ElasticSolid<dim> &solid,
                  const ContactParameters        &parameters);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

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
       * Carry::infeasible says which, the same on every rank. Throws
       * InputError, naming the entry, where an obstacle's placement within
       * the step is too large for its gaps to be resolved
       * (check_placement()). Collective.
       */
      Carry
      carry(const VectorType &u0,
            const VectorType &boundary,
            const double      t0,
            const double      t1,
            VectorType       &increment) const;

      /**
       * Lagged smoothed Coulomb friction (IPC, Li et al. 2020, Sec. 5):
       * for the step from @p t0 to @p t1 from the state @p u (collective),
       * each node within d_hat of an obstacle with a friction coefficient
       * mu keeps its normal force lambda = -w kappa b'(s) and its normal n
       * (at its position in @p start, the step's first state, at t1: the
       * normal of the surface the point slides on during the step), its
       * position x_0 and the obstacle's displacement d_obs of that point
       * over the step, (t1 - t0) times the velocity of the obstacle's
       * material point at x_0 at the step's middle (a spinning disc's
       * surface slides by omega r (t1 - t0) under it, whatever the angle
       * it turns by). The
       * step's energy then has the friction potential
       * \f$\sum \mu\lambda f_0(|P(x - x_0 - d_{obs})|)\f$, P = I - n n^T,
       * f_0 IPC's mollified |y| with eps = eps_v (t1 - t0).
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

      /// Friction iterations per step and their tolerance (Contact/
      /// Friction iterations, Friction tolerance).
      unsigned int
      friction_iterations() const
      {
        return max_lag_iterations;
      }
      double
      friction_tolerance() const
      {
        return lag_tolerance;
      }

      /// The per-step statistics: line searches whose feasible step was
      /// below 1 (note_clipped(), called by the nonlinear problem), the
      /// friction work of the step (friction_work()) and the friction
      /// iterations taken; reset by start_step_statistics().
      void
      start_step_statistics() const
      {
        clipped_searches = 0;
        step_friction    = 0.;
        lag_updates      = 0;
      }
      void
      note_clipped() const
      {
        ++clipped_searches;
      }
      void
      note_lag_update() const
      {
        ++lag_updates;
      }

      /// The friction work of the step to @p u (the sum of mu lambda |slip|
      /// over the lagged pairs: the energy friction dissipates, J).
      /// Collective.
      double
      friction_work(const VectorType &u) const;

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

      bool
      has_friction() const
      {
        return any_friction;
      }

      /// The round-off of the barrier's part of the residual at @p u and
      /// time @p t (N, all ranks): each active point's barrier stiffness
      /// w kappa b''(s) / d_hat times the round-off of its gap, 4 eps |y|
      /// (y the point in the obstacle's frame), summed in the l2 sense.
      /// Collective.
      double
      residual_noise(const VectorType &u, const double t) const;

      /**
       * The obstacles' cores against the contact surface over the step
       * from (@p u0, @p t0) to (@p u1, @p t1), continuous collision of the
       * nodes' gaps' blind spot: the barrier keeps the contact points (the
       * nodes) clear, not the faces between them, so an obstacle smaller
       * than the cells can pass between two nodes. No core point of an
       * obstacle (Obstacle::core_points(), deep in its solid) may meet a
       * facet of the contact surface: each boundary face of `Contact/
       * Boundary ids` through its nodes (split into segments in 2D, into
       * triangles in 3D, along the grid of its nodes: a Q2 face into
       * four, a P2 face into four), the body moving on the straight line
       * from u0 to u1 (the trajectory the barrier's CCD assumes too), the
       * obstacle along its sweep (ObstacleSweep, its core points on the
       * chords of its sub-intervals). Returns, the same on every rank,
       * empty where no core point meets one, else which obstacle, where
       * and when first (the stepper then halves the step and, where that
       * does not help, fails the run as infeasible). Collective.
       */
      std::string
      core_crossing(const VectorType &u0,
                    const double      t0,
                    const VectorType &u1,
                    const double      t1) const;

      /// Throws InputError, on every rank, naming the obstacle and the
      /// point, where a node of the mesh (any node: an obstacle may
      /// enclose interior ones) at @p u and time @p t is on or past an
      /// obstacle, or where a point of an obstacle's solid
      /// (Obstacle::core_points()) lies in a cell of the body (an
      /// obstacle inside it between the nodes). Collective.
      void
      check_feasible(const VectorType &u, const double t) const;

      /// What the output reports of a state.
      struct Summary
      {
        double       energy  = 0.;
        double       min_gap = std::numeric_limits<double>::infinity();
        unsigned int active  = 0;
        /// The barrier's force of each obstacle on the body (N; normal
        /// to the obstacle, friction not included).
        std::vector<Tensor<1, dim>> force;
        /// kappa (Pa), the line searches clipped by the feasible step in
        /// the last step, its friction work (J) and friction iterations.
        double       kappa               = 0.;
        unsigned int clipped             = 0;
        double       friction_work       = 0.;
        unsigned int friction_iterations = 0;
      };

      /// Collective.
      Summary
      summary(const VectorType &u, const double t) const;

      /**
       * The contact fields of the output at @p u and time @p t, in two
       * vectors of the solid's layout (locally owned entries, compressed;
       * zero elsewhere). @p scalars holds, at every node of the mesh, in
       * component 0 the smallest gap to any obstacle (m; negative past
       * one), and at the contact points, in component 1, the contact
       * pressure: the barrier's normal force per boundary area, the sum
       * of kappa (-b'(g/d_hat)) over the obstacles within d_hat (Pa;
       * positive exactly where the point is active). @p friction holds at
       * the contact points the lagged friction's force on the body per
       * boundary area (Pa; the step's lag, begin_step(), evaluated at @p
       * u). Collective.
       */
      void
      output_fields(const VectorType &u,
                    const double      t,
                    VectorType       &scalars,
                    VectorType       &friction) const;

      double
      stiffness() const
      {
        return kappa;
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
       * balance. Nothing without the option. Collective.
       */
      double
      adapt_stiffness(const VectorType &u, const double t);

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
      double
      activation_distance() const
      {
        return d_hat;
      }
      /// Refuse, naming the entry, a barrier whose energy would overflow a
      /// double (kappa d_hat times the boundary's area above 1e297: every
      /// energy evaluation would be infinite) or whose stiffness exceeds
      /// 1e12 times the largest Young's modulus (a tangent singular to
      /// double precision). Collective.
      void
      check_scales() const;

      /// The number of contact points (all ranks).
      unsigned int
      n_points() const;

      unsigned int
      n_obstacles() const
      {
        return obstacles.size();
      }

      /// The obstacles' surfaces at time @p t for the output (a half-space
      /// drawn about the body, twice its size).
      std::vector<SurfaceMesh<dim>>
      surfaces(const double t) const;

    private:
      struct Node
      {
        std::array<types::global_dof_index, dim> dofs;
        Point<dim>                               X;
        double                                   weight = 0.;
      };

      /// A flat piece of the contact surface (a segment in 2D, a triangle
      /// in 3D) between dim of its nodes: their DoFs and reference
      /// positions.
      struct Facet
      {
        std::array<std::array<types::global_dof_index, dim>, dim> dofs;
        std::array<Point<dim>, dim>                               X;
      };

      /// Every obstacle's sweep over [@p t0, @p t1] (Obstacle::sweep(),
      /// its turns weighed over the box of the contact points at @p u0),
      /// each placement checked (check_placement()). Collective.
      std::vector<ObstacleSweep<dim>>
      obstacle_sweeps(const VectorType &u0,
                      const double      t0,
                      const double      t1) const;

      /// The node's position at @p u.
      Point<dim>
      position(const Node &node, const VectorType &u) const;

      /// The box of the contact points at @p u (their reference positions
      /// where it is null), over all ranks. Collective.
      void
      bounding_box(const VectorType *u,
                   Point<dim>       &lower,
                   Point<dim>       &upper) const;

      /// Evaluate every obstacle's motion at @p t on every rank, so that a
      /// motion that is not finite there throws its InputError on all
      /// ranks, also those without contact points (no rank is left
      /// waiting in a collective call).
      void
      check_motions(const double t) const;

      /// A node's lagged friction against one obstacle.
      struct Lag
      {
        double         lambda = 0.;
        Tensor<1, dim> normal;
        Point<dim>     start;
        Tensor<1, dim> obstacle_increment;
      };

      /**
       * The lag of node @p i against obstacle @p k (zero without friction
       * or farther than d_hat): the normal force at @p x at time @p t, the
       * normal at @p x_normal at @p t_normal (where the gap there is
       * positive; else at @p x), the slip measured from @p x0, and the
       * obstacle's displacement of its material point at @p x0 over the
       * step from @p t0 to @p t1.
       */
      Lag
      lag_at(const unsigned int i,
             const unsigned int k,
             const Point<dim>  &x,
             const double       t,
             const Point<dim>  &x_normal,
             const double       t_normal,
             const Point<dim>  &x0,
             const double       t0,
             const double       t1) const;

      /**
       * One contact point's sweep for carry(): from @p x0 at @p t0, its
       * constrained components (@p free false) moving by @p own over the
       * step, through the obstacles' @p sweeps to @p t1; the point's end
       * in @p x. False, with @p why, where it cannot be kept clear.
       */
      bool
      sweep_point(const Point<dim>                      &x0,
                  const Tensor<1, dim>                  &own,
                  const std::array<bool, dim>           &free,
                  const std::vector<ObstacleSweep<dim>> &sweeps,
                  const double                           t0,
                  const double                           t1,
                  Point<dim>                            &x,
                  std::string                           &why) const;

      /// Throws InputError naming obstacle @p k's Centre where its
      /// placement @p p at time @p t (its sizes and centre) is too large
      /// for gaps of d_hat to be resolved in double precision.
      void
      check_placement(const unsigned int    k,
                      const Placement<dim> &p,
                      const double          t) const;

      /// P (x - x_0 - d_obs): the slip of @p x against @p lag, tangential.
      static Tensor<1, dim>
      tangential_slip(const Lag &lag, const Point<dim> &x);

      /// The slip of @p x against @p lag (tangential), its energy, force
      /// and projected tangent block, scaled by mu lambda.
      void
      friction(const Lag               &lag,
               const double             mu,
               const Point<dim>        &x,
               double                  &energy,
               Tensor<1, dim>          &force,
               SymmetricTensor<2, dim> &tangent) const;

      const Solid::ElasticSolid<dim> &solid;
      std::vector<Obstacle<dim>>      obstacles;
      double                          kappa = 0.;
      double                          d_hat = 0.;
      /// Adaptive barrier stiffness: the option, its gap fraction, the
      /// initial and the largest kappa, and the smallest gap of the state
      /// of the last adaptation (infinite before the first).
      bool   adaptive      = false;
      double gap_fraction  = 1e-2;
      double initial_kappa = 0.;
      /// kappa before the adaptation at the start of the step (the
      /// obstacles' work at the step's start).
      double start_kappa   = 0.;
      double maximum_kappa = 0.;
      double last_min_gap  = std::numeric_limits<double>::infinity();
      double fraction      = 0.9;
      std::vector<double> mu;
      bool                any_friction       = false;
      double              eps_v              = 1e-3;
      unsigned int        max_lag_iterations = 1;
      double              lag_tolerance      = 1e-2;
      /// eps_v times the step (m).
      double eps = 0.;
      /// By node, then obstacle.
      std::vector<Lag>     lags;
      mutable unsigned int clipped_searches = 0;
      mutable double       step_friction    = 0.;
      mutable unsigned int lag_updates      = 0;
      /// The locally owned contact points.
      std::vector<Node> nodes;
      /// The facets of the contact boundary's faces of the locally owned
      /// cells (core_crossing()).
      std::vector<Facet> facets;
      /// The centre and the diagonal of the contact points' bounding box
      /// (the drawing of a half-space).
      Point<dim> focus;
      double     extent = 1.;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
