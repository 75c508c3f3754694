#include <invertible_elasticity/time_integration/backward_euler_stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    template <int dim>
    double
    BackwardEulerStepper<dim>::begin_step(const double t_new,
                                          const double dt,
                                          VectorType  &u)
    {
      u_tilde = this->u_n;
      u_tilde.add(dt, this->v_n);
      u = u_tilde;
      this->parts.solid.apply_boundary_values(t_new, u);
      this->problem.set_step(t_new, dt, &this->u_n, &u_tilde);
      return 0.;
    }



    template <int dim>
    bool
    BackwardEulerStepper<dim>::dynamic() const
    {
      return true;
    }



    template class BackwardEulerStepper<2>;
    template class BackwardEulerStepper<3>;
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
