#ifndef invertible_elasticity_time_integration_newmark_stepper_h
#define invertible_elasticity_time_integration_newmark_stepper_h

#include <invertible_elasticity/time_integration/stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * `Scheme = newmark` and `Scheme = generalized alpha`: the
     * generalized-alpha family (AlphaCoefficients; Newmark's scheme is
     * \f$\alpha_m = \alpha_f = 0\f$) written as the minimization of an
     * incremental potential, solved like a backward Euler step by the
     * energy Newton with its line search, projection and step halving.
     *
     * The unknown of the step is the displacement at the alpha level,
     * \f$x = u_{n+1-\alpha_f} = (1-\alpha_f)u_{n+1} + \alpha_f u_n\f$ (for
     * Newmark \f$u_{n+1}\f$ itself). With Newmark's predictor \f$\tilde u =
     * u_n + \Delta t v_n + \Delta t^2(\frac12 - \beta)a_n\f$ and
     * \f$a_{n+1} = (u_{n+1} - \tilde u)/(\beta\Delta t^2)\f$, the
     * accelerations and velocities of the equation of motion are affine
     * in x:
     * \f[ a_{n+1-\alpha_m} = \frac{x - x_a}{d_M},\quad
     *     d_M = \frac{\beta\Delta t^2(1-\alpha_f)}{1-\alpha_m},\quad
     *     x_a = \alpha_f u_n + (1-\alpha_f)\tilde u - \alpha_m d_M a_n, \f]
     * \f[ v_{n+1-\alpha_f} = \frac{x - x_a}{d_C} + v_b,\quad
     *     d_C = \frac{\beta\Delta t}{\gamma},\quad
     *     v_b = v_n + (1-\alpha_f)\Delta t\Big(1 - \gamma -
     *           \frac{\gamma\alpha_m}{1-\alpha_m}\Big)a_n, \f]
     * so that \f$M a_{n+1-\alpha_m} + C v_{n+1-\alpha_f} + f_{int}(x) -
     * f_{ext}(t_{n+1-\alpha_f})\f$ is the gradient of
     * \f$\frac{1}{2d_M}\|x - x_a\|_M^2 + \frac{d_C}{2}\|v_{n+1-\alpha_f}
     * \|_C^2 + E(x; t_{n+1-\alpha_f})\f$ (IncrementalProblem::set_step()).
     * The Dirichlet values of x are \f$(1-\alpha_f)g(t_{n+1}) + \alpha_f
     * u_n\f$, so that \f$u_{n+1} = g(t_{n+1})\f$. The first guess is the
     * constant-acceleration predictor \f$u_n + \Delta t v_n + \frac12
     * \Delta t^2 a_n\f$ (exact for a free fall). The initial acceleration
     * solves \f$M a_0 = f_{ext}(0) - f_{int}(u_0) - C v_0\f$ on the free
     * DoFs (the prescribed accelerations on the others); a checkpoint
     * stores a.
     */
    template <int dim>
    class NewmarkStepper : public IncrementalStepper<dim>
    {
    public:
      explicit NewmarkStepper(const SimulationParts<dim> &parts);

      /// The acceleration of the converged state (a restart reads its
      /// checkpoint's there).
      VectorType *
      checkpoint_vector() override;

    protected:
      double
      begin_step(const double t_new, const double dt, VectorType &u) override;
      bool
      dynamic() const override;
      void
      start(const VectorType &u, const VectorType &v) override;
      void
      end_step(const double t_new,
               const double dt,
               VectorType  &u,
               VectorType  &v) override;
      Assembly::AssemblyState
      end_state(const double      t,
                const VectorType &u,
                const VectorType &v,
                VectorType       &a,
                VectorType       &w) const override;

    private:
      const AlphaCoefficients c;
      /// The acceleration of the converged state; Newmark's predictor and
      /// x_a, v_b of the current step.
      VectorType acceleration, u_tilde, x_a, v_b, scratch;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
