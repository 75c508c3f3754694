// The capsule: the points within Radius of the segment |z| <= Half length
// of the axis (a stadium in 2D).

#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi = |y - its nearest point on the segment| - r.
    template <int dim>
    class Capsule : public ShapeModel<Capsule<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "capsule";

      explicit Capsule(const ShapeSizes &sizes)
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
        const Number &z = y[dim - 1];
        Number        p[dim];
        for (unsigned int i = 0; i + 1 < dim; ++i)
          p[i] = y[i];
        // z minus its nearest point on the segment.
        if (ShapeTools::scalar(z) > half_length)
          p[dim - 1] = z - half_length;
        else if (ShapeTools::scalar(z) < -half_length)
          p[dim - 1] = z + half_length;
        else
          p[dim - 1] = 0. * z;
        return ShapeTools::norm(p, dim) - radius;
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

      /// The origin and the segment's ends.
      std::vector<Point<dim>>
      core_points() const override
      {
        std::vector<Point<dim>> points;
        ShapeTools::axis<dim>(half_length, points);
        return points;
      }

      double
      thickness(const bool body_outside) const override
      {
        return body_outside ? radius : std::numeric_limits<double>::infinity();
      }

      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        ShapeTools::Profile profile(1);
        ShapeTools::arc(0., -half_length, radius, -0.5 * M_PI, 0., profile[0]);
        ShapeTools::arc(0., half_length, radius, 0., 0.5 * M_PI, profile[0]);
        return ShapeTools::revolution_surface<dim>(profile);
      }

    private:
      double radius;
      double half_length;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(
      Capsule,
      "capsule: within Radius of the axis segment |z| < Half length.")
  } // namespace Contact
} // namespace InvertibleElasticity
