// The time axis of the step loops: steps, halving, regrowth, the end, and
// the axis's record in a checkpoint.

#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/time_integration/time_control.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    TimeControl::TimeControl(const TimeIntegrationParameters &axis,
                             const unsigned int               max_halvings,
                             const unsigned int               growth_iterations)
      : axis(axis)
      , halving_limit(max_halvings)
      , growth_iterations(growth_iterations)
      , dt(axis.time_step)
    {}



    std::string
    TimeControl::restore(const Output::Checkpoint &checkpoint)
    {
      n_steps     = checkpoint.step;
      t           = checkpoint.time;
      dt          = checkpoint.next_step;
      time_anchor = checkpoint.time_anchor;
      n_uniform   = checkpoint.uniform_steps;
      n_halvings  = 0;
      if (checkpoint.time_step == axis.time_step)
        return "";
      time_anchor = t;
      n_uniform   = 0;
      dt          = std::min(dt, axis.time_step);
      std::ostringstream line;
      line << std::scientific << std::setprecision(3) << "restart: Time step "
           << axis.time_step << " instead of the checkpoint's "
           << checkpoint.time_step
           << ": the time axis starts anew at t = " << t;
      return line.str();
    }



    void
    TimeControl::save(Output::Checkpoint &checkpoint) const
    {
      checkpoint.step          = n_steps;
      checkpoint.time          = t;
      checkpoint.next_step     = dt;
      checkpoint.time_step     = axis.time_step;
      checkpoint.time_anchor   = time_anchor;
      checkpoint.uniform_steps = n_uniform;
    }



    TimeControl::Trial
    TimeControl::trial() const
    {
      Trial        trial;
      const double t_end = axis.step_end(t, dt);
      trial.uniform      = (t_end != axis.end_time && dt == axis.time_step);
      trial.t_new =
        trial.uniform ? time_anchor + (n_uniform + 1) * axis.time_step : t_end;
      trial.dt = trial.t_new - t;
      return trial;
    }



    double
    TimeControl::report_period() const
    {
      const double rest    = axis.end_time - t;
      const double reports = axis.steps_from(t);
      return reports * axis.time_step > rest ? axis.time_step : rest / reports;
    }



    bool
    TimeControl::halve(const Trial &trial)
    {
      const double smallest_step =
        axis.time_step * std::ldexp(1., -static_cast<int>(halving_limit));
      if (n_halvings == halving_limit ||
          trial.dt / 2 < smallest_step * (1. - 1e-12) ||
          !(t + trial.dt / 2 > t))
        return false;
      ++n_halvings;
      dt = trial.dt / 2;
      return true;
    }



    void
    TimeControl::accept(const Trial &trial, const unsigned int iterations)
    {
      n_halvings = 0;
      t          = trial.t_new;
      ++n_steps;
      if (trial.uniform)
        ++n_uniform;
      else
        {
          time_anchor = t;
          n_uniform   = 0;
        }
      if (growth_iterations == 0 || iterations <= growth_iterations)
        dt = std::min(2 * trial.dt, axis.time_step);
    }
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
