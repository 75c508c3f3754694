#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    void
    TimeIntegrationParameters::declare_parameters(ParameterHandler &prm)
    {
      std::string names;
      for (const SchemeTraits &t : schemes())
        names += (names.empty() ? "" : "|") + std::string(t.name);
      prm.enter_subsection("Time integration");
      prm.declare_entry(
        "Scheme",
        "static",
        Patterns::Selection(names),
        "static: quasi-static load stepping (no inertia; t is a pseudo-time "
        "and the expressions are evaluated at the end of each load step). "
        "backward euler: implicit Euler as the minimization of the "
        "incremental potential 1/(2 dt^2) |u - u_n - dt v_n|_M^2 + E(u) (+ "
        "damping), with the energy Newton, line search and step halving of "
        "the static scheme (the robust choice for inverted starts). ida: "
        "SUNDIALS IDA, variable-order variable-step BDF on u' = v, M v' + C "
        "v + f_int(u) = f_ext(t). newmark: Newmark's scheme (subsection "
        "Newmark; average acceleration by default: second order, no "
        "numerical dissipation) and generalized alpha: Chung and Hulbert's "
        "(subsection Generalized alpha: second order, high frequencies "
        "damped to the spectral radius at infinity), both as the "
        "minimization of an incremental potential with the energy Newton, "
        "line search and step halving of backward euler.");
      prm.declare_entry("End time",
                        "",
                        Patterns::Anything(),
                        "The time (s) at which the run ends, exactly: "
                        "the last step (or IDA report) ends there, a "
                        "remainder shorter than 0.01 Time step being "
                        "merged into it; the expressions see t in [0, End "
                        "time]. Empty: Loading/End time (whose default is "
                        "1).");
      prm.declare_entry("Time step",
                        "",
                        Patterns::Anything(),
                        "static and backward euler: the step (s), halved "
                        "when a step fails to converge; ida: the interval "
                        "at which the state is reported (statistics, "
                        "probes, output), IDA choosing its own steps. Empty: "
                        "Loading/Time step (whose default is 1).");
      prm.declare_entry("Maximum number of steps",
                        "1000000",
                        Patterns::Integer(1),
                        "A run whose End time / Time step exceeds this is "
                        "refused before it starts (a Time step of 1e-300 "
                        "would never end); raise it for a run that really "
                        "needs more steps.");
      prm.declare_entry("Mass matrix",
                        "lumped",
                        Patterns::Selection("lumped|consistent"),
                        "lumped: diagonal, the consistent diagonal scaled "
                        "to the element mass (HRZ; positive for quadratic "
                        "elements too); consistent: the full mass matrix.");
      prm.declare_entry("Rayleigh mass coefficient",
                        "0",
                        Patterns::Double(0),
                        "a in C = a M + b K0, in 1/s (K0: the tangent of the "
                        "reference configuration).");
      prm.declare_entry("Rayleigh stiffness coefficient",
                        "0",
                        Patterns::Double(0),
                        "b in C = a M + b K0, in s.");
      prm.enter_subsection("Newmark");
      prm.declare_entry("Beta",
                        "0.25",
                        Patterns::Double(0, 1),
                        "beta in u_n+1 = u_n + dt v_n + dt^2 ((1/2 - beta) "
                        "a_n + beta a_n+1); > 0. 1/4 with Gamma 1/2: the "
                        "average acceleration (trapezoidal) rule, "
                        "unconditionally stable and without numerical "
                        "dissipation. Unconditionally stable for 2 beta >= "
                        "Gamma >= 1/2; beta < Gamma/2 is stable only below "
                        "a step limit (1/6: linear acceleration).");
      prm.declare_entry("Gamma",
                        "0.5",
                        Patterns::Double(0.5, 1),
                        "gamma in v_n+1 = v_n + dt ((1 - gamma) a_n + gamma "
                        "a_n+1); 1/2: second order; > 1/2 damps (first "
                        "order).");
      prm.leave_subsection();
      prm.enter_subsection("Generalized alpha");
      prm.declare_entry("Spectral radius at infinity",
                        "0.8",
                        Patterns::Double(0, 1),
                        "rho_inf in [0, 1]: how much of a mode whose period "
                        "is far shorter than the step survives a step (1: "
                        "none is damped, the midpoint rule; 0: "
                        "annihilated in one step). Chung and Hulbert's "
                        "alpha_m = (2 rho_inf - 1)/(rho_inf + 1), alpha_f = "
                        "rho_inf/(rho_inf + 1), gamma = 1/2 - alpha_m + "
                        "alpha_f, beta = (1 - alpha_m + alpha_f)^2/4.");
      prm.leave_subsection();
      prm.enter_subsection("IDA");
      prm.declare_entry("Relative tolerance",
                        "1e-6",
                        Patterns::Double(0, 1),
                        "IDA's relative tolerance of the local error.");
      prm.declare_entry("Absolute tolerance",
                        "1e-8",
                        Patterns::Double(0),
                        "IDA's absolute tolerance of the local error (m for "
                        "displacements, m/s for velocities).");
      prm.declare_entry("Maximum order",
                        "5",
                        Patterns::Integer(1, 5),
                        "The highest BDF order IDA may use.");
      prm.declare_entry("Initial step",
                        "0",
                        Patterns::Double(0),
                        "IDA's first step (s); 0: Time step / 100.");
      prm.declare_entry("Minimum step",
                        "1e-12",
                        Patterns::Double(0),
                        "IDA gives up (the run ends with status 4) below "
                        "this step (s).");
      prm.declare_entry("Maximum nonlinear iterations",
                        "10",
                        Patterns::Integer(1),
                        "Newton iterations per IDA step before IDA shrinks "
                        "the step.");
      prm.declare_entry("Initial condition",
                        "computed",
                        Patterns::Selection("computed|ida|none"),
                        "How the initial acceleration is made consistent: "
                        "computed (solve M a = f_ext - f_int(u0) - C v0), "
                        "ida (IDA's IDACalcIC on the differential "
                        "components), none (start from a = 0).");
      prm.leave_subsection();
      prm.leave_subsection();

      prm.enter_subsection("Loading");
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0),
                        "Older name of Time integration/End time, read "
                        "where that is not set.");
      prm.declare_entry("Time step",
                        "1",
                        Patterns::Double(0),
                        "Older name of Time integration/Time step, read "
                        "where that is not set.");
      prm.leave_subsection();
    }



    std::vector<std::string>
    TimeIntegrationParameters::free_on_restart()
    {
      // The end, the step (a restart with another one re-anchors the time
      // axis at its time), the step limit and IDA's solver settings do not
      // define the problem.
      return {"Time integration/End time",
              "Time integration/Time step",
              "Time integration/Maximum number of steps",
              "Time integration/IDA/",
              "Loading/End time",
              "Loading/Time step"};
    }



    namespace
    {
      /// The value of @p name in subsection Time integration, or, where
      /// that is empty, the older entry of subsection Loading (default 1).
      double
      get_time_entry(ParameterHandler &prm, const std::string &name)
      {
        prm.enter_subsection("Time integration");
        const std::string current = prm.get(name);
        prm.leave_subsection();
        prm.enter_subsection("Loading");
        const std::string older = prm.get(name);
        prm.leave_subsection();
        const bool        from_loading = current.empty();
        const std::string value        = (from_loading ? older : current);
        const std::string entry =
          (from_loading ? "Loading/" : "Time integration/") + name;
        if (!from_loading && older != "1" && older != current)
          throw InputError("Time integration/" + name +
                           ": also set as Loading/" + name +
                           " with another value; set only one.");
        const double x = parse_number(value, entry);
        if (!(x > 0) || !std::isfinite(x))
          throw InputError(entry + ": must be positive.");
        return x;
      }
    } // namespace



    void
    TimeIntegrationParameters::parse_parameters(ParameterHandler &prm)
    {
      end_time  = get_time_entry(prm, "End time");
      time_step = get_time_entry(prm, "Time step");

      prm.enter_subsection("Time integration");
      maximum_steps = prm.get_integer("Maximum number of steps");
      {
        const double steps = steps_from(0.);
        if (!(steps <= maximum_steps))
          {
            char text[64];
            std::snprintf(text, sizeof(text), "%.3g", steps);
            throw InputError(
              "Time integration/Time step: End time / Time step asks for " +
              std::string(text) +
              " steps, more than Time integration/Maximum number of steps "
              "= " +
              std::to_string(maximum_steps) +
              " (raise it if the run really needs them).");
          }
      }
      {
        std::vector<std::pair<std::string, Scheme>> names;
        for (const SchemeTraits &t : schemes())
          names.emplace_back(t.name, t.scheme);
        scheme = parse_selection<Scheme>(prm.get("Scheme"),
                                         names,
                                         "Time integration/Scheme");
      }
      mass_matrix = parse_selection<Assembly::MassMatrixType>(
        prm.get("Mass matrix"),
        {{"lumped", Assembly::MassMatrixType::lumped},
         {"consistent", Assembly::MassMatrixType::consistent}},
        "Time integration/Mass matrix");
      mass_damping      = prm.get_double("Rayleigh mass coefficient");
      stiffness_damping = prm.get_double("Rayleigh stiffness coefficient");
      if (!(mass_damping >= 0) || !std::isfinite(mass_damping))
        throw InputError("Time integration/Rayleigh mass coefficient: must "
                         "be a finite number >= 0.");
      if (!(stiffness_damping >= 0) || !std::isfinite(stiffness_damping))
        throw InputError("Time integration/Rayleigh stiffness coefficient: "
                         "must be a finite number >= 0.");
      if (!dynamic() && (mass_damping > 0 || stiffness_damping > 0))
        throw InputError("Time integration/Rayleigh mass coefficient: "
                         "damping needs a dynamic Scheme (backward euler, "
                         "newmark, generalized alpha or ida); static has no "
                         "velocity.");

      prm.enter_subsection("Newmark");
      newmark_beta  = prm.get_double("Beta");
      newmark_gamma = prm.get_double("Gamma");
      prm.leave_subsection();
      if (scheme == Scheme::newmark && !(newmark_beta > 0))
        throw InputError("Time integration/Newmark/Beta: must be positive "
                         "(beta = 0, the explicit central difference, has no "
                         "incremental potential to minimize).");
      prm.enter_subsection("Generalized alpha");
      spectral_radius = prm.get_double("Spectral radius at infinity");
      prm.leave_subsection();

      prm.enter_subsection("IDA");
      ida_relative_tolerance = prm.get_double("Relative tolerance");
      ida_absolute_tolerance = prm.get_double("Absolute tolerance");
      ida_maximum_order      = prm.get_integer("Maximum order");
      ida_initial_step       = prm.get_double("Initial step");
      ida_minimum_step       = prm.get_double("Minimum step");
      ida_maximum_nonlinear_iterations =
        prm.get_integer("Maximum nonlinear iterations");
      ida_initial_condition = parse_selection<InitialCondition>(
        prm.get("Initial condition"),
        {{"computed", InitialCondition::computed},
         {"ida", InitialCondition::ida},
         {"none", InitialCondition::none}},
        "Time integration/IDA/Initial condition");
      if (!(ida_relative_tolerance > 0) && !(ida_absolute_tolerance > 0))
        throw InputError("Time integration/IDA/Absolute tolerance: it and "
                         "the relative tolerance cannot both be zero.");
      if (scheme == Scheme::ida)
        {
          if (!(end_time > 100. * ida_minimum_step))
            throw InputError("Time integration/End time: must exceed 100 "
                             "times Time integration/IDA/Minimum step (" +
                             std::to_string(ida_minimum_step) +
                             " s) for IDA to take a step.");
        }
      if (ida_initial_step == 0.)
        ida_initial_step = std::min(time_step, end_time) / 100.;
      if (scheme == Scheme::ida)
        {
          if (!(ida_minimum_step < ida_initial_step))
            throw InputError("Time integration/IDA/Minimum step: must be "
                             "smaller than the initial step.");
          // IDA weighs errors by 1/(rtol |y| + atol): a zero atol makes the
          // weight of every component at rest infinite.
          if (!(ida_absolute_tolerance > 0))
            throw InputError("Time integration/IDA/Absolute tolerance: must "
                             "be positive (the state starts at rest, where "
                             "only it bounds the error weights).");
          if (!(ida_initial_step <= end_time))
            throw InputError("Time integration/IDA/Initial step: must not "
                             "exceed the End time.");
        }
      prm.leave_subsection();
      prm.leave_subsection();
    }
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
