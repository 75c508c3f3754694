#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>
#include <invertible_elasticity/output/output_parameters.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <filesystem>

namespace InvertibleElasticity
{
  namespace Output
  {
    void
    OutputParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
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
      prm.declare_entry("Stability check",
                        "false",
                        Patterns::Bool(),
                        "true: the final report adds the smallest and "
                        "largest eigenvalue of the exact (unprojected) "
                        "stiffness of the potential energy at the final "
                        "state on the free DoFs (the rigid motions of a "
                        "free body removed), its residual, and whether the "
                        "state is a strict local minimum of the discrete "
                        "energy, a saddle or degenerate (tells a folded "
                        "equilibrium, a limit of the method, from a solver "
                        "failure). Dense: one rank and at most 4000 free "
                        "DoFs.");
      prm.declare_entry("Timer summary",
                        "true",
                        Patterns::Bool(),
                        "Print the wall-time summary at the end.");
      prm.leave_subsection();
    }



    void
    OutputParameters::parse_parameters(ParameterHandler  &prm,
                                       const unsigned int dim)
    {
      prm.enter_subsection("Output");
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
      stability_check        = prm.get_bool("Stability check");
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
        check_vector_expression(reference_displacement,
                                dim,
                                "Output/Reference displacement");
      prm.leave_subsection();
    }



    std::vector<std::string>
    OutputParameters::free_on_restart()
    {
      return {"Output/Output folder",
              "Output/Output interval",
              "Output/Output time interval",
              "Output/Checkpoint interval",
              "Output/Write fields",
              "Output/Reference displacement",
              "Output/Require no inverted elements",
              "Output/Timer summary"};
    }
  } // namespace Output
} // namespace InvertibleElasticity
