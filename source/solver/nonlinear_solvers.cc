// The two nonlinear solvers of a load step: our energy Newton with a
// backtracking line search, and SUNDIALS KINSOL. Both talk to the discrete
// problem only through NonlinearProblem, and this is the only file that
// touches deal.II's KINSOL wrapper.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/nonlinear_solvers.h>
#include <invertible_elasticity/solver/sundials_support.h>

#include <deal.II/base/mpi.h>
#include <deal.II/sundials/kinsol.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <kinsol/kinsol.h>
#include <limits>
#include <sstream>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using KINSOL = SUNDIALS::KINSOL<VectorType>;

    // deal.II 9.4 keeps KINSOL's memory private, and SUNDIALS prints
    // KINSOL's errors to stderr, also those that only make us halve a step:
    // the memory is reached (solver/sundials_support.h) to catch those
    // messages and report them in one line.
    struct KinsolMemoryTag
    {
      using type = void *KINSOL::*;
      friend type        get(KinsolMemoryTag);
    };
    template struct ExposeMember<KinsolMemoryTag, &KINSOL::kinsol_mem>;

    namespace
    {
      void
      keep_kinsol_message(int,
                          const char *,
                          const char *,
                          char *message,
                          void *kept)
      {
        *static_cast<std::string *>(kept) = message;
      }

      std::string
      format(const double x)
      {
        std::ostringstream s;
        s.precision(3);
        s << std::scientific << x;
        return s.str();
      }
      /// The residual at the initial guess, its norm in @p result and the
      /// tolerance of the solve; false (with the failure set) where the
      /// residual is not defined.
      bool
      initial_residual(NonlinearProblem                &problem,
                       const NonlinearSolverParameters &parameters,
                       const VectorType                &u,
                       const double                     reference_norm,
                       VectorType                      &r,
                       double                          &tolerance,
                       NonlinearSolveResult            &result)
      {
        if (!problem.residual(u, r))
          {
            result.failure = "the residual is not defined at the initial guess";
            return false;
          }
        result.residual_norm  = r.l2_norm();
        const double scale    = std::max(result.residual_norm, reference_norm);
        double       absolute = parameters.absolute_tolerance;
        const double floor    = problem.residual_round_off();
        if (floor > 0.)
          absolute = std::min(absolute, std::max(1e-6 * scale, floor));
        tolerance = std::max({absolute,
                              parameters.relative_tolerance * scale,
                              problem.residual_noise(u)});
        return true;
      }
    } // namespace



    NonlinearSolveResult
    solve_energy_newton(NonlinearProblem                &problem,
                        const NonlinearSolverParameters &parameters,
                        VectorType                      &u,
                        const double                     reference_norm,
                        const ConditionalOStream        *log)
    {
      NonlinearSolveResult result;
      VectorType           r, d, trial, trial_residual;
      problem.reinit_vector(r);
      problem.reinit_vector(d);
      problem.reinit_vector(trial);
      problem.reinit_vector(trial_residual);

      double energy = 0.;
      if (!problem.energy(u, energy) || !std::isfinite(energy))
        {
          result.failure = "the energy is not defined at the initial guess "
                           "(an inverted element without extension, a "
                           "contact point on or past an obstacle, or an "
                           "energy that overflows a double?)";
          return result;
        }
      double tolerance = 0.;
      if (!initial_residual(
            problem, parameters, u, reference_norm, r, tolerance, result))
        return result;
      // The size of the energy at the start of the step, the scale of the
      // round-off of later energy differences.
      const double energy_scale = std::abs(energy);
      const double start_energy = energy;

      // The Armijo constant, and an allowance for round-off in the energy
      // difference near convergence, where r.d is as small as that error.
      const double armijo = 1e-4;

      // With `Tangent projection = blocks` the projected tangent differs
      // from the Hessian wherever an element's Hessian is indefinite, also
      // at a minimum whose global Hessian is positive definite (a body
      // recovering from a collapse passes through such states): Newton
      // then converges only linearly (a residual ratio of 0.93 per
      // iteration from the 3D hexahedral collapse, 361 iterations). Once
      // full steps reduce the residual by a steady ratio above
      // slow_ratio and the Newton decrement -r.d is below near_minimum of
      // the energy (close to a minimum, where the exact tangent does not
      // lead into another basin), the exact tangent is used; where its
      // direction fails (not a descent direction, a failed solve, a
      // shortened step) the projected one is back for a few iterations.
      const double       slow_ratio   = 0.25;
      const double       near_minimum = 1e-4;
      const unsigned int slow_window  = 3;
      unsigned int       slow_steps   = 0;
      unsigned int       cooldown     = 0;
      bool               exact        = false;
      problem.set_exact_tangent(false);
      double previous_decrement = std::numeric_limits<double>::infinity();
      // The residual norm after each iteration (the initial one first),
      // for the test whether the iterations still converge.
      std::vector<double> history{result.residual_norm};
      const unsigned int  window = std::max(5u, parameters.max_iterations / 4);
      // The inexact Newton of `Linear tolerance = eisenstat walker`: the
      // relative residual the direction is solved to, Eisenstat and
      // Walker's choice 2 (S. C. Eisenstat, H. F. Walker, Choosing the
      // forcing terms in an inexact Newton method, SIAM J. Sci. Comput.
      // 17 (1996) 16-32): eta_k = gamma (|r_k| / |r_k-1|)^2, kept at
      // least gamma eta_k-1^2 where that exceeds 0.1 (no sudden
      // tightening), at most eta_max, and not below half the nonlinear
      // tolerance over |r_k| (no solving past what the step needs;
      // C. T. Kelley, Iterative Methods for Linear and Nonlinear
      // Equations, SIAM 1995, 6.3). Any CG iterate is a descent
      // direction of an SPD tangent, so the line search is unchanged.
      const bool inexact = parameters.forcing == ForcingTerm::eisenstat_walker;
      const double gamma = 0.9;
      const double eta_max  = 0.1;
      double       eta      = 0.;
      const auto   next_eta = [&]() {
        const std::size_t k = history.size() - 1;
        double            e = eta_max;
        if (k > 0)
          {
            const double ratio = history[k] / history[k - 1];
            e                  = gamma * ratio * ratio;
            const double keep  = gamma * eta * eta;
            if (keep > 0.1)
              e = std::max(e, keep);
          }
        e = std::max(e, 0.5 * tolerance / result.residual_norm);
        return std::min(e, eta_max);
      };
      const auto still_converging = [&]() {
        const std::size_t k     = history.size() - 1;
        const std::size_t start = (k > window ? k - window : 0);
        const double      before =
          *std::min_element(history.begin(), history.begin() + start + 1);
        const double recent =
          *std::min_element(history.begin() + start + 1, history.end());
        return recent <= 0.5 * before;
      };
      while (true)
        {
          if (!std::isfinite(result.residual_norm))
            {
              result.failure = "the residual is not finite";
              return result;
            }
          if (result.residual_norm <= tolerance)
            {
              result.converged = true;
              return result;
            }
          if (result.iterations >= parameters.max_iterations &&
              (!parameters.continue_while_converging ||
               result.iterations >= 10 * parameters.max_iterations ||
               !still_converging()))
            {
              result.failure =
                "no convergence in " + std::to_string(result.iterations) +
                " iterations (residual " + format(result.residual_norm) +
                ", tolerance " + format(tolerance) +
                (result.iterations > parameters.max_iterations ?
                   std::string("; went on past Maximum iterations = ") +
                     std::to_string(parameters.max_iterations) +
                     " while the residual fell" :
                   std::string()) +
                ")";
              return result;
            }
          ++result.iterations;

          if (!exact && cooldown == 0 && slow_steps >= slow_window &&
              previous_decrement <=
                near_minimum * (std::abs(energy) + energy_scale))
            exact = problem.set_exact_tangent(true);
          if (cooldown > 0)
            --cooldown;
          try
            {
              try
                {
                  problem.setup_jacobian(u);
                }
              catch (const SolverFailure &)
                {
                  if (!exact)
                    throw;
                  exact = false;
                  problem.set_exact_tangent(false);
                  cooldown = 5;
                  problem.setup_jacobian(u);
                }
            }
          catch (const SolverFailure &e)
            {
              result.failure =
                std::string("the tangent could not be set up: ") + e.what();
              return result;
            }
          VectorType minus_r(r);
          minus_r *= -1.;
          if (inexact)
            eta = next_eta();
          // With an exact tangent that is indefinite here, the step may not
          // descend or the solve may fail: retry once with the projection.
          double      slope = 0.;
          std::string why, first_failure;
          for (unsigned int attempt = 0; attempt < 2; ++attempt)
            {
              why.clear();
              d = 0.;
              try
                {
                  if (attempt == 1 && exact)
                    {
                      // The exact direction failed: the projected one.
                      exact = false;
                      problem.set_exact_tangent(false);
                      cooldown   = 5;
                      slow_steps = 0;
                      problem.setup_jacobian(u);
                    }
                  else if (attempt == 1 && !problem.project_tangent())
                    {
                      why = first_failure;
                      break;
                    }
                  result.linear_iterations +=
                    problem.solve_jacobian(minus_r, d, eta);
                  slope = r * d;
                  if (slope < 0)
                    break;
                  why = "the Newton direction is not a descent direction (an "
                        "indefinite tangent: set Material/Tangent projection "
                        "= blocks or adaptive)";
                }
              catch (const SolverFailure &e)
                {
                  why = e.what();
                }
              if (attempt == 0)
                first_failure = why;
            }
          if (!why.empty())
            {
              result.failure = why;
              return result;
            }

          const double round_off =
            64. * std::numeric_limits<double>::epsilon() * std::abs(energy);
          // The feasible step first (contact: no point reaches an
          // obstacle along the step), then Armijo backtracking from it.
          double alpha        = std::min(1., problem.maximum_step(u, d));
          double trial_energy = 0.;
          // Whether trial_residual already holds the residual at the step
          // taken (the round-off branch computed it).
          bool residual_known = false;
          // The first trial is mostly the step taken: its residual comes
          // with its energy in one pass; shorter ones only need the energy.
          bool first_trial = true;
          while (true)
            {
              trial = u;
              trial.add(alpha, d);
              const bool with_residual = first_trial;
              first_trial              = false;
              if ((with_residual ? problem.energy_and_residual(trial,
                                                               trial_energy,
                                                               trial_residual) :
                                   problem.energy(trial, trial_energy)) &&
                  std::isfinite(trial_energy))
                {
                  if (trial_energy <=
                      energy + armijo * alpha * slope + round_off)
                    {
                      residual_known = with_residual;
                      break;
                    }
                  // Near the minimum the predicted decrease r.d falls below
                  // the round-off of the energy sum itself (terms of size
                  // mu cancel to ~0): there the energy cannot tell, and a
                  // step that the energy does not visibly reject is taken
                  // if it reduces the residual norm instead.
                  if (std::abs(trial_energy - energy) <=
                        1e-10 * (std::abs(energy) + energy_scale) +
                          problem.energy_round_off() &&
                      (with_residual ||
                       problem.residual(trial, trial_residual)) &&
                      trial_residual.l2_norm() <
                        (1. - armijo * alpha) * result.residual_norm)
                    {
                      residual_known = true;
                      break;
                    }
                }
              alpha *= 0.5;
              if (alpha < parameters.minimum_step_length)
                {
                  result.failure =
                    "the line search found no energy decrease down to "
                    "step length " +
                    format(parameters.minimum_step_length) + " (residual " +
                    format(result.residual_norm) + ")";
                  return result;
                }
            }
          // The convergence so far: full steps with a steady ratio.
          const double previous_norm   = result.residual_norm;
          const bool   exact_direction = exact;
          previous_decrement           = -slope;
          if (exact && alpha < 1.)
            {
              // A shortened exact step: back to the projected tangent.
              exact = false;
              problem.set_exact_tangent(false);
              cooldown = 5;
            }
          u.swap(trial);
          energy = trial_energy;
          // An energy that falls by more than 1e6 times the body's energy
          // scale E|Omega| within one step is unbounded below along the
          // path: an extension whose inverted states lie far below the rest
          // state (measured: isochoric Neo-Hookean + C1 from a scatter
          // falls to -1e205 J, then the residual overflows). No step
          // length or iteration count helps; say so instead of going on.
          if (problem.energy_scale() > 0. &&
              energy < start_energy - 1e6 * (std::abs(start_energy) +
                                             problem.energy_scale()))
            {
              result.failure =
                "the energy is unbounded below: the step's potential fell "
                "from " +
                format(start_energy) + " J to " + format(energy) +
                " J, more than 1e6 times the body's energy scale E|Omega| = " +
                format(problem.energy_scale()) +
                " J (the extension has inverted states far below the rest "
                "state: a limit of the energy, not of the solver)";
              return result;
            }
          if (residual_known)
            r.swap(trial_residual);
          else if (!problem.residual(u, r))
            {
              result.failure = "the residual is not defined";
              return result;
            }
          result.residual_norm = r.l2_norm();
          history.push_back(result.residual_norm);
          if (log != nullptr)
            {
              // |alpha d|_inf: the IPC-style step-size measure (divided by
              // the time step, a velocity), next to the force residual.
              const double increment = alpha * d.linfty_norm();
              *log << "    newton " << std::setw(4) << result.iterations
                   << "  residual " << format(result.residual_norm)
                   << "  potential " << format(energy) << "  decrement "
                   << format(-slope) << "  step " << format(alpha)
                   << "  max |du| " << format(increment)
                   << (inexact ? "  eta " + format(eta) : std::string())
                   << (exact_direction ? "  (exact finish)" : "") << std::endl;
            }
          if (alpha == 1. &&
              result.residual_norm > slow_ratio * previous_norm &&
              result.residual_norm < previous_norm)
            ++slow_steps;
          else
            slow_steps = 0;
        }
    }



    NonlinearSolveResult
    solve_kinsol(NonlinearProblem                &problem,
                 const NonlinearSolverParameters &parameters,
                 VectorType                      &u,
                 const double                     reference_norm)
    {
      NonlinearSolveResult result;
      VectorType           r;
      problem.reinit_vector(r);
      // KINSOL measures the residual in the maximum norm; the l2 tolerance
      // is converted conservatively below.
      double tolerance = 0.;
      if (!initial_residual(
            problem, parameters, u, reference_norm, r, tolerance, result))
        return result;
      if (result.residual_norm <= tolerance)
        {
          result.converged = true;
          return result;
        }

      typename KINSOL::AdditionalData data(
        parameters.kinsol_strategy == KinsolStrategy::newton ?
          KINSOL::AdditionalData::newton :
          KINSOL::AdditionalData::linesearch,
        parameters.max_iterations,
        tolerance / std::sqrt(static_cast<double>(u.size())),
        // KINSOL's default step tolerance (eps^(2/3) of the scaled step)
        // stops a solve whose steps are small against u long before the
        // residual is: with a mass term (backward Euler) a residual of
        // 1e-5 is a step of 1e-9. Our residual test decides instead.
        1e3 * std::numeric_limits<double>::epsilon(),
        false,
        parameters.jacobian_interval);
      KINSOL solver(data, u.get_mpi_communicator());

      // Every callback runs through the guard: a SolverFailure (a failed
      // linear solve or tangent set-up) is recoverable (1: KINSOL shortens
      // the step or stops), anything else is kept and rethrown after KINSOL
      // returns (-1: fatal).
      CallbackGuard guard;
      solver.reinit_vector = [&](VectorType &v) { problem.reinit_vector(v); };
      const MPI_Comm communicator = u.get_mpi_communicator();
      // KINSOL's memory exists once it calls back: the first residual
      // installs the handler that keeps KINSOL's error messages.
      std::string kinsol_message;
      bool        handler_installed = false;
      solver.residual = [&](const VectorType &x, VectorType &f) -> int {
        if (!handler_installed)
          {
            KINSetErrHandlerFn(solver.*get(KinsolMemoryTag()),
                               keep_kinsol_message,
                               &kinsol_message);
            handler_installed = true;
          }
        return guard.call([&]() {
          if (!problem.residual(x, f))
            return 1;
          // Every rank must give KINSOL the same answer.
          bool finite = true;
          for (const auto value : f)
            finite = finite && std::isfinite(value);
          return Utilities::MPI::min(finite ? 1 : 0, communicator) == 1 ? 0 : 1;
        });
      };
      solver.setup_jacobian = [&](const VectorType &x,
                                  const VectorType &) -> int {
        return guard.call([&]() {
          problem.setup_jacobian(x);
          return 0;
        });
      };
      solver.solve_with_jacobian =
        [&](const VectorType &rhs, VectorType &x, const double) -> int {
        return guard.call([&]() {
          x = 0.;
          result.linear_iterations += problem.solve_jacobian(rhs, x, 0.);
          return 0;
        });
      };

      VectorType solution(u);
      if (const auto report =
            guard.solve([&]() { result.iterations = solver.solve(solution); }))
        {
          // deal.II's report that KINSOL failed.
          const auto position = report->find("KINSOL");
          result.failure =
            "KINSOL failed" +
            (position == std::string::npos ?
               std::string() :
               ": " + report->substr(position,
                                     report->find('\n', position) - position));
          if (!kinsol_message.empty())
            result.failure += " (" + kinsol_message + ")";
          else if (!guard.last_failure.empty())
            result.failure += " (" + guard.last_failure + ")";
          return result;
        }
      if (!problem.residual(solution, r))
        {
          result.failure = "the residual is not defined at KINSOL's solution";
          return result;
        }
      result.residual_norm = r.l2_norm();
      // KINSOL also returns normally when its step stalls (KIN_STEP_LT_STPTOL),
      // which need not be a solution.
      if (!(result.residual_norm <= tolerance))
        {
          result.failure = "KINSOL stopped at residual " +
                           format(result.residual_norm) + " (tolerance " +
                           format(tolerance) + ")";
          if (!kinsol_message.empty())
            result.failure += ": " + kinsol_message;
          return result;
        }
      u                = solution;
      result.converged = true;
      return result;
    }
  } // namespace Solver
} // namespace InvertibleElasticity
