#ifndef invertible_elasticity_postprocessing_energy_account_h
#define invertible_elasticity_postprocessing_energy_account_h

#include <invertible_elasticity/base/checkpoint_record.h>

#include <deal.II/base/tensor.h>

#include <string>

namespace InvertibleElasticity
{
  namespace Postprocessing
  {
    /**
     * The energy account of a run: the work done on the body by the loads
     * and the Dirichlet boundaries (their reactions) and by moving
     * obstacles since t = 0, the energy damping took out, the energy
     * friction took out, and the total (elastic + kinetic) energy
     * and the linear momentum at t = 0. Every stepper keeps one (how it
     * adds a step's work is the scheme's: backward Euler sums f.du per
     * step, IDA integrates between reported times); a checkpoint stores it
     * as one record, so that a restart goes on with the same account.
     */
    struct EnergyAccount
    {
      double work = 0.;
      /// Rayleigh damping's dissipation.
      double dissipation = 0.;
      /// Contact friction's dissipation (the work of mu lambda |slip|).
      double friction_dissipation = 0.;
      double initial_total        = 0.;
      /// Three components whatever the dimension (the checkpoint's form).
      dealii::Tensor<1, 3> initial_momentum;

      /// Start the account at the state of t = 0.
      void
      start(const double elastic_energy, const double kinetic_energy)
      {
        initial_total = elastic_energy + kinetic_energy;
      }

      template <int dim>
      void
      set_initial_momentum(const dealii::Tensor<1, dim> &momentum)
      {
        initial_momentum = dealii::Tensor<1, 3>();
        for (unsigned int c = 0; c < dim; ++c)
          initial_momentum[c] = momentum[c];
      }

      template <int dim>
      dealii::Tensor<1, dim>
      initial_momentum_in() const
      {
        dealii::Tensor<1, dim> momentum;
        for (unsigned int c = 0; c < dim; ++c)
          momentum[c] = initial_momentum[c];
        return momentum;
      }

      void
      add_work(const double step_work)
      {
        work += step_work;
      }

      void
      add_dissipation(const double step_dissipation)
      {
        dissipation += step_dissipation;
      }

      void
      add_friction_dissipation(const double step_dissipation)
      {
        friction_dissipation += step_dissipation;
      }

      /// (elastic + kinetic + dissipated - work) - the initial total: zero
      /// for an exact integrator without quadrature error of the work.
      double
      balance_error(const double elastic_energy,
                    const double kinetic_energy) const
      {
        return elastic_energy + kinetic_energy + dissipation +
               friction_dissipation - work - initial_total;
      }

      /// "energy balance: kinetic .., work of loads and boundaries ..,
      /// dissipated by damping .., [dissipated by friction .., ]balance
      /// error .." for the final report (friction's part @p with_friction).
      std::string
      balance_line(const double kinetic_energy,
                   const double balance_error,
                   const bool   with_friction) const;

      /// The account's entries of a checkpoint record (work, dissipation,
      /// friction_dissipation, initial_total, initial_momentum).
      void
      save(CheckpointRecord &record) const;

      /// The account of a checkpoint @p record (a damaged entry is
      /// refused naming it).
      void
      load(const CheckpointRecord &record);

      /// "linear momentum: x .. y .. (change since t = 0: ..)" for the
      /// final report.
      template <int dim>
      std::string
      momentum_line(const dealii::Tensor<1, dim> &final_momentum) const;
    };
  } // namespace Postprocessing
} // namespace InvertibleElasticity

#endif
