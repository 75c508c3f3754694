// The ball |y| <= Radius (a disc in 2D).

#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /// phi = |y| - r.
    template <int dim>
    class Sphere : public ShapeModel<Sphere<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "sphere";

      explicit Sphere(const ShapeSizes &sizes)
        : radius(sizes.positive("Radius", shape_name))
      {}

      static std::vector<SizeEntry>
      size_entries(const unsigned int)
      {
        return {ShapeTools::length_entry("Radius", "1", "(m)")};
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        return ShapeTools::norm(y, dim) - radius;
      }

      double
      size() const override
      {
        return radius;
      }

      typename Shape<dim>::Symmetry
      symmetry() const override
      {
        return Shape<dim>::Symmetry::centre;
      }

      std::vector<Point<dim>>
      core_points() const override
      {
        return {Point<dim>()};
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
        ShapeTools::arc(0., 0., radius, -0.5 * M_PI, 0.5 * M_PI, profile[0]);
        return ShapeTools::revolution_surface<dim>(profile);
      }

      /// |y + a e| = r + side level: the first root of
      /// |e|^2 a^2 + 2 (y.e) a + |y|^2 - (r + side level)^2 = 0 on the
      /// body's side.
      bool
      feasible_step(const Point<dim>     &y,
                    const Tensor<1, dim> &e,
                    const double          side,
                    const double          g0,
                    const double          level,
                    double               &alpha) const override
      {
        const Tensor<1, dim> p  = y;
        const double         r  = p.norm() - side * g0;
        const double         rt = r + side * level;
        const double         A = e * e, B = p * e, C = p * p - rt * rt;
        const double         discriminant = B * B - A * C;
        if (side > 0.)
          // Outside: |y| > rt; the distance falls only while B < 0.
          alpha = (B >= 0. || discriminant <= 0.) ?
                    1. :
                    std::min(1., (-B - std::sqrt(discriminant)) / A);
        else
          // Inside: |y| < rt; the segment leaves the ball at the larger
          // root.
          alpha =
            std::min(1., (-B + std::sqrt(std::max(discriminant, 0.))) / A);
        return true;
      }

    private:
      double radius;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(Sphere,
                                         "sphere: |p| < Radius (a disc in 2D).")
  } // namespace Contact
} // namespace InvertibleElasticity
