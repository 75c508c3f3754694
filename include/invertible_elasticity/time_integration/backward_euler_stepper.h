#ifndef invertible_elasticity_time_integration_backward_euler_stepper_h
#define invertible_elasticity_time_integration_backward_euler_stepper_h

#include <invertible_elasticity/time_integration/stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * `Scheme = backward euler`: implicit Euler written as the minimization
     * of the incremental potential
     * \f[ u_{n+1} = \arg\min_u \frac{1}{2\Delta t^2}\|u - u_n - \Delta t\,
     * v_n\|_M^2 + \frac{1}{2\Delta t}\|u - u_n\|_C^2 + E(u; t_{n+1}),
     * \qquad v_{n+1} = (u_{n+1} - u_n)/\Delta t, \f]
     * whose stationarity condition is \f$M(v_{n+1} - v_n)/\Delta t + C
     * v_{n+1} + f_{int}(u_{n+1}) = f_{ext}(t_{n+1})\f$. The energy Newton
     * with its line search, tangent projection and step halving solves it
     * like a static step (the robust integrator for inverted starts); the
     * stress-only IFE extension, which has no energy, goes through KINSOL.
     * The first guess is \f$u_n + \Delta t\,v_n\f$ with the Dirichlet values
     * of \f$t_{n+1}\f$.
     */
    template <int dim>
    class BackwardEulerStepper : public IncrementalStepper<dim>
    {
    public:
      using IncrementalStepper<dim>::IncrementalStepper;

    protected:
      double
      begin_step(const double t_new, const double dt, VectorType &u) override;
      bool
      dynamic() const override;

    private:
      VectorType u_tilde;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
