// The cylinder rho <= Radius, |z| <= Half length (a rectangle in 2D).

#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi: a box in (rho, z).
    template <int dim>
    class Cylinder : public ShapeModel<Cylinder<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "cylinder";

      explicit Cylinder(const ShapeSizes &sizes)
        : radius(sizes.positive("Radius", shape_name))
        , half_length(sizes.positive("Half length", shape_name))
      {}

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {ShapeTools::length_entry("Radius", "1", "(m)"),
                ShapeTools::length_entry("Half length", "1", "(m)")};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        using std::abs;
        const Number q[2] = {ShapeTools::norm(y, dim - 1) - radius,
                             abs(y[dim - 1]) - half_length};
        return ShapeTools::box_distance(q, 2);
      }

      double
      size() const override
      {
        return std::max(radius, half_length);
      }

      typename Shape<dim>::Symmetry
      symmetry() const override
      {
        return Shape<dim>::Symmetry::axis;
      }

      /// A long one's axis, a flat one's middle disc.
      std::vector<Point<dim>>
      core_points() const override
      {
        std::vector<Point<dim>> points;
        ShapeTools::axis<dim>(half_length - std::min(radius, half_length),
                              points);
        if (radius > half_length)
          ShapeTools::ring<dim>(radius - half_length, 0., points);
        return points;
      }

      double
      thickness(const bool body_outside) const override
      {
        return body_outside ? std::min(radius, half_length) :
                              std::numeric_limits<double>::infinity();
      }

      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        return ShapeTools::revolution_surface<dim>({{{{0., -half_length}},
                                                     {{radius, -half_length}},
                                                     {{radius, half_length}},
                                                     {{0., half_length}}}});
      }

    private:
      double radius;
      double half_length;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(
      Cylinder,
      "cylinder: rho < Radius, |z| < Half length.")
  } // namespace Contact
} // namespace InvertibleElasticity
