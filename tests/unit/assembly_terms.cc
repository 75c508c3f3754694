// Every assembly term through the Assembler, on one or two cells in 2D and
// 3D (Q1, Q2, P1 and P2 simplices), against finite differences and closed
// forms:
// - ElasticTerm (several models and extensions, mildly deformed and
//   inverted): the residual against central differences of the energy in
//   every DoF, the tangent against central differences of the residual
//   along random directions, both with the raw rows (apply_constraints =
//   false, all DoFs) and with the constrained rows eliminated (free DoFs;
//   the constrained rows must be zero); at a uniform F the energy, the
//   residual's moments and the tangent's moments against Psi(F) V, P(F) V
//   and dP/dF(F) V of the material itself; zero energy and residual at a
//   rigid rotation, invariance under a translation; the tangent's symmetry;
//   the projected tangent (Tangent projection = adaptive) positive
//   semidefinite and different from the exact one. The stress-only IFE
//   extension is checked where it is not active (J above its threshold);
//   where it is, only its tangent's symmetry (doc/architecture.md: it is
//   not the derivative of the IFE stress there).
// - ExternalLoadTerm (body force, gravity, two tractions, all depending on
//   x and t): totals and first moments of the residual against integrals of
//   the same expressions by an independent Gauss rule over the box; the
//   energy is minus the work f.u; the residual does not depend on u and the
//   tangent is zero; gravity as the consistent load and as M_L g (lumped).
// - InertiaTerm and DampingTerm with backward Euler's kinematics
//   (a = c_M (u - u~), v = c_C (u - u_n)), lumped and consistent mass:
//   residual and tangent against differences on the free DoFs, the mass of
//   a uniform acceleration (rho V), C v = a M v + b K0 v with K0 the
//   elastic tangent at u = 0.
// - RigidBodyPenaltyTerm on a free body: residual and tangent + c Z Z^T
//   against differences, energy (c/2)|u - u0|^2 for a rigid motion and zero
//   for a stretch about the centroid.
// - All terms together as the backward Euler and the static free-body
//   functionals.
// - SelfContactTerm on one cell whose surface is within d_hat of itself
//   (2D Q1, 3D Q1, 3D P1): residual and tangent (the exact one, on the
//   pattern widened by the pairs) against differences on the free rows.
// - A surface obstacle (a bent plate moving and turning under one cell,
//   2D Q1 and 3D Q1): residual and tangent against differences, without
//   and with lagged friction; its force on the body (summary) is minus the
//   barrier's gradient summed over the body; friction's slip counts the
//   obstacle's motion; the feasible jump against brute force sampling.
// - ContactModel's barrier and friction terms against a floor and a
//   spherical shell (the body inside),
//   with and without lagged friction: residual and tangent against
//   differences (both blocks exact there), the energy descends along
//   -residual, friction's f0(0) = eps/3 at the step's start with zero work.
// Everywhere with an energy: the energy decreases along -residual (a wrong
// sign shows there even if energy and residual had the same wrong sign).
// Errors are printed as pass/fail against a tolerance; the numbers go to
// stderr.
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/simulation/parameters.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;
using Matrix = TrilinosWrappers::SparseMatrix;

namespace
{
  // ------------------------------------------------------------------------
  // The one place that turns a parameter text into the program's parts: the
  // parameters as the program reads them (every entry declared, the text
  // parsed, the aggregate filled and cross-checked) and the solid built from
  // them. Adapt only this when the parameter structs change.
  template <int dim>
  struct Problem
  {
    ParameterHandler                          prm;
    Simulation::Parameters                    parameters;
    std::unique_ptr<Solid::ElasticSolid<dim>> solid;
  };

  template <int dim>
  std::unique_ptr<Problem<dim>>
  make_problem(const std::string &text)
  {
    auto problem = std::make_unique<Problem<dim>>();
    App::declare_program_parameters(problem->prm);
    problem->prm.parse_input_from_string(
      "set Dimension = " + std::to_string(dim) + "\n" + text);
    problem->parameters.parse_parameters(problem->prm);
    problem->solid = std::make_unique<Solid::ElasticSolid<dim>>(
      problem->parameters.solid,
      problem->parameters.free_body(),
      problem->parameters.time_integration.end_time,
      problem->prm,
      MPI_COMM_WORLD);
    return problem;
  }
  // ------------------------------------------------------------------------

  /// The meshes: the unit square or cube, in the given cells and elements.
  std::string
  mesh(const std::string &cell_type,
       const std::string &subdivisions,
       const unsigned int degree)
  {
    return "subsection Geometry\n  set Cell type = " + cell_type +
           "\n  set Subdivisions = " + subdivisions +
           "\nend\nsubsection Finite element\n  set Polynomial degree = " +
           std::to_string(degree) + "\nend\n";
  }

  std::string
  material(const std::string &model,
           const std::string &extension  = "none",
           const std::string &projection = "none")
  {
    return "subsection Material\n  set Model = " + model +
           "\n  set Extension = " + extension +
           "\n  set Tangent projection = " + projection +
           "\n  set Young's modulus = 1000\n  set Poisson's ratio = 0.3\n"
           "  set Density = 2\nend\n";
  }

  /// A dynamic problem held on the face x = 0 (components x and y, so that
  /// some DoFs there stay free in 3D); IFE needs KINSOL and no CG.
  std::string
  held_dynamic(const unsigned int dim, const bool ife = false)
  {
    return std::string("subsection Boundary conditions\n"
                       "  subsection Dirichlet 1\n"
                       "    set Boundary ids = 0\n"
                       "    set Components = x, y\n"
                       "    set Displacement = ") +
           (dim == 2 ? "0; 0" : "0; 0; 0") +
           "\n  end\nend\n"
           "subsection Time integration\n"
           "  set Scheme = backward euler\n"
           "  set End time = 1\n"
           "  set Time step = 0.1\n"
           "end\n" +
           (ife ? "subsection Nonlinear solver\n  set Method = kinsol\nend\n"
                  "subsection Linear solver\n  set Type = direct\nend\n" :
                  "");
  }

  /// A static free body (the rigid-body penalty is on).
  std::string
  free_static()
  {
    return "subsection Boundary conditions\n"
           "  set Rigid body constraint = on\n"
           "end\n";
  }

  /// Loads depending on x and t: body force, gravity and two tractions (on
  /// x = 1, id 1, and on y = 1, id 3).
  std::string
  loads(const unsigned int dim)
  {
    if (dim == 2)
      return "subsection Loading\n"
             "  set Gravity = 0.3, -2\n"
             "  set Body force = 1 + 2*x*t; -3*y\n"
             "end\n"
             "subsection Boundary conditions\n"
             "  subsection Traction 1\n"
             "    set Boundary ids = 1\n"
             "    set Traction = t*y; 2\n"
             "  end\n"
             "  subsection Traction 2\n"
             "    set Boundary ids = 3\n"
             "    set Traction = x; -1 + t\n"
             "  end\n"
             "end\n";
    return "subsection Loading\n"
           "  set Gravity = 0.3, -2, 0.5\n"
           "  set Body force = 1 + 2*x*t; -3*y; z*t\n"
           "end\n"
           "subsection Boundary conditions\n"
           "  subsection Traction 1\n"
           "    set Boundary ids = 1\n"
           "    set Traction = t*y; 2; z\n"
           "  end\n"
           "  subsection Traction 2\n"
           "    set Boundary ids = 3\n"
           "    set Traction = x; -1 + t; x + z\n"
           "  end\n"
           "end\n";
  }

  /// The loads above as expressions, for the independent integrals.
  struct LoadExpressions
  {
    std::string                                       body_force;
    std::vector<double>                               gravity;
    std::vector<std::pair<unsigned int, std::string>> tractions;
  };

  LoadExpressions
  load_expressions(const unsigned int dim)
  {
    if (dim == 2)
      return {"1 + 2*x*t; -3*y", {0.3, -2}, {{1, "t*y; 2"}, {3, "x; -1 + t"}}};
    return {"1 + 2*x*t; -3*y; z*t",
            {0.3, -2, 0.5},
            {{1, "t*y; 2; z"}, {3, "x; -1 + t; x + z"}}};
  }

  constexpr double load_time = 0.5;
  constexpr double density   = 2.;



  // ------------------------------------------------------------------------
  // Reporting.
  class Report
  {
  public:
    void
    section(const std::string &title)
    {
      name = title;
      Testing::output() << title << std::endl;
    }

    /// "what (error < tolerance): yes" (NaN fails).
    void
    check(const std::string &what, const double error, const double tolerance)
    {
      Testing::output() << "  " << what << " (error < " << tolerance
                        << "): " << Testing::yes_no(error < tolerance)
                        << std::endl;
      std::cerr << name << ": " << what << ": " << error << std::endl;
    }

    void
    check(const std::string &what, const bool condition)
    {
      Testing::output() << "  " << what << ": " << Testing::yes_no(condition)
                        << std::endl;
    }

  private:
    std::string name;
  };

  Report report;



  // ------------------------------------------------------------------------
  // Vectors.

  /// Whether each DoF takes part in a comparison: all, or the free ones.
  template <int dim>
  std::vector<bool>
  dof_mask(const Solid::ElasticSolid<dim> &solid, const bool free_only)
  {
    std::vector<bool> mask(solid.discretization().dof_handler.n_dofs(), true);
    if (free_only)
      for (unsigned int i = 0; i < mask.size(); ++i)
        mask[i] = !solid.discretization().zero_constraints.is_constrained(i);
    return mask;
  }

  /// |a - b| / |b| over the masked DoFs (Euclidean norms).
  double
  relative_difference(const VectorType        &a,
                      const VectorType        &b,
                      const std::vector<bool> &mask)
  {
    double difference = 0., norm = 0.;
    for (unsigned int i = 0; i < mask.size(); ++i)
      if (mask[i])
        {
          difference += (a[i] - b[i]) * (a[i] - b[i]);
          norm += b[i] * b[i];
        }
    return std::sqrt(difference) / std::max(std::sqrt(norm), 1e-300);
  }

  /// The largest |v_i| over the DoFs not in the mask.
  double
  max_outside(const VectorType &v, const std::vector<bool> &mask)
  {
    double m = 0.;
    for (unsigned int i = 0; i < mask.size(); ++i)
      if (!mask[i])
        m = std::max(m, std::abs(v[i]));
    return m;
  }

  /// Uniform in [-1, 1) on the masked DoFs, zero elsewhere.
  template <int dim>
  VectorType
  random_vector(const Solid::ElasticSolid<dim> &solid,
                Testing::Random                &random,
                const std::vector<bool>        &mask)
  {
    VectorType v;
    solid.reinit_vector(v);
    for (const auto i : solid.discretization().locally_owned_dofs)
      v[i] = mask[i] ? random.uniform(-1., 1.) : 0.;
    v.compress(VectorOperation::insert);
    return v;
  }

  /// The nodal interpolant of u(X) = G X + c.
  template <int dim>
  VectorType
  affine(const Solid::ElasticSolid<dim> &solid,
         const Tensor<2, dim>           &G,
         const Tensor<1, dim>           &c = Tensor<1, dim>())
  {
    VectorType v;
    solid.reinit_vector(v);
    solid.set_nodal_values(
      [&](const Point<dim> &X, const Point<dim> &, const unsigned int k) {
        return (G * X)[k] + c[k];
      },
      nullptr,
      v);
    return v;
  }

  template <int dim>
  Tensor<2, dim>
  unit_matrix(const unsigned int a, const unsigned int b)
  {
    Tensor<2, dim> E;
    E[a][b] = 1.;
    return E;
  }

  /// The number of quadrature points with det(I + grad u) < 0, and all.
  template <int dim>
  std::pair<unsigned int, unsigned int>
  count_inverted(const Solid::ElasticSolid<dim> &solid, const VectorType &u)
  {
    VectorType ghosted;
    solid.reinit_ghosted(ghosted);
    ghosted = u;
    FEValues<dim>               fe_values(*solid.discretization().mapping,
                            *solid.discretization().fe,
                            solid.discretization().quadrature,
                            update_gradients);
    std::vector<Tensor<2, dim>> grad_u(
      solid.discretization().quadrature.size());
    unsigned int inverted = 0, all = 0;
    for (const auto &cell :
         solid.discretization().dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(
            ghosted, grad_u);
          for (auto F : grad_u)
            {
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              inverted += (determinant(F) < 0);
              ++all;
            }
        }
    return {inverted, all};
  }



  // ------------------------------------------------------------------------
  /**
   * A functional of u through one assembler: the energy, the residual and
   * the tangent at u, with the request's constraint handling and
   * coefficients. With @p inertial_guess (@p previous) set, the state's
   * acceleration (velocity) follows u as in a backward Euler step:
   * a = c_M (u - u~), v = c_C (u - u_n), with c_M = 1/dt^2 and c_C = 1/dt.
   */
  template <int dim>
  struct Functional
  {
    Functional(const Solid::ElasticSolid<dim> &solid,
               const Assembly::Assembler<dim> &assembler)
      : solid(solid)
      , assembler(assembler)
    {}

    double
    energy(const VectorType &u) const
    {
      Assembly::AssemblyRequest r = request;
      r.energy                    = true;
      Assembly::AssemblyOutput output;
      assemble(r, u, output);
      return output.energy;
    }

    void
    residual(const VectorType &u, VectorType &residual) const
    {
      Assembly::AssemblyRequest r = request;
      r.residual                  = true;
      Assembly::AssemblyOutput output;
      output.residual = &residual;
      assemble(r, u, output);
    }

    /// The tangent, on the eliminated pattern, or the full one for the raw
    /// rows.
    void
    tangent(const VectorType &u, Matrix &tangent) const
    {
      // With self-contact, the eliminated pattern widened by its pairs.
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.time         = time;
      const auto groups  = assembler.couplings(state, false);
      if (request.apply_constraints && !groups.empty())
        {
          TrilinosWrappers::SparsityPattern pattern;
          assembler.make_pattern(groups, pattern);
          tangent.reinit(pattern);
        }
      else
        tangent.reinit(request.apply_constraints ?
                         solid.discretization().sparsity :
                         solid.discretization().full_sparsity);
      Assembly::AssemblyRequest r = request;
      r.tangent                   = true;
      Assembly::AssemblyOutput output;
      output.tangent = &tangent;
      assemble(r, u, output);
    }

    const Solid::ElasticSolid<dim> &solid;
    const Assembly::Assembler<dim> &assembler;
    Assembly::AssemblyRequest       request;
    double                          time           = load_time;
    const VectorType               *inertial_guess = nullptr;
    const VectorType               *previous       = nullptr;

  private:
    void
    assemble(const Assembly::AssemblyRequest &r,
             const VectorType                &u,
             Assembly::AssemblyOutput        &output) const
    {
      VectorType              a, v;
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.time         = time;
      if (inertial_guess != nullptr)
        {
          a = u;
          a -= *inertial_guess;
          a *= request.mass_coefficient;
          state.acceleration = &a;
        }
      if (previous != nullptr)
        {
          v = u;
          v -= *previous;
          v *= request.damping_coefficient;
          state.velocity = &v;
        }
      AssertThrow(assembler.assemble(r, state, output),
                  ExcMessage("the assembly is not defined at this u"));
    }
  };

  /// The difference step (a variable: the self-contact checks take a
  /// shorter one).
  double           h            = 1e-5;
  constexpr double fd_tolerance = 1e-6;

  /// |r - grad E| / |r| over the masked DoFs, grad E by central differences
  /// in every masked DoF.
  template <int dim>
  double
  gradient_error(const Functional<dim>   &f,
                 const VectorType        &u,
                 const std::vector<bool> &mask)
  {
    VectorType r, gradient;
    f.residual(u, r);
    gradient = r;
    gradient = 0.;
    VectorType shifted(u);
    for (unsigned int i = 0; i < mask.size(); ++i)
      if (mask[i])
        {
          shifted[i] = u[i] + h;
          shifted.compress(VectorOperation::insert);
          const double plus = f.energy(shifted);
          shifted[i]        = u[i] - h;
          shifted.compress(VectorOperation::insert);
          const double minus = f.energy(shifted);
          shifted[i]         = u[i];
          shifted.compress(VectorOperation::insert);
          gradient[i] = (plus - minus) / (2 * h);
        }
    gradient.compress(VectorOperation::insert);
    return relative_difference(gradient, r, mask);
  }

  /**
   * max over random directions w (on the masked DoFs) of
   * |K w - (r(u + h w) - r(u - h w)) / 2h| / |K w| over the masked DoFs;
   * @p low_rank adds what the assembled tangent leaves out.
   */
  template <int dim>
  double
  tangent_error(const Functional<dim>   &f,
                const VectorType        &u,
                const std::vector<bool> &mask,
                Testing::Random         &random,
                const std::function<void(const VectorType &, VectorType &)>
                  &low_rank = nullptr)
  {
    Matrix K;
    f.tangent(u, K);
    double error = 0.;
    for (unsigned int k = 0; k < 3; ++k)
      {
        const VectorType w = random_vector(f.solid, random, mask);
        VectorType       Kw(w), plus(u), minus(u), r_plus, r_minus;
        K.vmult(Kw, w);
        if (low_rank)
          low_rank(w, Kw);
        plus.add(h, w);
        minus.add(-h, w);
        f.residual(plus, r_plus);
        f.residual(minus, r_minus);
        r_plus -= r_minus;
        r_plus /= 2 * h;
        error = std::max(error, relative_difference(r_plus, Kw, mask));
      }
    return error;
  }

  /// E(u - s r) < E(u) for a step s r of size 1e-4 (max norm).
  template <int dim>
  bool
  descends(const Functional<dim> &f, const VectorType &u)
  {
    VectorType r;
    f.residual(u, r);
    VectorType stepped(u);
    stepped.add(-1e-4 / r.linfty_norm(), r);
    return f.energy(stepped) < f.energy(u);
  }

  /// The checks every functional with an energy gets: with the raw rows
  /// (if @p raw) and with the constrained rows eliminated.
  template <int dim>
  void
  check_derivatives(Functional<dim>  &f,
                    const VectorType &u,
                    Testing::Random  &random,
                    const bool        raw,
                    const bool        has_energy = true,
                    const std::function<void(const VectorType &, VectorType &)>
                      &low_rank = nullptr)
  {
    const auto &solid = f.solid;
    if (raw)
      {
        const auto all              = dof_mask(solid, false);
        f.request.apply_constraints = false;
        if (has_energy)
          report.check("raw rows: residual = differences of the energy",
                       gradient_error(f, u, all),
                       fd_tolerance);
        report.check("raw rows: tangent = differences of the residual",
                     tangent_error(f, u, all, random, low_rank),
                     fd_tolerance);
      }
    const auto free             = dof_mask(solid, true);
    f.request.apply_constraints = true;
    if (has_energy)
      report.check("free rows: residual = differences of the energy",
                   gradient_error(f, u, free),
                   fd_tolerance);
    report.check("free rows: tangent = differences of the residual",
                 tangent_error(f, u, free, random, low_rank),
                 fd_tolerance);
    {
      // The eliminated rows: zero in the residual; the tangent maps a w
      // that is zero there to zero there.
      VectorType r, Kw;
      f.residual(u, r);
      Matrix K;
      f.tangent(u, K);
      const VectorType w = random_vector(solid, random, free);
      Kw                 = w;
      K.vmult(Kw, w);
      report.check("constrained rows of residual and tangent zero",
                   max_outside(r, free) == 0. && max_outside(Kw, free) == 0.);
      if (raw)
        {
          // Elimination leaves the free rows as they are.
          f.request.apply_constraints = false;
          VectorType r_raw, Kw_raw(w);
          f.residual(u, r_raw);
          Matrix K_raw;
          f.tangent(u, K_raw);
          K_raw.vmult(Kw_raw, w);
          f.request.apply_constraints = true;
          report.check("free rows the same with and without elimination",
                       std::max(relative_difference(r, r_raw, free),
                                relative_difference(Kw, Kw_raw, free)),
                       1e-12);
        }
    }
    if (has_energy)
      report.check("energy decreases along -residual", descends(f, u));
  }



  // ------------------------------------------------------------------------
  // ElasticTerm.

  enum class Deformation
  {
    /// 0.1 times a random field: J well away from 0 everywhere.
    mild,
    /// 0.01 times a random field: J above the IFE threshold 0.9.
    small,
    /// An inverted affine map plus 0.15 times a random field: inverted at
    /// some quadrature points (not all).
    inverted
  };

  template <int dim>
  Tensor<2, dim>
  inverting_gradient()
  {
    // F0 = Q1 diag(1.1, (0.9,) 0.05) Q2^T, its rotations fixed.
    Testing::Random random(7);
    Tensor<1, dim>  sigma;
    for (unsigned int i = 0; i < dim; ++i)
      sigma[i] = (i + 1 == dim ? 0.05 : 1.1 - 0.2 * i);
    const auto     Q1 = random.rotation<dim>(), Q2 = random.rotation<dim>();
    Tensor<2, dim> G = Testing::matrix_with_singular_values<dim>(Q1, sigma, Q2);
    for (unsigned int i = 0; i < dim; ++i)
      G[i][i] -= 1.;
    return G;
  }

  template <int dim>
  void
  check_elastic(const std::string &title,
                const std::string &mesh_text,
                const std::string &material_text,
                const Deformation  deformation,
                const bool         ife = false)
  {
    report.section(title);
    const auto problem =
      make_problem<dim>(mesh_text + material_text + held_dynamic(dim, ife));
    const auto              &solid = *problem->solid;
    Assembly::Assembler<dim> assembler(solid);
    assembler.add_term(std::make_shared<Assembly::ElasticTerm<dim>>(solid));
    Functional<dim> f(solid, assembler);
    Testing::Random random(dim * 1000 +
                           solid.discretization().dof_handler.n_dofs());

    const auto all = dof_mask(solid, false);
    VectorType u   = random_vector(solid, random, all);
    if (deformation == Deformation::mild)
      u *= 0.1;
    else if (deformation == Deformation::small)
      u *= 0.01;
    else
      {
        u *= 0.15;
        u += affine(solid, inverting_gradient<dim>());
      }
    const auto [inverted, n_points] = count_inverted(solid, u);
    std::cerr << title << ": " << inverted << " of " << n_points
              << " quadrature points inverted" << std::endl;
    if (deformation == Deformation::inverted)
      report.check("inverted at some quadrature points, not all",
                   inverted > 0 && inverted < n_points);
    else
      report.check("inverted nowhere", inverted == 0);

    const bool active_ife = ife && deformation == Deformation::inverted;
    if (!active_ife)
      check_derivatives(f, u, random, true);
    else
      {
        // Where the IFE extension acts there is no energy and its tangent
        // is not the residual's derivative; it must still be symmetric.
        f.request.apply_constraints = false;
        VectorType r;
        f.residual(u, r);
        bool finite = true;
        for (const auto x : r)
          finite = finite && std::isfinite(x);
        report.check("residual finite", finite);
      }

    // Symmetry of the tangent: w^T K v = v^T K w.
    {
      f.request.apply_constraints = false;
      Matrix K;
      f.tangent(u, K);
      const VectorType v = random_vector(solid, random, all),
                       w = random_vector(solid, random, all);
      const double a     = K.matrix_scalar_product(w, v),
                   b     = K.matrix_scalar_product(v, w);
      report.check("tangent symmetric",
                   std::abs(a - b) /
                     (K.frobenius_norm() * v.l2_norm() * w.l2_norm()),
                   1e-14);
    }
    if (active_ife)
      return;

    // A uniform F = I + G: energy Psi(F) V, the residual's moments
    // r . (e_a X_b) = P_ab V, the tangent's w_ab^T K w_cd = dP/dF_abcd V.
    {
      const Tensor<2, dim> G =
        (deformation == Deformation::inverted ?
           inverting_gradient<dim>() :
           0.2 * unit_matrix<dim>(0, 1) - 0.1 * unit_matrix<dim>(1, 1));
      Tensor<2, dim> F = G;
      for (unsigned int i = 0; i < dim; ++i)
        F[i][i] += 1.;
      Material::MaterialPointResponse<dim> response;
      AssertThrow(solid.materials().material(0).evaluate(F, response, true),
                  ExcInternalError());
      const VectorType uF         = affine(solid, G);
      f.request.apply_constraints = false;
      const double energy         = f.energy(uF);
      VectorType   r;
      f.residual(uF, r);
      Matrix K;
      f.tangent(uF, K);
      const double V        = solid.discretization().volume;
      double residual_error = 0., tangent_error = 0., P_max = 0., C_max = 0.;
      std::vector<VectorType> w;
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          {
            w.push_back(affine(solid, unit_matrix<dim>(a, b)));
            P_max = std::max(P_max, std::abs(response.P[a][b]));
            for (unsigned int c = 0; c < dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                C_max = std::max(C_max, std::abs(response.dPdF[a][b][c][d]));
          }
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          {
            residual_error =
              std::max(residual_error,
                       std::abs(r * w[a * dim + b] - response.P[a][b] * V));
            for (unsigned int c = 0; c < dim; ++c)
              for (unsigned int d = 0; d < dim; ++d)
                tangent_error =
                  std::max(tangent_error,
                           std::abs(K.matrix_scalar_product(w[a * dim + b],
                                                            w[c * dim + d]) -
                                    response.dPdF[a][b][c][d] * V));
          }
      report.check("uniform F: energy = Psi(F) V",
                   std::abs(energy - response.psi * V) /
                     std::abs(response.psi * V),
                   1e-12);
      report.check("uniform F: residual moments = P(F) V",
                   residual_error / (P_max * V),
                   1e-12);
      report.check("uniform F: tangent moments = dP/dF(F) V",
                   tangent_error / (C_max * V),
                   1e-12);
    }

    // Objectivity: zero at a rigid rotation, a translation changes nothing.
    {
      f.request.apply_constraints = false;
      Tensor<2, dim> R            = random.rotation<dim>();
      for (unsigned int i = 0; i < dim; ++i)
        R[i][i] -= 1.;
      const VectorType uR = affine(solid, R);
      VectorType       r;
      f.residual(uR, r);
      const double scale = 1000. * solid.discretization().volume; // E V
      report.check("rigid rotation: energy and residual zero",
                   std::max(std::abs(f.energy(uR)), r.linfty_norm()) / scale,
                   1e-10);
      Tensor<1, dim> c;
      for (unsigned int i = 0; i < dim; ++i)
        c[i] = random.uniform(-1., 1.);
      VectorType shifted(u);
      shifted += affine(solid, Tensor<2, dim>(), c);
      VectorType r_u, r_shifted;
      f.residual(u, r_u);
      f.residual(shifted, r_shifted);
      report.check("translation: energy and residual unchanged",
                   std::max(std::abs(f.energy(shifted) - f.energy(u)) /
                              std::abs(f.energy(u)),
                            relative_difference(r_shifted, r_u, all)),
                   1e-12);
    }

    // The projected tangent of Tangent projection = adaptive.
    if (solid.materials().adaptive_projection())
      {
        f.request.apply_constraints = false;
        Matrix exact, projected;
        f.tangent(u, exact);
        f.request.projected_tangent = true;
        f.tangent(u, projected);
        f.request.projected_tangent = false;
        double lowest               = 0.;
        for (unsigned int k = 0; k < 5; ++k)
          {
            const VectorType w = random_vector(solid, random, all);
            lowest             = std::min(lowest,
                              projected.matrix_scalar_product(w, w) /
                                (projected.frobenius_norm() * (w * w)));
          }
        report.check("projected tangent: w^T K w >= 0 for random w",
                     -lowest,
                     1e-14);
        exact.add(-1., projected);
        report.check("projected tangent differs from the exact one",
                     exact.frobenius_norm() >
                       1e-3 * projected.frobenius_norm());
      }
  }



  // ------------------------------------------------------------------------
  // ExternalLoadTerm.

  /// The integrals over the unit box of f_c X_k (k = dim: f_c), by a Gauss
  /// rule of its own, for the body force, rho g and the tractions.
  template <int dim>
  std::vector<Tensor<1, dim>>
  reference_load_moments(const LoadExpressions &loads)
  {
    const std::string variables = (dim == 2 ? "x,y,t" : "x,y,z,t");
    // [k][c]: the moment with X_k (k < dim) or the total (k = dim).
    std::vector<Tensor<1, dim>> moments(dim + 1);
    const auto                  add =
      [&](FunctionParser<dim> &f, const Point<dim> &X, const double weight) {
        Vector<double> value(dim);
        f.vector_value(X, value);
        for (unsigned int c = 0; c < dim; ++c)
          {
            for (unsigned int k = 0; k < dim; ++k)
              moments[k][c] += value[c] * X[k] * weight;
            moments[dim][c] += value[c] * weight;
          }
      };
    FunctionParser<dim> body(dim);
    body.initialize(variables, loads.body_force, {}, true);
    body.set_time(load_time);
    const QGauss<dim> volume_rule(4);
    for (unsigned int q = 0; q < volume_rule.size(); ++q)
      {
        add(body, volume_rule.point(q), volume_rule.weight(q));
        for (unsigned int c = 0; c < dim; ++c)
          {
            const double rho_g =
              density * loads.gravity[c] * volume_rule.weight(q);
            for (unsigned int k = 0; k < dim; ++k)
              moments[k][c] += rho_g * volume_rule.point(q)[k];
            moments[dim][c] += rho_g;
          }
      }
    const QGauss<dim - 1> face_rule(4);
    for (const auto &[id, expression] : loads.tractions)
      {
        FunctionParser<dim> traction(dim);
        traction.initialize(variables, expression, {}, true);
        traction.set_time(load_time);
        // Boundary id 2i (2i + 1) is the face x_i = 0 (1).
        const unsigned int normal = id / 2;
        for (unsigned int q = 0; q < face_rule.size(); ++q)
          {
            Point<dim>   X;
            unsigned int j = 0;
            for (unsigned int i = 0; i < dim; ++i)
              X[i] = (i == normal ? double(id % 2) : face_rule.point(q)[j++]);
            add(traction, X, face_rule.weight(q));
          }
      }
    return moments;
  }

  template <int dim>
  void
  check_loads(const std::string &title, const std::string &mesh_text)
  {
    const auto  problem   = make_problem<dim>(mesh_text + material("stvk") +
                                           held_dynamic(dim) + loads(dim));
    const auto &solid     = *problem->solid;
    const auto  reference = reference_load_moments<dim>(load_expressions(dim));
    const auto  all       = dof_mask(solid, false);
    Testing::Random  random(dim * 2000 +
                           solid.discretization().dof_handler.n_dofs());
    const VectorType u = random_vector(solid, random, all);

    for (const std::string gravity : {"consistent", "lumped M g"})
      {
        report.section(title + ", gravity as " + gravity);
        Assembly::MassMatrix<dim> mass(solid, Assembly::MassMatrixType::lumped);
        const bool                lumped = (gravity != "consistent");
        Assembly::Assembler<dim>  assembler(solid);
        assembler.add_term(std::make_shared<Assembly::ExternalLoadTerm<dim>>(
          solid, lumped ? &mass : nullptr));
        Functional<dim> f(solid, assembler);
        f.request.apply_constraints = false;

        // Totals and first moments against the reference integrals: the
        // raw residual is minus the load vector.
        VectorType r;
        f.residual(u, r);
        double total_error = 0., moment_error = 0., scale = 0.;
        for (unsigned int c = 0; c < dim; ++c)
          {
            Tensor<1, dim> e;
            e[c] = 1.;
            total_error =
              std::max(total_error,
                       std::abs(r * affine(solid, Tensor<2, dim>(), e) +
                                reference[dim][c]));
            scale = std::max(scale, std::abs(reference[dim][c]));
            for (unsigned int k = 0; k < dim; ++k)
              moment_error =
                std::max(moment_error,
                         std::abs(r * affine(solid, unit_matrix<dim>(c, k)) +
                                  reference[k][c]));
          }
        report.check("total load = integrals of b + rho g + t",
                     total_error / scale,
                     1e-12);
        if (!lumped)
          report.check("first moments = integrals of (b + rho g + t) X",
                       moment_error / scale,
                       1e-12);
        report.check("energy = -f.u = r.u",
                     std::abs(f.energy(u) - r * u) / std::abs(r * u),
                     1e-12);
        report.check("raw rows: residual = differences of the energy",
                     gradient_error(f, u, all),
                     fd_tolerance);

        // Dead loads: the residual does not depend on u, no tangent.
        VectorType other = random_vector(solid, random, all), r_other;
        f.residual(other, r_other);
        r_other -= r;
        Matrix K;
        f.tangent(u, K);
        report.check("residual independent of u, tangent zero",
                     r_other.linfty_norm() == 0. && K.frobenius_norm() == 0.);

        f.request.apply_constraints = true;
        const auto free             = dof_mask(solid, true);
        VectorType r_free;
        f.residual(u, r_free);
        report.check("constrained rows zero, free rows unchanged",
                     max_outside(r_free, free) == 0. &&
                       relative_difference(r_free, r, free) < 1e-14);
        report.check("energy decreases along -residual", descends(f, u));
      }
  }



  // ------------------------------------------------------------------------
  // InertiaTerm, DampingTerm.

  template <int dim>
  void
  check_dynamics(const std::string             &title,
                 const std::string             &mesh_text,
                 const Assembly::MassMatrixType type)
  {
    const auto problem = make_problem<dim>(mesh_text + material("neo_hookean") +
                                           held_dynamic(dim));
    const auto                  &solid = *problem->solid;
    const auto                   all   = dof_mask(solid, false);
    const auto                   free  = dof_mask(solid, true);
    Testing::Random              random(dim * 3000 +
                           solid.discretization().dof_handler.n_dofs() +
                           (type == Assembly::MassMatrixType::lumped));
    const double                 dt = 0.1, alpha = 0.7, beta = 0.03;
    Assembly::MassMatrix<dim>    mass(solid, type);
    Assembly::DampingMatrix<dim> damping(solid, mass, alpha, beta);
    const VectorType             u        = random_vector(solid, random, all);
    const VectorType             guess    = random_vector(solid, random, all);
    const VectorType             previous = random_vector(solid, random, all);

    report.section(title + ": inertia");
    {
      Assembly::Assembler<dim> assembler(solid);
      assembler.add_term(std::make_shared<Assembly::InertiaTerm<dim>>(mass));
      Functional<dim> f(solid, assembler);
      f.request.mass_coefficient = 1. / (dt * dt);
      f.inertial_guess           = &guess;
      // The tangent is the eliminated c_M M in either mode: free rows only.
      f.request.apply_constraints = false;
      report.check("raw rows: residual = differences of the energy",
                   gradient_error(f, u, all),
                   fd_tolerance);
      check_derivatives(f, u, random, false);

      // A uniform acceleration a: the raw residual M a sums to rho V a, the
      // energy is rho V |a|^2 / (2 c_M).
      Tensor<1, dim> a;
      for (unsigned int c = 0; c < dim; ++c)
        a[c] = random.uniform(-1., 1.);
      const VectorType        uniform = affine(solid, Tensor<2, dim>(), a);
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.acceleration = &uniform;
      Assembly::AssemblyRequest request;
      request.energy            = true;
      request.residual          = true;
      request.apply_constraints = false;
      request.mass_coefficient  = f.request.mass_coefficient;
      VectorType               r;
      Assembly::AssemblyOutput output;
      output.residual = &r;
      AssertThrow(assembler.assemble(request, state, output),
                  ExcInternalError());
      const double m     = density * solid.discretization().volume;
      double       error = 0.;
      for (unsigned int c = 0; c < dim; ++c)
        {
          Tensor<1, dim> e;
          e[c]  = 1.;
          error = std::max(error,
                           std::abs(r * affine(solid, Tensor<2, dim>(), e) -
                                    m * a[c]) /
                             (m * a.norm()));
        }
      report.check("uniform acceleration: force = rho V a", error, 1e-12);
      report.check("uniform acceleration: energy = rho V |a|^2 / (2 c_M)",
                   std::abs(output.energy - 0.5 * m * a.norm_square() /
                                              request.mass_coefficient) /
                     output.energy,
                   1e-12);
      if (mass.is_lumped())
        report.check("lumped masses positive",
                     *std::min_element(mass.lumped_diagonal().begin(),
                                       mass.lumped_diagonal().end()) > 0.);
    }

    report.section(title + ": damping");
    {
      Assembly::Assembler<dim> assembler(solid);
      assembler.add_term(std::make_shared<Assembly::DampingTerm<dim>>(damping));
      Functional<dim> f(solid, assembler);
      f.request.damping_coefficient = 1. / dt;
      f.previous                    = &previous;
      f.request.apply_constraints   = false;
      report.check("raw rows: residual = differences of the energy",
                   gradient_error(f, u, all),
                   fd_tolerance);
      check_derivatives(f, u, random, false);

      // C v = alpha M v + beta K0 v, K0 the elastic tangent at u = 0 and
      // M v the inertia term's force; v^T C v >= 0.
      Assembly::Assembler<dim> elastic(solid), inertia(solid);
      elastic.add_term(std::make_shared<Assembly::ElasticTerm<dim>>(solid));
      inertia.add_term(std::make_shared<Assembly::InertiaTerm<dim>>(mass));
      VectorType zero, v = random_vector(solid, random, all);
      solid.reinit_vector(zero);
      Functional<dim> k0(solid, elastic);
      k0.request.apply_constraints = false;
      Matrix K0;
      k0.tangent(zero, K0);
      VectorType expected(v), Mv, Cv;
      K0.vmult(expected, v);
      expected *= beta;
      Assembly::AssemblyRequest request;
      request.residual          = true;
      request.energy            = true;
      request.apply_constraints = false;
      request.mass_coefficient = request.damping_coefficient = 1.;
      Assembly::AssemblyState state;
      state.displacement = &zero;
      state.acceleration = &v;
      state.velocity     = &v;
      Assembly::AssemblyOutput output;
      output.residual = &Mv;
      AssertThrow(inertia.assemble(request, state, output), ExcInternalError());
      expected.add(alpha, Mv);
      output.residual = &Cv;
      AssertThrow(assembler.assemble(request, state, output),
                  ExcInternalError());
      report.check("C v = a M v + b K0 v",
                   relative_difference(Cv, expected, all),
                   1e-12);
      report.check("dissipation v^T C v / 2 positive", output.energy > 0.);
    }

    report.section(title + ": backward Euler functional (all terms)");
    {
      Assembly::Assembler<dim> assembler(solid);
      assembler.add_term(std::make_shared<Assembly::ElasticTerm<dim>>(solid));
      assembler.add_term(
        std::make_shared<Assembly::ExternalLoadTerm<dim>>(solid, &mass));
      assembler.add_term(std::make_shared<Assembly::InertiaTerm<dim>>(mass));
      assembler.add_term(std::make_shared<Assembly::DampingTerm<dim>>(damping));
      Functional<dim> f(solid, assembler);
      f.request.mass_coefficient    = 1. / (dt * dt);
      f.request.damping_coefficient = 1. / dt;
      f.inertial_guess              = &guess;
      f.previous                    = &previous;
      VectorType mild(u);
      mild *= 0.1;
      check_derivatives(f, mild, random, false);
    }
  }



  // ------------------------------------------------------------------------
  // ContactModel: the barrier and the lagged friction terms.

  template <int dim>
  void
  check_contact(const std::string &title, const std::string &mesh_text)
  {
    // A floor 0.05 below the body and a spherical shell around it (the body
    // inside), both within the activation distance 0.2 of some nodes, both
    // with friction. Their tangent blocks are exact (a plane has no
    // curvature; the shell's curvature term w kappa b' grad^2 g is
    // positive semidefinite for a body inside it; the friction blocks are
    // positive semidefinite on both sides of eps), so the differences
    // check them without the projection getting in the way.
    const std::string floor_centre = (dim == 2 ? "0; -0.05" : "0; 0; -0.05");
    const std::string centre       = (dim == 2 ? "0.5; 0.5" : "0.5; 0.5; 0.5");
    const std::string text         = mesh_text + material("neo_hookean") +
                             "subsection Contact\n"
                             "  set Number of obstacles = 2\n"
                             "  set Activation distance = 0.2\n"
                             "  set Friction smoothing velocity = 0.5\n"
                             "  subsection Obstacle 1\n"
                             "    set Centre = " +
                             floor_centre +
                             "\n    set Friction coefficient = 0.4\n"
                             "  end\n"
                             "  subsection Obstacle 2\n"
                             "    set Shape = sphere\n"
                             "    set Side = inside\n"
                             "    set Radius = " +
                             std::string(dim == 2 ? "0.85" : "1") +
                             "\n    set Centre = " + centre +
                             "\n    set Friction coefficient = 0.3\n"
                             "  end\n"
                             "end\n";
    const auto                 problem = make_problem<dim>(text);
    const auto                &solid   = *problem->solid;
    const auto                 all     = dof_mask(solid, false);
    Testing::Random            random(dim * 5000 +
                           solid.discretization().dof_handler.n_dofs());
    Contact::ContactModel<dim> contact(solid, problem->parameters.contact);
    report.section(title + ": contact (barrier and friction)");
    report.check("the contact terms: the barrier, then friction",
                 contact.terms().size() == 2 &&
                   contact.terms()[0]->name() == "contact" &&
                   contact.terms()[1]->name() == "friction");
    Assembly::Assembler<dim> assembler(solid);
    for (const auto &term : contact.terms())
      assembler.add_term(term);
    Functional<dim> f(solid, assembler);
    f.time       = 0.1;
    VectorType u = random_vector(solid, random, all);
    u *= 0.02;
    report.check("frictionless: residual and tangent against differences",
                 std::max(gradient_error(f, u, all),
                          tangent_error(f, u, all, random, nullptr)),
                 fd_tolerance);
    // The friction lagged at a start 0.03 away: slips on both sides of
    // eps = 0.5 * 0.1.
    VectorType start = random_vector(solid, random, all);
    start *= 0.02;
    const double frictionless = f.energy(start);
    contact.friction()->begin_step(start, start, 0., 0.1);
    report.check("with friction: residual and tangent against differences",
                 std::max(gradient_error(f, u, all),
                          tangent_error(f, u, all, random, nullptr)),
                 fd_tolerance);
    report.check("with friction: energy decreases along -residual",
                 descends(f, u));
    report.check("friction adds mu lambda eps / 3 per lagged pair at the "
                 "start (no slip), and no work there (round-off)",
                 f.energy(start) > frictionless &&
                   contact.friction()->friction_work(start) < 1e-10);
    const auto summary = contact.summary(u, 0.1);
    report.check("some points within the activation distance",
                 summary.active > 0);
  }



  // ------------------------------------------------------------------------
  // SelfContactTerm.

  template <int dim>
  void
  check_self_contact(const std::string &title, const std::string &mesh_text)
  {
    // A unit square or cube whose own surface is within d_hat = 1.5 of
    // itself everywhere: every vertex against the faces it is not on,
    // with the inclusion-exclusion terms of the far vertices and edges, and
    // in 3D the edge-edge pairs; the tangent on the pattern widened by the
    // pairs' couplings (Assembler::make_pattern). The exact tangent (no
    // projection), held on x = 0 (components x and y) for the constrained
    // rows, the free rows checked (the raw rows' full pattern has no
    // couplings of the pairs).
    const std::string text = mesh_text + material("neo_hookean") +
                             held_dynamic(dim) +
                             "subsection Contact\n"
                             "  set Self contact = true\n"
                             "  set Activation distance = 1.5\n"
                             "  set Self friction coefficient = 0.4\n"
                             "  set Friction smoothing velocity = 0.5\n"
                             "end\n";
    const auto                 problem = make_problem<dim>(text);
    const auto                &solid   = *problem->solid;
    Testing::Random            random(dim * 7000 + 31);
    Contact::ContactModel<dim> contact(solid, problem->parameters.contact);
    report.section(title + ": self-contact");
    report.check("the contact terms: the barrier, self-contact, friction",
                 contact.terms().size() == 3 &&
                   contact.terms()[1]->name() == "self contact" &&
                   contact.terms()[2]->name() == "friction");
    Assembly::Assembler<dim> assembler(solid);
    for (const auto &term : contact.terms())
      assembler.add_term(term);
    Functional<dim> f(solid, assembler);
    f.request.exact_tangent = true;
    VectorType u = random_vector(solid, random, dof_mask(solid, false));
    u *= 0.05;
    // The mollifier of the cube's nearly parallel edges (epsilon_x = 1e-3
    // |e|^4) makes the third derivatives large: the differences' error
    // with h = 1e-5 was 2.9e-6, falling as h^2 (1.2e-7 at 2e-6).
    h = 2e-6;
    check_derivatives(f, u, random, false);
    h                  = 1e-5;
    const auto summary = contact.summary(u, 0.);
    report.check("pairs within the activation distance, energy positive",
                 summary.self.active > 0 && summary.self.energy > 0.);
    // The pairs' friction lagged at a start 0.02 away (eps = 0.5 * 0.1:
    // slips on both sides of it), as a whole (the groups with their
    // negative-weight terms), then projected.
    VectorType start = random_vector(solid, random, dof_mask(solid, false));
    start *= 0.02;
    f.time                    = 0.1;
    const double frictionless = f.energy(start);
    auto        &friction     = *contact.friction();
    friction.begin_step(start, start, 0., 0.1);
    report.check("friction: pairs lagged", friction.n_lagged_pairs() > 0);
    h = 2e-6;
    check_derivatives(f, u, random, false);
    h = 1e-5;
    report.check("friction adds mu lambda eps / 3 per lagged pair at the "
                 "start (no slip), and no work there (round-off)",
                 f.energy(start) > frictionless &&
                   friction.friction_work(start) < 1e-10);
    f.request.exact_tangent = false;
    report.check("with friction, projected: energy decreases along "
                 "-residual",
                 descends(f, u));
  }



  // ------------------------------------------------------------------------
  // A surface obstacle (a rigid part of the collision surface).

  template <int dim>
  void
  check_surface_obstacle(const std::string &title, const std::string &mesh_text)
  {
    // A bent plate (a polyline of two segments in 2D, two triangles in
    // 3D) under the unit square or cube, within d_hat = 1.5 of it, moving
    // and turning with t; no self pairs (Self contact off): the obstacle's
    // vertices against the body's faces, the body's against the
    // obstacle's, in 3D their edges, with friction (mu = 0.4) lagged at
    // the step's start: the slip counts the obstacle's motion.
    const std::string file =
      dim == 2 ? "surface_obstacle.msh" : "surface_obstacle.stl";
    {
      std::ofstream out(file);
      if (dim == 2)
        out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n"
               "1 -0.5 -0.3 0\n2 0.4 -0.4 0\n3 1.5 -0.25 0\n$EndNodes\n"
               "$Elements\n2\n1 1 2 1 1 1 2\n2 1 2 1 1 2 3\n$EndElements\n";
      else
        {
          const double p[4][3] = {{-0.5, -0.5, -0.3},
                                  {1.5, -0.5, -0.4},
                                  {1.5, 1.5, -0.25},
                                  {-0.5, 1.5, -0.35}};
          out << "solid plate\n";
          for (const auto &t :
               {std::array<int, 3>{{0, 1, 2}}, std::array<int, 3>{{0, 2, 3}}})
            {
              out << "facet normal 0 0 1\nouter loop\n";
              for (const int v : t)
                out << "vertex " << p[v][0] << ' ' << p[v][1] << ' ' << p[v][2]
                    << '\n';
              out << "endloop\nendfacet\n";
            }
          out << "endsolid plate\n";
        }
    }
    const std::string centre = dim == 2 ? "0.1*t; 0.25*t" : "0.1*t; 0; 0.25*t";
    const std::string text   = mesh_text + material("neo_hookean") +
                             held_dynamic(dim) +
                             "subsection Contact\n"
                             "  set Activation distance = 1.5\n"
                             "  set Friction smoothing velocity = 0.5\n"
                             "  set Number of surface obstacles = 1\n"
                             "  subsection Surface obstacle 1\n"
                             "    set Surface file = " +
                             file + "\n    set Centre = " + centre +
                             "\n    set Rotation axis = 0, 1, 0"
                             "\n    set Rotation angle = 0.2*t"
                             "\n    set Friction coefficient = 0.4\n"
                             "  end\nend\n";
    const auto                 problem = make_problem<dim>(text);
    const auto                &solid   = *problem->solid;
    Testing::Random            random(dim * 9000 + 17);
    Contact::ContactModel<dim> contact(solid, problem->parameters.contact);
    report.section(title + ": surface obstacle");
    report.check("the contact terms: the barrier, the surface barrier, "
                 "friction",
                 contact.terms().size() == 3 &&
                   contact.terms()[1]->name() == "self contact" &&
                   contact.terms()[2]->name() == "friction");
    Assembly::Assembler<dim> assembler(solid);
    for (const auto &term : contact.terms())
      assembler.add_term(term);
    Functional<dim> f(solid, assembler);
    f.request.exact_tangent = true;
    f.time                  = 0.1;
    VectorType u = random_vector(solid, random, dof_mask(solid, false));
    u *= 0.05;
    check_derivatives(f, u, random, false);
    const auto summary = contact.summary(u, 0.1);
    report.check("pairs within the activation distance, energy positive",
                 summary.self.active > 0 && summary.self.energy > 0.);
    // The obstacle's force on the body is the body's vertices' barrier
    // force: minus the gradient's sum over the body's DoFs (unconstrained
    // residual, summed by component).
    {
      VectorType r;
      solid.reinit_vector(r);
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.time         = 0.1;
      Assembly::AssemblyRequest request;
      request.residual          = true;
      request.apply_constraints = false;
      Assembly::AssemblyOutput output;
      output.residual = &r;
      double energy   = 0.;
      contact.terms()[1]->add_global(request, state, energy, output);
      Tensor<1, dim> sum;
      for (const auto &dofs : solid.discretization().node_dofs)
        for (unsigned int c = 0; c < dim; ++c)
          sum[c] -= r[dofs[c]];
      report.check("the obstacle's force on the body (summary) is minus the "
                   "barrier's gradient summed over the body (relative)",
                   (sum - summary.self.rigid_force[0]).norm() / sum.norm(),
                   1e-10);
    }
    VectorType start = random_vector(solid, random, dof_mask(solid, false));
    start *= 0.02;
    auto &friction = *contact.friction();
    friction.begin_step(start, start, 0., 0.1);
    report.check("friction: pairs lagged", friction.n_lagged_pairs() > 0);
    check_derivatives(f, u, random, false);
    report.check("friction: the obstacle's motion slips the lagged pairs "
                 "at the start (work > 0 there)",
                 friction.friction_work(start) > 1e-6);
    f.request.exact_tangent = false;
    report.check("with friction, projected: energy decreases along "
                 "-residual",
                 descends(f, u));

    // The feasible share of the way from the rest at t = 0 to u at t = 2
    // (the plate rises 0.5 through the body's bottom, turning by 0.4)
    // against brute force: 400 samples of every pair's distance.
    const auto &self    = *contact.self_contact();
    const auto &surface = self.collision_surface();
    VectorType  rest(u);
    rest               = 0.;
    const double kept  = 0.1;
    const double alpha = self.feasible_jump(rest, 0., u, 2., kept);
    std::map<std::array<unsigned int, 5>, double> start_distance;
    double                                        first_below = 2.;
    double                                        worst       = 1e300;
    for (unsigned int i = 0; i <= 400; ++i)
      {
        const double s = i / 400.;
        VectorType   us(u);
        us *= s;
        const auto x = surface.positions(us, 2. * s);
        for (const auto &pair : surface.candidates(x, nullptr, 10., false))
          {
            if (pair.correction)
              continue;
            const std::array<unsigned int, 5> key{
              {static_cast<unsigned int>(pair.kind),
               pair.v[0],
               pair.v[1],
               pair.v[2],
               pair.v[3]}};
            const double d =
              std::sqrt(Contact::PrimitiveDistance::squared_distance<dim>(
                pair.kind, surface.points(pair, x)));
            if (i == 0)
              start_distance[key] = d;
            const auto at = start_distance.find(key);
            if (at == start_distance.end())
              continue;
            if (d < kept * at->second)
              first_below = std::min(first_below, s);
            if (s <= alpha)
              worst = std::min(worst, d / at->second);
          }
      }
    std::cerr << title << ": feasible jump " << alpha
              << ", brute force first below kept " << first_below
              << ", least kept share up to it " << worst << std::endl;
    report.check("the plate's rise is cut short by the feasible jump, no "
                 "sampled pair below the kept share before it (1 % of the "
                 "chords' stray), and it stops no earlier than half way to "
                 "the first sampled violation",
                 alpha < 1. && worst >= 0.99 * kept &&
                   alpha >= 0.5 * first_below);
  }



  // ------------------------------------------------------------------------
  // RigidBodyPenaltyTerm.

  template <int dim>
  void
  check_penalty(const std::string &title, const std::string &mesh_text)
  {
    const auto problem = make_problem<dim>(mesh_text + material("neo_hookean") +
                                           free_static() + loads(dim));
    const auto     &solid = *problem->solid;
    const auto      all   = dof_mask(solid, false);
    Testing::Random random(dim * 4000 +
                           solid.discretization().dof_handler.n_dofs());
    VectorType      u0 = random_vector(solid, random, all);
    u0 *= 0.1;
    const auto penalty =
      std::make_shared<Assembly::RigidBodyPenaltyTerm<dim>>(solid, u0);
    // The low-rank term c Z Z^T the tangent solver applies. The assembled
    // part is the shift 1e-8 c on the diagonal (terms.h), which the
    // residual does not have: the tangent's difference is about 1e-8.
    const auto low_rank = [&](const VectorType &w, VectorType &Kw) {
      for (const auto &z : penalty->modes())
        Kw.add(penalty->coefficient() * (z * w), z);
    };

    report.section(title + ": rigid body penalty");
    {
      Assembly::Assembler<dim> assembler(solid);
      assembler.add_term(penalty);
      Functional<dim>  f(solid, assembler);
      const VectorType u = random_vector(solid, random, all);
      check_derivatives(f, u, random, false, true, low_rank);
      report.check("modes: dim (dim + 1) / 2 of them",
                   penalty->modes().size() == dim * (dim + 1) / 2);

      // u - u0 a rigid motion (translation and linearized rotation): the
      // energy (c/2)|u - u0|^2, the residual c (u - u0).
      Tensor<2, dim> W;
      W[0][1] = 0.3;
      W[1][0] = -0.3;
      if (dim == 3)
        {
          W[0][2] = -0.2;
          W[2][0] = 0.2;
        }
      Tensor<1, dim> c;
      for (unsigned int i = 0; i < dim; ++i)
        c[i] = random.uniform(-1., 1.);
      const VectorType rigid = affine(solid, W, c);
      VectorType       u_rigid(u0), r;
      u_rigid += rigid;
      f.residual(u_rigid, r);
      VectorType expected(rigid);
      expected *= penalty->coefficient();
      const double energy = 0.5 * penalty->coefficient() * (rigid * rigid);
      report.check("rigid motion: energy (c/2)|u - u0|^2, residual c (u - u0)",
                   std::max(std::abs(f.energy(u_rigid) - energy) / energy,
                            relative_difference(r, expected, all)),
                   1e-12);
      // A stretch about the centroid (the box's centre): no rigid part.
      Tensor<2, dim> S;
      for (unsigned int i = 0; i < dim; ++i)
        S[i][i] = 0.1 * (i + 1);
      Tensor<1, dim> centre;
      for (unsigned int i = 0; i < dim; ++i)
        centre[i] = -0.5 * S[i][i];
      VectorType u_stretch(u0);
      u_stretch += affine(solid, S, centre);
      f.residual(u_stretch, r);
      report.check("stretch about the centroid: energy and residual zero",
                   std::max(f.energy(u_stretch) / energy,
                            r.linfty_norm() / expected.linfty_norm()),
                   1e-12);
    }

    report.section(title + ": static free body functional (all terms)");
    {
      Assembly::Assembler<dim> assembler(solid);
      assembler.add_term(std::make_shared<Assembly::ElasticTerm<dim>>(solid));
      assembler.add_term(
        std::make_shared<Assembly::ExternalLoadTerm<dim>>(solid));
      assembler.add_term(penalty);
      Functional<dim> f(solid, assembler);
      VectorType      u = random_vector(solid, random, all);
      u *= 0.1;
      check_derivatives(f, u, random, false, true, low_rank);
    }
  }

  // ------------------------------------------------------------------------
  /**
   * The cells' reference data kept between assemblies (CellCache), the
   * matrix positions and the one-pass energy and residual change no bit:
   * the same assembler terms on the same mesh, once with the data evaluated
   * anew (Cell cache (MiB) = 0, which also leaves no room for positions),
   * once cached with and without positions. Elastic and load terms with
   * Dirichlet constraints (cells with and without constrained DoFs), a body
   * force, gravity and tractions, at a random state that inverts cells
   * (Neo-Hookean C1).
   */
  template <int dim>
  void
  check_cache(const std::string &title, const std::string &mesh_text)
  {
    report.section(title + ": cell cache");
    const std::string text = mesh_text + material("neo_hookean", "c1") +
                             loads(dim) +
                             "subsection Boundary conditions\n"
                             "  subsection Dirichlet 1\n"
                             "    set Boundary ids = 0\n"
                             "  end\n"
                             "end\n";
    const auto cached = make_problem<dim>(text);
    const auto fresh  = make_problem<dim>(
      text + "subsection Finite element\n  set Cell cache (MiB) = 0\nend\n");
    const auto make_assembler = [](const Solid::ElasticSolid<dim> &solid) {
      auto assembler = std::make_unique<Assembly::Assembler<dim>>(solid);
      assembler->add_term(std::make_shared<Assembly::ElasticTerm<dim>>(solid));
      assembler->add_term(
        std::make_shared<Assembly::ExternalLoadTerm<dim>>(solid));
      return assembler;
    };
    const auto with_cache    = make_assembler(*cached->solid);
    const auto without_cache = make_assembler(*fresh->solid);
    report.check("the data are kept by default",
                 with_cache->cell_cache()->geometry_cached());
    report.check("and not with a budget of 0",
                 !without_cache->cell_cache()->geometry_cached());

    const auto &solid = *cached->solid;
    const auto &disc  = solid.discretization();
    report.check("the energy's rule: one point on linear simplices, the "
                 "mass's rule otherwise",
                 disc.elastic_quadrature.size() ==
                   ((disc.simplex && disc.fe->degree == 1) ?
                      1u :
                      disc.quadrature.size()));
    if (disc.simplex && disc.fe->degree == 1)
      {
        // A rule the user sets is every term's; on linear simplices it
        // gives the one point's energy to round-off (F is constant).
        const auto chosen = make_problem<dim>(
          text + "subsection Finite element\n  set Quadrature points = "
                 "2\nend\n");
        const auto      &chosen_disc      = chosen->solid->discretization();
        const auto       chosen_assembler = make_assembler(*chosen->solid);
        Testing::Random  draw(dim * 3000 + disc.dof_handler.n_dofs());
        const VectorType w = random_vector(solid, draw, dof_mask(solid, true));
        Functional<dim>  one(solid, *with_cache);
        Functional<dim>  several(*chosen->solid, *chosen_assembler);
        const double     e1 = one.energy(w), e2 = several.energy(w);
        report.check("with Quadrature points = 2 the energy has that rule's " +
                       std::to_string(chosen_disc.quadrature.size()) +
                       " points",
                     chosen_disc.elastic_quadrature.size() ==
                         chosen_disc.quadrature.size() &&
                       chosen_disc.quadrature.size() > 1);
        report.check("and the one point's energy (relative)",
                     std::abs(e1 - e2) / std::abs(e2),
                     1e-12);
      }
    Testing::Random  random(dim * 3000 +
                           solid.discretization().dof_handler.n_dofs());
    const VectorType u = random_vector(solid, random, dof_mask(solid, true));
    const VectorType v = random_vector(solid, random, dof_mask(solid, false));
    Functional<dim>  f_cached(solid, *with_cache);
    Functional<dim>  f_fresh(*fresh->solid, *without_cache);

    report.check("energy identical", f_cached.energy(u) == f_fresh.energy(u));
    VectorType r_cached, r_fresh;
    for (const bool constrained : {true, false})
      {
        f_cached.request.apply_constraints = constrained;
        f_fresh.request.apply_constraints  = constrained;
        f_cached.residual(u, r_cached);
        f_fresh.residual(u, r_fresh);
        r_cached -= r_fresh;
        report.check(std::string("residual identical") +
                       (constrained ? "" : " (raw rows)"),
                     r_cached.linfty_norm() == 0.);

        // The tangent: with positions (cached), without, and uncached (no
        // positions fit the budget); compared through products with v.
        const auto &sparsity = constrained ?
                                 solid.discretization().sparsity :
                                 solid.discretization().full_sparsity;
        const auto &fresh_sparsity =
          constrained ? fresh->solid->discretization().sparsity :
                        fresh->solid->discretization().full_sparsity;
        Matrix with_positions(sparsity), plain(sparsity),
          uncached(fresh_sparsity);
        const auto positions = with_cache->matrix_positions(with_positions);
        const auto fresh_positions = without_cache->matrix_positions(uncached);
        if (constrained)
          {
            report.check("positions made for the tangent", !positions->empty());
            report.check("none within a budget of 0", fresh_positions->empty());
            report.check("positions belong to their matrix only",
                         positions->matches(with_positions) &&
                           !positions->matches(plain));
          }
        Assembly::AssemblyRequest request;
        request.tangent           = true;
        request.apply_constraints = constrained;
        Assembly::AssemblyState state;
        state.displacement = &u;
        state.time         = load_time;
        double     norm[3] = {};
        VectorType product[3];
        Matrix    *matrices[3] = {&with_positions, &plain, &uncached};
        for (unsigned int k = 0; k < 3; ++k)
          {
            Assembly::AssemblyOutput output;
            output.tangent           = matrices[k];
            output.tangent_positions = (k == 0 ? positions.get() :
                                        k == 2 ? fresh_positions.get() :
                                                 nullptr);
            AssertThrow((k == 2 ? *without_cache : *with_cache)
                          .assemble(request, state, output),
                        ExcInternalError());
            norm[k] = matrices[k]->frobenius_norm();
            solid.reinit_vector(product[k]);
            matrices[k]->vmult(product[k], v);
          }
        product[1] -= product[0];
        product[2] -= product[0];
        report.check(std::string("tangent identical with and without "
                                 "positions and cache") +
                       (constrained ? "" : " (raw rows)"),
                     norm[0] > 0 && norm[0] == norm[1] && norm[0] == norm[2] &&
                       product[1].linfty_norm() == 0. &&
                       product[2].linfty_norm() == 0.);
      }

    // Two threads (WorkStream's workers, the copier in the cells' order):
    // the same numbers as one.
    {
      f_cached.request.apply_constraints = true;
      const double e_serial              = f_cached.energy(u);
      VectorType   r_serial, r_threads;
      f_cached.residual(u, r_serial);
      Matrix serial(solid.discretization().sparsity),
        threads(solid.discretization().sparsity);
      f_cached.tangent(u, serial);
      MultithreadInfo::set_thread_limit(2);
      const double e_threads = f_cached.energy(u);
      f_cached.residual(u, r_threads);
      f_cached.tangent(u, threads);
      MultithreadInfo::set_thread_limit(1);
      r_threads -= r_serial;
      VectorType p_serial, p_threads;
      solid.reinit_vector(p_serial);
      solid.reinit_vector(p_threads);
      serial.vmult(p_serial, v);
      threads.vmult(p_threads, v);
      p_threads -= p_serial;
      report.check("two threads: energy, residual and tangent identical",
                   MultithreadInfo::n_cores() < 2 ||
                     (e_threads == e_serial && r_threads.linfty_norm() == 0. &&
                      p_threads.linfty_norm() == 0. &&
                      serial.frobenius_norm() == threads.frobenius_norm()));
    }

    // One pass for the energy and the residual: the same numbers as two.
    Assembly::AssemblyRequest both;
    both.energy   = true;
    both.residual = true;
    Assembly::AssemblyState state;
    state.displacement = &u;
    state.time         = load_time;
    Assembly::AssemblyOutput output;
    VectorType               r_both;
    output.residual = &r_both;
    AssertThrow(with_cache->assemble(both, state, output), ExcInternalError());
    f_cached.request.apply_constraints = true;
    f_cached.residual(u, r_cached);
    r_both -= r_cached;
    report.check("energy and residual in one pass identical",
                 output.energy == f_cached.energy(u) &&
                   r_both.linfty_norm() == 0.);
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using MassMatrix = Assembly::MassMatrixType;

  const std::string q1_2d = mesh("tensor product", "2, 1", 1);
  const std::string p2_2d = mesh("simplex", "1, 1", 2);
  const std::string q1_3d = mesh("tensor product", "1, 1, 1", 1);
  const std::string q2_3d = mesh("tensor product", "1, 1, 1", 2);
  const std::string p1_3d = mesh("simplex", "1, 1, 1", 1);

  // The elastic term.
  check_elastic<2>("2D Q1, neo_hookean, mild",
                   q1_2d,
                   material("neo_hookean"),
                   Deformation::mild);
  check_elastic<2>("2D Q1, neo_hookean c1, inverted",
                   q1_2d,
                   material("neo_hookean", "c1"),
                   Deformation::inverted);
  check_elastic<2>("2D Q1, stvk, inverted",
                   q1_2d,
                   material("stvk"),
                   Deformation::inverted);
  check_elastic<2>("2D P2, fixed_corotated, inverted",
                   p2_2d,
                   material("fixed_corotated"),
                   Deformation::inverted);
  check_elastic<2>("2D P2, neo_hookean c2, inverted",
                   p2_2d,
                   material("neo_hookean", "c2"),
                   Deformation::inverted);
  check_elastic<2>("2D Q1, neo_hookean ife, J above the threshold",
                   q1_2d,
                   material("neo_hookean", "ife"),
                   Deformation::small,
                   true);
  check_elastic<2>("2D Q1, neo_hookean ife, inverted",
                   q1_2d,
                   material("neo_hookean", "ife"),
                   Deformation::inverted,
                   true);
  check_elastic<3>("3D Q1, neo_hookean_isochoric, mild",
                   q1_3d,
                   material("neo_hookean_isochoric"),
                   Deformation::mild);
  check_elastic<3>("3D Q1, stable_neo_hookean, inverted",
                   q1_3d,
                   material("stable_neo_hookean"),
                   Deformation::inverted);
  check_elastic<3>("3D Q2, neo_hookean c2 adaptive, inverted",
                   q2_3d,
                   material("neo_hookean", "c2", "adaptive"),
                   Deformation::inverted);
  check_elastic<3>("3D P1, neo_hookean c1, inverted",
                   p1_3d,
                   material("neo_hookean", "c1"),
                   Deformation::inverted);
  check_elastic<3>("3D P1, fixed_corotated, inverted",
                   p1_3d,
                   material("fixed_corotated"),
                   Deformation::inverted);

  // The loads.
  check_loads<2>("2D Q1 loads", q1_2d);
  check_loads<2>("2D P2 loads", p2_2d);
  check_loads<3>("3D Q2 loads", q2_3d);
  check_loads<3>("3D P1 loads", p1_3d);

  // Inertia, damping and the backward Euler functional.
  check_dynamics<2>("2D Q1, lumped mass", q1_2d, MassMatrix::lumped);
  check_dynamics<2>("2D P2, consistent mass", p2_2d, MassMatrix::consistent);
  check_dynamics<3>("3D Q2, lumped mass", q2_3d, MassMatrix::lumped);
  check_dynamics<3>("3D P1, consistent mass", p1_3d, MassMatrix::consistent);

  // Self-contact's barrier on one cell.
  check_self_contact<2>("2D Q1", mesh("tensor product", "2, 1", 1));
  check_self_contact<3>("3D Q1", q1_3d);
  check_self_contact<3>("3D P1", mesh("simplex", "1, 1, 1", 1));

  // A surface obstacle's pairs with one cell.
  check_surface_obstacle<2>("2D Q1", mesh("tensor product", "2, 1", 1));
  check_surface_obstacle<3>("3D Q1", q1_3d);

  // The rigid-body penalty and the static free-body functional.
  check_penalty<2>("2D Q1", q1_2d);
  check_penalty<3>("3D P1", p1_3d);

  // The cells' reference data kept between assemblies, on meshes with
  // constrained and free cells.
  check_cache<2>("2D Q1", mesh("tensor product", "4, 3", 1));
  check_cache<2>("2D P2", mesh("simplex", "3, 2", 2));
  check_cache<3>("3D Q2", mesh("tensor product", "2, 2, 1", 2));
  check_cache<3>("3D P1", mesh("simplex", "3, 2, 2", 1));

  // Contact with obstacles: the barrier and the lagged friction.
  check_contact<2>("2D Q1", q1_2d);
  check_contact<3>("3D P1", p1_3d);
}
