#ifndef invertible_elasticity_time_integration_quasi_static_stepper_h
#define invertible_elasticity_time_integration_quasi_static_stepper_h

#include <invertible_elasticity/time_integration/stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * `Scheme = static`: quasi-static load stepping. At each pseudo-time the
     * displacement that satisfies the Dirichlet data makes the potential
     * energy stationary. Each step starts from a linearized predictor that
     * carries the Dirichlet increment into the body: writing the new
     * boundary values into the last state would shear the layer of
     * elements next to a moving boundary (and invert it for a large step).
     */
    template <int dim>
    class QuasiStaticStepper : public IncrementalStepper<dim>
    {
    public:
      using IncrementalStepper<dim>::IncrementalStepper;

    protected:
      double
      begin_step(const double t_new, const double dt, VectorType &u) override;
      bool
      dynamic() const override;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
