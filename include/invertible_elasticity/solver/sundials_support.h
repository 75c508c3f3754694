#ifndef invertible_elasticity_solver_sundials_support_h
#define invertible_elasticity_solver_sundials_support_h

// What the two files that touch deal.II's SUNDIALS wrappers share
// (solver/nonlinear_solvers.cc for KINSOL, solver/ida_solver.cc for IDA):
// the one way an exception is carried across SUNDIALS, and the access to
// the wrappers' private memory pointers.

#include <deal.II/base/config.h>

#include <exception>
#include <functional>
#include <optional>
#include <string>

// ExposeMember below names SUNDIALS::KINSOL::kinsol_mem and
// SUNDIALS::IDA::ida_mem, private members of deal.II 9.4's wrappers, and
// the callbacks assume 9.4's wrappers, which do not catch exceptions
// themselves. Another deal.II may rename or remove those members, or
// change how callbacks report errors: check solver/ida_solver.cc and
// solver/nonlinear_solvers.cc against its wrappers before allowing it here.
#if DEAL_II_VERSION_MAJOR != 9 || DEAL_II_VERSION_MINOR != 4
#  error "invertible-elasticity needs deal.II 9.4 (solver/sundials_support.h)"
#endif

namespace InvertibleElasticity
{
  namespace Solver
  {
    /**
     * The one way an exception crosses SUNDIALS (KINSOL and IDA): no
     * exception may unwind SUNDIALS' C frames, so every callback SUNDIALS
     * calls runs through call(), which turns a SolverFailure into the
     * recoverable return code 1 (its message kept in last_failure: KINSOL or
     * IDA shortens the step or gives up) and any other exception into the
     * fatal -1, the exception kept. The solve itself runs through solve(),
     * which rethrows the kept exception once SUNDIALS has returned.
     */
    class CallbackGuard
    {
    public:
      /// @p callback's return code, or 1 for a SolverFailure, or -1 for any
      /// other exception (the first one is kept).
      int
      call(const std::function<int()> &callback);

      /**
       * Runs @p solve (a wrapper's solve, whose SUNDIALS callbacks go
       * through call()). A kept exception is rethrown first, once SUNDIALS
       * has returned; then an exception of ours (an Error thrown by code
       * deal.II calls outside SUNDIALS, such as IDA's output step) or one
       * that is not deal.II's passes. What is left is deal.II's report that
       * SUNDIALS failed: its message is returned, for the caller to turn
       * into a SolverFailure or a failed solve; nothing if @p solve
       * returned.
       */
      std::optional<std::string>
      solve(const std::function<void()> &solve);

      /// Rethrows the kept exception, if any: for code deal.II calls
      /// outside SUNDIALS (IDA's output step) that must not go on after a
      /// callback failed fatally.
      void
      rethrow_kept_exception();

      /// The message of the last SolverFailure a callback threw.
      std::string last_failure;

    private:
      std::exception_ptr kept_exception;
    };

    /*
     * Access to a private member of deal.II's wrappers, which keep
     * SUNDIALS' memory (needed to catch SUNDIALS' error messages and to read
     * IDA's step statistics) private in deal.II 9.4. An explicit
     * instantiation may name a private member ([temp.spec] in C++17): a
     * file declares a tag for the member,
     *
     *   struct IdaMemoryTag
     *   {
     *     using type = void *IDA::*;
     *     friend type get(IdaMemoryTag);
     *   };
     *   template struct ExposeMember<IdaMemoryTag, &IDA::ida_mem>;
     *
     * in namespace Solver, where ExposeMember is (so that the get() the tag
     * declares is the one ExposeMember defines), once in the program, and
     * reads the member as ida.*get(IdaMemoryTag()).
     */
    template <typename Tag, typename Tag::type member>
    struct ExposeMember
    {
      friend typename Tag::type
      get(Tag)
      {
        return member;
      }
    };
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
