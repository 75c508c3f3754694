// Postprocessing::EnergyAccount, the energy bookkeeping every stepper shares
// (issue 17): its balance against a closed form and its final lines.
//
// 1. A forced, damped oscillator m x'' + c x' + k x = F with its exact
//    solution: the account is fed the work F dx and the dissipation c v^2 dt
//    of each step (trapezoidal rule, as the IDA stepper does between reported
//    times) and the exact elastic and kinetic energies. The balance error is
//    the quadrature error only: O(h^2), so it falls by 4 when the step is
//    halved. A wrong sign of the work or the dissipation in balance_error()
//    leaves an O(1) error that does not fall.
// 2. The account carried across a "restart" (copied at the midpoint, as a
//    checkpoint stores it) gives the same balance bit for bit.
// 3. The final lines: numbers, "n/a" for an undefined energy, the momentum
//    and its change in 2D and 3D.

#include <invertible_elasticity/postprocessing/energy_account.h>

#include <cmath>
#include <iostream>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;

namespace
{
  // m = 1, k = 4, c = 0.4 (damping ratio 0.1), F = 1.5, x(0) = 1, v(0) = 0.
  constexpr double m = 1., k = 4., c = 0.4, F = 1.5, x0 = 1.;

  struct State
  {
    double x, v;
  };

  State
  exact(const double t)
  {
    const double w0 = std::sqrt(k / m), zeta = c / (2. * std::sqrt(k * m));
    const double wd = w0 * std::sqrt(1. - zeta * zeta);
    const double A = x0 - F / k, B = zeta * w0 * A / wd;
    const double e = std::exp(-zeta * w0 * t);
    const double x = F / k + e * (A * std::cos(wd * t) + B * std::sin(wd * t));
    const double v = e * ((B * wd - zeta * w0 * A) * std::cos(wd * t) -
                          (A * wd + zeta * w0 * B) * std::sin(wd * t));
    return {x, v};
  }

  double
  elastic(const State &s)
  {
    return 0.5 * k * s.x * s.x;
  }

  double
  kinetic(const State &s)
  {
    return 0.5 * m * s.v * s.v;
  }

  /// Run the account to t = 3 in @p n steps; with @p restart_at > 0, copy
  /// the account at that step and go on with the copy.
  double
  final_balance_error(const unsigned int n,
                      const unsigned int restart_at = 0,
                      const bool         report     = false)
  {
    Postprocessing::EnergyAccount account;
    const State                   start = exact(0.);
    account.start(elastic(start), kinetic(start));
    const double h = 3. / n;
    for (unsigned int i = 0; i < n; ++i)
      {
        if (restart_at > 0 && i == restart_at)
          {
            const Postprocessing::EnergyAccount stored = account;
            account                                    = stored;
          }
        const State a = exact(i * h), b = exact((i + 1) * h);
        account.add_work(F * (b.x - a.x));
        account.add_dissipation(0.5 * h * c * (a.v * a.v + b.v * b.v));
      }
    const State end = exact(3.);
    if (report)
      Testing::output() << "  at t = 3: elastic " << elastic(end)
                        << ", kinetic " << kinetic(end) << ", work "
                        << account.work << ", dissipated "
                        << account.dissipation << std::endl;
    return account.balance_error(elastic(end), kinetic(end));
  }
} // namespace

int
main()
{
  auto &out = Testing::output();

  out << "1. Damped, forced oscillator: balance error against the step"
      << std::endl;
  final_balance_error(200, 0, true);
  double previous     = 0.;
  bool   second_order = true;
  for (const unsigned int n : {100u, 200u, 400u, 800u})
    {
      const double error = final_balance_error(n);
      out << "  " << n << " steps: |balance error| < 1e-3: "
          << (std::abs(error) < 1e-3 ? "yes" : "no");
      if (previous != 0.)
        {
          const double ratio = previous / error;
          out << ", ratio to the coarser step in [3.8, 4.2]: "
              << (ratio > 3.8 && ratio < 4.2 ? "yes" : "no");
          second_order = second_order && ratio > 3.8 && ratio < 4.2;
        }
      out << std::endl;
      previous = error;
    }
  out << "  second order: " << (second_order ? "yes" : "no") << std::endl;

  // The same sums with the dissipation left out: the error is the energy
  // damping took out, of order one, and does not fall with the step.
  {
    Postprocessing::EnergyAccount account;
    account.start(elastic(exact(0.)), kinetic(exact(0.)));
    const unsigned int n = 800;
    for (unsigned int i = 0; i < n; ++i)
      account.add_work(F * (exact((i + 1) * 3. / n).x - exact(i * 3. / n).x));
    const double error =
      account.balance_error(elastic(exact(3.)), kinetic(exact(3.)));
    out << "  without the dissipation the error is below -0.1 (energy lost): "
        << (error < -0.1 ? "yes" : "no") << std::endl;
  }

  out << "2. Restart at step 137 of 400: the same balance bit for bit: "
      << (final_balance_error(400, 137) == final_balance_error(400) ? "yes" :
                                                                      "no")
      << std::endl;

  out << "3. Final lines" << std::endl;
  {
    Postprocessing::EnergyAccount account;
    account.start(2., 0.5);
    account.add_work(1.25);
    account.add_dissipation(0.25);
    out << "  initial total " << account.initial_total << std::endl;
    out << "  balance error at elastic 2.5, kinetic 0.5: "
        << account.balance_error(2.5, 0.5) << std::endl;
    out << "  "
        << account.balance_line(0.5, account.balance_error(2.5, 0.5), false)
        << std::endl;
    out << "  " << account.balance_line(std::nan(""), std::nan(""), false)
        << std::endl;
    // Friction's dissipation is booked apart from damping's and closes the
    // balance as it does.
    account.add_friction_dissipation(0.125);
    out << "  with 0.125 dissipated by friction, balance error "
        << account.balance_error(2.5, 0.5) << std::endl;
    out << "  "
        << account.balance_line(0.5, account.balance_error(2.5, 0.5), true)
        << std::endl;

    Tensor<1, 2> p2;
    p2[0] = 1.;
    p2[1] = -2.;
    account.set_initial_momentum(p2);
    Tensor<1, 2> q2;
    q2[0] = 4.;
    q2[1] = 2.;
    out << "  " << account.momentum_line(q2) << std::endl;

    Tensor<1, 3> p3;
    p3[2] = 1.;
    account.set_initial_momentum(p3);
    out << "  " << account.momentum_line(p3) << std::endl;
  }
  return 0;
}
