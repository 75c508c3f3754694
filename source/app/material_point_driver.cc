#include <invertible_elasticity/app/material_point_driver.h>
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/base/errors.h>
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
            // strtod also reads C's hexadecimal floats ("0x1p3").
            if (end == word.c_str() || *end != '\0' ||
                word.find_first_of("xX") != std::string::npos)
              {
                reason = "'" + word + "' is not a " +
                         (word.find_first_of("xX") != std::string::npos ?
                            "decimal number" :
                            "number");
                return false;
              }
            if (!std::isfinite(x) || (errno == ERANGE && std::abs(x) >= 1.))
              {
                reason = "'" + word + "' is not a finite double";
                return false;
              }
            if (errno == ERANGE || std::fpclassify(x) == FP_SUBNORMAL)
              {
                reason = "'" + word +
                         "' is subnormal or underflows (below 2.2e-308); "
                         "write 0 or a normal number";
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
            // Deformation gradients are ASCII numbers: a control byte or a
            // byte above 127 means binary input, which is refused as a
            // whole rather than answered with an error per "line".
            for (const char c : line)
              {
                const auto byte = static_cast<unsigned char>(c);
                if ((byte < 0x20 && c != '\t' && c != '\r') || byte >= 0x7f)
                  throw InputError("input line " + std::to_string(line_number) +
                                   ": holds the byte " + std::to_string(byte) +
                                   ", not ASCII text (binary input?).");
              }
            if (line.size() > 10000)
              throw InputError("input line " + std::to_string(line_number) +
                               ": " + std::to_string(line.size()) +
                               " characters, too long for dim^2 numbers.");
            if (!parse_numbers(line, dim * dim, numbers, reason))
              {
                err << "invertible-elasticity: error: input line "
                    << line_number << ": " << reason << "." << std::endl;
                ++n_failed;
                continue;
              }
            Tensor<2, dim> F;
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = 0; j < dim; ++j)
                F[i][j] = numbers[i * dim + j];

            if (!material.evaluate(F, response))
              {
                err << "invertible-elasticity: error: input line "
                    << line_number << ": the model '" << parameters.model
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
            // A response that overflows (F of 1e200) has no answer in
            // doubles; null is reserved for "no energy" (IFE).
            bool finite = std::isfinite(response.J) &&
                          (!response.has_energy || std::isfinite(response.psi));
            for (const double x : P)
              finite = finite && std::isfinite(x);
            for (const double x : dPdF)
              finite = finite && std::isfinite(x);
            if (!finite)
              {
                err << "invertible-elasticity: error: input line "
                    << line_number
                    << ": the energy, stress or its derivative overflows a "
                       "double at this F (its entries are too large)."
                    << std::endl;
                ++n_failed;
                continue;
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
        if (in.bad())
          throw OutputError("cannot read the standard input (is it a "
                            "folder?).");
        if (!out)
          throw OutputError("cannot write the standard output.");
        if (n_failed > 1)
          err << "invertible-elasticity: error: " << n_failed
              << " input lines could not be answered." << std::endl;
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
