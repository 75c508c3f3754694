#ifndef invertible_elasticity_time_integration_time_control_h
#define invertible_elasticity_time_integration_time_control_h

#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <string>

namespace InvertibleElasticity
{
  namespace Output
  {
    struct Checkpoint;
  }

  namespace TimeIntegration
  {
    /**
     * The time axis of a step loop (the role of step-44's Time and Lethe's
     * SimulationControl): the time and the step reached, the length of the
     * next step, its halving after a failed step and its regrowth after
     * accepted ones, the end of the run, and its own record in a
     * checkpoint.
     *
     * Steps of the full `Time step` are counted from the anchor, the last
     * time another step ended (t = anchor + n Time step: no drift of summed
     * steps); the last step ends exactly at `End time`, a remainder shorter
     * than TimeIntegrationParameters::end_merge_fraction Time step merged
     * into it (TimeIntegrationParameters::step_end()). A step may not
     * shrink below Time step / 2^(Maximum step halvings) in total (halvings
     * in a row reset after every accepted step, so alone they let the steps
     * creep towards a singular time with ever smaller steps), nor below the
     * resolution of t. After a halving the step grows back towards Time
     * step, doubling after every accepted step or, with `Step growth
     * iterations` > 0, only after one that took at most that many Newton
     * iterations.
     */
    class TimeControl
    {
    public:
      /// A step to try: its end, its length and whether it is one of the
      /// uniform grid's (anchor + n Time step).
      struct Trial
      {
        double t_new   = 0.;
        double dt      = 0.;
        bool   uniform = false;
      };

      TimeControl(const TimeIntegrationParameters &axis,
                  const unsigned int               max_halvings,
                  const unsigned int               growth_iterations);

      /**
       * Continue from @p checkpoint: its step and this control's record
       * "time" (time, next_step, time_step, anchor: the axis's anchor and
       * the uniform steps since), so that the times are those of the
       * uninterrupted run bit for bit. A damaged entry, or a checkpoint
       * after this file's End time, is refused (InputError). Where the file's
       * Time step is not the checkpoint's (a restart that continues a
       * struggling run with smaller steps), the axis starts anew at the
       * checkpoint's time, from a step no longer than the new Time step; the
       * line that says so is returned (empty otherwise).
       */
      std::string
      restore(const Output::Checkpoint &checkpoint);

      /// The step of @p checkpoint and this control's record "time" in it.
      void
      save(Output::Checkpoint &checkpoint) const;

      /// A scheme that takes its own steps (IDA) reached @p step at
      /// @p time and goes on with a step of @p next: the axis is anchored
      /// there (a restart starts the scheme afresh at that time).
      void
      reached(const unsigned int step, const double time, const double next);

      /// Whether no step is left (TimeIntegrationParameters::at_end()).
      bool
      finished() const
      {
        return axis.at_end(t);
      }

      /// The next step to try from the current time.
      Trial
      trial() const;

      /// The interval of a scheme that reports at its own pace (IDA) from
      /// the current time: Time step, the last report at End time; where
      /// End time leaves a remainder shorter than end_merge_fraction Time
      /// step, the reports spread evenly instead (each interval longer by
      /// less than that fraction), so that no report is a sliver of its
      /// own.
      double
      report_period() const;

      /// @p trial failed: true, with the next step halved, where another
      /// halving is allowed; false where the step may not shrink further.
      bool
      halve(const Trial &trial);

      /// @p trial was accepted after @p iterations Newton iterations: the
      /// time, the step and the axis move on, halvings in a row reset,
      /// the next step grows back towards Time step.
      void
      accept(const Trial &trial, const unsigned int iterations);

      double
      time() const
      {
        return t;
      }
      unsigned int
      step() const
      {
        return n_steps;
      }
      /// The length of the next step to try.
      double
      next_step() const
      {
        return dt;
      }
      /// The failed attempts in a row at the current step.
      unsigned int
      halvings() const
      {
        return n_halvings;
      }
      unsigned int
      max_halvings() const
      {
        return halving_limit;
      }
      double
      anchor() const
      {
        return time_anchor;
      }
      unsigned int
      uniform_steps() const
      {
        return n_uniform;
      }

    private:
      const TimeIntegrationParameters &axis;
      const unsigned int               halving_limit;
      const unsigned int               growth_iterations;
      double                           t           = 0.;
      unsigned int                     n_steps     = 0;
      double                           dt          = 0.;
      unsigned int                     n_halvings  = 0;
      double                           time_anchor = 0.;
      unsigned int                     n_uniform   = 0;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
