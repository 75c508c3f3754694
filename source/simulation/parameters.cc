#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/simulation/parameters.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Simulation
  {
    void
    Parameters::declare_parameters(ParameterHandler &prm)
    {
      // The printed order of the sections (ParameterHandler prints in the
      // order of first declaration): create them empty, in this order,
      // before the parts fill them.
      std::vector<std::string> sections = {"Geometry",
                                           "Material",
                                           "Finite element"};
      for (unsigned int k = 1;
           k <= Material::MaterialAssignment::max_extra_materials;
           ++k)
        sections.push_back("Material " + std::to_string(k));
      for (const char *section : {"Boundary conditions",
                                  "Loading",
                                  "Initial state",
                                  "Contact",
                                  "Time integration",
                                  "Nonlinear solver",
                                  "Linear solver",
                                  "Output"})
        sections.push_back(section);
      for (const auto &section : sections)
        {
          prm.enter_subsection(section);
          prm.leave_subsection();
        }
      // Time integration first: its older entries End time and Time step
      // come first in subsection Loading.
      TimeIntegration::TimeIntegrationParameters::declare_parameters(prm);
      Solid::SolidParameters::declare_parameters(prm);
      Solver::NonlinearSolverParameters::declare_parameters(prm);
      Solver::LinearSolverParameters::declare_parameters(prm);
      Output::OutputParameters::declare_parameters(prm);
      Contact::ContactParameters::declare_parameters(prm);
    }



    std::vector<std::string>
    Parameters::free_on_restart()
    {
      std::vector<std::string> free;
      for (const auto &part :
           {TimeIntegration::TimeIntegrationParameters::free_on_restart(),
            Solver::NonlinearSolverParameters::free_on_restart(),
            Solver::LinearSolverParameters::free_on_restart(),
            Output::OutputParameters::free_on_restart(),
            Solid::FiniteElementParameters::free_on_restart(),
            Material::MaterialAssignment::free_on_restart()})
        free.insert(free.end(), part.begin(), part.end());
      return free;
    }



    std::map<std::string, std::string>
    Parameters::added_entries()
    {
      std::map<std::string, std::string> added{
        {"Contact/Self contact", "false"},
        {"Contact/Self friction coefficient", "0"},
        {"Contact/Body-body friction coefficient", "0"},
        {"Contact/Friction by material ids", ""},
        {"Initial state/Velocity by material ids", ""},
        {"Geometry/Copies", ""},
        {"Geometry/Copy material ids", ""},
        {"Contact/Number of surface obstacles", "0"}};
      for (unsigned int k = 1;
           k <= Contact::ContactParameters::max_surface_obstacles;
           ++k)
        {
          const std::string section =
            "Contact/Surface obstacle " + std::to_string(k) + "/";
          added[section + "Surface file"]         = "";
          added[section + "Centre"]               = "0; 0; 0";
          added[section + "Rotation axis"]        = "0, 0, 1";
          added[section + "Rotation angle"]       = "0";
          added[section + "Friction coefficient"] = "0";
        }
      return added;
    }



    namespace
    {
      /// Whether @p path ("Time integration/IDA/Maximum order") is one of
      /// @p free: equal to an entry, or inside a section "Section/".
      bool
      is_free(const std::string &path, const std::vector<std::string> &free)
      {
        for (const auto &f : free)
          if (path == f ||
              (!f.empty() && f.back() == '/' && path.rfind(f, 0) == 0))
            return true;
        return false;
      }



      /// The entries of @p prm that define the problem (see
      /// Parameters::physics), read from its printed form.
      std::vector<std::string>
      physics_entries(const ParameterHandler         &prm,
                      const std::vector<std::string> &free)
      {
        std::ostringstream printed;
        prm.print_parameters(printed, ParameterHandler::ShortPRM);
        std::istringstream       in(printed.str());
        std::vector<std::string> sections, entries;
        std::string              line;
        const auto               trim = [](const std::string &s) {
          const auto begin = s.find_first_not_of(" \t");
          if (begin == std::string::npos)
            return std::string();
          return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
        };
        while (std::getline(in, line))
          {
            line = trim(line);
            if (line.rfind("subsection ", 0) == 0)
              sections.push_back(trim(line.substr(11)));
            else if (line == "end" && !sections.empty())
              sections.pop_back();
            else if (line.rfind("set ", 0) == 0)
              {
                const auto  equal = line.find('=');
                std::string path;
                for (const auto &s : sections)
                  path += s + "/";
                path += trim(line.substr(4, equal - 4));
                if (!is_free(path, free))
                  entries.push_back(path + " = " +
                                    trim(line.substr(equal + 1)));
              }
          }
        return entries;
      }
    } // namespace



    bool
    Parameters::is_free_on_restart(const std::string &path) const
    {
      return is_free(path, free_entries);
    }



    void
    Parameters::parse_parameters(ParameterHandler               &prm,
                                 const std::vector<std::string> &also_free)
    {
      free_entries = free_on_restart();
      free_entries.insert(free_entries.end(),
                          also_free.begin(),
                          also_free.end());
      physics = physics_entries(prm, free_entries);

      solid.parse_parameters(prm);
      const unsigned int dim = solid.dimension;
      time_integration.parse_parameters(prm);
      const bool dynamic = time_integration.dynamic();

      if (!solid.initial_state.velocity.empty() && !dynamic)
        throw InputError("Initial state/Velocity: needs a dynamic "
                         "Time integration/Scheme (backward euler, newmark, "
                         "generalized alpha or ida); static has no velocity.");
      if (!solid.initial_state.velocity_by_material.empty() && !dynamic)
        throw InputError("Initial state/Velocity by material ids: needs a "
                         "dynamic Time integration/Scheme (backward euler, "
                         "newmark, generalized alpha or ida); static has no "
                         "velocity.");

      nonlinear.parse_parameters(prm);
      contact.parse_parameters(prm, dim);
      // A default that stands for another value in 2D is compared on a
      // restart by what it means (a 2D file that spells out Centre = 0; 0
      // continues a run that left it at its default).
      for (std::string &entry : physics)
        {
          const auto found =
            contact.resolved_defaults.find(entry.substr(0, entry.find(" = ")));
          if (found != contact.resolved_defaults.end())
            entry = found->first + " = " + found->second;
        }
      const bool any_ife = solid.materials.any_ife();
      const bool minimization =
        TimeIntegration::traits(time_integration.scheme).minimization;
      if (any_ife && nonlinear.method == Solver::NonlinearMethod::newton &&
          minimization)
        throw InputError("Nonlinear solver/Method: newton minimizes the "
                         "energy, and Extension = ife has none; use kinsol.");

      linear.parse_parameters(prm);

      using Solid::RigidBodyConstraint;
      const RigidBodyConstraint rigid = solid.boundary.rigid_body_constraint;
      const bool                no_dirichlet = solid.boundary.dirichlet.empty();
      if (rigid == RigidBodyConstraint::on && dynamic)
        throw InputError("Boundary conditions/Rigid body constraint: on is "
                         "for static problems; with inertia (a dynamic "
                         "Scheme) a free body needs no constraint; use auto.");
      if (rigid == RigidBodyConstraint::on && !no_dirichlet)
        throw InputError("Boundary conditions/Rigid body constraint: on holds "
                         "the rigid motions of a free body and cannot be "
                         "combined with a Dirichlet boundary; use auto.");
      if (rigid == RigidBodyConstraint::off && no_dirichlet && !dynamic &&
          !contact.enabled())
        throw InputError("Boundary conditions/Rigid body constraint: off "
                         "without any Dirichlet boundary leaves the rigid "
                         "motions free (a singular tangent); use auto.");
      if (contact.enabled())
        {
          // The barrier lives in the energy: only the energy Newton sees it
          // and only its line search keeps the points clear.
          const std::string entry =
            contact.n_obstacles > 0 ? "Contact/Number of obstacles: " :
            contact.self_contact    ? "Contact/Self contact: " :
                                      "Contact/Number of surface obstacles: ";
          if (!minimization)
            throw InputError(entry +
                             "contact needs a Scheme whose steps minimize an "
                             "energy (static, backward euler, newmark, "
                             "generalized alpha); IDA solves the residual "
                             "and its steps could cross an obstacle.");
          if (any_ife)
            throw InputError(entry +
                             "contact needs an energy, and Extension = ife "
                             "has none (use c1 or c2).");
          if (nonlinear.method != Solver::NonlinearMethod::newton)
            throw InputError(entry +
                             "contact needs Nonlinear solver/Method = newton "
                             "(its line search keeps every point clear of "
                             "the obstacles; KINSOL's does not).");
          // The lagged friction at generalized-alpha's intermediate states
          // is wrong (measured: a block on an incline at mu = 0.2 kept a
          // tenth of backward Euler's kinetic energy, a block sliding on
          // another turned back); refused until it is derived for them.
          if (contact.friction() &&
              time_integration.scheme ==
                TimeIntegration::Scheme::generalized_alpha)
            throw InputError(
              "Time integration/Scheme: generalized alpha does not take "
              "contact friction yet (its lagged friction at the scheme's "
              "intermediate states does not give Coulomb's law); use "
              "backward euler or newmark, or friction coefficients of 0.");
        }
      linear.indefinite_tangent = any_ife;
      if (any_ife && linear.type == Solver::LinearSolverType::cg)
        throw InputError("Linear solver/Type: cg is refused with Extension = "
                         "ife: its tangent (the base energy's Hessian at the "
                         "clamped point) is not the Jacobian of the IFE "
                         "residual and is indefinite in inverted states; use "
                         "gmres or direct.");

      check_scales();

      output.parse_parameters(prm, dim);
    }



    bool
    Parameters::rigid_body_constraint() const
    {
      using Solid::RigidBodyConstraint;
      const RigidBodyConstraint rigid = solid.boundary.rigid_body_constraint;
      return rigid == RigidBodyConstraint::on ||
             (rigid == RigidBodyConstraint::automatic &&
              solid.boundary.dirichlet.empty() && !time_integration.dynamic() &&
              !contact.enabled());
    }



    bool
    Parameters::free_body() const
    {
      return time_integration.dynamic() || rigid_body_constraint() ||
             contact.enabled();
    }



    void
    Parameters::check_scales() const
    {
      // Products of the inputs the assembly forms (rho g, rho / dt^2) must
      // stay far from the range of a double: their squares enter the norms.
      const double limit       = 1e100;
      const double max_density = solid.materials.max_density();
      const auto   text        = [](const double x) {
        if (!std::isfinite(x))
          return std::string("more than 1e308");
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.3g", x);
        return std::string(buffer);
      };
      double g = 0;
      for (const double c : solid.loading.gravity)
        g = std::max(g, std::abs(c));
      if (!(g <= limit) || !(max_density * g <= limit))
        throw InputError(
          "Loading/Gravity: Density x |Gravity| = " + text(max_density * g) +
          " N/m^3 exceeds 1e100, where loads and energies "
          "overflow a double; use other units.");
      // Rayleigh damping C = a M + b K0: a rho and b E are its scales, and
      // backward Euler divides them by the step.
      const double max_modulus = solid.materials.max_youngs_modulus();
      const auto  &ti          = time_integration;
      // The minimizing dynamic schemes divide by the step (and Newmark's
      // by beta dt^2).
      const bool   backward_euler = ti.incremental_dynamic();
      const double smallest_step =
        std::ldexp(ti.time_step,
                   -static_cast<int>(nonlinear.max_step_halvings));
      const double      per_step = backward_euler ? 1. / smallest_step : 1.;
      const std::string per_step_text =
        backward_euler ? " / (Time step / 2^" +
                           std::to_string(nonlinear.max_step_halvings) + ")" :
                         std::string();
      if (ti.mass_damping > 0 &&
          !(ti.mass_damping * max_density * per_step <= limit))
        throw InputError(
          "Time integration/Rayleigh mass coefficient: a x Density" +
          per_step_text + " = " +
          text(ti.mass_damping * max_density * per_step) +
          " exceeds 1e100, where the damping term overflows a double; use "
          "other units.");
      if (ti.stiffness_damping > 0 &&
          !(ti.stiffness_damping * max_modulus * per_step <= limit))
        throw InputError(
          "Time integration/Rayleigh stiffness coefficient: b x Young's "
          "modulus" +
          per_step_text + " = " +
          text(ti.stiffness_damping * max_modulus * per_step) +
          " exceeds 1e100, where the damping term overflows a double; use "
          "other units.");
      if (backward_euler)
        {
          const double inertia =
            max_density * ti.inertia_factor() / (smallest_step * smallest_step);
          if (!(inertia <= limit))
            throw InputError(
              "Time integration/Time step: Density / (Time step / 2^" +
              std::to_string(nonlinear.max_step_halvings) +
              ")^2 = " + text(inertia) +
              " exceeds 1e100, where the inertia term overflows a double; "
              "use a larger step or other units.");
        }
    }
  } // namespace Simulation
} // namespace InvertibleElasticity
