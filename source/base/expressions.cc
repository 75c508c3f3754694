#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstdlib>

namespace InvertibleElasticity
{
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



  namespace
  {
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
  } // namespace



  void
  check_vector_expression(const std::string &expression,
                          const unsigned int dim,
                          const std::string &entry)
  {
    if (dim == 2)
      check_expression<2>(expression, entry);
    else
      check_expression<3>(expression, entry);
  }



  std::string
  get_vector_expression(const ParameterHandler &prm,
                        const std::string      &name,
                        const unsigned int      dim,
                        const std::string      &entry,
                        const bool              check)
  {
    std::string expression = prm.get(name);
    if (dim == 2 && expression == "0; 0; 0")
      expression = "0; 0";
    if (check)
      check_vector_expression(expression, dim, entry);
    return expression;
  }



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



  std::vector<types::boundary_id>
  parse_id_list(const std::string &text, const std::string &entry)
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
} // namespace InvertibleElasticity
