// The obstacles' signed distances, the barrier of Incremental Potential
// Contact and the feasible step of its line search (issue 19). The
// distances are the closed forms of the shapes (see e.g. Quilez's catalogue
// of exact distance functions, or any text on implicit surfaces); their
// derivatives come from forward automatic differentiation (Sacado), whose
// templates stay in this file.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/obstacle.h>

#include <deal.II/base/utilities.h>

#include <Sacado.hpp>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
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



      /// The gear's profile r(a) = R + A cos(n a) and its derivatives in a.
      template <typename Number>
      void
      gear_radius(const double  R,
                  const double  A,
                  const double  n,
                  const Number &a,
                  Number       &r,
                  Number       &dr,
                  Number       &ddr)
      {
        using std::cos;
        using std::sin;
        r   = R + A * cos(n * a);
        dr  = -A * n * sin(n * a);
        ddr = -A * n * n * cos(n * a);
      }



      /**
       * The signed distance of the point p of the plane to the gear's
       * profile C(a) = r(a) (cos a, sin a): the nearest angle in doubles
       * (samples, then Newton safeguarded by the bracket of the best
       * sample, on f(a) = |p - C(a)|^2 / 2), then one Newton step in
       * Number (see ShapeDistance). Negative inside (|p| < r(polar angle of
       * p): the profile is star-shaped about the centre).
       */
      template <typename Number>
      Number
      gear_distance(const Number      *p,
                    const double       R,
                    const double       A,
                    const unsigned int teeth)
      {
        using std::cos;
        using std::sin;
        const double n  = teeth;
        const double px = scalar(p[0]), py = scalar(p[1]);
        // f_a and f_aa at the angle a, in doubles.
        const auto derivatives =
          [&](const double a, double &f, double &fa, double &faa) {
            double r, dr, ddr;
            gear_radius(R, A, n, a, r, dr, ddr);
            const double c = std::cos(a), s = std::sin(a);
            const double ex = px - r * c, ey = py - r * s;
            const double tx = dr * c - r * s, ty = dr * s + r * c;
            const double kx = ddr * c - 2. * dr * s - r * c,
                         ky = ddr * s + 2. * dr * c - r * s;
            f               = 0.5 * (ex * ex + ey * ey);
            fa              = -(ex * tx + ey * ty);
            faa             = tx * tx + ty * ty - (ex * kx + ey * ky);
          };
        const unsigned int samples = std::max(64u, 16u * teeth);
        const double       h       = 2. * M_PI / samples;
        // The profile's point on p's own ray, at the polar angle phi, is
        // |rho - r(phi)| =: d0 away, and a point C(a) is at least rho
        // sin|a - phi| away (|a - phi| < pi/2; rho beyond): the nearest
        // point lies within asin(d0/rho) of phi. Only the samples of that
        // window are taken (a few for a point near the teeth instead of
        // 16 per tooth), with phi itself among them.
        const double rho = std::hypot(px, py), phi = std::atan2(py, px);
        double best = 0., best_f = std::numeric_limits<double>::infinity();
        double lo = 0., hi = 0.;
        long   first = 0, last = static_cast<long>(samples) - 1;
        double d0 = 0.;
        if (rho > 0.)
          {
            double r, dr, ddr;
            gear_radius(R, A, n, phi, r, dr, ddr);
            d0 = std::abs(rho - r);
          }
        const bool window = rho > 0. && d0 < rho;
        if (window)
          {
            const double w = std::asin(d0 / rho);
            first          = static_cast<long>(std::floor((phi - w) / h)) - 1;
            last           = static_cast<long>(std::ceil((phi + w) / h)) + 1;
            best           = phi;
            best_f         = 0.5 * d0 * d0;
          }
        if (!window || last - first + 1 >= static_cast<long>(samples))
          {
            first = 0;
            last  = static_cast<long>(samples) - 1;
          }
        // The samples' cos and sin of a and of n a by rotations (a sample
        // only picks the bracket; Newton then works at exact angles).
        double       c = std::cos(first * h), s = std::sin(first * h);
        double       cn = std::cos(n * first * h), sn = std::sin(n * first * h);
        const double ch = std::cos(h), sh = std::sin(h);
        const double cnh = std::cos(n * h), snh = std::sin(n * h);
        for (long j = first; j <= last; ++j)
          {
            const double r = R + A * cn, ex = px - r * c, ey = py - r * s;
            const double f = 0.5 * (ex * ex + ey * ey);
            if (f < best_f)
              {
                best_f = f;
                best   = j * h;
              }
            const double c1 = c * ch - s * sh, cn1 = cn * cnh - sn * snh;
            s  = s * ch + c * sh;
            c  = c1;
            sn = sn * cnh + cn * snh;
            cn = cn1;
          }
        if (best == phi && window)
          {
            // f(phi) <= f at the samples on either side of it: a local
            // minimum lies between them.
            lo = std::floor(phi / h) * h;
            hi = lo + h;
          }
        else
          {
            // f(best) <= f(best -+ h): a local minimum lies in the
            // bracket.
            lo = best - h;
            hi = best + h;
          }
        double a = best;
        for (unsigned int iteration = 0; iteration < 100; ++iteration)
          {
            double f, fa, faa;
            derivatives(a, f, fa, faa);
            if (fa > 0.)
              hi = a;
            else if (fa < 0.)
              lo = a;
            else
              break;
            double next = (faa > 0. ? a - fa / faa : 0.5 * (lo + hi));
            if (!(next > lo && next < hi))
              next = 0.5 * (lo + hi);
            const bool done = std::abs(next - a) <= 1e-15 * (1. + std::abs(a));
            a               = next;
            if (done || hi - lo <= 1e-15 * (1. + std::abs(a)))
              break;
          }
        // The step in Number, where f_aa > 0 (off the profile's centres of
        // curvature, where the nearest point is not unique).
        double f, fa, faa;
        derivatives(a, f, fa, faa);
        Number angle = 0. * p[0] + a;
        if (faa > 0.)
          {
            Number r, dr, ddr;
            gear_radius(R, A, n, angle, r, dr, ddr);
            const double c = std::cos(a), s = std::sin(a);
            const Number ex = p[0] - r * c, ey = p[1] - r * s;
            const Number tx = dr * c - r * s, ty = dr * s + r * c;
            const Number kx  = ddr * c - 2. * dr * s - r * c,
                         ky  = ddr * s + 2. * dr * c - r * s;
            const Number Fa  = -(ex * tx + ey * ty);
            const Number Faa = tx * tx + ty * ty - (ex * kx + ey * ky);
            angle            = angle - Fa / Faa;
          }
        Number r, dr, ddr;
        gear_radius(R, A, n, angle, r, dr, ddr);
        const Number e[2]   = {p[0] - r * cos(angle), p[1] - r * sin(angle)};
        const Number d      = norm(e, 2);
        const double polar  = std::atan2(py, px);
        const bool   inside = std::hypot(px, py) < R + A * std::cos(n * polar);
        return inside ? -d : d;
      }
    } // namespace



    std::string
    shape_name(const Shape shape)
    {
      switch (shape)
        {
          case Shape::half_space:
            return "half-space";
          case Shape::sphere:
            return "sphere";
          case Shape::box:
            return "box";
          case Shape::cylinder:
            return "cylinder";
          case Shape::pipe:
            return "pipe";
          case Shape::capsule:
            return "capsule";
          case Shape::torus:
            return "torus";
          case Shape::gear:
            return "gear";
        }
      return "";
    }



    Shape
    parse_shape(const std::string &name, const std::string &entry)
    {
      for (const Shape shape : {Shape::half_space,
                                Shape::sphere,
                                Shape::box,
                                Shape::cylinder,
                                Shape::pipe,
                                Shape::capsule,
                                Shape::torus,
                                Shape::gear})
        if (name == shape_name(shape))
          return shape;
      throw InputError(entry + ": unknown shape '" + name +
                       "' (half-space, sphere, box, cylinder, pipe, "
                       "capsule, torus or gear).");
    }



    template <int dim>
    ShapeDistance<dim>::ShapeDistance(const Shape            shape,
                                      const ShapeSizes<dim> &sizes)
      : shape_(shape)
      , sizes_(sizes)
    {}



    template <int dim>
    void
    ShapeDistance<dim>::check(const std::string &entry) const
    {
      const auto positive = [&](const double x, const std::string &name) {
        if (!(x > 0.) || !std::isfinite(x))
          throw InputError(entry + ": the " + name + " of a " +
                           shape_name(shape_) +
                           " must be positive and finite.");
      };
      switch (shape_)
        {
          case Shape::half_space:
            break;
          case Shape::sphere:
            positive(sizes_.radius, "radius");
            break;
          case Shape::box:
            for (unsigned int i = 0; i < dim; ++i)
              positive(sizes_.half_sizes[i], "half size");
            break;
          case Shape::cylinder:
          case Shape::capsule:
            positive(sizes_.radius, "radius");
            positive(sizes_.half_length, "half length");
            break;
          case Shape::pipe:
            positive(sizes_.radius, "radius");
            positive(sizes_.half_length, "half length");
            if (!(sizes_.inner_radius >= 0.) ||
                !(sizes_.inner_radius < sizes_.radius))
              throw InputError(entry +
                               ": the inner radius of a pipe must lie in "
                               "[0, radius).");
            break;
          case Shape::torus:
            positive(sizes_.radius, "radius");
            positive(sizes_.major_radius, "major radius");
            if (!(sizes_.radius < sizes_.major_radius))
              throw InputError(entry +
                               ": the tube radius of a torus must be below "
                               "its major radius.");
            break;
          case Shape::gear:
            positive(sizes_.radius, "radius");
            if (dim == 3)
              positive(sizes_.half_length, "half length");
            if (sizes_.teeth < 1)
              throw InputError(entry + ": a gear needs at least one tooth.");
            if (!(sizes_.tooth_height >= 0.) ||
                !(sizes_.tooth_height < sizes_.radius))
              throw InputError(entry +
                               ": the tooth height of a gear must lie in "
                               "[0, radius).");
            break;
        }
    }



    template <int dim>
    template <typename Number>
    Number
    ShapeDistance<dim>::distance(const Number (&y)[dim]) const
    {
      using std::abs;
      const Number &z = y[dim - 1];
      // The distance from the axis, rho = |(y_0, ..., y_{d-2})|.
      const auto rho = [&]() { return norm(y, dim - 1); };
      switch (shape_)
        {
          case Shape::half_space:
            return z;
          case Shape::sphere:
            return norm(y, dim) - sizes_.radius;
            case Shape::box: {
              Number q[dim];
              for (unsigned int i = 0; i < dim; ++i)
                q[i] = abs(y[i]) - sizes_.half_sizes[i];
              return box_distance(q, dim);
            }
            case Shape::cylinder: {
              const Number q[2] = {rho() - sizes_.radius,
                                   abs(z) - sizes_.half_length};
              return box_distance(q, 2);
            }
            case Shape::pipe: {
              // A box in (rho, z) around the middle of the wall.
              const double middle = 0.5 * (sizes_.radius + sizes_.inner_radius);
              const double half   = 0.5 * (sizes_.radius - sizes_.inner_radius);
              const Number q[2]   = {abs(rho() - middle) - half,
                                     abs(z) - sizes_.half_length};
              return box_distance(q, 2);
            }
            case Shape::capsule: {
              Number p[dim];
              for (unsigned int i = 0; i + 1 < dim; ++i)
                p[i] = y[i];
              // z minus its nearest point on the segment.
              if (scalar(z) > sizes_.half_length)
                p[dim - 1] = z - sizes_.half_length;
              else if (scalar(z) < -sizes_.half_length)
                p[dim - 1] = z + sizes_.half_length;
              else
                p[dim - 1] = 0. * z;
              return norm(p, dim) - sizes_.radius;
            }
            case Shape::torus: {
              const Number p[2] = {rho() - sizes_.major_radius, z};
              return norm(p, 2) - sizes_.radius;
            }
            case Shape::gear: {
              const Number d = gear_distance(y,
                                             sizes_.radius,
                                             sizes_.tooth_height,
                                             sizes_.teeth);
              if (dim == 2)
                return d;
              // The extrusion of the profile: a box in (d, z).
              const Number q[2] = {d, abs(z) - sizes_.half_length};
              return box_distance(q, 2);
            }
        }
      return z;
    }



    template <int dim>
    double
    ShapeDistance<dim>::value(const Point<dim> &y) const
    {
      double p[dim];
      for (unsigned int i = 0; i < dim; ++i)
        p[i] = y[i];
      return distance(p);
    }



    template <int dim>
    double
    ShapeDistance<dim>::size() const
    {
      switch (shape_)
        {
          case Shape::half_space:
            return 0.;
          case Shape::sphere:
            return sizes_.radius;
            case Shape::box: {
              double largest = 0.;
              for (unsigned int i = 0; i < dim; ++i)
                largest = std::max(largest, sizes_.half_sizes[i]);
              return largest;
            }
          case Shape::torus:
            return sizes_.major_radius + sizes_.radius;
          case Shape::gear:
            return std::max(sizes_.radius + sizes_.tooth_height,
                            dim == 3 ? sizes_.half_length : 0.);
          default:
            return std::max(sizes_.radius, sizes_.half_length);
        }
    }



    template <int dim>
    DistanceValue<dim>
    ShapeDistance<dim>::evaluate(const Point<dim> &y) const
    {
      using AD1 = Sacado::Fad::SFad<double, dim>;
      using AD2 = Sacado::Fad::SFad<AD1, dim>;
      AD2 p[dim];
      for (unsigned int i = 0; i < dim; ++i)
        p[i] = AD2(dim, i, AD1(dim, i, y[i]));
      const AD2          phi = distance(p);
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



    template <int dim>
    Obstacle<dim>::Obstacle(
      const ShapeDistance<dim>                   &shape,
      const bool                                  body_inside,
      std::function<Placement<dim>(const double)> placement)
      : shape(shape)
      , side(body_inside ? -1. : 1.)
      , motion(std::move(placement))
    {}



    template <int dim>
    Placement<dim>
    Obstacle<dim>::placement(const double t) const
    {
      if (!motion)
        return Placement<dim>();
      // NaN never equals: the first call evaluates.
      if (t != cached_time)
        {
          cached_placement = motion(t);
          cached_time      = t;
        }
      return cached_placement;
    }



    template <int dim>
    DistanceValue<dim>
    Obstacle<dim>::gap(const Point<dim> &x, const double t) const
    {
      const Placement<dim>     frame = placement(t);
      const Tensor<2, dim>    &R     = frame.rotation;
      const Point<dim>         y(transpose(R) * (x - frame.centre));
      const DistanceValue<dim> local = shape.evaluate(y);
      DistanceValue<dim>       result;
      result.value    = side * local.value;
      result.gradient = side * (R * local.gradient);
      const Tensor<2, dim> H =
        side * (R * Tensor<2, dim>(local.hessian) * transpose(R));
      // R H R^T is symmetric; symmetrize the round-off away.
      result.hessian = symmetrize(H);
      return result;
    }



    template <int dim>
    double
    Obstacle<dim>::gap_value(const Point<dim> &x, const double t) const
    {
      const Placement<dim> frame = placement(t);
      return side * shape.value(Point<dim>(transpose(frame.rotation) *
                                           (x - frame.centre)));
    }



    template <int dim>
    Tensor<1, dim>
    Obstacle<dim>::velocity(const Point<dim> &x, const double t) const
    {
      if (!motion)
        return Tensor<1, dim>();
      const double h = 1e-6 * std::max(1., std::abs(t));
      // One-sided at t = 0 (the motion need not be defined before it).
      const double         t0 = (t - h < 0. ? t : t - h), t1 = t + h;
      const Placement<dim> a = motion(t0), b = motion(t1), c = motion(t);
      const Tensor<1, dim> dc = (b.centre - a.centre) / (t1 - t0);
      const Tensor<2, dim> dR = (b.rotation - a.rotation) / (t1 - t0);
      return dc + dR * (transpose(c.rotation) * (x - c.centre));
    }



    template <int dim>
    double
    Obstacle<dim>::feasible_step(const Point<dim>     &x,
                                 const Tensor<1, dim> &d,
                                 const double          t,
                                 const double          fraction) const
    {
      const double g0 = gap_value(x, t);
      Assert(g0 > 0., ExcMessage("feasible_step needs a positive gap"));
      Assert(fraction > 0. && fraction < 1., ExcMessage("fraction"));
      const double length = d.norm();
      if (length == 0.)
        return 1.;
      // The level the gap may fall to.
      const double         level = (1. - fraction) * g0;
      const Placement<dim> frame = placement(t);
      if (shape.shape() == Shape::half_space)
        {
          // g(a) = g0 + a s n.d with n the frame's z axis in the world.
          Tensor<1, dim> n;
          for (unsigned int i = 0; i < dim; ++i)
            n[i] = frame.rotation[i][dim - 1];
          const double slope = side * (n * d);
          if (slope >= 0.)
            return 1.;
          return std::min(1., (level - g0) / slope);
        }
      if (shape.shape() == Shape::sphere)
        {
          // |p + a d| = r + s level, p = x - c: the first root of
          // |d|^2 a^2 + 2 (p.d) a + |p|^2 - rho^2 = 0 on the body's side.
          const Tensor<1, dim> p  = x - frame.centre;
          const double         r  = p.norm() - side * g0;
          const double         rt = r + side * level;
          const double         A = d * d, B = p * d, C = p * p - rt * rt;
          const double         discriminant = B * B - A * C;
          if (side > 0.)
            {
              // Outside: |p| > rt; the distance falls only while B < 0.
              if (B >= 0. || discriminant <= 0.)
                return 1.;
              return std::min(1., (-B - std::sqrt(discriminant)) / A);
            }
          // Inside: |p| < rt; the segment leaves the ball at the larger root.
          return std::min(1., (-B + std::sqrt(std::max(discriminant, 0.))) / A);
        }
      double alpha = 0.;
      for (unsigned int advance = 0; advance < 1000; ++advance)
        {
          const double g    = gap_value(x + alpha * d, t);
          const double step = (g - level) / length;
          if (!(step > 1e-12))
            break;
          alpha += step;
          if (alpha >= 1.)
            return 1.;
        }
      return alpha;
    }



    template <int dim>
    bool
    ObstacleSweep<dim>::moves() const
    {
      for (unsigned int j = 0; j < translation.size(); ++j)
        if (translation[j] > 0. || angle[j] > 0.)
          return true;
      return false;
    }



    namespace
    {
      /// The margin of ObstacleSweep's bounds over the chords of its
      /// sub-intervals (which Obstacle::sweep() refines to 1 %).
      constexpr double sweep_margin = 1.1;
    } // namespace



    template <int dim>
    double
    ObstacleSweep<dim>::path(const unsigned int j, const Point<dim> &x) const
    {
      return translation[j] +
             angle[j] * ((x - placements[j].centre).norm() + translation[j]);
    }



    template <int dim>
    double
    ObstacleSweep<dim>::motion_bound(const Point<dim> &x,
                                     const double      ta,
                                     const double      tb) const
    {
      double bound = 0.;
      for (unsigned int j = 0; j + 1 < times.size(); ++j)
        {
          const double a = std::max(ta, times[j]),
                       b = std::min(tb, times[j + 1]);
          if (!(b > a))
            continue;
          bound += path(j, x) * (b - a) / (times[j + 1] - times[j]);
        }
      return sweep_margin * bound;
    }



    template <int dim>
    double
    ObstacleSweep<dim>::advance(const Point<dim> &x,
                                const double      ta,
                                const double      allowed,
                                const double      own_speed) const
    {
      double       t         = ta;
      double       remaining = allowed;
      unsigned int j =
        std::upper_bound(times.begin(), times.end(), ta) - times.begin();
      j = (j == 0 ? 0 : j - 1);
      for (; j + 1 < times.size(); ++j)
        {
          const double end = times[j + 1];
          if (!(end > t))
            continue;
          const double speed =
            sweep_margin * path(j, x) / (times[j + 1] - times[j]) + own_speed;
          if (speed * (end - t) <= remaining)
            {
              remaining -= speed * (end - t);
              t = end;
              continue;
            }
          return t + remaining / speed;
        }
      return times.back();
    }



    template <int dim>
    double
    Obstacle<dim>::turn_angle(const Placement<dim> &a,
                              const Placement<dim> &b) const
    {
      const Shape kind = shape.shape();
      if (kind == Shape::sphere)
        return 0.;
      if (dim == 3 && kind != Shape::box && kind != Shape::gear)
        {
          // The axis z of the frame in the world, at a and at b.
          Tensor<1, dim> za, zb;
          for (unsigned int i = 0; i < dim; ++i)
            {
              za[i] = a.rotation[i][dim - 1];
              zb[i] = b.rotation[i][dim - 1];
            }
          double cross = 0.;
          if constexpr (dim == 3)
            cross = cross_product_3d(za, zb).norm();
          return std::atan2(cross, za * zb);
        }
      // The angle of Q = R_b R_a^T: in 2D atan2(Q_10, Q_00); in 3D from
      // tr Q = 1 + 2 cos(angle) and |axial(Q - Q^T)| = 2 sin(angle).
      const Tensor<2, dim> Q = b.rotation * transpose(a.rotation);
      if (dim == 2)
        return std::abs(std::atan2(Q[1][0], Q[0][0]));
      const double s = std::sqrt(Utilities::fixed_power<2>(Q[2][1] - Q[1][2]) +
                                 Utilities::fixed_power<2>(Q[0][2] - Q[2][0]) +
                                 Utilities::fixed_power<2>(Q[1][0] - Q[0][1]));
      return std::atan2(s, trace(Q) - 1.);
    }



    template <int dim>
    ObstacleSweep<dim>
    Obstacle<dim>::sweep(const double t0,
                         const double t1,
                         const double radius,
                         const double tolerance) const
    {
      ObstacleSweep<dim> result;
      const auto         at = [&](const double t) {
        return motion ? motion(t) : Placement<dim>();
      };
      result.times.push_back(t0);
      result.placements.push_back(at(t0));
      if (!motion)
        {
          result.times.push_back(t1);
          result.placements.push_back(Placement<dim>());
          result.translation.push_back(0.);
          result.angle.push_back(0.);
          return result;
        }
      const auto path = [&](const Placement<dim> &a, const Placement<dim> &b) {
        return (b.centre - a.centre).norm() + turn_angle(a, b) * radius;
      };
      // Depth-first, left to right: the leaves come in the order of time.
      const std::function<void(double,
                               const Placement<dim> &,
                               double,
                               const Placement<dim> &,
                               unsigned int)>
        refine = [&](const double          a,
                     const Placement<dim> &pa,
                     const double          b,
                     const Placement<dim> &pb,
                     const unsigned int    depth) {
          if (depth < 12)
            {
              const double         m  = 0.5 * (a + b);
              const Placement<dim> pm = at(m);
              if (depth < 2 || turn_angle(pa, pb) > 0.25 * M_PI ||
                  path(pa, pm) + path(pm, pb) > 1.01 * path(pa, pb) + tolerance)
                {
                  refine(a, pa, m, pm, depth + 1);
                  refine(m, pm, b, pb, depth + 1);
                  return;
                }
            }
          result.times.push_back(b);
          result.placements.push_back(pb);
          result.translation.push_back((pb.centre - pa.centre).norm());
          result.angle.push_back(turn_angle(pa, pb));
        };
      // A copy: the vector the reference would point into grows.
      const Placement<dim> first = result.placements[0];
      refine(t0, first, t1, at(t1), 0);
      return result;
    }



    template <int dim>
    std::vector<Point<dim>>
    Obstacle<dim>::frame_core_points() const
    {
      std::vector<Point<dim>> points;
      if (side < 0. || shape.shape() == Shape::half_space)
        return points;
      const ShapeSizes<dim> &s = shape.sizes();
      // A point at distance r from the axis (in the direction of angle a
      // about it in 3D; y_0 = r in 2D, where a is 0 or pi) at height z.
      const auto at = [](const double r, const double a, const double z) {
        Point<dim> y;
        y[0] = r * std::cos(a);
        if (dim == 3)
          y[1] = r * std::sin(a);
        y[dim - 1] = z;
        return y;
      };
      // A circle of radius r about the axis at height z: eight points in
      // 3D, the two of the section in 2D.
      const auto ring = [&](const double r, const double z) {
        const unsigned int n = (dim == 3 ? 8 : 2);
        for (unsigned int i = 0; i < n; ++i)
          points.push_back(at(r, 2. * M_PI * i / n, z));
      };
      // The origin and, where positive, the points +-z of the axis.
      const auto axis = [&](const double z) {
        points.push_back(Point<dim>());
        if (z > 0.)
          {
            points.push_back(at(0., 0., z));
            points.push_back(at(0., 0., -z));
          }
      };
      switch (shape.shape())
        {
          case Shape::half_space:
            break;
          case Shape::sphere:
            points.push_back(Point<dim>());
            break;
            case Shape::box: {
              double smallest = std::numeric_limits<double>::infinity();
              for (unsigned int i = 0; i < dim; ++i)
                smallest = std::min(smallest, s.half_sizes[i]);
              points.push_back(Point<dim>());
              for (unsigned int corner = 0; corner < (1u << dim); ++corner)
                {
                  Point<dim> y;
                  for (unsigned int i = 0; i < dim; ++i)
                    y[i] = ((corner >> i) & 1 ? 1. : -1.) *
                           (s.half_sizes[i] - smallest);
                  if (std::find(points.begin(), points.end(), y) ==
                      points.end())
                    points.push_back(y);
                }
              break;
            }
          case Shape::cylinder:
            // A long one's axis, a flat one's middle disc.
            axis(s.half_length - std::min(s.radius, s.half_length));
            if (s.radius > s.half_length)
              ring(s.radius - s.half_length, 0.);
            break;
          case Shape::capsule:
            axis(s.half_length);
            break;
            case Shape::pipe: {
              const double wall = 0.5 * (s.radius - s.inner_radius);
              const double z    = s.half_length - std::min(wall, s.half_length);
              ring(s.inner_radius + wall, 0.);
              if (z > 0.)
                {
                  ring(s.inner_radius + wall, z);
                  ring(s.inner_radius + wall, -z);
                }
              break;
            }
          case Shape::torus:
            ring(s.major_radius, 0.);
            break;
          case Shape::gear:
            if (dim == 2)
              points.push_back(Point<dim>());
            else
              axis(s.half_length -
                   std::min(s.radius - s.tooth_height, s.half_length));
            break;
        }
      return points;
    }



    template <int dim>
    std::vector<Point<dim>>
    Obstacle<dim>::core_points(const double t) const
    {
      std::vector<Point<dim>> points = frame_core_points();
      if (points.empty())
        return points;
      const Placement<dim> frame = placement(t);
      for (Point<dim> &y : points)
        y = frame.centre + frame.rotation * y;
      return points;
    }



    template <int dim>
    double
    Obstacle<dim>::thickness() const
    {
      const ShapeSizes<dim> &s        = shape.sizes();
      const double           infinite = std::numeric_limits<double>::infinity();
      const double           R = s.radius, A = s.tooth_height;
      const double           n            = s.teeth;
      const bool             body_outside = (side > 0.);
      switch (shape.shape())
        {
          case Shape::half_space:
            return infinite;
          case Shape::sphere:
          case Shape::capsule:
            return body_outside ? R : infinite;
            case Shape::box: {
              double smallest = infinite;
              for (unsigned int i = 0; i < dim; ++i)
                smallest = std::min(smallest, s.half_sizes[i]);
              return body_outside ? smallest : infinite;
            }
          case Shape::cylinder:
            return body_outside ? std::min(R, s.half_length) : infinite;
          case Shape::pipe:
            // The wall's half thickness; inside, the bore.
            if (body_outside)
              return std::min(0.5 * (R - s.inner_radius), s.half_length);
            return s.inner_radius > 0. ? s.inner_radius : infinite;
          case Shape::torus:
            // The tube; inside it, the hole of the ring.
            return body_outside ? R : s.major_radius - R;
            case Shape::gear: {
              // A tooth's tip, its width at the root circle and the
              // disc within the roots; inside, the gaps between teeth.
              const double root = R - A, tip = R + A;
              const double width = M_PI * root / (2. * n);
              double       curvature_radius =
                body_outside ?
                        tip * tip / (tip + A * n * n) :
                        (A * n * n > root ? root * root / (A * n * n - root) :
                                            infinite);
              double smallest = std::min(curvature_radius, width);
              if (body_outside)
                smallest = std::min(smallest, root);
              if (dim == 3 && body_outside)
                smallest = std::min(smallest, s.half_length);
              return smallest;
            }
        }
      return 0.;
    }



    namespace
    {
      /// The profile of a shape of revolution in (rho, z), as polylines.
      template <int dim>
      std::vector<std::vector<std::array<double, 2>>>
      profile(const Shape shape, const ShapeSizes<dim> &s)
      {
        const unsigned int                 n = 24;
        std::vector<std::array<double, 2>> line;
        const auto                         arc = [&](const double rho0,
                             const double z0,
                             const double r,
                             const double from,
                             const double to) {
          for (unsigned int k = 0; k <= n; ++k)
            {
              const double a = from + (to - from) * k / n;
              line.push_back({{rho0 + r * std::cos(a), z0 + r * std::sin(a)}});
            }
        };
        switch (shape)
          {
            case Shape::sphere:
              arc(0., 0., s.radius, -0.5 * M_PI, 0.5 * M_PI);
              break;
            case Shape::cylinder:
              line = {{{0., -s.half_length}},
                      {{s.radius, -s.half_length}},
                      {{s.radius, s.half_length}},
                      {{0., s.half_length}}};
              break;
            case Shape::pipe:
              line = {{{s.inner_radius, -s.half_length}},
                      {{s.radius, -s.half_length}},
                      {{s.radius, s.half_length}},
                      {{s.inner_radius, s.half_length}},
                      {{s.inner_radius, -s.half_length}}};
              break;
            case Shape::capsule:
              arc(0., -s.half_length, s.radius, -0.5 * M_PI, 0.);
              arc(0., s.half_length, s.radius, 0., 0.5 * M_PI);
              break;
            case Shape::torus:
              arc(s.major_radius, 0., s.radius, 0., 2. * M_PI);
              break;
            default:
              break;
          }
        return {line};
      }
    } // namespace



    template <int dim>
    SurfaceMesh<dim>
    Obstacle<dim>::surface(const double      t,
                           const Point<dim> &focus,
                           const double      extent) const
    {
      SurfaceMesh<dim>       mesh;
      const Placement<dim>   frame = placement(t);
      const ShapeSizes<dim> &s     = shape.sizes();
      // Points in the frame, mapped to the world at the end.
      std::vector<Point<dim>> local;
      const auto              add = [&](const Point<dim> &p) {
        local.push_back(p);
        return static_cast<unsigned int>(local.size() - 1);
      };
      if (shape.shape() == Shape::half_space)
        {
          // The foot of the focus on the plane z = 0, in the frame.
          Point<dim> c(transpose(frame.rotation) * (focus - frame.centre));
          c[dim - 1] = 0.;
          if (dim == 2)
            {
              Point<dim> a = c, b = c;
              a[0] -= extent;
              b[0] += extent;
              mesh.cells.push_back({{add(a), add(b)}});
            }
          else
            {
              unsigned int corner[4];
              for (unsigned int k = 0; k < 4; ++k)
                {
                  Point<dim> p = c;
                  p[0] += (k == 1 || k == 2 ? extent : -extent);
                  p[1] += (k >= 2 ? extent : -extent);
                  corner[k] = add(p);
                }
              std::array<unsigned int, dim> t0, t1;
              t0[0] = corner[0], t0[1] = corner[1], t0[dim - 1] = corner[2];
              t1[0] = corner[0], t1[1] = corner[2], t1[dim - 1] = corner[3];
              mesh.cells.push_back(t0);
              mesh.cells.push_back(t1);
            }
        }
      else if (shape.shape() == Shape::box)
        {
          // The 2^dim corners; the faces as segments or two triangles.
          std::vector<unsigned int> corner(1u << dim);
          for (unsigned int k = 0; k < corner.size(); ++k)
            {
              Point<dim> p;
              for (unsigned int i = 0; i < dim; ++i)
                p[i] = ((k >> i) & 1u ? 1. : -1.) * s.half_sizes[i];
              corner[k] = add(p);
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
        }
      else if (shape.shape() == Shape::gear)
        {
          // The profile at 24 points per tooth (at least 96); in 3D its
          // extrusion and the two caps as fans about the axis (the profile
          // is star-shaped about it).
          const unsigned int      m = std::max(96u, 24u * s.teeth);
          std::vector<Point<dim>> outline(m);
          for (unsigned int k = 0; k < m; ++k)
            {
              const double a = 2. * M_PI * k / m;
              const double r =
                s.radius + s.tooth_height * std::cos(s.teeth * a);
              outline[k][0] = r * std::cos(a);
              outline[k][1] = r * std::sin(a);
            }
          if (dim == 2)
            for (unsigned int k = 0; k < m; ++k)
              {
                std::array<unsigned int, dim> c;
                c[0]       = add(outline[k]);
                c[dim - 1] = add(outline[(k + 1) % m]);
                mesh.cells.push_back(c);
              }
          else
            {
              const unsigned int first = local.size();
              for (const double z : {-s.half_length, s.half_length})
                for (Point<dim> q : outline)
                  {
                    q[dim - 1] = z;
                    add(q);
                  }
              unsigned int centre[2];
              for (unsigned int side = 0; side < 2; ++side)
                {
                  Point<dim> c;
                  c[dim - 1]   = (side == 0 ? -1. : 1.) * s.half_length;
                  centre[side] = add(c);
                }
              for (unsigned int k = 0; k < m; ++k)
                {
                  const unsigned int            kn = (k + 1) % m;
                  const unsigned int            a = first + k, b = first + kn;
                  std::array<unsigned int, dim> t0, t1, c0, c1;
                  t0[0] = a, t0[1 % dim] = b, t0[dim - 1] = b + m;
                  t1[0] = a, t1[1 % dim] = b + m, t1[dim - 1] = a + m;
                  c0[0] = centre[0], c0[1 % dim] = b, c0[dim - 1] = a;
                  c1[0] = centre[1], c1[1 % dim] = a + m, c1[dim - 1] = b + m;
                  for (const auto &c : {t0, t1, c0, c1})
                    mesh.cells.push_back(c);
                }
            }
        }
      else
        for (const auto &line : profile<dim>(shape.shape(), s))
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
                // Turned about the axis: a grid of profile points by sector.
                const unsigned int sectors = 48;
                const unsigned int first   = local.size();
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
      for (const auto &p : local)
        mesh.points.push_back(frame.centre + frame.rotation * p);
      return mesh;
    }



    double
    barrier(const double s)
    {
      if (!(s > 0.))
        return std::numeric_limits<double>::infinity();
      if (s >= 1.)
        return 0.;
      return -(s - 1.) * (s - 1.) * std::log(s);
    }



    double
    barrier_derivative(const double s)
    {
      if (s >= 1.)
        return 0.;
      return (1. - s) * (2. * std::log(s) - 1. / s + 1.);
    }



    double
    barrier_second_derivative(const double s)
    {
      if (s >= 1.)
        return 0.;
      return 1. / (s * s) + 2. / s - 2. * std::log(s) - 3.;
    }



    template class ShapeDistance<2>;
    template class ShapeDistance<3>;
    template class Obstacle<2>;
    template class Obstacle<3>;
    template struct ObstacleSweep<2>;
    template struct ObstacleSweep<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
