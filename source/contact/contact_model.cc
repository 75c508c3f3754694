// Contact with rigid obstacles: its parts put together, and its report.

#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// `Activation distance`, or 1 % of the mean cell size.
      template <int dim>
      double
      activation_distance(const Solid::ElasticSolid<dim> &solid,
                          const ContactParameters        &parameters)
      {
        return parameters.activation_distance > 0. ?
                 parameters.activation_distance :
                 1e-2 * solid.discretization().mean_cell_size;
      }
    } // namespace



    template <int dim>
    ContactModel<dim>::ContactModel(const Solid::ElasticSolid<dim> &solid,
                                    const ContactParameters        &parameters)
      : solid(solid)
      , contact_surface(solid, parameters.boundary_ids)
      , obstacle_set(contact_surface,
                     parameters,
                     activation_distance(solid, parameters))
      , barrier_term(std::make_shared<BarrierTerm<dim>>(
          contact_surface,
          obstacle_set,
          parameters,
          activation_distance(solid, parameters)))
    {
      if (parameters.surface_contact())
        self_term = std::make_shared<SelfContactTerm<dim>>(
          contact_surface,
          *barrier_term,
          parameters.step_fraction,
          parameters.make_surface_obstacles<dim>(),
          parameters.self_contact);
      if (parameters.friction())
        friction_term = std::make_shared<FrictionTerm<dim>>(contact_surface,
                                                            obstacle_set,
                                                            *barrier_term,
                                                            self_term.get(),
                                                            parameters);
    }



    template <int dim>
    std::vector<std::shared_ptr<const Assembly::AssemblyTerm<dim>>>
    ContactModel<dim>::terms() const
    {
      std::vector<std::shared_ptr<const Assembly::AssemblyTerm<dim>>> result{
        barrier_term};
      if (self_term)
        result.push_back(self_term);
      if (friction_term)
        result.push_back(friction_term);
      return result;
    }



    template <int dim>
    double
    ContactModel<dim>::maximum_step(const VectorType &u,
                                    const VectorType &d,
                                    const double      t)
    {
      const double alpha = feasible_step(u, d, t);
      if (alpha < 1.)
        ++clipped_searches;
      return alpha;
    }



    template <int dim>
    double
    ContactModel<dim>::feasible_step(const VectorType &u,
                                     const VectorType &d,
                                     const double      t) const
    {
      double alpha = obstacle_set.feasible_step(u, d, t);
      if (self_term)
        alpha = std::min(alpha, self_term->feasible_step(u, d, t));
      return alpha;
    }



    template <int dim>
    double
    ContactModel<dim>::adapt_stiffness(const VectorType &u, const double t)
    {
      if (!self_term)
        return barrier_term->adapt_stiffness(u, t);
      const auto self = self_term->summary(u, t);
      return barrier_term->adapt_stiffness(u,
                                           t,
                                           self.energy,
                                           self.min_distance);
    }



    template <int dim>
    double
    ContactModel<dim>::residual_noise(const VectorType &u, const double t) const
    {
      const double obstacles = barrier_term->residual_noise(u, t);
      if (!self_term)
        return obstacles;
      // Both parts' round-off, summed in the l2 sense.
      return std::hypot(obstacles, self_term->residual_noise(u, t));
    }



    template <int dim>
    void
    ContactModel<dim>::check_scales() const
    {
      barrier_term->check_scales();
      obstacle_set.check_scales();
      if (self_term)
        self_term->check_rest();
    }



    template <int dim>
    void
    ContactModel<dim>::start_step()
    {
      clipped_searches = 0;
      step_friction    = 0.;
      lag_updates      = 0;
    }



    template <int dim>
    typename ContactModel<dim>::Summary
    ContactModel<dim>::summary(const VectorType &u, const double t) const
    {
      Summary result;
      static_cast<typename BarrierTerm<dim>::Summary &>(result) =
        barrier_term->summary(u, t);
      result.kappa               = barrier_term->stiffness();
      result.clipped             = clipped_searches;
      result.friction_work       = step_friction;
      result.friction_iterations = lag_updates;
      if (self_term)
        {
          result.self = self_term->summary(u, t);
          result.energy += result.self.energy;
          // The pairs' friction on each body, with the barrier's.
          if (friction_term)
            {
              const auto &collision = self_term->collision_surface();
              std::vector<Tensor<1, dim>> force(collision.vertices().size());
              friction_term->add_pair_forces(collision.positions(u, t), force);
              std::vector<Tensor<1, dim>> body(result.self.body_force.size());
              std::vector<Tensor<1, dim>> rigid(result.self.rigid_force.size());
              for (unsigned int v = 0; v < force.size(); ++v)
                if (collision.owns(v))
                  body[collision.vertices()[v].body] += force[v];
                else if (collision.is_rigid(v))
                  rigid[collision.vertices()[v].rigid] -= force[v];
              for (unsigned int b = 0; b < body.size(); ++b)
                result.self.body_force[b] +=
                  Utilities::MPI::sum(body[b], solid.communicator);
              for (unsigned int k = 0; k < rigid.size(); ++k)
                result.self.rigid_force[k] +=
                  Utilities::MPI::sum(rigid[k], solid.communicator);
            }
        }
      return result;
    }



    template <int dim>
    typename ContactModel<dim>::Summary
    ContactModel<dim>::empty_summary() const
    {
      Summary result;
      result.force.resize(n_obstacles());
      result.self.body_force.resize(solid.discretization().n_bodies);
      if (self_term)
        result.self.rigid_force.resize(
          self_term->collision_surface().rigid().size());
      return result;
    }



    template <int dim>
    Columns
    ContactModel<dim>::columns(const Summary &summary) const
    {
      Columns row;
      row.add("contact_energy", summary.energy);
      // Self-contact (or surface obstacles) alone has no obstacle gaps.
      if (n_obstacles() > 0 || !self_term)
        {
          row.add("min_gap", summary.min_gap);
          row.add("active_contacts", summary.active);
        }
      for (unsigned int k = 0; k < summary.force.size(); ++k)
        for (unsigned int i = 0; i < dim; ++i)
          row.add("contact_force_" + std::to_string(k + 1) + "_" + "xyz"[i],
                  summary.force[k][i]);
      row.add("barrier_stiffness", summary.kappa);
      row.add("clipped_line_searches", summary.clipped);
      row.add("friction_work", summary.friction_work);
      row.add("friction_iterations", summary.friction_iterations);
      if (self_term)
        {
          row.add("self_contact_energy", summary.self.energy);
          row.add("min_self_distance",
                  std::min(summary.self.min_distance,
                           10. * barrier_term->activation_distance()));
          row.add("active_self_pairs", summary.self.active);
          // With several bodies, the force of the surfaces on each.
          if (summary.self.body_force.size() > 1)
            for (unsigned int b = 0; b < summary.self.body_force.size(); ++b)
              for (unsigned int i = 0; i < dim; ++i)
                row.add("self_contact_force_" + std::to_string(b + 1) + "_" +
                          "xyz"[i],
                        summary.self.body_force[b][i]);
          // Each surface obstacle's force on the bodies.
          for (unsigned int k = 0; k < summary.self.rigid_force.size(); ++k)
            for (unsigned int i = 0; i < dim; ++i)
              row.add("surface_obstacle_force_" + std::to_string(k + 1) + "_" +
                        "xyz"[i],
                      summary.self.rigid_force[k][i]);
        }
      return row;
    }



    template <int dim>
    void
    ContactModel<dim>::output_fields(const VectorType &u,
                                     const double      t,
                                     VectorType       &scalars,
                                     VectorType       &friction,
                                     VectorType       &self) const
    {
      solid.reinit_vector(scalars);
      solid.reinit_vector(friction);
      solid.reinit_vector(self);
      if (self_term)
        {
          self_term->output_field(u, t, self);
          self.compress(VectorOperation::insert);
        }
      obstacle_set.gap_field(u, t, scalars);
      barrier_term->pressure_field(u, t, scalars);
      if (friction_term)
        friction_term->traction_field(u, t, friction);
      scalars.compress(VectorOperation::insert);
      friction.compress(VectorOperation::insert);
    }



    template class ContactModel<2>;
    template class ContactModel<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
