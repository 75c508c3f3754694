#ifndef invertible_elasticity_solver_solver_parameters_h
#define invertible_elasticity_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <array>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solver
  {
    using namespace dealii;

    /// `Nonlinear solver/Method`.
    enum class NonlinearMethod
    {
      /// Our Newton on the energy, with a backtracking line search.
      newton,
      /// SUNDIALS KINSOL on the residual.
      kinsol
    };

    /// `Nonlinear solver/KINSOL strategy`.
    enum class KinsolStrategy
    {
      newton,
      linesearch
    };

    /// `Nonlinear solver/Linear tolerance`: how accurately the energy
    /// Newton asks for each Newton direction.
    enum class ForcingTerm
    {
      /// Always `Linear solver/Relative tolerance`.
      constant,
      /// Eisenstat and Walker's choice 2 (SIAM J. Sci. Comput. 17, 1996):
      /// loose while the residual falls slowly, tight near the solution.
      eisenstat_walker
    };

    /// `subsection Nonlinear solver`.
    struct NonlinearSolverParameters
    {
      NonlinearMethod method              = NonlinearMethod::newton;
      KinsolStrategy  kinsol_strategy     = KinsolStrategy::linesearch;
      unsigned int    max_iterations      = 50;
      double          absolute_tolerance  = 1e-10;
      double          relative_tolerance  = 1e-9;
      unsigned int    jacobian_interval   = 1;
      double          minimum_step_length = 1e-6;
      unsigned int    max_step_halvings   = 6;
      /// `Step growth iterations`: after a halving, the step doubles only
      /// after an accepted step of at most this many nonlinear iterations
      /// (0: after every accepted step).
      unsigned int step_growth_iterations = 0;
      /// `Iteration log`: the energy Newton prints a line per iteration.
      bool iteration_log = false;
      /// `Continue while converging`: the energy Newton goes on past
      /// max_iterations (up to 10 times) while the residual keeps falling.
      bool continue_while_converging = true;
      /// `Linear tolerance` (newton only).
      ForcingTerm forcing = ForcingTerm::constant;
      /// Declare the entries of `subsection Nonlinear solver`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);

      /// The entries a restart may change: all of them (the solver does
      /// not define the problem).
      static std::vector<std::string>
      free_on_restart();
    };

    /// `Linear solver/Type`.
    enum class LinearSolverType
    {
      /// direct up to `Direct solver limit` nonzeros, cg (gmres for an
      /// indefinite tangent) above.
      automatic,
      cg,
      gmres,
      /// Amesos KLU.
      direct
    };

    /// `Linear solver/Direct solver`: Amesos' factorization.
    enum class DirectSolver
    {
      klu,
      mumps
    };

    /// `Linear solver/AMG smoother`.
    enum class AmgSmoother
    {
      chebyshev,
      symmetric_gauss_seidel,
      ilu
    };

    /// `Linear solver/Near null space`: what AMG is told.
    enum class NearNullSpace
    {
      none,
      translations,
      rigid_body_modes
    };

    /// `Linear solver/AMG prolongator`: ML's aggregation with or without
    /// the smoothing of its tentative prolongator.
    enum class AmgProlongator
    {
      smoothed,
      plain
    };

    /// `subsection Linear solver`.
    struct LinearSolverParameters
    {
      LinearSolverType type = LinearSolverType::automatic;
      /// automatic: the most nonzeros of a tangent that is factorized, in
      /// 2D and in 3D.
      std::array<unsigned long long, 2> direct_limit = {{50000, 25000}};
      /// automatic: the tangent may be indefinite (Extension = ife), so
      /// the iterative choice is gmres (set by Simulation::Parameters).
      bool           indefinite_tangent    = false;
      DirectSolver   direct_solver         = DirectSolver::klu;
      double         relative_tolerance    = 1e-8;
      unsigned int   max_iterations        = 1000;
      NearNullSpace  near_null_space       = NearNullSpace::rigid_body_modes;
      double         aggregation_threshold = 1e-4;
      unsigned int   smoother_sweeps       = 2;
      AmgSmoother    smoother              = AmgSmoother::chebyshev;
      AmgProlongator prolongator           = AmgProlongator::smoothed;
      /// Keep the AMG hierarchy across Newton iterations while it works.
      bool reuse_preconditioner = true;
      /// What an AMG set-up costs, in CG iterations: how many more than a
      /// fresh hierarchy's a kept one may take before it is rebuilt.
      double amg_setup_cost = 15.;

      /// Declare the entries of `subsection Linear solver`.
      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check them; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm);

      /// The entries a restart may change: all of them.
      static std::vector<std::string>
      free_on_restart();
    };
  } // namespace Solver
} // namespace InvertibleElasticity

#endif
