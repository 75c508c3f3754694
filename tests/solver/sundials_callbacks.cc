// The program's exception scheme, and how exceptions cross SUNDIALS
// (Solver::CallbackGuard): every Error carries its exit status; a
// SolverFailure thrown in a KINSOL or IDA callback is recoverable (KINSOL
// goes on, here to the solution, or reports a failed solve; IDA retries and
// gives up with a SolverFailure of its own), any other exception thrown in
// a callback comes out of the solve as itself, after SUNDIALS has returned;
// an Error thrown by IDA's output step passes as itself.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/ida_solver.h>
#include <invertible_elasticity/solver/nonlinear_solvers.h>

#include <deal.II/base/mpi.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;

namespace
{
  /// Where a test problem throws.
  enum class Throw
  {
    nothing,
    in_residual,
    in_setup,
    in_solve,
    in_output
  };

  /// f(x) = x - 2 in one unknown, throwing what @p thrower throws where
  /// it is told to (not in the first residual, which solve_kinsol()
  /// evaluates itself).
  class Line : public Solver::NonlinearProblem
  {
  public:
    Line(const Throw where, const std::function<void()> &thrower)
      : where(where)
      , thrower(thrower)
    {}
    void
    reinit_vector(VectorType &v) const override
    {
      v.reinit(complete_index_set(1), MPI_COMM_WORLD);
    }
    bool
    has_energy() const override
    {
      return false;
    }
    bool
    energy(const VectorType &, double &) override
    {
      return false;
    }
    bool
    residual(const VectorType &x, VectorType &r) override
    {
      if (where == Throw::in_residual && n_residuals++ > 0)
        thrower();
      r[0] = x[0] - 2.;
      r.compress(VectorOperation::insert);
      return true;
    }
    void
    setup_jacobian(const VectorType &) override
    {
      if (where == Throw::in_setup)
        thrower();
    }
    unsigned int
    solve_jacobian(const VectorType &rhs, VectorType &x, const double) override
    {
      if (where == Throw::in_solve)
        thrower();
      x[0] = rhs[0];
      x.compress(VectorOperation::insert);
      return 1;
    }

  private:
    const Throw                 where;
    const std::function<void()> thrower;
    unsigned int                n_residuals = 0;
  };

  /// x' = -x as y = [x] (one block), throwing what @p thrower throws
  /// where it is told to (in the residual once t > 0.5, in the output at
  /// output 3, t = 0.3).
  class Decay : public Solver::DaeProblem
  {
  public:
    Decay(const Throw where, const std::function<void()> &thrower)
      : where(where)
      , thrower(thrower)
    {}
    void
    reinit_vector(BlockVectorType &v) const override
    {
      v.reinit(std::vector<IndexSet>(1, complete_index_set(1)), MPI_COMM_WORLD);
    }
    IndexSet
    differential_components() const override
    {
      return complete_index_set(1);
    }
    bool
    residual(const double           t,
             const BlockVectorType &y,
             const BlockVectorType &y_dot,
             BlockVectorType       &F) override
    {
      if (where == Throw::in_residual && t > 0.5)
        thrower();
      F.block(0)[0] = y_dot.block(0)[0] + y.block(0)[0];
      F.compress(VectorOperation::insert);
      return true;
    }
    void
    setup_jacobian(const double,
                   const BlockVectorType &,
                   const BlockVectorType &,
                   const double a) override
    {
      if (where == Throw::in_setup)
        thrower();
      alpha = a;
    }
    unsigned int
    solve_jacobian(const BlockVectorType &rhs, BlockVectorType &x) override
    {
      if (where == Throw::in_solve)
        thrower();
      x.block(0)[0] = rhs.block(0)[0] / (alpha + 1.);
      x.compress(VectorOperation::insert);
      return 1;
    }
    void
    output(const double,
           const BlockVectorType &,
           const BlockVectorType &,
           const unsigned int step,
           const Solver::IdaStatistics &) override
    {
      if (where == Throw::in_output && step == 3)
        thrower();
      n_outputs = step + 1;
    }

    unsigned int n_outputs = 0;

  private:
    const Throw                 where;
    const std::function<void()> thrower;
    double                      alpha = 0.;
  };

  /// What came out of @p run: "nothing" or the kind and message of the
  /// exception, as main() would print it.
  std::string
  outcome(const std::function<std::string()> &run)
  {
    try
      {
        return run();
      }
    catch (const Error &e)
      {
        return std::string(e.kind()) + " (exit " +
               std::to_string(e.exit_status()) + "): " + e.what();
      }
    catch (const std::exception &e)
      {
        return std::string("another exception: ") + e.what();
      }
  }

  std::string
  kinsol(const Throw where, const std::function<void()> &thrower)
  {
    return outcome([&]() {
      Line       problem(where, thrower);
      VectorType x;
      problem.reinit_vector(x);
      Solver::NonlinearSolverParameters parameters;
      parameters.method = Solver::NonlinearMethod::kinsol;
      const auto result = Solver::solve_kinsol(problem, parameters, x);
      return std::string("returned, converged ") +
             Testing::yes_no(result.converged) +
             (result.converged ?
                std::string() :
                ", failure given " +
                  std::string(Testing::yes_no(!result.failure.empty())));
    });
  }

  std::string
  ida(const Throw where, const std::function<void()> &thrower)
  {
    return outcome([&]() {
      Decay           problem(where, thrower);
      BlockVectorType y, y_dot;
      problem.reinit_vector(y);
      problem.reinit_vector(y_dot);
      y.block(0)[0]     = 1.;
      y_dot.block(0)[0] = -1.;
      y.compress(VectorOperation::insert);
      y_dot.compress(VectorOperation::insert);
      Solver::IdaSettings settings;
      settings.final_time    = 1.;
      settings.output_period = 0.1;
      settings.initial_step  = 1e-3;
      settings.minimum_step  = 1e-8;
      Solver::solve_dae_with_ida(problem, settings, y, y_dot);
      return "returned after " + std::to_string(problem.n_outputs) + " outputs";
    });
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  auto                            &out = Testing::output();

  // 1. Every Error says how main() reports it.
  out << outcome([]() -> std::string { throw InputError("a bad entry"); })
      << std::endl
      << outcome([]() -> std::string { throw SolverFailure("no step"); })
      << std::endl
      << outcome([]() -> std::string { throw OutputError("a full disk"); })
      << std::endl
      << outcome([]() -> std::string {
           throw RequirementFailure("inverted elements");
         })
      << std::endl
      << outcome([]() -> std::string { throw InternalError("a bug"); })
      << std::endl;

  const auto solver_failure = []() { throw SolverFailure("not solved"); };
  const auto input_error    = []() { throw InputError("not finite"); };
  const auto output_error   = []() { throw OutputError("cannot write"); };
  const auto internal_error = []() { throw InternalError("a bug"); };
  const auto logic_error    = []() { throw std::logic_error("a bug"); };

  // 2. KINSOL.
  out << "KINSOL, nothing thrown: " << kinsol(Throw::nothing, nullptr)
      << std::endl
      << "KINSOL, SolverFailure in the set-up: "
      << kinsol(Throw::in_setup, solver_failure) << std::endl
      << "KINSOL, SolverFailure in the solve: "
      << kinsol(Throw::in_solve, solver_failure) << std::endl
      << "KINSOL, InputError in the residual: "
      << kinsol(Throw::in_residual, input_error) << std::endl
      << "KINSOL, InternalError in the set-up: "
      << kinsol(Throw::in_setup, internal_error) << std::endl
      << "KINSOL, std::logic_error in the solve: "
      << kinsol(Throw::in_solve, logic_error) << std::endl;

  // 3. IDA. A SolverFailure in every residual after t = 0.5 makes IDA give
  // up (its message depends on SUNDIALS, only the class is shown).
  out << "IDA, nothing thrown: " << ida(Throw::nothing, nullptr) << std::endl;
  const std::string given_up = ida(Throw::in_residual, solver_failure);
  out << "IDA, SolverFailure in the residual after t = 0.5: "
      << given_up.substr(0, given_up.find(':')) << std::endl
      << "IDA, InputError in the residual after t = 0.5: "
      << ida(Throw::in_residual, input_error) << std::endl
      << "IDA, InternalError in the set-up: "
      << ida(Throw::in_setup, internal_error) << std::endl
      << "IDA, std::logic_error in the solve: "
      << ida(Throw::in_solve, logic_error) << std::endl
      << "IDA, OutputError in the output step: "
      << ida(Throw::in_output, output_error) << std::endl;
}
