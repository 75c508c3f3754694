// The shapes' common part: their sizes, the registry the shape classes of
// source/contact/shapes/ enter at load time, and the drawing of surfaces
// of revolution.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/registry.h>
#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>

namespace InvertibleElasticity
{
  namespace Contact
  {
    ShapeSizes::ShapeSizes(const std::string &subsection)
      : subsection_(subsection)
    {}



    void
    ShapeSizes::set(const std::string &name, const std::vector<double> &v)
    {
      values[name] = v;
    }



    void
    ShapeSizes::set(const std::string &name, const double value)
    {
      values[name] = {value};
    }



    const std::vector<double> &
    ShapeSizes::list(const std::string &name) const
    {
      const auto it = values.find(name);
      if (it == values.end())
        throw InternalError(subsection_ + ": the size '" + name +
                            "' was not handed to the shape.");
      return it->second;
    }



    double
    ShapeSizes::number(const std::string &name) const
    {
      const std::vector<double> &v = list(name);
      if (v.size() != 1)
        throw InputError(path(name) + ": needs one value.");
      return v[0];
    }



    double
    ShapeSizes::positive(const std::string &name,
                         const std::string &shape) const
    {
      const double x = number(name);
      if (!(x > 0.) || !std::isfinite(x))
        {
          std::string lower = name;
          std::transform(lower.begin(), lower.end(), lower.begin(), [](char c) {
            return static_cast<char>(std::tolower(c));
          });
          throw InputError(path(name) + ": the " + lower + " of a " + shape +
                           " must be positive and finite.");
        }
      return x;
    }



    std::string
    ShapeSizes::path(const std::string &name) const
    {
      return subsection_ + "/" + name;
    }



    template <int dim>
    Point<dim>
    Shape<dim>::closest_point(const Point<dim> &y) const
    {
      const DistanceValue<dim> d = evaluate(y);
      return y - d.value * d.gradient;
    }



    template <int dim>
    bool
    Shape<dim>::feasible_step(const Point<dim> &,
                              const Tensor<1, dim> &,
                              const double,
                              const double,
                              const double,
                              double &) const
    {
      return false;
    }



    namespace ShapeRegistry
    {
      namespace
      {
        using Registry = NamedRegistry<Entry>;
      } // namespace



      bool
      register_shape(const Entry &entry)
      {
        return Registry::add(entry, "shape");
      }



      std::vector<Entry>
      entries()
      {
        return Registry::entries();
      }



      std::string
      selection_pattern()
      {
        return Registry::selection_pattern();
      }



      std::string
      name_list()
      {
        return Registry::name_list();
      }



      std::string
      documentation()
      {
        std::string text;
        for (const auto &entry : Registry::entries())
          text += (text.empty() ? "" : " ") + entry.description;
        return text;
      }



      std::vector<SizeEntry>
      all_size_entries()
      {
        std::vector<SizeEntry> all;
        // Per entry, the shapes that use it and in which dimensions.
        std::vector<std::vector<std::pair<std::string, unsigned int>>> users;
        for (const auto &shape : Registry::entries())
          for (const unsigned int dim : {3u, 2u})
            for (const SizeEntry &e : shape.sizes(dim))
              {
                const auto it =
                  std::find_if(all.begin(), all.end(), [&](const auto &a) {
                    return a.name == e.name;
                  });
                if (it == all.end())
                  {
                    all.push_back(e);
                    users.push_back({{shape.name, dim}});
                    continue;
                  }
                auto &used_by = users[it - all.begin()];
                if (it->default_value != e.default_value ||
                    it->default_2d != e.default_2d ||
                    it->pattern->description() != e.pattern->description())
                  throw InternalError("The size entry '" + e.name +
                                      "' is declared differently by the "
                                      "shapes " +
                                      used_by.front().first + " and " +
                                      shape.name + ".");
                used_by.emplace_back(shape.name, dim);
              }
        // The documentation names the shapes that use the entry ("gear in
        // 3D" where only there).
        for (unsigned int k = 0; k < all.size(); ++k)
          {
            std::string names;
            for (unsigned int j = 0; j < users[k].size(); ++j)
              {
                const auto &[name, dim] = users[k][j];
                const bool both =
                  std::count(users[k].begin(),
                             users[k].end(),
                             std::make_pair(name, 5u - dim)) > 0;
                if (both && dim == 2)
                  continue;
                names += (names.empty() ? "" : ", ") + name +
                         (both     ? "" :
                          dim == 3 ? " in 3D" :
                                     " in 2D");
              }
            all[k].documentation = names + ": " + all[k].documentation;
          }
        return all;
      }



      std::vector<std::string>
      size_entries(const std::string &shape, const unsigned int dim)
      {
        std::vector<std::string> names;
        for (const auto &entry : Registry::entries())
          if (entry.name == shape)
            for (const SizeEntry &e : entry.sizes(dim))
              names.push_back(e.name);
        return names;
      }



      template <int dim>
      std::unique_ptr<Shape<dim>>
      create(const std::string &name, const ShapeSizes &sizes)
      {
        for (const auto &entry : Registry::entries())
          if (entry.name == name)
            {
              if constexpr (dim == 2)
                return entry.create_2d(sizes);
              else
                return entry.create_3d(sizes);
            }
        throw InputError(sizes.path("Shape") + ": unknown shape '" + name +
                         "' (" + name_list() + ").");
      }

      template std::unique_ptr<Shape<2>>
      create<2>(const std::string &, const ShapeSizes &);
      template std::unique_ptr<Shape<3>>
      create<3>(const std::string &, const ShapeSizes &);
    } // namespace ShapeRegistry



    namespace ShapeTools
    {
      void
      arc(const double                        rho0,
          const double                        z0,
          const double                        r,
          const double                        from,
          const double                        to,
          std::vector<std::array<double, 2>> &line)
      {
        const unsigned int n = 24;
        for (unsigned int k = 0; k <= n; ++k)
          {
            const double a = from + (to - from) * k / n;
            line.push_back({{rho0 + r * std::cos(a), z0 + r * std::sin(a)}});
          }
      }



      template <int dim>
      SurfaceMesh<dim>
      revolution_surface(const Profile &profile)
      {
        SurfaceMesh<dim> mesh;
        const auto       add = [&](const Point<dim> &p) {
          mesh.points.push_back(p);
          return static_cast<unsigned int>(mesh.points.size() - 1);
        };
        for (const auto &line : profile)
          {
            if (dim == 2)
              // The section: the profile and its mirror image.
              for (const double sign : {1., -1.})
                for (unsigned int k = 0; k + 1 < line.size(); ++k)
                  {
                    Point<dim> a, b;
                    a[0]       = sign * line[k][0];
                    a[dim - 1] = line[k][1];
                    b[0]       = sign * line[k + 1][0];
                    b[dim - 1] = line[k + 1][1];
                    std::array<unsigned int, dim> c;
                    c[0]       = add(a);
                    c[dim - 1] = add(b);
                    mesh.cells.push_back(c);
                  }
            else
              {
                // Turned about the axis: a grid of profile points by
                // sector.
                const unsigned int sectors = 48;
                const unsigned int first   = mesh.points.size();
                for (unsigned int j = 0; j < sectors; ++j)
                  for (const auto &q : line)
                    {
                      const double a = 2. * M_PI * j / sectors;
                      Point<dim>   p;
                      p[0]       = q[0] * std::cos(a);
                      p[1 % dim] = q[0] * std::sin(a);
                      p[dim - 1] = q[1];
                      add(p);
                    }
                const unsigned int m = line.size();
                for (unsigned int j = 0; j < sectors; ++j)
                  for (unsigned int k = 0; k + 1 < m; ++k)
                    {
                      const unsigned int jn = (j + 1) % sectors;
                      const unsigned int a  = first + j * m + k,
                                         b  = first + jn * m + k;
                      std::array<unsigned int, dim> t0, t1;
                      t0[0] = a, t0[1 % dim] = b, t0[dim - 1] = b + 1;
                      t1[0] = a, t1[1 % dim] = b + 1, t1[dim - 1] = a + 1;
                      mesh.cells.push_back(t0);
                      mesh.cells.push_back(t1);
                    }
              }
          }
        return mesh;
      }

      template SurfaceMesh<2>
      revolution_surface<2>(const Profile &);
      template SurfaceMesh<3>
      revolution_surface<3>(const Profile &);
    } // namespace ShapeTools



    template class Shape<2>;
    template class Shape<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
