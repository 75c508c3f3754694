#ifndef invertible_elasticity_time_integration_ida_stepper_h
#define invertible_elasticity_time_integration_ida_stepper_h

#include <invertible_elasticity/time_integration/stepper.h>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    /**
     * `Scheme = ida`: SUNDIALS IDA (variable-order, variable-step BDF with
     * its own error control) on the first-order system in \f$y = [u; v]\f$
     * \f[ F(t, y, \dot y) = \begin{bmatrix} \dot u - v \\ M\dot v + C v +
     * f_{int}(u) - f_{ext}(t) \end{bmatrix} = 0, \f]
     * through deal.II's SUNDIALS::IDA over Trilinos block vectors. On the
     * Dirichlet DoFs the rows are the algebraic \f$u - g(t)\f$ and
     * \f$v - \dot g(t)\f$. IDA's Newton matrix \f$\partial F/\partial y +
     * \alpha\,\partial F/\partial\dot y\f$ is reduced to \f$(K + \alpha C +
     * \alpha^2 M)\,\delta u = b_v + (\alpha M + C) b_u\f$, \f$\delta v =
     * \alpha\delta u - b_u\f$, and solved with the shared tangent solver.
     * This is the only file that touches deal.II's IDA wrapper.
     */
    template <int dim>
    class IdaStepper : public Stepper<dim>
    {
    public:
      explicit IdaStepper(const SimulationParts<dim> &parts);

      /// The time control's record (IDA goes on from the checkpoint's
      /// time with a consistent acceleration and its last internal step)
      /// and the energy account's.
      void
      restore(const Output::Checkpoint &checkpoint,
              const VectorType         &u,
              const VectorType         &v) override;

      /// Run from (@p u, @p v) at t = 0, or at the time restore() read, to
      /// the end time.
      void
      run(VectorType &u, VectorType &v) override;

    private:
      using Stepper<dim>::parts;
      using Stepper<dim>::reporter;
      /// The report period, and IDA's axis record in checkpoints.
      using Stepper<dim>::control;
      using Stepper<dim>::restarted;
      TangentSystem<dim> tangent;
    };
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
