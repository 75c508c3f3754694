// Continuous collision detection of points against moving facets (linear
// trajectories): the roots of the coplanarity polynomial, then the
// barycentric test at each.

#include <invertible_elasticity/contact/ccd.h>

#include <algorithm>
#include <cmath>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace CCD
    {
      namespace
      {
        double
        evaluate(const std::array<double, 4> &c, const double s)
        {
          return ((c[3] * s + c[2]) * s + c[1]) * s + c[0];
        }

        /// The roots in (0, 1) of a + b s + c s^2 (the derivative of the
        /// cubic: only the breaks of its monotone pieces; a missed or
        /// inexact one merely merges two pieces).
        std::vector<double>
        quadratic_breaks(const double a, const double b, const double c)
        {
          std::vector<double> roots;
          const double        size = std::abs(a) + std::abs(b) + std::abs(c);
          if (!(size > 0.))
            return roots;
          if (std::abs(c) <= 1e-15 * size)
            {
              if (std::abs(b) > 1e-15 * size)
                roots.push_back(-a / b);
            }
          else
            {
              const double discriminant = b * b - 4. * a * c;
              if (discriminant >= 0.)
                {
                  // The stable pair: q = -(b + sign(b) sqrt(D)) / 2.
                  const double q =
                    -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
                  roots.push_back(q / c);
                  if (q != 0.)
                    roots.push_back(a / q);
                }
            }
          std::vector<double> inside;
          for (const double r : roots)
            if (r > 0. && r < 1.)
              inside.push_back(r);
          std::sort(inside.begin(), inside.end());
          return inside;
        }

        double
        det(const Tensor<1, 2> &a, const Tensor<1, 2> &b)
        {
          return a[0] * b[1] - a[1] * b[0];
        }

        double
        det(const Tensor<1, 3> &a, const Tensor<1, 3> &b, const Tensor<1, 3> &c)
        {
          return scalar_product(cross_product_3d(a, b), c);
        }

        /// The coefficients of det[e(s), q(s)] (2D) or det[e1(s), e2(s),
        /// q(s)] (3D), each argument x(s) = x0 + s dx, and their scale (the
        /// product of the arguments' largest lengths).
        std::array<double, 4>
        coplanarity(const std::array<Tensor<1, 2>, 2> &x0,
                    const std::array<Tensor<1, 2>, 2> &dx,
                    double                            &scale)
        {
          scale = (x0[0].norm() + dx[0].norm()) * (x0[1].norm() + dx[1].norm());
          return {{det(x0[0], x0[1]),
                   det(x0[0], dx[1]) + det(dx[0], x0[1]),
                   det(dx[0], dx[1]),
                   0.}};
        }

        std::array<double, 4>
        coplanarity(const std::array<Tensor<1, 3>, 3> &x0,
                    const std::array<Tensor<1, 3>, 3> &dx,
                    double                            &scale)
        {
          scale = (x0[0].norm() + dx[0].norm()) *
                  (x0[1].norm() + dx[1].norm()) * (x0[2].norm() + dx[2].norm());
          const auto &a = x0[0], &b = x0[1], &c = x0[2];
          const auto &da = dx[0], &db = dx[1], &dc = dx[2];
          return {{det(a, b, c),
                   det(da, b, c) + det(a, db, c) + det(a, b, dc),
                   det(da, db, c) + det(da, b, dc) + det(a, db, dc),
                   det(da, db, dc)}};
        }

        /// Whether the projection of @p p onto the facet @p v's line or
        /// plane lies in the facet (to @p tolerance in barycentric terms).
        template <int dim>
        bool
        projection_inside(const Point<dim>                  &p,
                          const std::array<Point<dim>, dim> &v,
                          const double                       tolerance)
        {
          const Tensor<1, dim> q = p - v[0];
          if constexpr (dim == 2)
            {
              const Tensor<1, 2> e      = v[1] - v[0];
              const double       length = e.norm_square();
              if (!(length > 0.))
                return false;
              const double l = (q * e) / length;
              return l >= -tolerance && l <= 1. + tolerance;
            }
          else
            {
              const Tensor<1, 3> e1 = v[1] - v[0], e2 = v[2] - v[0];
              const double       g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
              const double       d = g11 * g22 - g12 * g12;
              if (!(d > 1e-24 * g11 * g22))
                return false;
              const double r1 = e1 * q, r2 = e2 * q;
              const double a = (g22 * r1 - g12 * r2) / d;
              const double b = (g11 * r2 - g12 * r1) / d;
              return a >= -tolerance && b >= -tolerance &&
                     a + b <= 1. + tolerance;
            }
        }
      } // namespace



      std::vector<double>
      unit_interval_roots(const std::array<double, 4> &c,
                          const double                 scale,
                          bool                        &identically)
      {
        std::vector<double> roots;
        double              largest = 0.;
        for (const double x : c)
          largest = std::max(largest, std::abs(x));
        identically = !(largest > 1e-14 * scale);
        if (identically)
          return roots;
        std::vector<double> breaks{0.};
        for (const double b : quadratic_breaks(c[1], 2. * c[2], 3. * c[3]))
          breaks.push_back(b);
        breaks.push_back(1.);
        for (unsigned int i = 0; i + 1 < breaks.size(); ++i)
          {
            double       l = breaks[i], r = breaks[i + 1];
            double       fl = evaluate(c, l);
            const double fr = evaluate(c, r);
            if (fl == 0.)
              {
                roots.push_back(l);
                continue;
              }
            if (fr == 0. || (fl < 0.) == (fr < 0.))
              continue;
            // Bisection to round-off: the interval halves until its middle
            // is one of its ends.
            for (unsigned int k = 0; k < 200; ++k)
              {
                const double m = 0.5 * (l + r);
                if (!(m > l && m < r))
                  break;
                const double fm = evaluate(c, m);
                if (fm == 0.)
                  {
                    l = r = m;
                    break;
                  }
                if ((fm < 0.) == (fl < 0.))
                  {
                    l  = m;
                    fl = fm;
                  }
                else
                  r = m;
              }
            roots.push_back(0.5 * (l + r));
          }
        if (evaluate(c, 1.) == 0.)
          roots.push_back(1.);
        std::sort(roots.begin(), roots.end());
        roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
        return roots;
      }



      template <int dim>
      bool
      point_facet(const Point<dim>                  &p0,
                  const Point<dim>                  &p1,
                  const std::array<Point<dim>, dim> &v0,
                  const std::array<Point<dim>, dim> &v1,
                  double                            &s,
                  const double                       tolerance)
      {
        // The arguments of the determinant: the facet's edges from its
        // vertex 0, then the point from it, each x0 + s dx.
        std::array<Tensor<1, dim>, dim> x0, dx;
        for (unsigned int i = 1; i < dim; ++i)
          {
            x0[i - 1] = v0[i] - v0[0];
            dx[i - 1] = (v1[i] - v1[0]) - x0[i - 1];
          }
        x0[dim - 1]      = p0 - v0[0];
        dx[dim - 1]      = (p1 - v1[0]) - x0[dim - 1];
        double     scale = 0.;
        const auto c     = coplanarity(x0, dx, scale);
        const auto at    = [&](const double r) {
          std::array<Point<dim>, dim> v;
          for (unsigned int i = 0; i < dim; ++i)
            v[i] = v0[i] + r * (v1[i] - v0[i]);
          return std::make_pair(p0 + r * (p1 - p0), v);
        };
        bool identically = false;
        for (const double r : unit_interval_roots(c, scale, identically))
          {
            const auto [p, v] = at(r);
            if (projection_inside<dim>(p, v, tolerance))
              {
                s = r;
                return true;
              }
          }
        if (identically)
          for (unsigned int k = 0; k <= 64; ++k)
            {
              const double r    = k / 64.;
              const auto [p, v] = at(r);
              if (projection_inside<dim>(p, v, tolerance))
                {
                  s = r;
                  return true;
                }
            }
        return false;
      }



      template <int dim>
      bool
      on_facet(const Point<dim>                  &p,
               const std::array<Point<dim>, dim> &v,
               const double                       tolerance)
      {
        double s = 0.;
        return point_facet<dim>(p, p, v, v, s, tolerance);
      }



      template bool
      point_facet<2>(const Point<2> &,
                     const Point<2> &,
                     const std::array<Point<2>, 2> &,
                     const std::array<Point<2>, 2> &,
                     double &,
                     const double);
      template bool
      point_facet<3>(const Point<3> &,
                     const Point<3> &,
                     const std::array<Point<3>, 3> &,
                     const std::array<Point<3>, 3> &,
                     double &,
                     const double);
      template bool
      on_facet<2>(const Point<2> &,
                  const std::array<Point<2>, 2> &,
                  const double);
      template bool
      on_facet<3>(const Point<3> &,
                  const std::array<Point<3>, 3> &,
                  const double);
    } // namespace CCD
  }   // namespace Contact
} // namespace InvertibleElasticity
