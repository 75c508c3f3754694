#ifndef invertible_elasticity_contact_self_contact_term_h
#define invertible_elasticity_contact_self_contact_term_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/contact/barrier_term.h>
#include <invertible_elasticity/contact/collision_surface.h>

#include <limits>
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
     * global residual and tangent on the rows of the DoFs this rank owns
     * (never at constrained rows or columns where the request applies the
     * constraints), the energy counted by the owner of the group's first
     * vertex (CollisionSurface: the distributed rule). The Hessian is
     * projected to positive semidefinite as a whole, unless the request
     * asks for the exact tangent.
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

      /// Adds the residual rows of all groups and compresses the output.
      /// Collective: once, after the last group.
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
     * Hessians, each pair's Hessian projected to positive semidefinite
     * (IPC), added on the rows of the DoFs this rank owns
     * (CollisionSurface: the distributed rule) and never at constrained
     * rows or columns. A pair couples DoFs the mesh does not: couplings()
     * names them, and the tangent's sparsity pattern is widened where they
     * are missing (TimeIntegration::TangentSystem).
     *
     * The term is undefined where a pair touches (d = 0). The line search
     * never goes past a contact: feasible_step() is additive CCD of every
     * pair whose swept boxes meet, so that no pair's distance falls below
     * 1 - `Step fraction` of its start.
     */
    template <int dim>
    class SelfContactTerm : public Assembly::AssemblyTerm<dim>
    {
    public:
      /// Collective.
      SelfContactTerm(const ContactSurface<dim> &surface,
                      const BarrierTerm<dim>    &barrier,
                      const double               step_fraction);

      std::string
      name() const override;

      bool
      add_global(const Assembly::AssemblyRequest &,
                 const Assembly::AssemblyState &,
                 double &,
                 Assembly::AssemblyOutput &) const override;

      /// The DoFs of the pairs closer than d_hat (@p margin: 2 d_hat) at
      /// @p state that add_global() assembles on this rank: one group per
      /// point against the surface (its pairs are projected together), one
      /// per edge-edge pair. Collective.
      void
      couplings(const Assembly::AssemblyState                     &state,
                const bool                                         margin,
                std::vector<std::vector<types::global_dof_index>> &groups)
        const override;

      /// The largest step along @p d from @p u (at most 1) for which no
      /// pair's distance falls below @p kept (by default 1 - step
      /// fraction) of its distance at @p u. Collective.
      double
      feasible_step(const VectorType &u,
                    const VectorType &d,
                    const double      kept = -1.) const;

      /// The self-contact barrier at a state: its energy, the smallest
      /// distance of the pairs within 10 d_hat, the pairs within d_hat,
      /// and per body of the mesh (Solid::Discretization::body()) the
      /// force of the surfaces on it (N; its own surface's pairs cancel).
      struct Summary
      {
        double       energy       = 0.;
        double       min_distance = std::numeric_limits<double>::infinity();
        unsigned int active       = 0;
        std::vector<Tensor<1, dim>> body_force;
      };

      /// Collective.
      Summary
      summary(const VectorType &u) const;

      /// The round-off of self-contact's part of the residual at @p u (N,
      /// all ranks): each pair's stiffness along its distance,
      /// |d^2E/dd^2| with the mollifier held, times the round-off of the
      /// distance, 4 eps times its points' largest coordinate, summed in
      /// the l2 sense. Collective.
      double
      residual_noise(const VectorType &u) const;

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
      output_field(const VectorType &u, VectorType &field) const;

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
      CollisionSurface<dim>           surface;
      const BarrierTerm<dim>         &barrier;
      const Solid::ElasticSolid<dim> &solid;
      const double                    fraction;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
