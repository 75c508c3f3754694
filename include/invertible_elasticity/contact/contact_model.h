#ifndef invertible_elasticity_contact_contact_model_h
#define invertible_elasticity_contact_contact_model_h

#include <invertible_elasticity/base/columns.h>
#include <invertible_elasticity/contact/barrier_term.h>
#include <invertible_elasticity/contact/contact_parameters.h>
#include <invertible_elasticity/contact/contact_surface.h>
#include <invertible_elasticity/contact/friction_term.h>
#include <invertible_elasticity/contact/obstacle_set.h>
#include <invertible_elasticity/contact/self_contact_term.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * Contact with rigid obstacles as the rest of the program sees it: it
     * builds its parts from `subsection Contact` and holds them, each with
     * its own job,
     * - the body's contact surface (ContactSurface: the boundary nodes,
     *   their area weights, the boundary facets),
     * - the obstacles (ObstacleSet: shapes and motions, the feasible
     *   step, the sweep over a step, the core crossing, the start check),
     * - the barrier (BarrierTerm, an assembly term with its adaptive
     *   stiffness),
     * - friction (FrictionTerm, an assembly term, where an obstacle has a
     *   friction coefficient);
     * and the contact report: the numbers of a state (summary(): the
     * statistics columns and the final report) and its boundary fields
     * (output_fields()). The nonlinear problem asks it for the feasible
     * step of a line search (maximum_step(), counted when it clips) and
     * the residual's noise floor; the contact step hook
     * (TimeIntegration::ContactStep) drives the parts around each step.
     * With `Self contact`, the body's own surface is a second collider
     * (SelfContactTerm, with its CollisionSurface made from the same
     * ContactSurface): one more assembly term with the barrier's kappa and
     * d_hat, its CCD in the feasible step, its numbers in the report.
     */
    template <int dim>
    class ContactModel
    {
    public:
      ContactModel(const Solid::ElasticSolid<dim> &solid,
                   const ContactParameters        &parameters);

      /// The assembly terms (the barrier, and friction where there is
      /// some), in the order the assembler adds them.
      std::vector<std::shared_ptr<const Assembly::AssemblyTerm<dim>>>
      terms() const;

      const ContactSurface<dim> &
      surface() const
      {
        return contact_surface;
      }
      const ObstacleSet<dim> &
      obstacles() const
      {
        return obstacle_set;
      }
      BarrierTerm<dim> &
      barrier()
      {
        return *barrier_term;
      }
      const BarrierTerm<dim> &
      barrier() const
      {
        return *barrier_term;
      }
      /// Friction, or null where no obstacle has a friction coefficient.
      FrictionTerm<dim> *
      friction()
      {
        return friction_term.get();
      }

      /// The line search's largest step along @p d from @p u at @p t
      /// (feasible_step()); a step below 1 counts as a clipped line search
      /// of the current step. Collective.
      double
      maximum_step(const VectorType &u, const VectorType &d, const double t);

      /// The largest step along @p d from @p u at @p t, at most 1, that
      /// keeps every point clear of the obstacles
      /// (ObstacleSet::feasible_step()) and, with self-contact, every pair
      /// of the surface apart (SelfContactTerm::feasible_step()).
      /// Collective.
      double
      feasible_step(const VectorType &u,
                    const VectorType &d,
                    const double      t) const;

      /// The surface barrier (self-contact and surface obstacles), or null
      /// without `Self contact` and surface obstacles.
      const SelfContactTerm<dim> *
      self_contact() const
      {
        return self_term.get();
      }

      /// `Adaptive barrier stiffness` at the start of a step from the
      /// accepted state (@p u, @p t), over the obstacles' gaps and the
      /// self-contact distances (BarrierTerm::adapt_stiffness()); the
      /// barrier energy the doubling adds. Collective.
      double
      adapt_stiffness(const VectorType &u, const double t);

      /// The contact's part of the residual's round-off: the obstacles'
      /// barrier's (BarrierTerm::residual_noise()) and self-contact's
      /// (SelfContactTerm::residual_noise()), summed in the l2 sense.
      /// Collective.
      double
      residual_noise(const VectorType &u, const double t) const;

      /// The scale checks of the barrier and the obstacles' placements
      /// (InputError naming the entry).
      void
      check_scales() const;

      /// The per-step statistics: the line searches maximum_step()
      /// clipped, the friction work of the step and the friction
      /// iterations taken; reset by start_step().
      void
      start_step();
      void
      note_lag_update()
      {
        ++lag_updates;
      }
      void
      set_step_friction_work(const double work)
      {
        step_friction = work;
      }

      /// What the output reports of a state: the barrier's numbers
      /// (BarrierTerm::Summary: energy, smallest gap, active points, each
      /// obstacle's force) and the step's.
      struct Summary : BarrierTerm<dim>::Summary
      {
        /// kappa (Pa), the line searches clipped by the feasible step in
        /// the last step, its friction work (J) and friction iterations.
        double       kappa               = 0.;
        unsigned int clipped             = 0;
        double       friction_work       = 0.;
        unsigned int friction_iterations = 0;
        /// With self-contact: its barrier's numbers (energy also in
        /// `energy`).
        typename SelfContactTerm<dim>::Summary self;
      };

      /// Collective.
      Summary
      summary(const VectorType &u, const double t) const;

      /// A summary of no state (a force per obstacle): what the columns'
      /// names are made of.
      Summary
      empty_summary() const;

      /// The contact columns of statistics.csv from @p summary, by name:
      /// contact_energy (J), min_gap (m) and active_contacts (where there
      /// are obstacles), the force of
      /// each obstacle on the body (contact_force_K_x, _y, _z; N),
      /// barrier_stiffness (Pa), clipped_line_searches, friction_work (J)
      /// and friction_iterations of the last step; with self-contact
      /// self_contact_energy (J, included in contact_energy),
      /// min_self_distance (m; the smallest distance of the pairs within
      /// 10 d_hat of each other, 10 d_hat where none is) and
      /// active_self_pairs, and with several bodies the surfaces' force
      /// on body b (self_contact_force_B_x, _y, _z; N, barrier and
      /// friction; B from 1); with surface obstacles, the force of
      /// surface obstacle K on the bodies (surface_obstacle_force_K_x,
      /// _y, _z; N, barrier and friction). The self-contact columns are
      /// those of the surface barrier, surface obstacles' pairs included.
      /// A new contact column is a line here.
      Columns
      columns(const Summary &summary) const;

      /**
       * The contact fields of the output at @p u and time @p t, in three
       * vectors of the solid's layout (locally owned entries, compressed;
       * zero elsewhere). @p scalars holds, at every node of the mesh, in
       * component 0 the smallest gap to any obstacle (m; negative past
       * one), and at the contact points, in component 1, the contact
       * pressure (BarrierTerm::pressure_field()). @p friction holds at
       * the contact points the lagged friction's force on the body per
       * boundary area (Pa; FrictionTerm::traction_field(), zero without
       * friction). @p self holds with self-contact the smallest distance
       * of the surface's pairs at each node (component 0) and the
       * barrier's pressure (component 1; SelfContactTerm::output_field()),
       * zero without. Collective.
       */
      void
      output_fields(const VectorType &u,
                    const double      t,
                    VectorType       &scalars,
                    VectorType       &friction,
                    VectorType       &self) const;

      /// The obstacles' surfaces at @p t for the output, the surface
      /// obstacles' after the analytic ones'.
      std::vector<SurfaceMesh<dim>>
      surfaces(const double t) const
      {
        auto result = obstacle_set.surfaces(t);
        if (self_term)
          for (auto &mesh : self_term->rigid_surfaces(t))
            result.push_back(std::move(mesh));
        return result;
      }

      /// The number of surface obstacles.
      unsigned int
      n_surface_obstacles() const
      {
        return self_term ? self_term->collision_surface().rigid().size() : 0;
      }

      /// The number of contact points on all ranks. Collective.
      unsigned int
      n_points() const
      {
        return contact_surface.n_points();
      }

      unsigned int
      n_obstacles() const
      {
        return obstacle_set.size();
      }

    private:
      const Solid::ElasticSolid<dim>       &solid;
      ContactSurface<dim>                   contact_surface;
      ObstacleSet<dim>                      obstacle_set;
      std::shared_ptr<BarrierTerm<dim>>     barrier_term;
      std::shared_ptr<FrictionTerm<dim>>    friction_term;
      std::shared_ptr<SelfContactTerm<dim>> self_term;
      unsigned int                          clipped_searches = 0;
      double                                step_friction    = 0.;
      unsigned int                          lag_updates      = 0;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
