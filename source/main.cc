// invertible-elasticity: the program's entry point. It only dispatches to
// the modes of the library; see README.md for the command line.
#include <invertible_elasticity/app/material_point_driver.h>
#include <invertible_elasticity/app/primary_contour.h>
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/errors.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <iostream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
  /// @p status, once what was written to std::cout has reached it (a full
  /// disk or /dev/full as standard output is an I/O failure, status 5).
  int
  checked_output(const int status)
  {
    std::cout.flush();
    if (!std::cout)
      throw InvertibleElasticity::OutputError(
        "cannot write the standard output.");
    return status;
  }

  const char *usage =
    "Usage:\n"
    "  [mpirun -np N] invertible-elasticity FILE.prm\n"
    "      run the simulation of FILE.prm (see parameter_files/); results in\n"
    "      the folder set by 'Output/Output folder'\n"
    "  [mpirun -np N] invertible-elasticity --restart FOLDER FILE.prm\n"
    "      continue the run of FILE.prm from the checkpoint in FOLDER\n"
    "      (Output/Checkpoint interval; e.g. results.partial of a killed run)\n"
    "  invertible-elasticity --material-point FILE.prm < F.txt\n"
    "      evaluate the material of FILE.prm at the deformation gradients\n"
    "      read from standard input (dim^2 numbers per line, row-major)\n"
    "      and write one JSON object per line\n"
    "  invertible-elasticity --primary-contour FILE.prm\n"
    "      the primary contour of the material of FILE.prm: CSV files and a\n"
    "      plot in the folder set by 'Primary contour/Output folder'\n"
    "  invertible-elasticity --mesh-info FILE.prm\n"
    "      build the mesh of FILE.prm and print its cells, boundary and\n"
    "      material ids\n"
    "  invertible-elasticity --print-parameters\n"
    "      print every parameter with its default and documentation\n"
    "  invertible-elasticity --help\n";
} // namespace

int
main(int argc, char **argv)
{
  using namespace InvertibleElasticity;
  // User errors are reported by InputError; deal.II's own checks must not
  // abort the program with a stack trace.
  dealii::deal_II_exceptions::disable_abort_on_exception();
  // One thread per MPI rank: the machines this runs on have few cores.
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // Every rank meets the same errors; only rank 0 reports them.
  const bool root =
    (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0);
  try
    {
      const std::string mode = (argc > 1 ? argv[1] : "");
      // The modes other than the simulation are serial: under mpirun only
      // rank 0 runs them (the others would print, and write the contour's
      // files, a second time).
      if (!root && (mode == "--help" || mode == "-h" ||
                    mode == "--print-parameters" || mode == "--mesh-info" ||
                    mode == "--primary-contour" || mode == "--material-point"))
        return 0;
      if (mode == "--help" || mode == "-h")
        {
          std::cout << usage;
          return 0;
        }
      if (mode == "--print-parameters" && argc == 2)
        {
          dealii::ParameterHandler prm;
          App::declare_program_parameters(prm);
          try
            {
              prm.print_parameters(
                std::cout,
                dealii::ParameterHandler::PRM |
                  dealii::ParameterHandler::KeepDeclarationOrder);
            }
          catch (const dealii::ExceptionBase &)
            {
              throw OutputError("cannot write the standard output.");
            }
          std::cout.flush();
          if (!std::cout)
            throw OutputError("cannot write the standard output.");
          return 0;
        }
      if (mode == "--material-point" && argc == 3)
        {
          struct stat status;
          if (fstat(STDIN_FILENO, &status) == 0 && S_ISDIR(status.st_mode))
            throw OutputError("cannot read the standard input: it is a "
                              "folder.");
          return App::run_material_point_driver(argv[2],
                                                std::cin,
                                                std::cout,
                                                std::cerr);
        }
      if (mode == "--mesh-info" && argc == 3)
        return checked_output(App::run_mesh_info(argv[2], std::cout));
      if (mode == "--primary-contour" && argc == 3)
        return checked_output(App::run_primary_contour(argv[2], std::cout));
      if (mode == "--restart" && argc == 4)
        return App::run_simulation(argv[3], argv[2]);
      if (argc == 2 && mode.rfind("-", 0) != 0)
        return App::run_simulation(argv[1]);
      if (root)
        {
          std::cerr << "invertible-elasticity: error: unknown command line '";
          for (int i = 1; i < argc; ++i)
            std::cerr << (i > 1 ? " " : "") << argv[i];
          std::cerr << "'; 'invertible-elasticity --help' shows the usage."
                    << std::endl;
        }
      return 2;
    }
  catch (const Error &e)
    {
      if (root)
        std::cerr << "invertible-elasticity: " << e.kind() << ": " << e.what()
                  << std::endl;
      return e.exit_status();
    }
  catch (const dealii::ExceptionBase &e)
    {
      if (root)
        std::cerr << "invertible-elasticity: internal error: "
                  << printable(single_line_message(e)) << std::endl;
      return 3;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "invertible-elasticity: internal error: "
                  << printable(e.what()) << std::endl;
      return 3;
    }
  catch (...)
    {
      if (root)
        std::cerr << "invertible-elasticity: internal error: an exception "
                     "that is not a std::exception."
                  << std::endl;
      return 3;
    }
}
