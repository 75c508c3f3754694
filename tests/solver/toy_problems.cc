// The nonlinear and time-integration solvers on toy problems with known
// answers, independent of finite elements:
// 1. The energy Newton (with line search) and KINSOL on the strictly convex
//    E(x) = sum_i (x_i - c_i)^4 / 4 + (x_i - c_i)^2 / 2 + x_i x_{i+1} / 4
//    (a coupling that keeps the Hessian positive definite), started far
//    away: both must reach the minimizer, whose gradient vanishes; the
//    minimizer is compared with an independent scalar fixed-point solve.
// 2. IDA (through Solver::solve_dae_with_ida, the program's own driver) on
//    the harmonic oscillator x'' = -w^2 x as y = [x; v]: the error against
//    cos(w t) at every output time is within a bound proportional to the
//    tolerance, falls when the tolerance is tightened, and the energy
//    x^2 w^2 / 2 + v^2 / 2 drifts by less than that bound.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/ida_solver.h>
#include <invertible_elasticity/solver/nonlinear_solvers.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;

namespace
{
  constexpr unsigned int n = 8;

  double
  center(const unsigned int i)
  {
    return 1. + 0.5 * i;
  }

  /// The convex quartic above as a NonlinearProblem.
  class ConvexQuartic : public Solver::NonlinearProblem
  {
  public:
    void
    reinit_vector(VectorType &v) const override
    {
      v.reinit(complete_index_set(n), MPI_COMM_WORLD);
    }
    bool
    has_energy() const override
    {
      return true;
    }
    bool
    energy(const VectorType &x, double &value) override
    {
      value = 0.;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double d = x[i] - center(i);
          value += d * d * d * d / 4 + d * d / 2;
          if (i + 1 < n)
            value += x[i] * x[i + 1] / 4;
        }
      return true;
    }
    bool
    residual(const VectorType &x, VectorType &r) override
    {
      for (unsigned int i = 0; i < n; ++i)
        {
          const double d = x[i] - center(i);
          r[i]           = d * d * d + d + (i > 0 ? x[i - 1] / 4 : 0.) +
                 (i + 1 < n ? x[i + 1] / 4 : 0.);
        }
      r.compress(VectorOperation::insert);
      return true;
    }
    void
    setup_jacobian(const VectorType &x) override
    {
      diagonal.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const double d = x[i] - center(i);
          diagonal[i]    = 3 * d * d + 1;
        }
    }
    /// The tridiagonal Hessian (diagonal, 1/4 off the diagonal), solved by
    /// the Thomas algorithm.
    unsigned int
    solve_jacobian(const VectorType &rhs, VectorType &x, const double) override
    {
      std::vector<double> c(n), d(n);
      const double        off = 0.25;
      c[0]                    = off / diagonal[0];
      d[0]                    = rhs[0] / diagonal[0];
      for (unsigned int i = 1; i < n; ++i)
        {
          const double m = diagonal[i] - off * c[i - 1];
          c[i]           = off / m;
          d[i]           = (rhs[i] - off * d[i - 1]) / m;
        }
      x[n - 1] = d[n - 1];
      for (unsigned int i = n - 1; i-- > 0;)
        x[i] = d[i] - c[i] * x[i + 1];
      x.compress(VectorOperation::insert);
      return 1;
    }

  private:
    std::vector<double> diagonal;
  };

  /// x'' = -w^2 x as y = [x; v]: F = [x' - v; v' + w^2 x].
  class Oscillator : public Solver::DaeProblem
  {
  public:
    explicit Oscillator(const double omega)
      : omega(omega)
    {}
    void
    reinit_vector(BlockVectorType &v) const override
    {
      v.reinit(std::vector<IndexSet>(2, complete_index_set(1)), MPI_COMM_WORLD);
    }
    IndexSet
    differential_components() const override
    {
      return complete_index_set(2);
    }
    bool
    residual(const double,
             const BlockVectorType &y,
             const BlockVectorType &y_dot,
             BlockVectorType       &F) override
    {
      F.block(0)[0] = y_dot.block(0)[0] - y.block(1)[0];
      F.block(1)[0] = y_dot.block(1)[0] + omega * omega * y.block(0)[0];
      F.compress(VectorOperation::insert);
      return true;
    }
    void
    setup_jacobian(const double,
                   const BlockVectorType &,
                   const BlockVectorType &,
                   const double a) override
    {
      alpha = a;
    }
    // [a, -1; w^2, a] [x_u; x_v] = [b_u; b_v].
    unsigned int
    solve_jacobian(const BlockVectorType &rhs, BlockVectorType &x) override
    {
      const double det = alpha * alpha + omega * omega;
      const double bu = rhs.block(0)[0], bv = rhs.block(1)[0];
      x.block(0)[0] = (alpha * bu + bv) / det;
      x.block(1)[0] = (alpha * bv - omega * omega * bu) / det;
      x.compress(VectorOperation::insert);
      return 1;
    }
    void
    output(const double           t,
           const BlockVectorType &y,
           const BlockVectorType &,
           const unsigned int,
           const Solver::IdaStatistics &) override
    {
      const double x = y.block(0)[0], v = y.block(1)[0];
      max_error = std::max(max_error, std::abs(x - std::cos(omega * t)));
      const double energy = 0.5 * (omega * omega * x * x + v * v);
      max_drift           = std::max(max_drift,
                           std::abs(energy - 0.5 * omega * omega) /
                             (0.5 * omega * omega));
      ++n_outputs;
    }

    const double omega;
    double       alpha     = 0.;
    double       max_error = 0., max_drift = 0.;
    unsigned int n_outputs = 0;
  };
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  auto                            &out = Testing::output();

  // 1. Energy Newton and KINSOL on the convex quartic.
  {
    // The minimizer by Gauss-Seidel on the scalar equations (each a
    // monotone cubic, solved by bisection): independent of both solvers.
    std::vector<double> reference(n, 0.);
    for (unsigned int sweep = 0; sweep < 200; ++sweep)
      for (unsigned int i = 0; i < n; ++i)
        {
          const double s = (i > 0 ? reference[i - 1] / 4 : 0.) +
                           (i + 1 < n ? reference[i + 1] / 4 : 0.);
          double lo = -100., hi = 100.;
          for (unsigned int k = 0; k < 200; ++k)
            {
              const double mid = 0.5 * (lo + hi), d = mid - center(i);
              (d * d * d + d + s > 0 ? hi : lo) = mid;
            }
          reference[i] = 0.5 * (lo + hi);
        }

    Solver::NonlinearSolverParameters parameters;
    parameters.max_iterations     = 100;
    parameters.absolute_tolerance = 1e-12;
    parameters.relative_tolerance = 1e-14;
    for (const auto method :
         {Solver::NonlinearMethod::newton, Solver::NonlinearMethod::kinsol})
      {
        ConvexQuartic problem;
        VectorType    x;
        problem.reinit_vector(x);
        for (unsigned int i = 0; i < n; ++i)
          x[i] = -20. + 7. * i; // far from the minimizer
        x.compress(VectorOperation::insert);
        parameters.method = method;
        const auto result =
          (method == Solver::NonlinearMethod::newton ?
             Solver::solve_energy_newton(problem, parameters, x) :
             Solver::solve_kinsol(problem, parameters, x));
        double error = 0.;
        for (unsigned int i = 0; i < n; ++i)
          error = std::max(error, std::abs(x[i] - reference[i]));
        out << (method == Solver::NonlinearMethod::newton ? "energy newton" :
                                                            "kinsol")
            << ": converged " << Testing::yes_no(result.converged)
            << ", residual below 1e-9 "
            << Testing::yes_no(result.residual_norm <= 1e-9)
            << ", distance to the minimizer below 1e-10 "
            << Testing::yes_no(error < 1e-10) << std::endl;
      }
  }

  // 2. IDA on the harmonic oscillator, two tolerances.
  {
    const double omega          = 2 * numbers::PI;
    double       previous_error = 0.;
    for (const double tolerance : {1e-6, 1e-9})
      {
        Oscillator      problem(omega);
        BlockVectorType y, y_dot;
        problem.reinit_vector(y);
        problem.reinit_vector(y_dot);
        y.block(0)[0]     = 1.;
        y_dot.block(1)[0] = -omega * omega;
        y.compress(VectorOperation::insert);
        y_dot.compress(VectorOperation::insert);
        Solver::IdaSettings settings;
        settings.final_time         = 3.;
        settings.output_period      = 0.01;
        settings.initial_step       = 1e-4;
        settings.relative_tolerance = tolerance;
        settings.absolute_tolerance = tolerance;
        const auto statistics =
          Solver::solve_dae_with_ida(problem, settings, y, y_dot);
        // Three periods: the global error grows to 14 (1e-6) and 51 (1e-9)
        // times the tolerance.
        out << "IDA, tolerance " << tolerance << ": " << problem.n_outputs
            << " outputs, error below 100 * tolerance "
            << Testing::yes_no(problem.max_error < 100 * tolerance)
            << ", energy drift below 200 * tolerance "
            << Testing::yes_no(problem.max_drift < 200 * tolerance)
            << ", order at most 5 "
            << Testing::yes_no(statistics.last_order >= 1 &&
                               statistics.last_order <= 5)
            << std::endl;
        if (previous_error > 0)
          out << "error falls by more than 100 when the tolerance falls by "
                 "1000: "
              << Testing::yes_no(problem.max_error < previous_error / 100)
              << std::endl;
        previous_error = problem.max_error;
        std::cerr << "tolerance " << tolerance << ": error "
                  << problem.max_error << ", drift " << problem.max_drift
                  << ", steps " << statistics.steps << std::endl;
      }
  }
}
