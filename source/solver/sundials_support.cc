#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/sundials_support.h>

#include <deal.II/base/exceptions.h>

namespace InvertibleElasticity
{
  namespace Solver
  {
    int
    CallbackGuard::call(const std::function<int()> &callback)
    {
      try
        {
          return callback();
        }
      catch (const SolverFailure &e)
        {
          last_failure = e.what();
          return 1;
        }
      catch (...)
        {
          if (!kept_exception)
            kept_exception = std::current_exception();
          return -1;
        }
    }



    std::optional<std::string>
    CallbackGuard::solve(const std::function<void()> &solve)
    {
      try
        {
          solve();
        }
      catch (const dealii::ExceptionBase &e)
        {
          rethrow_kept_exception();
          return std::string(e.what());
        }
      catch (...)
        {
          rethrow_kept_exception();
          throw;
        }
      rethrow_kept_exception();
      return std::nullopt;
    }



    void
    CallbackGuard::rethrow_kept_exception()
    {
      if (kept_exception)
        {
          const std::exception_ptr e = kept_exception;
          kept_exception             = nullptr;
          std::rethrow_exception(e);
        }
    }
  } // namespace Solver
} // namespace InvertibleElasticity
