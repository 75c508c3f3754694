#ifndef invertible_elasticity_contact_self_contact_term_h
#define invertible_elasticity_contact_self_contact_term_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/contact/barrier_term.h>
#include <invertible_elasticity/contact/collision_surface.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * One function of a few vertices of the CollisionSurface (a point's
     * pairs with the surface, an edge-edge pair, or their friction),
     * gathered pair by pair: its energy, gradient and Hessian, added to the
     * global residual and tangent (never at constrained rows or columns
     * where the request applies the constraints). A group is evaluated by
     * one rank, the owner of its first vertex that is a body's (its
     * counter, evaluates()), which counts its energy and adds all its
     * rows: its own directly, those of another rank's DoFs sent to that
     * rank in compress() (CollisionSurface: the distributed rule); the
     * other ranks that find the group skip it. The Hessian is projected to
     * positive semidefinite as a whole, unless the request asks for the
     * exact tangent.
     */
    template <int dim>
    class PairGroup
    {
    public:
      PairGroup(const CollisionSurface<dim>     &surface,
                const Assembly::AssemblyRequest &request,
                Assembly::AssemblyOutput        &output);

      /// Whether a group is being gathered.
      bool
      active() const
      {
        return !group.empty();
      }

      /// Starts a group whose first vertex is @p first.
      void
      start(const unsigned int first);

      /// Whether this rank evaluates the group that starts at @p first and
      /// whose first pair has the vertices @p v (@p n of them): whether it
      /// owns the first of them that is a body's.
      bool
      evaluates(const unsigned int                 first,
                const std::array<unsigned int, 4> &v,
                const unsigned int                 n) const;

      /// Adds a pair of the vertices @p v (@p n of them): its @p value and,
      /// where the request asks for them, its @p gradient and @p hessian
      /// (point-major, n dim entries).
      void
      add(const std::array<unsigned int, 4> &v,
          const unsigned int                 n,
          const double                       value,
          const Vector<double>              &gradient,
          const FullMatrix<double>          &hessian);

      /// Adds the group to the tangent and to the residual rows kept for
      /// compress(), its energy to @p local_energy; ends it.
      void
      finish(double &local_energy);

      /// Sends the rows of other ranks' DoFs to their owners, adds the
      /// residual rows of all groups and those received, and compresses the
      /// output. Collective: once, after the last group.
      void
      compress();

    private:
      unsigned int
      index(const unsigned int v);

      const CollisionSurface<dim>         &surface;
      const AffineConstraints<double>     &constraints;
      const Assembly::AssemblyRequest     &request;
      Assembly::AssemblyOutput            &output;
      std::vector<unsigned int>            group;
      Vector<double>                       g;
      FullMatrix<double>                   H;
      double                               energy = 0.;
      std::vector<types::global_dof_index> rows;
      std::vector<double>                  values;
      std::vector<types::global_dof_index> columns;
      std::vector<double>                  row_values;
      /// The rows for other ranks, by rank: the residual's (DoF, value) and
      /// the tangent's (row, number of columns, the columns; the values).
      std::map<unsigned int, std::vector<types::global_dof_index>>
        residual_rows_out, tangent_rows_out;
      std::map<unsigned int, std::vector<double>> residual_values_out,
        tangent_values_out;
    };



    /**
     * Self- and body-body contact as a term of the one assembler: the
     * barrier of Incremental Potential Contact (Li et al. 2020) between
     * the primitives of the CollisionSurface, \f$B(u) = \sum_{pairs}
     * \frac12 w \kappa \hat d\, b(d^2/\hat d^2)\, m\f$ over the point-face
     * pairs (point-triangle in 3D, point-segment in 2D) and, in 3D, the
     * edge-edge pairs (with the mollifier m of nearly parallel edges) that
     * share no vertex (PrimitiveDistance). kappa, its adaptive doubling
     * and d_hat are the obstacles' (BarrierTerm: one barrier stiffness for
     * all contact).
     *
     * The residual and the tangent are the pairs' exact gradients and
     * Hessians, each point's group's Hessian projected to positive
     * semidefinite (IPC), each group evaluated by one rank and its rows
     * added by their owners (PairGroup, CollisionSurface: the distributed
     * rule), never at constrained rows or columns. A pair couples DoFs the mesh
     * does not: couplings() names them, and the tangent's sparsity pattern is
     * widened where they are missing (TimeIntegration::TangentSystem).
     *
     * The term is undefined where a pair touches (d = 0). The line search
     * never goes past a contact: feasible_step() is additive CCD of every
     * pair whose swept boxes meet, so that no pair's distance falls below
     * 1 - `Step fraction` of its start.
     *
     * Surface obstacles (`Contact/Surface obstacle k`) are rigid parts of
     * the CollisionSurface: their pairs with the bodies' primitives are
     * assembled alike (their vertices have no DoFs), held at the state's
     * time. Over a step they move: carry() takes the body's vertices
     * within d_hat of one along with it into the step's first state, and
     * feasible_jump() checks the way there, the obstacles on their
     * motions (rigid_samples()); rigid_work() is their work on the body.
     */
    template <int dim>
    class SelfContactTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      /// The barrier between the primitives of the bodies of @p surface
      /// (with @p self_pairs: Self contact) and of the surface obstacles
      /// @p rigid. Collective.
      SelfContactTerm(const ContactSurface<dim>               &surface,
                      const BarrierTerm<dim>                  &barrier,
                      const double                             step_fraction,
                      const std::vector<SurfaceObstacle<dim>> &rigid = {},
                      const bool self_pairs                          = true);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

      /// The DoFs of the pairs closer than d_hat (@p margin: 2 d_hat) at
      /// @p state that touch a vertex this rank owns (the rows it adds,
      /// whichever rank evaluates the pair): one group per point against
      /// the surface (its pairs are projected together), one per edge-edge
      /// pair. Collective.
      void
      couplings(const Assembly::AssemblyState                     &state,
                const bool                                         margin,
                std::vector<std::vector<types::global_dof_index>> &groups)
        const override;

      /// The largest step along @p d from @p u (at most 1) for which no
      /// pair's distance falls below @p kept (by default 1 - step
      /// fraction) of its distance at @p u, the surface obstacles held at
      /// time @p t. Collective.
      double
      feasible_step(const VectorType &u,
                    const VectorType &d,
                    const double      t,
                    const double      kept = -1.) const;

      /**
       * The share of the way from (@p u0, @p t0) to (@p u1, @p t1), the
       * bodies' vertices on straight lines, the surface obstacles along
       * their motions, over which no pair's distance falls below @p kept
       * of its distance at the start (1: the whole way). The motions are
       * sampled (rigid_samples()) and taken on the chords between the
       * samples, each sub-interval by additive CCD, the pairs found with
       * the boxes of all samples inflated by the chords' stray; 0 where
       * 4096 chords do not follow the motion. Collective.
       */
      double
      feasible_jump(const VectorType &u0,
                    const double      t0,
                    const VectorType &u1,
                    const double      t1,
                    const double      kept) const;

      /// Sample times of [@p t0, @p t1] (into @p times, t0 first, t1
      /// last) and the surface obstacles' placements there: halved, up to
      /// 4096 sub-intervals, until no obstacle's vertex strays from the
      /// chord of a sub-interval by more than d_hat / 10 at its middle
      /// (a fixed obstacle at its one placement); @p straight false where
      /// 4096 did not get there (the middles are samples, not a bound).
      std::vector<std::vector<Placement<dim>>>
      rigid_samples(const double         t0,
                    const double         t1,
                    std::vector<double> &times,
                    bool                &straight) const;

      /// The body's vertices near a moving surface obstacle at (@p u,
      /// @p t0) move with its surface's normal motion over the step to
      /// @p t1: each by its nearest pair with one (within d_hat plus a
      /// bound of the obstacles' path over the step), along that pair's
      /// normal by the normal motion of the obstacle's closest point, where
      /// the obstacle approaches and, within d_hat, where it recedes (the
      /// gap kept both ways; its tangential motion, a spinning roller's or
      /// a belt's, moves none). Their free components' displacement into
      /// @p increment (locally owned entries; others left untouched;
      /// compressed). Returns the vertices moved on all ranks.
      /// Collective.
      unsigned int
      carry(const VectorType &u0,
            const double      t0,
            const double      t1,
            VectorType       &increment) const;

      /// The surface obstacles' work on the body from (@p u0, @p t0) to
      /// (@p u1, @p t1) (J): the trapezoid of the barrier's power, its
      /// gradient at the obstacles' vertices times their velocities, with
      /// kappa @p kappa0 at the start and @p kappa1 at the end.
      /// Collective.
      double
      rigid_work(const VectorType &u0,
                 const double      t0,
                 const double      kappa0,
                 const VectorType &u1,
                 const double      t1,
                 const double      kappa1) const;

      /// One vertex of each connected part of each surface obstacle at
      /// @p t, with its obstacle's Centre entry: a part with no edge
      /// through a face of a body is inside it where this vertex is
      /// (ObstacleSet::check_outside()).
      std::vector<std::pair<std::string, Point<dim>>>
      rigid_probes(const double t) const;

      /// The surface obstacles' surfaces at @p t, for the output.
      std::vector<SurfaceMesh<dim>>
      rigid_surfaces(const double t) const;

      /// The self-contact barrier at a state: its energy, the smallest
      /// distance of the pairs within 10 d_hat, the pairs within d_hat,
      /// and per body of the mesh (Solid::Discretization::body()) the
      /// force of the surfaces on it (N; its own surface's pairs cancel;
      /// the surface obstacles' included), and per surface obstacle its
      /// force on the bodies (N).
      struct Summary
      {
        double       energy       = 0.;
        double       min_distance = std::numeric_limits<double>::infinity();
        unsigned int active       = 0;
        std::vector<Tensor<1, dim>> body_force;
        std::vector<Tensor<1, dim>> rigid_force;
      };

      /// At (@p u, @p t). Collective.
      Summary
      summary(const VectorType &u, const double t) const;

      /// The round-off of self-contact's part of the residual at @p u (N,
      /// all ranks): each pair's stiffness along its distance,
      /// |d^2E/dd^2| with the mollifier held, times the round-off of the
      /// distance, 4 eps times its points' largest coordinate, summed in
      /// the l2 sense. Collective.
      double
      residual_noise(const VectorType &u, const double t) const;

      /// Per vertex of the collision surface at the positions @p x, the
      /// barrier's force on it (N), added to @p force, and the smallest
      /// distance of the pairs it is in within 10 d_hat (10 d_hat where
      /// none), in @p distance: complete at the vertices this rank owns.
      void
      vertex_forces(const std::vector<Point<dim>> &x,
                    std::vector<Tensor<1, dim>>   &force,
                    std::vector<double>           &distance) const;

      /// The boundary fields of self-contact at @p u into @p field
      /// (locally owned entries, not compressed): at every node in
      /// component 0 the smallest distance of the surface's pairs it is
      /// in (10 d_hat where none is nearer, and at nodes off the
      /// surface), in component 1 the barrier's force on it per vertex
      /// area (Pa). Collective.
      void
      output_field(const VectorType &u,
                   const double      t,
                   VectorType       &field) const;

      /// Throws InputError naming Contact/Activation distance where two
      /// primitives that share no vertex are closer than d_hat at rest
      /// (the rest shape would touch itself). Collective.
      void
      check_rest() const;

      /// Throws InputError naming Initial state where the straight path
      /// from the rest shape to the initial displacement @p u brings two
      /// primitives within 1 % of their distance at rest (the initial
      /// state touches or crosses itself; additive CCD). Collective.
      void
      check_initial(const VectorType &u) const;

      const CollisionSurface<dim> &
      collision_surface() const
      {
        return surface;
      }

    private:
      using Pairs = std::vector<typename CollisionSurface<dim>::Pair>;

      /// Calls @p f(pair, p, c, d2) for each of @p pairs at the positions
      /// @p x: its points, closest features and squared distance; with
      /// @p counted only for the pairs this rank counts (the owner of the
      /// first vertex that is a body's, CollisionSurface::counter()).
      template <typename Function>
      void
      for_each_pair(const Pairs                   &pairs,
                    const std::vector<Point<dim>> &x,
                    const bool                     counted,
                    const Function                &f) const;

      /// vertex_forces() of the pairs @p pairs, the candidates within
      /// 10 d_hat at @p x.
      void
      vertex_forces(const Pairs                   &pairs,
                    const std::vector<Point<dim>> &x,
                    std::vector<Tensor<1, dim>>   &force,
                    std::vector<double>           &distance) const;

      CollisionSurface<dim>           surface;
      const BarrierTerm<dim>         &barrier;
      const Solid::ElasticSolid<dim> &solid;
      const double                    fraction;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
