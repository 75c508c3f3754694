// The torus: the points within Radius (the tube's) of the circle rho =
// Major radius in z = 0 (two discs in 2D).

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/shape.templates.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi = |(rho - R, z)| - r.
    template <int dim>
    class Torus : public ShapeModel<Torus<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "torus";

      explicit Torus(const ShapeSizes &sizes)
        : radius(sizes.positive("Radius", shape_name))
        , major_radius(sizes.positive("Major radius", shape_name))
      {
        if (!(radius < major_radius))
          throw InputError(sizes.path("Radius") +
                           ": the tube radius of a torus must be below "
                           "its major radius.");
      }

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {ShapeTools::length_entry("Radius", "1", "(m)"),
                ShapeTools::length_entry("Major radius", "2", "(m)")};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        const Number p[2] = {ShapeTools::norm(y, dim - 1) - major_radius,
                             y[dim - 1]};
        return ShapeTools::norm(p, 2) - radius;
      }

      double
      size() const override
      {
        return major_radius + radius;
      }

      typename Shape<dim>::Symmetry
      symmetry() const override
      {
        return Shape<dim>::Symmetry::axis;
      }

      /// The core circle (the two discs' centres in 2D).
      std::vector<Point<dim>>
      core_points() const override
      {
        std::vector<Point<dim>> points;
        ShapeTools::ring<dim>(major_radius, 0., points);
        return points;
      }

      /// The tube; inside it, the hole of the ring.
      double
      thickness(const bool body_outside) const override
      {
        return body_outside ? radius : major_radius - radius;
      }

      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        ShapeTools::Profile profile(1);
        ShapeTools::arc(major_radius, 0., radius, 0., 2. * M_PI, profile[0]);
        return ShapeTools::revolution_surface<dim>(profile);
      }

    private:
      double radius;
      double major_radius;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(
      Torus,
      "torus: within Radius of the circle rho = Major radius in z = 0.")
  } // namespace Contact
} // namespace InvertibleElasticity
