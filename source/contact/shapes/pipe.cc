// The wall of a pipe: Inner radius <= rho <= Radius, |z| <= Half length
// (two walls in 2D). A body inside it is outside of the wall.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi: a box in (rho, z) around the middle of the wall.
    template <int dim>
    class Pipe : public ShapeModel<Pipe<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "pipe";

      explicit Pipe(const ShapeSizes &sizes)
        : radius(sizes.positive("Radius", shape_name))
        , inner_radius(sizes.number("Inner radius"))
        , half_length(sizes.positive("Half length", shape_name))
      {
        if (!(inner_radius >= 0.) || !(inner_radius < radius))
          throw InputError(sizes.path("Inner radius") +
                           ": the inner radius of a pipe must lie in "
                           "[0, radius).");
      }

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {ShapeTools::length_entry("Radius", "1", "(m)"),
                ShapeTools::length_entry("Inner radius", "0", "(m)"),
                ShapeTools::length_entry("Half length", "1", "(m)")};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        using std::abs;
        const double middle = 0.5 * (radius + inner_radius);
        const double half   = 0.5 * (radius - inner_radius);
        const Number q[2] = {abs(ShapeTools::norm(y, dim - 1) - middle) - half,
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

      /// Circles in the middle of the wall (the two walls' middles in 2D).
      std::vector<Point<dim>>
      core_points() const override
      {
        std::vector<Point<dim>> points;
        const double            wall = 0.5 * (radius - inner_radius);
        const double            z = half_length - std::min(wall, half_length);
        ShapeTools::ring<dim>(inner_radius + wall, 0., points);
        if (z > 0.)
          {
            ShapeTools::ring<dim>(inner_radius + wall, z, points);
            ShapeTools::ring<dim>(inner_radius + wall, -z, points);
          }
        return points;
      }

      /// The wall's half thickness; inside, the bore.
      double
      thickness(const bool body_outside) const override
      {
        if (body_outside)
          return std::min(0.5 * (radius - inner_radius), half_length);
        return inner_radius > 0. ? inner_radius :
                                   std::numeric_limits<double>::infinity();
      }

      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        return ShapeTools::revolution_surface<dim>(
          {{{{inner_radius, -half_length}},
            {{radius, -half_length}},
            {{radius, half_length}},
            {{inner_radius, half_length}},
            {{inner_radius, -half_length}}}});
      }

    private:
      double radius;
      double inner_radius;
      double half_length;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(
      Pipe,
      "pipe (a wall): Inner radius < rho < Radius, |z| < Half length.")
  } // namespace Contact
} // namespace InvertibleElasticity
