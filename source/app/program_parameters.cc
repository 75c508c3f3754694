#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/input_error.h>
#include <invertible_elasticity/material/material_parameters.h>

#include <fstream>
#include <sstream>

namespace InvertibleElasticity
{
  namespace App
  {
    void
    declare_program_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Dimension",
                        "3",
                        Patterns::Integer(2, 3),
                        "Spatial dimension of the problem: 2 or 3.");
      prm.enter_subsection("Material");
      Material::MaterialParameters::declare_parameters(prm);
      prm.leave_subsection();
    }



    void
    parse_parameter_file(ParameterHandler &prm, const std::string &filename)
    {
      std::ifstream file(filename);
      if (!file)
        throw InputError("cannot open the parameter file '" + filename + "'.");
      try
        {
          prm.parse_input(file, filename);
        }
      catch (const ExceptionBase &e)
        {
          // deal.II's message spans several lines; keep its content on one.
          std::ostringstream text;
          e.print_info(text);
          std::string        message, word;
          std::istringstream words(text.str());
          while (words >> word)
            message += (message.empty() ? "" : " ") + word;
          throw InputError(message);
        }
    }
  } // namespace App
} // namespace InvertibleElasticity
