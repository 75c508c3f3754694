// The energy account every stepper keeps: its checkpoint record and its
// final lines.
#include <invertible_elasticity/postprocessing/energy_account.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Postprocessing
  {
    namespace
    {
      /// Six digits in scientific notation; "n/a" for a NaN (the energy of
      /// Extension = ife is not defined).
      std::string
      number(const double x)
      {
        if (std::isnan(x))
          return "n/a";
        std::ostringstream s;
        s << std::scientific << std::setprecision(6) << x;
        return s.str();
      }
    } // namespace



    void
    EnergyAccount::save(CheckpointRecord &record) const
    {
      record.set("work", work);
      record.set("dissipation", dissipation);
      record.set("friction_dissipation", friction_dissipation);
      record.set("initial_total", initial_total);
      record.set_numbers("initial_momentum",
                         {initial_momentum[0],
                          initial_momentum[1],
                          initial_momentum[2]});
    }



    void
    EnergyAccount::load(const CheckpointRecord &record)
    {
      record.expect_only({"work",
                          "dissipation",
                          "friction_dissipation",
                          "initial_total",
                          "initial_momentum"});
      work                 = record.number("work");
      dissipation          = record.number("dissipation");
      friction_dissipation = record.number("friction_dissipation");
      initial_total        = record.number("initial_total");
      const auto momentum  = record.numbers("initial_momentum", 3);
      for (unsigned int c = 0; c < 3; ++c)
        initial_momentum[c] = momentum[c];
    }



    std::string
    EnergyAccount::balance_line(const double kinetic_energy,
                                const double balance_error,
                                const bool   with_friction) const
    {
      return "energy balance: kinetic " + number(kinetic_energy) +
             ", work of loads and boundaries " + number(work) +
             ", dissipated by damping " + number(dissipation) +
             (with_friction ?
                ", dissipated by friction " + number(friction_dissipation) :
                std::string()) +
             ", balance error " + number(balance_error);
    }



    template <int dim>
    std::string
    EnergyAccount::momentum_line(
      const dealii::Tensor<1, dim> &final_momentum) const
    {
      const dealii::Tensor<1, dim> initial = initial_momentum_in<dim>();
      std::ostringstream           line;
      line << std::scientific << std::setprecision(10) << "linear momentum:";
      for (unsigned int c = 0; c < dim; ++c)
        line << ' ' << "xyz"[c] << ' ' << final_momentum[c];
      line << std::setprecision(2)
           << " (change since t = 0: " << (final_momentum - initial).norm()
           << ")";
      return line.str();
    }



    template std::string
    EnergyAccount::momentum_line(const dealii::Tensor<1, 2> &) const;
    template std::string
    EnergyAccount::momentum_line(const dealii::Tensor<1, 3> &) const;
  } // namespace Postprocessing
} // namespace InvertibleElasticity
