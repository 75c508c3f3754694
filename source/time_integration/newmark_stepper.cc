#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/newmark_stepper.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    template <int dim>
    NewmarkStepper<dim>::NewmarkStepper(const SimulationParts<dim> &parts)
      : IncrementalStepper<dim>(parts)
      , c(parts.time_integration.alpha_coefficients())
    {
      for (VectorType *x : {&acceleration, &u_tilde, &x_a, &v_b, &scratch})
        parts.solid.reinit_vector(*x);
    }



    template <int dim>
    void
    NewmarkStepper<dim>::start(const VectorType &u, const VectorType &v)
    {
      consistent_acceleration(
        this->parts, 0., u, v, acceleration, scratch, u_tilde);
    }



    template <int dim>
    double
    NewmarkStepper<dim>::begin_step(const double t_new,
                                    const double dt,
                                    VectorType  &u)
    {
      const VectorType &u_n     = this->u_n;
      const VectorType &v_n     = this->v_n;
      const double      beta    = c.beta;
      const double      gamma   = c.gamma;
      const double      alpha_m = c.alpha_m;
      const double      alpha_f = c.alpha_f;

      u_tilde = u_n;
      u_tilde.add(dt, v_n, dt * dt * (0.5 - beta), acceleration);
      const double mass_divisor =
        beta * dt * dt * (1. - alpha_f) / (1. - alpha_m);
      const double damping_divisor = beta * dt / gamma;
      // x_a = alpha_f u_n + (1 - alpha_f) u~ - alpha_m d_M a_n
      x_a.equ(alpha_f, u_n);
      x_a.add(1. - alpha_f, u_tilde, -alpha_m * mass_divisor, acceleration);
      // v_b = v_n + (1 - alpha_f) dt (1 - gamma - gamma alpha_m/(1 -
      // alpha_m)) a_n
      v_b = v_n;
      v_b.add((1. - alpha_f) * dt *
                (1. - gamma - gamma * alpha_m / (1. - alpha_m)),
              acceleration);

      // The constant-acceleration predictor with the boundary values of
      // t_new, at the alpha level.
      u = u_n;
      u.add(dt, v_n, 0.5 * dt * dt, acceleration);
      this->parts.solid.apply_boundary_values(t_new, u);
      if (alpha_f != 0.)
        u.sadd(1. - alpha_f, alpha_f, u_n);
      this->problem.set_step(
        t_new - alpha_f * dt, mass_divisor, damping_divisor, &x_a, &x_a, &v_b);
      // Where the predictor leaves the energy (or, without one, the
      // residual) undefined, e.g. an element it inverts without an
      // extension, start from the last state with the new boundary values.
      double     value   = 0.;
      const bool defined = this->problem.has_energy() ?
                             this->problem.energy(u, value) :
                             this->problem.residual(u, scratch);
      if (!defined || !std::isfinite(value))
        {
          u = u_n;
          this->parts.solid.apply_boundary_values(t_new, u);
          if (alpha_f != 0.)
            u.sadd(1. - alpha_f, alpha_f, u_n);
        }
      return 0.;
    }



    template <int dim>
    void
    NewmarkStepper<dim>::end_step(const double t_new,
                                  const double dt,
                                  VectorType  &u,
                                  VectorType  &v)
    {
      const double alpha_f = c.alpha_f;
      if (alpha_f != 0.)
        {
          // u_n+1 = (x - alpha_f u_n)/(1 - alpha_f), the boundary values
          // exact.
          u.sadd(1. / (1. - alpha_f), -alpha_f / (1. - alpha_f), this->u_n);
          this->parts.solid.apply_boundary_values(t_new, u);
        }
      // a_n+1 = (u_n+1 - u~)/(beta dt^2),
      // v_n+1 = v_n + dt ((1 - gamma) a_n + gamma a_n+1).
      scratch = u;
      scratch -= u_tilde;
      scratch /= c.beta * dt * dt;
      v = this->v_n;
      v.add(dt * (1. - c.gamma), acceleration, dt * c.gamma, scratch);
      acceleration = scratch;
    }



    template <int dim>
    Assembly::AssemblyState
    NewmarkStepper<dim>::end_state(const double      t,
                                   const VectorType &u,
                                   const VectorType &v,
                                   VectorType &,
                                   VectorType &) const
    {
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.velocity     = &v;
      state.acceleration = &acceleration;
      state.time         = t;
      return state;
    }



    template <int dim>
    VectorType *
    NewmarkStepper<dim>::checkpoint_vector()
    {
      return &acceleration;
    }



    template <int dim>
    bool
    NewmarkStepper<dim>::dynamic() const
    {
      return true;
    }



    template class NewmarkStepper<2>;
    template class NewmarkStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
