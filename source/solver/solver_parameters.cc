#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/solver_parameters.h>

#include <deal.II/base/utilities.h>

#include <Amesos.h>

namespace InvertibleElasticity
{
  namespace Solver
  {
    void
    NonlinearSolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Nonlinear solver");
      prm.declare_entry("Method",
                        "newton",
                        Patterns::Selection("newton|kinsol"),
                        "newton: Newton's method on the total energy with "
                        "a backtracking line search that rejects NaN and "
                        "energy increases (needs an energy, so not with "
                        "Extension = ife); kinsol: SUNDIALS KINSOL on the "
                        "residual.");
      prm.declare_entry("KINSOL strategy",
                        "linesearch",
                        Patterns::Selection("newton|linesearch"),
                        "KINSOL's globalization: plain Newton or its line "
                        "search on the residual norm.");
      prm.declare_entry("Maximum iterations",
                        "50",
                        Patterns::Integer(1),
                        "Nonlinear iterations per load step.");
      prm.declare_entry("Continue while converging",
                        "true",
                        Patterns::Bool(),
                        "newton: past Maximum iterations, go on while the "
                        "iterations still converge (the smallest residual "
                        "of the last max(5, Maximum iterations / 4) "
                        "iterations at most half the smallest before "
                        "them), up to 10 times Maximum iterations, so that "
                        "a step that is slowly converging is not cut off "
                        "and halved; false: Maximum iterations is a hard "
                        "limit.");
      prm.declare_entry("Absolute tolerance",
                        "1e-10",
                        Patterns::Double(0),
                        "Converged when the Euclidean norm of the "
                        "residual (N) is below this, or below Relative "
                        "tolerance times the larger of the step's first "
                        "residual and its force scale (the right-hand "
                        "side of the step's predictor). It is lowered to "
                        "1e-6 of that force scale where that is smaller "
                        "(small bodies, soft materials), but not below "
                        "round-off, 1e-12 E |body|^((dim-1)/dim).");
      prm.declare_entry("Relative tolerance",
                        "1e-9",
                        Patterns::Double(0, 1),
                        "See Absolute tolerance.");
      prm.declare_entry("Jacobian rebuild interval",
                        "1",
                        Patterns::Integer(1),
                        "KINSOL: iterations between rebuilds of the "
                        "Jacobian (1: every iteration, i.e. full Newton; "
                        "KINSOL's own default would be 10).");
      prm.declare_entry("Minimum step length",
                        "1e-6",
                        Patterns::Double(0, 1),
                        "newton: the line search gives up below this "
                        "fraction of the Newton step.");
      prm.declare_entry("Maximum step halvings",
                        "6",
                        Patterns::Integer(0, 30),
                        "A load step that fails is retried with half the "
                        "time step, at most this many times in a row.");
      prm.declare_entry("Step growth iterations",
                        "0",
                        Patterns::Integer(0),
                        "After a halving the step doubles (up to the "
                        "requested Time step) after each accepted step "
                        "that needed at most this many nonlinear "
                        "iterations, and stays as it is after a harder "
                        "one; 0: it doubles after every accepted step.");
      prm.declare_entry("Iteration log",
                        "false",
                        Patterns::Bool(),
                        "newton: print one line per iteration (residual "
                        "norm, the step's potential, Newton decrement -r.d, "
                        "step length, largest nodal increment, and whether "
                        "the exact finish gave the direction), before the "
                        "step's own line.");
      prm.declare_entry(
        "Linear tolerance",
        "constant",
        Patterns::Selection("constant|eisenstat walker"),
        "newton: the relative residual each Newton direction is solved "
        "to. constant: Linear solver/Relative tolerance; eisenstat "
        "walker: an inexact Newton, Eisenstat and Walker's choice 2 "
        "(0.9 times the square of the last residual ratio, safeguarded, "
        "at most 0.1 and not below what the nonlinear tolerance needs), "
        "never tighter than Linear solver/Relative tolerance: far fewer "
        "CG iterations where the residual falls slowly (contact, "
        "inversion), the same quadratic finish.");
      prm.leave_subsection();
    }



    void
    NonlinearSolverParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Nonlinear solver");
      {
        method =
          parse_selection<NonlinearMethod>(prm.get("Method"),
                                           {{"newton", NonlinearMethod::newton},
                                            {"kinsol",
                                             NonlinearMethod::kinsol}},
                                           "Nonlinear solver/Method");
        forcing =
          parse_selection<ForcingTerm>(prm.get("Linear tolerance"),
                                       {{"constant", ForcingTerm::constant},
                                        {"eisenstat walker",
                                         ForcingTerm::eisenstat_walker}},
                                       "Nonlinear solver/Linear tolerance");
        kinsol_strategy =
          parse_selection<KinsolStrategy>(prm.get("KINSOL strategy"),
                                          {{"newton", KinsolStrategy::newton},
                                           {"linesearch",
                                            KinsolStrategy::linesearch}},
                                          "Nonlinear solver/KINSOL strategy");
      }
      max_iterations            = prm.get_integer("Maximum iterations");
      absolute_tolerance        = prm.get_double("Absolute tolerance");
      relative_tolerance        = prm.get_double("Relative tolerance");
      jacobian_interval         = prm.get_integer("Jacobian rebuild interval");
      minimum_step_length       = prm.get_double("Minimum step length");
      max_step_halvings         = prm.get_integer("Maximum step halvings");
      step_growth_iterations    = prm.get_integer("Step growth iterations");
      iteration_log             = prm.get_bool("Iteration log");
      continue_while_converging = prm.get_bool("Continue while converging");
      if (!(minimum_step_length > 0))
        throw InputError("Nonlinear solver/Minimum step length: must be "
                         "positive.");
      if (!(absolute_tolerance > 0) && !(relative_tolerance > 0))
        throw InputError("Nonlinear solver/Absolute tolerance: it and "
                         "Relative tolerance cannot both be zero.");
      prm.leave_subsection();
    }



    void
    LinearSolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      prm.declare_entry(
        "Type",
        "auto",
        Patterns::Selection("auto|cg|gmres|direct"),
        "auto: direct for a tangent of at most Direct solver limit "
        "nonzeros, cg above (gmres with Extension = ife); cg: "
        "conjugate gradients with ML AMG (needs a symmetric positive "
        "definite tangent: set Tangent projection = blocks when elements "
        "invert); gmres: GMRES with ML AMG; direct: a sparse direct "
        "factorization (Direct solver), its symbolic part kept across "
        "Newton iterations.");
      prm.declare_entry("Direct solver limit",
                        "50000, 25000",
                        Patterns::List(Patterns::Integer(0), 2, 2),
                        "auto: the most nonzeros of a tangent that is "
                        "factorized rather than solved by CG and AMG, in "
                        "2D and in 3D. Measured on this project's meshes "
                        "(doc/benchmarks.md), KLU is the faster up to "
                        "about these: some 3 000 DoFs of Q1 in 2D, 600 of "
                        "P1 tetrahedra or 300 of Q1 hexahedra in 3D.");
      prm.declare_entry("Direct solver",
                        "klu",
                        Patterns::Selection("klu|mumps"),
                        "The sparse direct solver of Type = direct "
                        "(and of auto for small tangents), "
                        "through Trilinos Amesos: klu (KLU, serial, "
                        "the matrix gathered on rank 0) or mumps "
                        "(MUMPS, distributed, multifrontal).");
      prm.declare_entry("Relative tolerance",
                        "1e-8",
                        Patterns::Double(0, 1),
                        "Iterative solvers stop at this residual relative "
                        "to the right-hand side.");
      prm.declare_entry("Maximum iterations",
                        "1000",
                        Patterns::Integer(1),
                        "Iterative solvers give up after this many "
                        "iterations.");
      prm.declare_entry("Near null space",
                        "rigid body modes",
                        Patterns::Selection(
                          "none|translations|rigid body modes"),
                        "What ML's smoothed aggregation is told about the "
                        "near null space of the tangent: nothing, the "
                        "dim translations, or translations and rotations "
                        "(in the current configuration).");
      prm.declare_entry("AMG aggregation threshold",
                        "1e-4",
                        Patterns::Double(0, 1),
                        "ML's aggregation threshold.");
      prm.declare_entry("Reuse preconditioner",
                        "true",
                        Patterns::Bool(),
                        "cg, gmres: keep the AMG hierarchy of an earlier "
                        "tangent while CG needs at most AMG set-up cost "
                        "(or max(5, 50 %)) more iterations than right "
                        "after it was built; false: rebuild it for every "
                        "tangent.");
      prm.declare_entry(
        "AMG set-up cost",
        "15",
        Patterns::Double(0, 1e6),
        "cg, gmres with Reuse preconditioner: how many CG iterations more "
        "than a fresh AMG hierarchy's a kept one may take before it is "
        "rebuilt (at least max(5, 50 %) more; 0: only that). A set-up "
        "costs 30-50 CG iterations of its tangent, but where contact "
        "changes the tangent fast a kept hierarchy fails anyway and the "
        "iterations up to the limit are lost: 15 was the best of 0, 15, "
        "30, 45 and 60 on Fig. 10 at ten times the cells "
        "(doc/benchmarks.md).");
      prm.declare_entry(
        "AMG prolongator",
        "smoothed",
        Patterns::Selection("smoothed|plain"),
        "smoothed: ML's smoothed aggregation (the tentative prolongator "
        "smoothed by one damped Jacobi step, damping 4/3 over the largest "
        "eigenvalue). plain: the tentative prolongator itself (ML's "
        "aggregation damping factor 0): a set-up costs less (on Fig. 10's "
        "hexahedra 50 ms against 142 ms with the rigid body modes, 37 ms "
        "against 81 ms with the translations), a V-cycle is weaker. "
        "Pays where the hierarchy is rebuilt often and the solves are "
        "loose (contact squeezes with the inexact Newton, "
        "doc/benchmarks.md).");
      prm.declare_entry("AMG smoother sweeps",
                        "2",
                        Patterns::Integer(1, 10),
                        "Smoother sweeps per level (for chebyshev: the "
                        "polynomial's degree).");
      prm.declare_entry("AMG smoother",
                        "chebyshev",
                        Patterns::Selection(
                          "chebyshev|symmetric gauss seidel|ilu"),
                        "ML's smoother on every level but the coarsest: "
                        "chebyshev (a polynomial in the diagonally scaled "
                        "matrix, the same on any number of ranks), "
                        "symmetric gauss seidel (within each rank), or "
                        "ilu (IFPACK's ILU(0) within each rank).");
      prm.leave_subsection();
    }



    void
    LinearSolverParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Linear solver");
      {
        type = parse_selection<LinearSolverType>(
          prm.get("Type"),
          {{"auto", LinearSolverType::automatic},
           {"cg", LinearSolverType::cg},
           {"gmres", LinearSolverType::gmres},
           {"direct", LinearSolverType::direct}},
          "Linear solver/Type");
        direct_solver =
          parse_selection<DirectSolver>(prm.get("Direct solver"),
                                        {{"klu", DirectSolver::klu},
                                         {"mumps", DirectSolver::mumps}},
                                        "Linear solver/Direct solver");
        smoother =
          parse_selection<AmgSmoother>(prm.get("AMG smoother"),
                                       {{"chebyshev", AmgSmoother::chebyshev},
                                        {"symmetric gauss seidel",
                                         AmgSmoother::symmetric_gauss_seidel},
                                        {"ilu", AmgSmoother::ilu}},
                                       "Linear solver/AMG smoother");
        near_null_space = parse_selection<NearNullSpace>(
          prm.get("Near null space"),
          {{"none", NearNullSpace::none},
           {"translations", NearNullSpace::translations},
           {"rigid body modes", NearNullSpace::rigid_body_modes}},
          "Linear solver/Near null space");
        prolongator =
          parse_selection<AmgProlongator>(prm.get("AMG prolongator"),
                                          {{"smoothed",
                                            AmgProlongator::smoothed},
                                           {"plain", AmgProlongator::plain}},
                                          "Linear solver/AMG prolongator");
      }
      {
        const auto limits =
          Utilities::split_string_list(prm.get("Direct solver limit"));
        for (unsigned int d = 0; d < 2; ++d)
          direct_limit[d] = std::stoull(limits[d]);
      }
      relative_tolerance    = prm.get_double("Relative tolerance");
      max_iterations        = prm.get_integer("Maximum iterations");
      aggregation_threshold = prm.get_double("AMG aggregation threshold");
      smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
      reuse_preconditioner  = prm.get_bool("Reuse preconditioner");
      amg_setup_cost        = prm.get_double("AMG set-up cost");
      if (direct_solver == DirectSolver::mumps &&
          !Amesos().Query("Amesos_Mumps"))
        throw InputError("Linear solver/Direct solver: this Trilinos has "
                         "no MUMPS (Amesos_Mumps); use klu.");
      prm.leave_subsection();
    }



    std::vector<std::string>
    NonlinearSolverParameters::free_on_restart()
    {
      return {"Nonlinear solver/"};
    }



    std::vector<std::string>
    LinearSolverParameters::free_on_restart()
    {
      return {"Linear solver/"};
    }
  } // namespace Solver
} // namespace InvertibleElasticity
