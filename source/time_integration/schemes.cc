// The scheme table: each scheme's one spelling (parameter files,
// checkpoints, messages), its flags and the stepper that runs it. A new
// scheme is a value of `Scheme` (time_integration_parameters.h), its
// stepper's files and one row here (doc/architecture.md, "Adding a
// scheme").

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/time_integration/backward_euler_stepper.h>
#include <invertible_elasticity/time_integration/ida_stepper.h>
#include <invertible_elasticity/time_integration/newmark_stepper.h>
#include <invertible_elasticity/time_integration/quasi_static_stepper.h>
#include <invertible_elasticity/time_integration/stepper.h>
#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <memory>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    namespace
    {
      template <template <int> class StepperType, int dim>
      std::unique_ptr<Stepper<dim>>
      make(const SimulationParts<dim> &parts)
      {
        return std::make_unique<StepperType<dim>>(parts);
      }

      /// One row of the table: the scheme, its flags and its stepper.
      template <template <int> class StepperType>
      SchemeTraits
      row(const Scheme scheme,
          const char  *name,
          const bool   dynamic,
          const bool   minimization,
          const bool   acceleration)
      {
        return {scheme,
                name,
                dynamic,
                minimization,
                acceleration,
                &make<StepperType, 2>,
                &make<StepperType, 3>};
      }
    } // namespace



    const std::vector<SchemeTraits> &
    schemes()
    {
      // clang-format off
      //                                                                     dynamic minimization acceleration
      static const std::vector<SchemeTraits> table{
        row<QuasiStaticStepper>(Scheme::static_loading, "static",            false,  true,        false),
        row<BackwardEulerStepper>(Scheme::backward_euler, "backward euler",  true,   true,        false),
        row<IdaStepper>(Scheme::ida, "ida",                                  true,   false,       false),
        row<NewmarkStepper>(Scheme::newmark, "newmark",                      true,   true,        true),
        row<NewmarkStepper>(Scheme::generalized_alpha, "generalized alpha",  true,   true,        true)};
      // clang-format on
      return table;
    }



    const SchemeTraits &
    traits(const Scheme scheme)
    {
      for (const SchemeTraits &t : schemes())
        if (t.scheme == scheme)
          return t;
      throw InternalError("a scheme without a row in the scheme table");
    }



    std::string
    scheme_name(const Scheme scheme)
    {
      return traits(scheme).name;
    }



    template <int dim>
    std::unique_ptr<Stepper<dim>>
    make_stepper(const SimulationParts<dim> &parts)
    {
      const SchemeTraits &t = traits(parts.time_integration.scheme);
      if constexpr (dim == 2)
        return t.make_2d(parts);
      else
        return t.make_3d(parts);
    }

    template std::unique_ptr<Stepper<2>>
    make_stepper(const SimulationParts<2> &);
    template std::unique_ptr<Stepper<3>>
    make_stepper(const SimulationParts<3> &);
  } // namespace TimeIntegration
} // namespace InvertibleElasticity
