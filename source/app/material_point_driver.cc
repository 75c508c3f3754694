#include <invertible_elasticity/app/material_point_driver.h>
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <vector>

namespace InvertibleElasticity
{
  namespace App
  {
    namespace
    {
      /// A JSON number, round-trip exact; JSON has no NaN or Inf: null.
      void
      write_number(std::ostream &out, const double x)
      {
        if (!std::isfinite(x))
          {
            out << "null";
            return;
          }
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.17g", x);
        out << buffer;
      }

      void
      write_array(std::ostream &out, const std::vector<double> &values)
      {
        out << '[';
        for (std::size_t i = 0; i < values.size(); ++i)
          {
            if (i > 0)
              out << ", ";
            write_number(out, values[i]);
          }
        out << ']';
      }

      /// Parse the numbers of one line; false (with a reason) if malformed.
      bool
      parse_numbers(const std::string   &line,
                    const unsigned int   expected,
                    std::vector<double> &numbers,
                    std::string         &reason)
      {
        numbers.clear();
        std::istringstream words(line);
        std::string        word;
        while (words >> word)
          {
            char *end      = nullptr;
            errno          = 0;
            const double x = std::strtod(word.c_str(), &end);
            if (end == word.c_str() || *end != '\0')
              {
                reason = "'" + word + "' is not a number";
                return false;
              }
            if (errno == ERANGE || !std::isfinite(x))
              {
                reason = "'" + word + "' is not a finite double";
                return false;
              }
            numbers.push_back(x);
          }
        if (numbers.size() != expected)
          {
            reason = "expected " + std::to_string(expected) +
                     " numbers (F row by row), found " +
                     std::to_string(numbers.size());
            return false;
          }
        return true;
      }

      template <int dim>
      int
      run(const ParameterHandler &prm_material,
          std::istream           &in,
          std::ostream           &out,
          std::ostream           &err)
      {
        Material::MaterialParameters parameters;
        parameters.parse_parameters(prm_material);
        const auto material =
          Material::HyperelasticMaterial<dim>::create(parameters, prm_material);

        Material::MaterialPointResponse<dim> response;
        std::vector<double>                  numbers;
        std::string                          line, reason;
        unsigned int                         line_number = 0, n_failed = 0;
        while (std::getline(in, line))
          {
            ++line_number;
            const auto first = line.find_first_not_of(" \t\r");
            if (first == std::string::npos || line[first] == '#')
              continue;
            if (!parse_numbers(line, dim * dim, numbers, reason))
              {
                err << "invertible-elasticity: input line " << line_number
                    << ": " << reason << "." << std::endl;
                ++n_failed;
                continue;
              }
            Tensor<2, dim> F;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                F[i][j] = numbers[i * dim + j];

            if (!material.evaluate(F, response))
              {
                err << "invertible-elasticity: input line " << line_number
                    << ": the model '" << parameters.model
                    << "' is not defined at this F (J = " << response.J
                    << "; it needs "
                    << material.get_energy().domain_description() << ")."
                    << std::endl;
                ++n_failed;
                continue;
              }

            // The singular values are part of the answer even where the
            // material did not need an SVD.
            if (!response.has_svd)
              response.svd = Kinematics::compute_signed_svd(F);
            std::vector<double> P, dPdF, sigma;
            for (unsigned int i = 0; i < dim; ++i)
              {
                sigma.push_back(response.svd.sigma[i]);
                for (unsigned int j = 0; j < dim; ++j)
                  {
                    P.push_back(response.P[i][j]);
                    for (unsigned int k = 0; k < dim; ++k)
                      for (unsigned int l = 0; l < dim; ++l)
                        dPdF.push_back(response.dPdF[i][j][k][l]);
                  }
              }
            out << "{\"psi\": ";
            if (response.has_energy)
              write_number(out, response.psi);
            else
              out << "null";
            out << ", \"P\": ";
            write_array(out, P);
            out << ", \"dPdF\": ";
            write_array(out, dPdF);
            out << ", \"sigma\": ";
            write_array(out, sigma);
            out << ", \"J\": ";
            write_number(out, response.J);
            out << "}\n";
          }
        out.flush();
        if (n_failed > 0)
          err << "invertible-elasticity: " << n_failed
              << " input line(s) could not be answered." << std::endl;
        return n_failed == 0 ? 0 : 1;
      }
    } // namespace



    int
    run_material_point_driver(const std::string &parameter_file,
                              std::istream      &in,
                              std::ostream      &out,
                              std::ostream      &err)
    {
      ParameterHandler prm;
      read_parameter_file(prm, parameter_file);
      const int dim = prm.get_integer("Dimension");
      prm.enter_subsection("Material");
      const int status =
        (dim == 2 ? run<2>(prm, in, out, err) : run<3>(prm, in, out, err));
      prm.leave_subsection();
      return status;
    }
  } // namespace App
} // namespace InvertibleElasticity
