// The box |y_i| <= Half sizes_i.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi by box_distance of q_i = |y_i| - h_i.
    template <int dim>
    class Box : public ShapeModel<Box<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "box";

      explicit Box(const ShapeSizes &sizes)
      {
        const std::vector<double> &h = sizes.list("Half sizes");
        if (h.size() != dim)
          throw InputError(sizes.path("Half sizes") + ": needs " +
                           std::to_string(dim) + " values.");
        for (unsigned int i = 0; i < dim; ++i)
          {
            if (!(h[i] > 0.) || !std::isfinite(h[i]))
              throw InputError(sizes.path("Half sizes") +
                               ": the half sizes of a box must be positive "
                               "and finite.");
            half_sizes[i] = h[i];
          }
      }

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {{"Half sizes",
                 "1, 1, 1",
                 "1, 1",
                 std::make_shared<Patterns::List>(Patterns::Double(0), 2, 3),
                 "(m; dim values; the default stands for 1, 1 in 2D)"}};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        using std::abs;
        Number q[dim];
        for (unsigned int i = 0; i < dim; ++i)
          q[i] = abs(y[i]) - half_sizes[i];
        return ShapeTools::box_distance(q, dim);
      }

      double
      size() const override
      {
        double largest = 0.;
        for (unsigned int i = 0; i < dim; ++i)
          largest = std::max(largest, half_sizes[i]);
        return largest;
      }

      /// The origin and the corners of the box inset by its smallest half
      /// size (the ends of a long box's medial line).
      std::vector<Point<dim>>
      core_points() const override
      {
        const double            smallest = smallest_half_size();
        std::vector<Point<dim>> points{Point<dim>()};
        for (unsigned int corner = 0; corner < (1u << dim); ++corner)
          {
            Point<dim> y;
            for (unsigned int i = 0; i < dim; ++i)
              y[i] =
                ((corner >> i) & 1 ? 1. : -1.) * (half_sizes[i] - smallest);
            if (std::find(points.begin(), points.end(), y) == points.end())
              points.push_back(y);
          }
        return points;
      }

      double
      thickness(const bool body_outside) const override
      {
        return body_outside ? smallest_half_size() :
                              std::numeric_limits<double>::infinity();
      }

      /// The 2^dim corners; the faces as segments or two triangles.
      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        SurfaceMesh<dim>          mesh;
        std::vector<unsigned int> corner(1u << dim);
        for (unsigned int k = 0; k < corner.size(); ++k)
          {
            Point<dim> p;
            for (unsigned int i = 0; i < dim; ++i)
              p[i] = ((k >> i) & 1u ? 1. : -1.) * half_sizes[i];
            mesh.points.push_back(p);
            corner[k] = k;
          }
        if (dim == 2)
          for (const auto &e : {std::array<unsigned int, 2>{{0, 1}},
                                std::array<unsigned int, 2>{{1, 3}},
                                std::array<unsigned int, 2>{{3, 2}},
                                std::array<unsigned int, 2>{{2, 0}}})
            {
              std::array<unsigned int, dim> c;
              c[0]       = corner[e[0]];
              c[dim - 1] = corner[e[1]];
              mesh.cells.push_back(c);
            }
        else
          // Each face of the cube by its four corners in order.
          for (const auto &f : {std::array<unsigned int, 4>{{0, 1, 3, 2}},
                                std::array<unsigned int, 4>{{4, 5, 7, 6}},
                                std::array<unsigned int, 4>{{0, 1, 5, 4}},
                                std::array<unsigned int, 4>{{2, 3, 7, 6}},
                                std::array<unsigned int, 4>{{0, 2, 6, 4}},
                                std::array<unsigned int, 4>{{1, 3, 7, 5}}})
            for (const auto &tri :
                 {std::array<unsigned int, 3>{{f[0], f[1], f[2]}},
                  std::array<unsigned int, 3>{{f[0], f[2], f[3]}}})
              {
                std::array<unsigned int, dim> c;
                for (unsigned int i = 0; i < dim; ++i)
                  c[i] = corner[tri[i]];
                mesh.cells.push_back(c);
              }
        return mesh;
      }

    private:
      double
      smallest_half_size() const
      {
        double smallest = std::numeric_limits<double>::infinity();
        for (unsigned int i = 0; i < dim; ++i)
          smallest = std::min(smallest, half_sizes[i]);
        return smallest;
      }

      Tensor<1, dim> half_sizes;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(Box, "box: |p_i| < Half sizes_i.")
  } // namespace Contact
} // namespace InvertibleElasticity
