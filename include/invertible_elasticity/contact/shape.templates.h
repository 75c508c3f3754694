#ifndef invertible_elasticity_contact_shape_templates_h
#define invertible_elasticity_contact_shape_templates_h

// For the files of source/contact/shapes/ only: the automatic
// differentiation of the shapes' distances (Sacado), the pieces of closed
// forms several shapes share, the drawing of surfaces of revolution and
// the registration macro. The distances are the closed forms of the
// shapes (see e.g. Quilez's catalogue of exact distance functions, or any
// text on implicit surfaces).

#include <invertible_elasticity/contact/shape.h>

#include <Sacado.hpp>
#include <cmath>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace ShapeTools
    {
      template <typename Number>
      double
      scalar(const Number &x)
      {
        return Sacado::ScalarValue<Number>::eval(x);
      }

      /// |v| of n numbers; at v = 0 exactly the value 0 with zero
      /// derivatives (the square root's derivative is infinite there).
      template <typename Number>
      Number
      norm(const Number *v, const unsigned int n)
      {
        using std::sqrt;
        Number s = 0.;
        for (unsigned int i = 0; i < n; ++i)
          s += v[i] * v[i];
        if (scalar(s) == 0.)
          return s;
        return sqrt(s);
      }

      /// The signed distance of the box |q_i + h_i| <= h_i, written with
      /// q_i = |y_i| - h_i: outside, the norm of the positive q_i; inside,
      /// the largest q_i (minus the distance to the nearest face).
      template <typename Number>
      Number
      box_distance(const Number *q, const unsigned int n)
      {
        Number       outside[3];
        unsigned int n_outside = 0;
        unsigned int largest   = 0;
        for (unsigned int i = 0; i < n; ++i)
          {
            if (scalar(q[i]) > 0.)
              outside[n_outside++] = q[i];
            if (scalar(q[i]) > scalar(q[largest]))
              largest = i;
          }
        if (n_outside > 0)
          return norm(outside, n_outside);
        return q[largest];
      }

      /// A point at distance @p r from the axis (in the direction of angle
      /// @p a about it in 3D; y_0 = r cos a in 2D, where a is 0 or pi) at
      /// height @p z.
      template <int dim>
      Point<dim>
      at(const double r, const double a, const double z)
      {
        Point<dim> y;
        y[0] = r * std::cos(a);
        if (dim == 3)
          y[1] = r * std::sin(a);
        y[dim - 1] = z;
        return y;
      }

      /// A circle of radius @p r about the axis at height @p z: eight
      /// points in 3D, the two of the section in 2D.
      template <int dim>
      void
      ring(const double r, const double z, std::vector<Point<dim>> &points)
      {
        const unsigned int n = (dim == 3 ? 8 : 2);
        for (unsigned int i = 0; i < n; ++i)
          points.push_back(at<dim>(r, 2. * M_PI * i / n, z));
      }

      /// The origin and, where @p z is positive, the points +-z of the axis.
      template <int dim>
      void
      axis(const double z, std::vector<Point<dim>> &points)
      {
        points.push_back(Point<dim>());
        if (z > 0.)
          {
            points.push_back(at<dim>(0., 0., z));
            points.push_back(at<dim>(0., 0., -z));
          }
      }

      /// A size entry that is a length in m (a double >= 0).
      inline SizeEntry
      length_entry(const std::string &name,
                   const std::string &default_value,
                   const std::string &documentation)
      {
        return {name,
                default_value,
                default_value,
                std::make_shared<Patterns::Double>(0.),
                documentation};
      }

      /// A profile in (rho, z): polylines.
      using Profile = std::vector<std::vector<std::array<double, 2>>>;

      /// The arc of the circle of radius @p r about (@p rho0, @p z0) from
      /// the angle @p from to @p to, in 24 pieces, appended to @p line.
      void
      arc(const double                        rho0,
          const double                        z0,
          const double                        r,
          const double                        from,
          const double                        to,
          std::vector<std::array<double, 2>> &line);

      /// The surface of revolution of @p profile: turned about the axis in
      /// 48 sectors (3D), or the profile and its mirror image (2D).
      template <int dim>
      SurfaceMesh<dim>
      revolution_surface(const Profile &profile);
    } // namespace ShapeTools

    /**
     * The base of a shape class @p Derived whose signed distance is one
     * template `Number distance(const Number (&y)[dim]) const`: value()
     * evaluates it in doubles, evaluate() in nested forward automatic
     * differentiation numbers for the gradient and the Hessian, and name()
     * returns Derived::shape_name.
     */
    template <typename Derived, int dim>
    class ShapeModel : public Shape<dim>
    {
    public:
      std::string
      name() const override
      {
        return Derived::shape_name;
      }

      double
      value(const Point<dim> &y) const override
      {
        double p[dim];
        for (unsigned int i = 0; i < dim; ++i)
          p[i] = y[i];
        return static_cast<const Derived &>(*this).distance(p);
      }

      DistanceValue<dim>
      evaluate(const Point<dim> &y) const override
      {
        using AD1 = Sacado::Fad::SFad<double, dim>;
        using AD2 = Sacado::Fad::SFad<AD1, dim>;
        AD2 p[dim];
        for (unsigned int i = 0; i < dim; ++i)
          p[i] = AD2(dim, i, AD1(dim, i, y[i]));
        const AD2 phi = static_cast<const Derived &>(*this).distance(p);
        DistanceValue<dim> result;
        result.value = phi.val().val();
        for (unsigned int i = 0; i < dim; ++i)
          {
            result.gradient[i] = phi.dx(i).val();
            for (unsigned int j = 0; j <= i; ++j)
              result.hessian[i][j] = phi.dx(i).dx(j);
          }
        return result;
      }
    };
  } // namespace Contact
} // namespace InvertibleElasticity

/**
 * Instantiate the shape class template @p classname for dim = 2 and 3 and
 * register it under classname<dim>::shape_name with @p description. The
 * class needs a constructor (const ShapeSizes &) that reads and checks its
 * sizes, a static size_entries(unsigned int dim) and a static constexpr
 * shape_name.
 */
#define INVERTIBLE_ELASTICITY_REGISTER_SHAPE(classname, description)          \
  template class classname<2>;                                                \
  template class classname<3>;                                                \
  namespace                                                                   \
  {                                                                           \
    const bool classname##_is_registered =                                    \
      ::InvertibleElasticity::Contact::ShapeRegistry::register_shape(         \
        {classname<3>::shape_name,                                            \
         description,                                                         \
         &classname<3>::size_entries,                                         \
         [](const ::InvertibleElasticity::Contact::ShapeSizes &sizes) {       \
           return std::unique_ptr<::InvertibleElasticity::Contact::Shape<2>>( \
             new classname<2>(sizes));                                        \
         },                                                                   \
         [](const ::InvertibleElasticity::Contact::ShapeSizes &sizes) {       \
           return std::unique_ptr<::InvertibleElasticity::Contact::Shape<3>>( \
             new classname<3>(sizes));                                        \
         }});                                                                 \
  }

#endif
