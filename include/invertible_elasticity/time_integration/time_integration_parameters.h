#ifndef invertible_elasticity_time_integration_time_integration_parameters_h
#define invertible_elasticity_time_integration_time_integration_parameters_h

#include <invertible_elasticity/assembly/mass_matrix_type.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    using namespace dealii;

    template <int dim>
    class Stepper;
    template <int dim>
    struct SimulationParts;

    /// `Scheme`: which stepper advances the solid.
    enum class Scheme
    {
      /// Quasi-static load stepping: no inertia, t is a pseudo-time.
      static_loading,
      /// Implicit backward Euler as incremental-potential minimization.
      backward_euler,
      /// SUNDIALS IDA: variable-order, variable-step BDF.
      ida,
      /// Newmark's scheme (beta, gamma) as incremental-potential
      /// minimization; average acceleration by default.
      newmark,
      /// The generalized-alpha scheme of Chung and Hulbert (1993) with the
      /// spectral radius at infinity, as incremental-potential minimization.
      generalized_alpha
    };

    /**
     * What a scheme is, in one table (schemes()): its name, the one
     * spelling of parameter files, checkpoints and messages; whether it has
     * inertia (a velocity); whether its step minimizes an incremental
     * potential (the energy Newton of the static and incremental schemes,
     * which contact needs) or is IDA's residual; whether it carries an
     * acceleration from step to step (and in its checkpoints); and the
     * stepper that runs it (make_stepper()).
     */
    struct SchemeTraits
    {
      Scheme      scheme;
      const char *name;
      bool        dynamic;
      bool        minimization;
      bool        acceleration;
      std::unique_ptr<Stepper<2>> (*make_2d)(const SimulationParts<2> &);
      std::unique_ptr<Stepper<3>> (*make_3d)(const SimulationParts<3> &);
    };

    /// Every scheme, in the order of the `Scheme` entry's selection
    /// (source/time_integration/schemes.cc).
    const std::vector<SchemeTraits> &
    schemes();

    /// The traits of @p scheme.
    const SchemeTraits &
    traits(const Scheme scheme);

    /// The name of @p scheme ("static", "backward euler", "ida",
    /// "newmark", "generalized alpha").
    std::string
    scheme_name(const Scheme scheme);

    /**
     * The four coefficients of the generalized-alpha family (Chung and
     * Hulbert, J. Appl. Mech. 60 (1993) 371-375): the equation of motion
     * \f$M a_{n+1-\alpha_m} + C v_{n+1-\alpha_f} + f_{int}(u_{n+1-\alpha_f})
     * = f_{ext}(t_{n+1-\alpha_f})\f$ with \f$x_{n+1-\alpha} = (1-\alpha)
     * x_{n+1} + \alpha x_n\f$ and Newmark's updates
     * \f$u_{n+1} = u_n + \Delta t v_n + \Delta t^2((\frac12-\beta)a_n +
     * \beta a_{n+1})\f$, \f$v_{n+1} = v_n + \Delta t((1-\gamma)a_n + \gamma
     * a_{n+1})\f$. Newmark's scheme is \f$\alpha_m = \alpha_f = 0\f$.
     */
    struct AlphaCoefficients
    {
      double alpha_m = 0.;
      double alpha_f = 0.;
      double beta    = 0.25;
      double gamma   = 0.5;

      /// Chung and Hulbert's choice for the spectral radius @p rho_infinity
      /// in [0, 1] of the amplification matrix as \f$\omega\Delta t \to
      /// \infty\f$: \f$\alpha_m = (2\rho_\infty - 1)/(\rho_\infty + 1)\f$,
      /// \f$\alpha_f = \rho_\infty/(\rho_\infty + 1)\f$, \f$\gamma =
      /// \frac12 - \alpha_m + \alpha_f\f$, \f$\beta = \frac14(1 - \alpha_m +
      /// \alpha_f)^2\f$ (second order, unconditionally stable, the
      /// high-frequency dissipation maximal for the low-frequency one).
      static AlphaCoefficients
      chung_hulbert(const double rho_infinity)
      {
        AlphaCoefficients c;
        c.alpha_m = (2. * rho_infinity - 1.) / (rho_infinity + 1.);
        c.alpha_f = rho_infinity / (rho_infinity + 1.);
        c.gamma   = 0.5 - c.alpha_m + c.alpha_f;
        c.beta =
          0.25 * (1. - c.alpha_m + c.alpha_f) * (1. - c.alpha_m + c.alpha_f);
        return c;
      }
    };

    /// `IDA/Initial condition`: how \f$\dot y(0)\f$ is made consistent.
    enum class InitialCondition
    {
      /// The program solves \f$M a_0 = f_{ext} - f_{int}(u_0) - C v_0\f$
      /// itself (one mass solve) and hands IDA a consistent pair.
      computed,
      /// IDA's IDACalcIC corrects the derivatives of the differential
      /// components (use_y_diff).
      ida,
      /// \f$\dot v(0) = 0\f$ is handed over as it is (inconsistent unless
      /// the body starts in equilibrium; IDA's first steps then shrink).
      none
    };

    /**
     * `subsection Time integration`: the scheme, the time axis (physical
     * time for the dynamic schemes, pseudo-time for `static`), the mass
     * matrix, Rayleigh damping and IDA's settings.
     *
     * `End time` and `Time step` used to live in `subsection Loading`;
     * those entries are still read where this subsection leaves its own at
     * the default, and setting both to different values is an error.
     */
    struct TimeIntegrationParameters
    {
      Scheme scheme    = Scheme::static_loading;
      double end_time  = 1.;
      double time_step = 1.;
      /// Time integration/Maximum number of steps: End time / Time step may
      /// not exceed it.
      unsigned long            maximum_steps = 1000000;
      Assembly::MassMatrixType mass_matrix   = Assembly::MassMatrixType::lumped;
      /// Rayleigh damping \f$C = a M + b K_0\f$ (\f$K_0\f$: the tangent of
      /// the reference configuration): a in 1/s, b in s.
      double mass_damping      = 0.;
      double stiffness_damping = 0.;

      double           ida_relative_tolerance           = 1e-6;
      double           ida_absolute_tolerance           = 1e-8;
      unsigned int     ida_maximum_order                = 5;
      double           ida_initial_step                 = 0.;
      double           ida_minimum_step                 = 1e-12;
      unsigned int     ida_maximum_nonlinear_iterations = 10;
      InitialCondition ida_initial_condition = InitialCondition::computed;

      /// `Newmark/Beta`, `Newmark/Gamma` and `Generalized alpha/Spectral
      /// radius at infinity`.
      double newmark_beta    = 0.25;
      double newmark_gamma   = 0.5;
      double spectral_radius = 0.8;

      /// The coefficients of the scheme (Newmark: alpha_m = alpha_f = 0).
      AlphaCoefficients
      alpha_coefficients() const
      {
        if (scheme == Scheme::generalized_alpha)
          return AlphaCoefficients::chung_hulbert(spectral_radius);
        AlphaCoefficients c;
        c.beta  = newmark_beta;
        c.gamma = newmark_gamma;
        return c;
      }

      /// Whether the scheme is one of the minimizing schemes with inertia
      /// (backward euler, newmark, generalized alpha).
      bool
      incremental_dynamic() const
      {
        return traits(scheme).dynamic && traits(scheme).minimization;
      }

      /// The step's mass coefficient (the tangent's factor of M) is
      /// this / dt^2: 1 for backward euler, 1/beta for Newmark,
      /// (1 - alpha_m)/(beta (1 - alpha_f)) for generalized alpha.
      double
      inertia_factor() const
      {
        if (scheme == Scheme::newmark || scheme == Scheme::generalized_alpha)
          {
            const auto c = alpha_coefficients();
            return (1. - c.alpha_m) / (c.beta * (1. - c.alpha_f));
          }
        return 1.;
      }

      /**
       * The end rule of the time axis: a remainder shorter than this
       * fraction of Time step is never a step (or an IDA report) of its
       * own but merged into the last one, which ends exactly at End time
       * (End time = 2T and Time step = T/400 given as rounded decimals
       * leave a remainder of 2e-11 s after 800 steps). One percent: a
       * backward Euler step alone of 1e-3 Time step and less fails to
       * converge where the inertia term M/dt^2 puts the round-off of the
       * residual above the absolute tolerance; 1e-2 converges.
       */
      static constexpr double end_merge_fraction = 1e-2;

      /// The end of a step of length @p step from @p t: End time where the
      /// rest of the axis after t + step would be shorter than
      /// end_merge_fraction Time step (or t + step passes End time),
      /// otherwise t + step.
      double
      step_end(const double t, const double step) const
      {
        if (end_time - t - step < end_merge_fraction * time_step)
          return end_time;
        return t + step;
      }

      /// Whether t is at End time (no step is left under the end rule).
      bool
      at_end(const double t) const
      {
        return !(end_time - t > end_merge_fraction * time_step);
      }

      /// The number of steps of Time step from @p start to End time under
      /// the end rule (at least 1).
      double
      steps_from(const double start) const
      {
        return std::max(1.,
                        std::ceil((end_time - start) / time_step -
                                  end_merge_fraction));
      }

      /// Whether the scheme has inertia.
      bool
      dynamic() const
      {
        return traits(scheme).dynamic;
      }

      /// Declare the entries of `subsection Time integration` (and the
      /// older `Loading/End time` and `Loading/Time step`) in the current
      /// (top-level) section.
      static void
      declare_parameters(ParameterHandler &prm);

      /// The entries a restart may change (a trailing '/' stands for a
      /// whole subsection).
      static std::vector<std::string>
      free_on_restart();

      /// Read and check them (and the older `Loading/End time` and
      /// `Loading/Time step`); throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
