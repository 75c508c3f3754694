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
      const CheckpointRecord record = checkpoint.record("time");
      record.expect_only({"time", "next_step", "time_step", "anchor"});
      const double time_step = record.number("time_step");
      if (!(time_step > 0.))
        record.fail("time_step", "is not positive");
      n_steps = checkpoint.step;
      t       = record.number("time");
      if (t < 0.)
        record.fail("time", "is negative");
      dt = record.number("next_step");
      if (!(dt > 0.))
        record.fail("next_step", "is not positive");
      const std::vector<double> anchor = record.numbers("anchor", 2);
      if (anchor[0] < 0. || anchor[0] > t || anchor[1] < 0. ||
          anchor[1] > n_steps || anchor[1] != std::floor(anchor[1]))
        record.fail("anchor",
                    "is not a time up to the checkpoint's and a count of "
                    "steps up to its step");
      time_anchor = anchor[0];
      n_uniform   = static_cast<unsigned int>(anchor[1]);
      n_halvings  = 0;
      if (axis.end_time < t - 1e-9 * axis.time_step)
        {
          std::ostringstream text;
          text << "the checkpoint is at t = " << t << ", after the End time "
               << axis.end_time
               << " of this parameter file; a restart can only go on (set a "
                  "later End time)";
          checkpoint.refuse(text.str());
        }
      if (time_step == axis.time_step)
        return "";
      time_anchor = t;
      n_uniform   = 0;
      dt          = std::min(dt, axis.time_step);
      std::ostringstream line;
      line << std::scientific << std::setprecision(3) << "restart: Time step "
           << axis.time_step << " instead of the checkpoint's " << time_step
           << ": the time axis starts anew at t = " << t;
      return line.str();
    }



    void
    TimeControl::save(Output::Checkpoint &checkpoint) const
    {
      checkpoint.step          = n_steps;
      CheckpointRecord &record = checkpoint.record("time");
      record.set("time", t);
      record.set("next_step", dt);
      record.set("time_step", axis.time_step);
      record.set_numbers("anchor",
                         {time_anchor, static_cast<double>(n_uniform)});
    }



    void
    TimeControl::reached(const unsigned int step,
                         const double       time,
                         const double       next)
    {
      n_steps     = step;
      t           = time;
      dt          = next;
      time_anchor = time;
      n_uniform   = 0;
      n_halvings  = 0;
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
