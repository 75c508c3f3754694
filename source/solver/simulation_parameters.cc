#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/solver/simulation_parameters.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Solver
  {
    namespace
    {
      std::vector<types::boundary_id>
      parse_ids(const std::string &text, const std::string &entry)
      {
        std::vector<types::boundary_id> ids;
        for (const auto &word : Utilities::split_string_list(text, ','))
          {
            char      *end = nullptr;
            const long id  = std::strtol(word.c_str(), &end, 10);
            if (word.empty() || *end != '\0' || id < 0 || id > 254)
              throw InputError(entry + ": '" + word +
                               "' is not an id in [0, 254].");
            if (std::find(ids.begin(),
                          ids.end(),
                          static_cast<types::boundary_id>(id)) != ids.end())
              throw InputError(entry + ": id " + word + " is listed twice.");
            ids.push_back(static_cast<types::boundary_id>(id));
          }
        return ids;
      }



      std::vector<double>
      parse_point(const std::string &text,
                  const unsigned int dim,
                  const std::string &entry)
      {
        std::vector<double> values = parse_numbers(text, entry);
        if (values.size() < dim || values.size() > 3)
          throw InputError(entry + ": needs " + std::to_string(dim) +
                           " numbers, got '" + text + "'.");
        // A third zero is the 3D default text; anything else there is a
        // coordinate a 2D problem does not have.
        for (unsigned int i = dim; i < values.size(); ++i)
          if (values[i] != 0.)
            throw InputError(entry + ": needs " + std::to_string(dim) +
                             " numbers in " + std::to_string(dim) + "D, got '" +
                             text + "'.");
        values.resize(dim);
        return values;
      }



      /// An entry "Boundary ids" or "Material ids": a list of ids, empty
      /// meaning that the subsection is unused.
      void
      declare_id_list(ParameterHandler  &prm,
                      const std::string &name,
                      const std::string &documentation)
      {
        prm.declare_entry(name,
                          "",
                          Patterns::List(Patterns::Integer(0, 254), 0, 255),
                          documentation);
      }



      /// Compile the expression once so that a typo is reported now, naming
      /// the entry, and not in the middle of a run.
      template <int dim>
      void
      check_expression(const std::string &expression, const std::string &entry)
      {
        FunctionParser<dim>  function(dim);
        CaptureStandardError quiet;
        try
          {
            function.initialize(expression_variables(dim),
                                split_vector_expression(expression, dim, entry),
                                expression_constants(),
                                true);
            Point<dim> p;
            // Every component: muParser compiles each one when first used.
            for (unsigned int c = 0; c < dim; ++c)
              (void)function.value(p, c);
          }
        catch (const InputError &)
          {
            throw;
          }
        catch (const ExceptionBase &e)
          {
            throw InputError(entry + ": cannot parse '" + expression +
                             "': " + single_line_message(e));
          }
      }



      void
      check_expression(const std::string &expression,
                       const unsigned int dim,
                       const std::string &entry)
      {
        if (dim == 2)
          check_expression<2>(expression, entry);
        else
          check_expression<3>(expression, entry);
      }



      /// The vector expression of entry @p name, checked (when @p check)
      /// and reported as @p entry. The declared default "0; 0; 0" names
      /// three components; in 2D it stands for "0; 0".
      std::string
      get_vector_expression(const ParameterHandler &prm,
                            const std::string      &name,
                            const unsigned int      dim,
                            const std::string      &entry,
                            const bool              check = true)
      {
        std::string expression = prm.get(name);
        if (dim == 2 && expression == "0; 0; 0")
          expression = "0; 0";
        if (check)
          check_expression(expression, dim, entry);
        return expression;
      }
    } // namespace



    std::map<std::string, double>
    expression_constants()
    {
      return {{"pi", numbers::PI}};
    }



    std::string
    expression_variables(const unsigned int dim)
    {
      return dim == 2 ? "x,y,t" : "x,y,z,t";
    }



    std::vector<std::string>
    split_vector_expression(const std::string &expression,
                            const unsigned int n_components,
                            const std::string &entry)
    {
      const std::vector<std::string> parts =
        Utilities::split_string_list(expression, ';');
      if (parts.size() != n_components)
        throw InputError(entry + ": needs " + std::to_string(n_components) +
                         " expressions separated by ';', got '" + expression +
                         "'.");
      for (const auto &part : parts)
        if (part.empty())
          throw InputError(entry + ": an empty expression in '" + expression +
                           "'.");
      return parts;
    }



    void
    FiniteElementParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Polynomial degree",
                        "1",
                        Patterns::Integer(1, 2),
                        "Degree of the Lagrange elements: FE_Q on "
                        "quadrilaterals/hexahedra, FE_SimplexP on "
                        "triangles/tetrahedra.");
      prm.declare_entry("Quadrature points",
                        "0",
                        Patterns::Integer(0, 6),
                        "Gauss points per direction (tensor-product "
                        "cells) or the QGaussSimplex order; 0 chooses "
                        "degree + 1.");
    }



    void
    FiniteElementParameters::parse_parameters(const ParameterHandler &prm)
    {
      degree            = prm.get_integer("Polynomial degree");
      quadrature_points = prm.get_integer("Quadrature points");
    }



    void
    NonlinearSolverParameters::declare_parameters(ParameterHandler &prm)
    {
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
    }



    void
    NonlinearSolverParameters::parse_parameters(const ParameterHandler &prm)
    {
      {
        method =
          parse_selection<NonlinearMethod>(prm.get("Method"),
                                           {{"newton", NonlinearMethod::newton},
                                            {"kinsol",
                                             NonlinearMethod::kinsol}},
                                           "Nonlinear solver/Method");
        kinsol_strategy =
          parse_selection<KinsolStrategy>(prm.get("KINSOL strategy"),
                                          {{"newton", KinsolStrategy::newton},
                                           {"linesearch",
                                            KinsolStrategy::linesearch}},
                                          "Nonlinear solver/KINSOL strategy");
      }
      max_iterations      = prm.get_integer("Maximum iterations");
      absolute_tolerance  = prm.get_double("Absolute tolerance");
      relative_tolerance  = prm.get_double("Relative tolerance");
      jacobian_interval   = prm.get_integer("Jacobian rebuild interval");
      minimum_step_length = prm.get_double("Minimum step length");
      max_step_halvings   = prm.get_integer("Maximum step halvings");
      if (!(minimum_step_length > 0))
        throw InputError("Nonlinear solver/Minimum step length: must be "
                         "positive.");
      if (!(absolute_tolerance > 0) && !(relative_tolerance > 0))
        throw InputError("Nonlinear solver/Absolute tolerance: it and "
                         "Relative tolerance cannot both be zero.");
    }



    void
    LinearSolverParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Type",
                        "cg",
                        Patterns::Selection("cg|gmres|direct"),
                        "cg: conjugate gradients with ML AMG (needs a "
                        "symmetric positive definite tangent: set "
                        "Tangent projection = blocks when elements "
                        "invert); gmres: GMRES with ML AMG; direct: "
                        "Amesos KLU (small problems).");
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
                        "tangent while CG needs at most max(5, 50 %) more "
                        "iterations than right after it was built (its "
                        "set-up costs several solves); false: rebuild it "
                        "for every tangent.");
      prm.declare_entry("AMG smoother sweeps",
                        "2",
                        Patterns::Integer(1, 10),
                        "Chebyshev smoother sweeps per level.");
    }



    void
    LinearSolverParameters::parse_parameters(const ParameterHandler &prm)
    {
      {
        type =
          parse_selection<LinearSolverType>(prm.get("Type"),
                                            {{"cg", LinearSolverType::cg},
                                             {"gmres", LinearSolverType::gmres},
                                             {"direct",
                                              LinearSolverType::direct}},
                                            "Linear solver/Type");
        near_null_space = parse_selection<NearNullSpace>(
          prm.get("Near null space"),
          {{"none", NearNullSpace::none},
           {"translations", NearNullSpace::translations},
           {"rigid body modes", NearNullSpace::rigid_body_modes}},
          "Linear solver/Near null space");
      }
      relative_tolerance    = prm.get_double("Relative tolerance");
      max_iterations        = prm.get_integer("Maximum iterations");
      aggregation_threshold = prm.get_double("AMG aggregation threshold");
      smoother_sweeps       = prm.get_integer("AMG smoother sweeps");
      reuse_preconditioner  = prm.get_bool("Reuse preconditioner");
    }



    void
    OutputParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry(
        "Output folder",
        "results",
        Patterns::FileName(Patterns::FileName::output),
        "Folder of the results (.pvd, .pvtu, .vtu, statistics.csv). The "
        "run writes into FOLDER.partial and renames it to FOLDER only when "
        "it succeeds, so a failed run leaves an earlier FOLDER intact.");
      prm.declare_entry("Base name",
                        "solution",
                        Patterns::Anything(),
                        "Name of the .pvd series and prefix of its files.");
      prm.declare_entry("Output interval",
                        "1",
                        Patterns::Integer(1),
                        "Write the fields every this many load steps (and "
                        "always the first and the last).");
      prm.declare_entry("Output time interval",
                        "0",
                        Patterns::Double(0),
                        "If positive: write the fields whenever the time "
                        "has advanced by this much (s) since the last "
                        "output (for IDA's variable steps), instead of "
                        "every Output interval steps.");
      prm.declare_entry("Checkpoint interval",
                        "0",
                        Patterns::Integer(0),
                        "Write the state (u, v, time, step, energy "
                        "bookkeeping) to FOLDER.partial/checkpoint every "
                        "this many steps (ida: reported times), atomically; "
                        "'invertible-elasticity --restart FOLDER.partial "
                        "FILE.prm' continues from it. 0: never.");
      prm.declare_entry("Probe points",
                        "",
                        Patterns::Anything(),
                        "Points in reference coordinates (m), dim numbers "
                        "each, separated by ';' (e.g. '1, 0.5, 0.5; 0, 0, "
                        "0'): their displacement and velocity go to "
                        "probes.csv every step, in double precision.");
      prm.declare_entry("Write fields",
                        "true",
                        Patterns::Bool(),
                        "Whether to write VTU/PVTU/PVD files (statistics."
                        "csv is always written).");
      prm.declare_entry("Reference displacement",
                        "",
                        Patterns::Anything(),
                        "Optional exact solution (dim expressions of x, "
                        "y, (z), t): the largest nodal error of the final "
                        "state is printed (patch and closed-form tests).");
      prm.declare_entry("Require no inverted elements",
                        "false",
                        Patterns::Bool(),
                        "true: a run that ends with a cell inverted (J <= 0) "
                        "at a quadrature point or at a vertex exits with "
                        "status 6 instead of 0 and is not published: its "
                        "results stay in FOLDER.partial and an earlier "
                        "FOLDER is left as it was (for scripts that test "
                        "recovery). false: such a run prints a warning, "
                        "exits with 0 and publishes FOLDER.");
      prm.declare_entry("Timer summary",
                        "true",
                        Patterns::Bool(),
                        "Print the wall-time summary at the end.");
    }



    void
    OutputParameters::parse_parameters(const ParameterHandler &prm,
                                       const unsigned int      dim)
    {
      folder = prm.get("Output folder");
      // "results/" and "results" name the same folder.
      while (folder.size() > 1 && folder.back() == '/')
        folder.pop_back();
      base_name           = prm.get("Base name");
      interval            = prm.get_integer("Output interval");
      time_interval       = prm.get_double("Output time interval");
      checkpoint_interval = prm.get_integer("Checkpoint interval");
      probe_points.clear();
      for (const auto &point :
           Utilities::split_string_list(prm.get("Probe points"), ';'))
        {
          const auto values = parse_numbers(point, "Output/Probe points");
          for (const double x : values)
            if (!std::isfinite(x))
              throw InputError("Output/Probe points: '" + point +
                               "' is not a finite point.");
          if (values.size() != dim)
            throw InputError("Output/Probe points: each point needs " +
                             std::to_string(dim) + " numbers, got '" + point +
                             "'.");
          probe_points.push_back(values);
        }
      write_vtu              = prm.get_bool("Write fields");
      reference_displacement = prm.get("Reference displacement");
      timer_summary          = prm.get_bool("Timer summary");
      require_no_inverted    = prm.get_bool("Require no inverted elements");
      // "./results/../results/" is "results": the folder, FOLDER.partial
      // and FOLDER.lock must be siblings whatever the spelling.
      {
        std::string normal =
          std::filesystem::path(folder).lexically_normal().string();
        while (normal.size() > 1 && normal.back() == '/')
          normal.pop_back();
        folder = normal;
      }
      const std::string last_component =
        folder.substr(folder.find_last_of('/') + 1);
      if (folder.empty() || last_component.empty() || last_component == "." ||
          last_component == "..")
        throw InputError("Output/Output folder: must name a folder of its "
                         "own, got '" +
                         folder + "'.");
      if (base_name.empty() || base_name.find('/') != std::string::npos ||
          base_name[0] == '.')
        throw InputError("Output/Base name: must be a plain file name, not "
                         "starting with '.', got '" +
                         base_name + "'.");
      // File names are at most 255 bytes: the field files add
      // "_0000.0000.vtu", the folder ".replaced-<pid>-<k>".
      if (base_name.size() > 200)
        throw InputError(
          "Output/Base name: " + std::to_string(base_name.size()) +
          " characters, more than 200 (file names are at most "
          "255 bytes).");
      for (const auto &component : std::filesystem::path(folder))
        if (component.string().size() > 200)
          throw InputError("Output/Output folder: a component of " +
                           std::to_string(component.string().size()) +
                           " characters, more than 200 (file names are at "
                           "most 255 bytes).");
      if (folder.size() > 3500)
        throw InputError(
          "Output/Output folder: " + std::to_string(folder.size()) +
          " characters, more than 3500 (paths are at most "
          "4096 bytes with the file names).");
      if (!reference_displacement.empty())
        check_expression(reference_displacement,
                         dim,
                         "Output/Reference displacement");
    }



    void
    SimulationParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      FiniteElementParameters::declare_parameters(prm);
      prm.leave_subsection();

      for (unsigned int k = 1; k <= max_extra_materials; ++k)
        {
          prm.enter_subsection("Material " + std::to_string(k));
          declare_id_list(prm,
                          "Material ids",
                          "Cells with these material ids use this "
                          "material; empty: the subsection is unused. "
                          "Cells with an id listed nowhere use subsection "
                          "Material.");
          Material::MaterialParameters::declare_parameters(prm);
          prm.leave_subsection();
        }

      prm.enter_subsection("Boundary conditions");
      {
        prm.declare_entry(
          "Rigid body constraint",
          "auto",
          Patterns::Selection("auto|on|off"),
          "on: hold the mean translation and the mean linearized rotation of "
          "the displacement at their initial values (a penalty that vanishes "
          "at the solution), so that a body with no Dirichlet boundary has a "
          "unique equilibrium; auto: on exactly when no Dirichlet boundary "
          "is given.");
        for (unsigned int k = 1; k <= max_dirichlet_boundaries; ++k)
          {
            prm.enter_subsection("Dirichlet " + std::to_string(k));
            declare_id_list(prm,
                            "Boundary ids",
                            "Boundary ids on which the displacement is "
                            "prescribed; empty (and no Vertices): the "
                            "subsection is unused.");
            prm.declare_entry(
              "Vertices",
              "",
              Patterns::Anything(),
              "Points at mesh vertices (dim coordinates in m each, points "
              "separated by ';', e.g. '0, 0, 1; 1, 0, 0') whose displacement "
              "is prescribed as well: a pulled vertex or a point support. "
              "Each point must be a vertex of the mesh (within 1e-6 of the "
              "body's size); a vertex condition replaces a boundary "
              "condition of the same component at that vertex.");
            prm.declare_entry("Components",
                              "x, y, z",
                              Patterns::MultipleSelection("x|y|z"),
                              "The prescribed components (z only in 3D).");
            prm.declare_entry("Displacement",
                              "0; 0; 0",
                              Patterns::Anything(),
                              "The displacement in m: dim muParser "
                              "expressions of the reference coordinates x, "
                              "y, (z) in m and the time t, separated by ';'. "
                              "A rotating boundary: e.g. "
                              "'0; y*(cos(t)-1)-z*sin(t); y*sin(t)+z*(cos(t)-"
                              "1)'.");
            prm.leave_subsection();
          }
        for (unsigned int k = 1; k <= max_traction_boundaries; ++k)
          {
            prm.enter_subsection("Traction " + std::to_string(k));
            declare_id_list(prm,
                            "Boundary ids",
                            "Boundary ids that carry this traction; empty: "
                            "the subsection is unused.");
            prm.declare_entry("Traction",
                              "0; 0; 0",
                              Patterns::Anything(),
                              "Nominal traction (force per reference area, "
                              "Pa, a dead load): dim expressions of x, y, "
                              "(z), t separated by ';'.");
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();

      prm.enter_subsection("Loading");
      {
        prm.declare_entry("End time",
                          "1",
                          Patterns::Double(0),
                          "Older name of Time integration/End time, read "
                          "where that is not set.");
        prm.declare_entry("Time step",
                          "1",
                          Patterns::Double(0),
                          "Older name of Time integration/Time step, read "
                          "where that is not set.");
        prm.declare_entry("Gravity",
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 2, 3),
                          "The acceleration of gravity g in m/s^2 (dim "
                          "numbers, e.g. 0, 0, -9.81): the body force "
                          "density g of every material, added to Body "
                          "force, in every scheme; with Mass matrix = "
                          "lumped its load is the nodal M g (a free body "
                          "falls rigidly for every element).");
        prm.declare_entry("Body force",
                          "0; 0; 0",
                          Patterns::Anything(),
                          "Body force per reference volume in N/m^3 (a dead "
                          "load, not proportional to the density: always "
                          "the consistent load): dim expressions of x, y, "
                          "(z), t.");
      }
      prm.leave_subsection();

      prm.enter_subsection("Initial state");
      {
        prm.declare_entry("Type",
                          "rest",
                          Patterns::Selection(
                            "rest|displacement|collapsed|scattered"),
                          "rest: zero displacement; displacement: the "
                          "expression of entry Displacement; collapsed: every "
                          "node moved to Collapse point; scattered: every "
                          "node moved to a random point of the scatter box "
                          "(the same in serial and parallel for a seed). "
                          "Dirichlet boundaries take their prescribed values "
                          "in every case.");
        prm.declare_entry("Displacement",
                          "0; 0; 0",
                          Patterns::Anything(),
                          "Initial displacement in m: dim expressions of x, "
                          "y, (z) (t = 0).");
        prm.declare_entry("Velocity",
                          "",
                          Patterns::Anything(),
                          "Initial velocity in m/s (dynamic schemes): dim "
                          "expressions of x, y, (z) separated by ';'; empty: "
                          "at rest. Dirichlet boundaries take the rate of "
                          "their prescribed values.");
        prm.declare_entry("Collapse point",
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 2, 3),
                          "The point (m) every node is moved to by Type = "
                          "collapsed.");
        prm.declare_entry("Scatter lower corner",
                          "",
                          Patterns::List(Patterns::Double(), 0, 3),
                          "Lower corner (m) of the scatter box; empty: the "
                          "mesh's bounding box.");
        prm.declare_entry("Scatter upper corner",
                          "",
                          Patterns::List(Patterns::Double(), 0, 3),
                          "Upper corner (m) of the scatter box; empty: the "
                          "mesh's bounding box.");
        prm.declare_entry("Random seed",
                          "1",
                          Patterns::Integer(0),
                          "Seed of the scattered positions.");
      }
      prm.leave_subsection();

      TimeIntegration::TimeIntegrationParameters::declare_parameters(prm);

      prm.enter_subsection("Nonlinear solver");
      NonlinearSolverParameters::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Linear solver");
      LinearSolverParameters::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Output");
      OutputParameters::declare_parameters(prm);
      prm.leave_subsection();
    }



    namespace
    {
      /// The entries of @p prm that define the problem (see
      /// SimulationParameters::physics), read from its printed form.
      std::vector<std::string>
      physics_entries(const ParameterHandler &prm)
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
                const std::string name = trim(line.substr(4, equal - 4));
                path += name;
                const std::string top = sections.empty() ? name : sections[0];
                // Every entry defines the problem unless its part lists it
                // as free to change on a restart: a section added later
                // counts until it says otherwise.
                const bool direct = sections.size() == 1;
                bool       used   = true;
                if (top == "Nonlinear solver" || top == "Linear solver" ||
                    top == "Primary contour")
                  used = false;
                if (top == "Loading" && direct && name == "End time")
                  used = false;
                // Output entries other than these may change: the probe
                // rows and field files of both parts share one series.
                if (top == "Output")
                  used =
                    direct && (name == "Probe points" || name == "Base name");
                // Time integration: the solver settings of IDA, the step
                // limit and the end time may change.
                if (top == "Time integration")
                  used = direct && name != "End time" &&
                         name != "Maximum number of steps";
                if (used)
                  entries.push_back(path + " = " +
                                    trim(line.substr(equal + 1)));
              }
          }
        return entries;
      }
    } // namespace



    void
    SimulationParameters::parse_parameters(ParameterHandler &prm)
    {
      physics                = physics_entries(prm);
      dimension              = prm.get_integer("Dimension");
      const unsigned int dim = dimension;

      prm.enter_subsection("Geometry");
      mesh.parse_parameters(prm, dim);
      prm.leave_subsection();

      prm.enter_subsection("Finite element");
      finite_element.parse_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Material");
      default_material.parse_parameters(prm, "Material");
      prm.leave_subsection();
      extra_materials.clear();
      extra_material_sections.clear();
      material_of_id.clear();
      for (unsigned int k = 1; k <= max_extra_materials; ++k)
        {
          const std::string section = "Material " + std::to_string(k);
          prm.enter_subsection(section);
          const auto ids =
            parse_ids(prm.get("Material ids"), section + "/Material ids");
          if (!ids.empty())
            {
              Material::MaterialParameters material;
              material.parse_parameters(prm, section);
              for (const auto id : ids)
                if (!material_of_id.emplace(id, extra_materials.size()).second)
                  throw InputError(section + "/Material ids: material id " +
                                   std::to_string(id) +
                                   " is listed in two subsections.");
              extra_materials.push_back(material);
              extra_material_sections.push_back(section);
            }
          else
            {
              // An unused subsection's values are checked too.
              Material::MaterialParameters unused;
              unused.parse_parameters(prm, section);
            }
          prm.leave_subsection();
        }

      prm.enter_subsection("Boundary conditions");
      boundary                        = BoundaryParameters();
      const std::string rigid_setting = prm.get("Rigid body constraint");
      for (unsigned int k = 1; k <= max_dirichlet_boundaries; ++k)
        {
          const std::string section = "Dirichlet " + std::to_string(k);
          prm.enter_subsection(section);
          const std::string prefix = "Boundary conditions/" + section + "/";
          DirichletBoundary d;
          d.section = section;
          d.boundary_ids =
            parse_ids(prm.get("Boundary ids"), prefix + "Boundary ids");
          for (const auto &point :
               Utilities::split_string_list(prm.get("Vertices"), ';'))
            {
              const auto values = parse_point(point, dim, prefix + "Vertices");
              for (const double x : values)
                if (!std::isfinite(x))
                  throw InputError(prefix + "Vertices: '" + point +
                                   "' is not a finite point.");
              if (std::find(d.vertices.begin(), d.vertices.end(), values) !=
                  d.vertices.end())
                throw InputError(prefix + "Vertices: '" + point +
                                 "' is listed twice.");
              d.vertices.push_back(values);
            }
          if (!d.boundary_ids.empty() || !d.vertices.empty())
            {
              d.components.assign(dim, false);
              std::string components = prm.get("Components");
              // The default names z, which a 2D problem does not have.
              if (dim == 2 && components == "x, y, z")
                components = "x, y";
              for (const auto &c :
                   Utilities::split_string_list(components, ','))
                {
                  if (c != "x" && c != "y" && c != "z")
                    throw InputError(prefix + "Components: '" + c +
                                     "' is not one of x, y, z.");
                  const unsigned int i = c[0] - 'x';
                  if (i >= dim)
                    throw InputError(prefix + "Components: '" + c +
                                     "' is not a component in 2D.");
                  if (d.components[i])
                    throw InputError(prefix + "Components: '" + c +
                                     "' is listed twice.");
                  d.components[i] = true;
                }
              // One boundary id in two Dirichlet subsections would let the
              // first one win silently where their components overlap.
              for (const auto &other : boundary.dirichlet)
                for (const auto id : d.boundary_ids)
                  if (std::find(other.boundary_ids.begin(),
                                other.boundary_ids.end(),
                                id) != other.boundary_ids.end())
                    for (unsigned int i = 0; i < dim; ++i)
                      if (d.components[i] && other.components[i])
                        throw InputError(
                          prefix + "Boundary ids: id " + std::to_string(id) +
                          " with component " + std::string(1, "xyz"[i]) +
                          " is already prescribed by Boundary conditions/" +
                          other.section +
                          "; prescribe each component of a "
                          "boundary in one subsection.");
              if (std::find(d.components.begin(), d.components.end(), true) ==
                  d.components.end())
                throw InputError(prefix + "Components: none given.");
              d.displacement = get_vector_expression(prm,
                                                     "Displacement",
                                                     dim,
                                                     prefix + "Displacement");
              boundary.dirichlet.push_back(d);
            }
          else
            // An unused subsection's expression is checked too: a typo
            // would otherwise surface only when the subsection is used.
            get_vector_expression(prm,
                                  "Displacement",
                                  dim,
                                  prefix + "Displacement");
          prm.leave_subsection();
        }
      for (unsigned int k = 1; k <= max_traction_boundaries; ++k)
        {
          const std::string section = "Traction " + std::to_string(k);
          prm.enter_subsection(section);
          const std::string prefix = "Boundary conditions/" + section + "/";
          TractionBoundary  t;
          t.section = section;
          t.boundary_ids =
            parse_ids(prm.get("Boundary ids"), prefix + "Boundary ids");
          if (!t.boundary_ids.empty())
            {
              t.traction = get_vector_expression(prm,
                                                 "Traction",
                                                 dim,
                                                 prefix + "Traction");
              boundary.traction.push_back(t);
            }
          else
            get_vector_expression(prm, "Traction", dim, prefix + "Traction");
          prm.leave_subsection();
        }
      prm.leave_subsection();

      time_integration.parse_parameters(prm);
      const bool dynamic = time_integration.dynamic();

      prm.enter_subsection("Loading");
      {
        std::string gravity = prm.get("Gravity");
        if (dim == 2 && gravity == "0, 0, 0")
          gravity = "0, 0";
        loading.gravity = parse_numbers(gravity, "Loading/Gravity");
        if (loading.gravity.size() != dim)
          throw InputError("Loading/Gravity: needs " + std::to_string(dim) +
                           " numbers, got '" + gravity + "'.");
        for (const double g : loading.gravity)
          if (!std::isfinite(g))
            throw InputError("Loading/Gravity: not a finite number in '" +
                             gravity + "'.");
      }
      loading.body_force =
        get_vector_expression(prm, "Body force", dim, "Loading/Body force");
      prm.leave_subsection();

      prm.enter_subsection("Initial state");
      {
        initial_state.type = parse_selection<InitialStateType>(
          prm.get("Type"),
          {{"rest", InitialStateType::rest},
           {"displacement", InitialStateType::displacement},
           {"collapsed", InitialStateType::collapsed},
           {"scattered", InitialStateType::scattered}},
          "Initial state/Type");
      }
      initial_state.displacement =
        get_vector_expression(prm,
                              "Displacement",
                              dim,
                              "Initial state/Displacement",
                              initial_state.type ==
                                InitialStateType::displacement);
      initial_state.velocity = prm.get("Velocity");
      if (!initial_state.velocity.empty())
        {
          check_expression(initial_state.velocity,
                           dim,
                           "Initial state/Velocity");
          if (!dynamic)
            throw InputError("Initial state/Velocity: needs a dynamic "
                             "Time integration/Scheme (backward euler or "
                             "ida); static has no velocity.");
        }
      initial_state.collapse_point =
        parse_point(prm.get("Collapse point"),
                    dim,
                    "Initial state/Collapse point");
      const std::string lower = prm.get("Scatter lower corner");
      const std::string upper = prm.get("Scatter upper corner");
      if (lower.empty() != upper.empty())
        throw InputError("Initial state/Scatter upper corner: give both "
                         "corners or neither.");
      initial_state.scatter_lower.clear();
      initial_state.scatter_upper.clear();
      if (!lower.empty())
        {
          initial_state.scatter_lower =
            parse_point(lower, dim, "Initial state/Scatter lower corner");
          initial_state.scatter_upper =
            parse_point(upper, dim, "Initial state/Scatter upper corner");
          for (unsigned int i = 0; i < dim; ++i)
            if (!(initial_state.scatter_upper[i] >
                  initial_state.scatter_lower[i]))
              throw InputError("Initial state/Scatter upper corner: must "
                               "exceed the lower corner in every coordinate.");
        }
      initial_state.seed = prm.get_integer("Random seed");
      prm.leave_subsection();

      prm.enter_subsection("Nonlinear solver");
      nonlinear.parse_parameters(prm);
      prm.leave_subsection();

      auto uses_ife = [](const Material::MaterialParameters &m) {
        return m.extension == Material::Extension::ife;
      };
      bool any_ife = uses_ife(default_material);
      for (const auto &m : extra_materials)
        any_ife = any_ife || uses_ife(m);
      if (any_ife && nonlinear.method == NonlinearMethod::newton &&
          time_integration.scheme != TimeIntegration::Scheme::ida)
        throw InputError("Nonlinear solver/Method: newton minimizes the "
                         "energy, and Extension = ife has none; use kinsol.");

      prm.enter_subsection("Linear solver");
      linear.parse_parameters(prm);
      prm.leave_subsection();

      const std::string &rigid = rigid_setting;
      if (rigid != "auto" && rigid != "on" && rigid != "off")
        throw InputError("Boundary conditions/Rigid body constraint: unknown "
                         "value '" +
                         rigid + "'.");
      if (rigid == "on" && dynamic)
        throw InputError("Boundary conditions/Rigid body constraint: on is "
                         "for static problems; with inertia (a dynamic "
                         "Scheme) a free body needs no constraint; use auto.");
      if (rigid == "on" && !boundary.dirichlet.empty())
        throw InputError("Boundary conditions/Rigid body constraint: on holds "
                         "the rigid motions of a free body and cannot be "
                         "combined with a Dirichlet boundary; use auto.");
      if (rigid == "off" && boundary.dirichlet.empty() && !dynamic)
        throw InputError("Boundary conditions/Rigid body constraint: off "
                         "without any Dirichlet boundary leaves the rigid "
                         "motions free (a singular tangent); use auto.");
      boundary.rigid_body_constraint =
        (rigid == "on" ||
         (rigid == "auto" && boundary.dirichlet.empty() && !dynamic));
      if (any_ife && linear.type == LinearSolverType::cg)
        throw InputError("Linear solver/Type: cg is refused with Extension = "
                         "ife: its tangent (the base energy's Hessian at the "
                         "clamped point) is not the Jacobian of the IFE "
                         "residual and is indefinite in inverted states; use "
                         "gmres or direct.");

      check_scales();

      prm.enter_subsection("Output");
      output.parse_parameters(prm, dim);
      prm.leave_subsection();
    }



    void
    SimulationParameters::check_scales() const
    {
      // Products of the inputs the assembly forms (rho g, rho / dt^2) must
      // stay far from the range of a double: their squares enter the norms.
      const double limit       = 1e100;
      double       max_density = default_material.density;
      for (const auto &m : extra_materials)
        max_density = std::max(max_density, m.density);
      const auto text = [](const double x) {
        if (!std::isfinite(x))
          return std::string("more than 1e308");
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.3g", x);
        return std::string(buffer);
      };
      double g = 0;
      for (const double c : loading.gravity)
        g = std::max(g, std::abs(c));
      if (!(g <= limit) || !(max_density * g <= limit))
        throw InputError(
          "Loading/Gravity: Density x |Gravity| = " + text(max_density * g) +
          " N/m^3 exceeds 1e100, where loads and energies "
          "overflow a double; use other units.");
      // Rayleigh damping C = a M + b K0: a rho and b E are its scales, and
      // backward Euler divides them by the step.
      double max_modulus = default_material.moduli.youngs_modulus;
      for (const auto &m : extra_materials)
        max_modulus = std::max(max_modulus, m.moduli.youngs_modulus);
      const auto &ti = time_integration;
      const bool  backward_euler =
        (ti.scheme == TimeIntegration::Scheme::backward_euler);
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
          const double inertia = max_density / (smallest_step * smallest_step);
          if (!(inertia <= limit))
            throw InputError(
              "Time integration/Time step: Density / (Time step / 2^" +
              std::to_string(nonlinear.max_step_halvings) +
              ")^2 = " + text(inertia) +
              " exceeds 1e100, where the inertia term overflows a double; "
              "use a larger step or other units.");
        }
    }
  } // namespace Solver
} // namespace InvertibleElasticity
