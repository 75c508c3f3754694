#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/quasi_static_stepper.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    // The first guess of a load step: one linearized step K d = -r with
    // d = g(t) - u on the constrained DoFs spreads the boundary increment
    // over the body. Where that guess leaves the energy undefined, the plain
    // boundary values are used. Returns the norm of the step's right-hand
    // side, the force scale of the relative tolerance.
    template <int dim>
    double
    QuasiStaticStepper<dim>::begin_step(const double t_new,
                                        const double,
                                        VectorType &solution)
    {
      const auto &parts = this->parts;
      const auto &solid = parts.solid;
      this->problem.set_step(t_new, 0., nullptr, nullptr);
      if (solid.parameters.boundary.dirichlet.empty())
        return 0.;
      VectorType target(solution);
      solid.apply_boundary_values(t_new, target);
      VectorType increment(target);
      increment -= solution;
      if (increment.linfty_norm() == 0.)
        return 0.;

      TimerOutput::Scope scope(parts.timer, "predictor");
      // Inhomogeneities -d on the constrained DoFs: the assembled right-hand
      // side is then r + K_fc d on the free rows, and the solution x of
      // K x = rhs is -d there, so that the increment is -x.
      AffineConstraints<double> constraints;
      constraints.reinit(solid.discretization().locally_relevant_dofs);
      {
        VectorType increment_ghosted;
        solid.reinit_ghosted(increment_ghosted);
        increment_ghosted = increment;
        for (const auto dof : solid.discretization().locally_relevant_dofs)
          if (solid.discretization().zero_constraints.is_constrained(dof))
            {
              constraints.add_line(dof);
              constraints.set_inhomogeneity(dof, -increment_ghosted[dof]);
            }
      }
      constraints.close();

      VectorType rhs;
      solid.reinit_vector(rhs);
      Assembly::AssemblyRequest request;
      request.residual                  = true;
      request.tangent                   = true;
      request.inhomogeneous_constraints = &constraints;
      Assembly::AssemblyState state;
      state.displacement = &solution;
      state.time         = t_new;
      Assembly::AssemblyOutput output;
      output.residual = &rhs;
      output.tangent  = &this->tangent.matrix;
      this->tangent.prepare(state);
      if (!parts.assembler.assemble(request, state, output))
        {
          solution = target;
          return 0.;
        }
      VectorType x;
      solid.reinit_vector(x);
      try
        {
          this->tangent.initialize_solver(solution);
          parts.tangent_solver.solve(rhs, x);
        }
      catch (const SolverFailure &)
        {
          solution = target;
          return rhs.l2_norm();
        }
      VectorType predicted(solution);
      predicted.add(-1., x);
      // Exactly the boundary values on the constrained DoFs.
      solid.apply_boundary_values(t_new, predicted);
      double e = 0.;
      if ((solid.materials().energy_defined() &&
           this->problem.energy(predicted, e) && std::isfinite(e)) ||
          (!solid.materials().energy_defined() &&
           this->problem.residual(predicted, x)))
        solution = predicted;
      else
        solution = target;
      return rhs.l2_norm();
    }



    template <int dim>
    bool
    QuasiStaticStepper<dim>::dynamic() const
    {
      return false;
    }



    template class QuasiStaticStepper<2>;
    template class QuasiStaticStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
