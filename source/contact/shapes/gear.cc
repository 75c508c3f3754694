// The gear: a smooth gear whose radius varies with the polar angle a of
// the (y_0, y_1) plane as r(a) = Radius + Tooth height cos(Teeth a),
// extruded to |z| <= Half length in 3D. In 2D the gear is its profile in
// the plane (its axis is normal to it), not a section through the axis.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/shape.templates.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <type_traits>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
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
       * The gear's sampled angles a_k = k h, h = 2 pi / samples (16 per
       * tooth, at least 64), with cos and sin of a_k and of n a_k: the
       * samples of every distance read them instead of calling cos and sin.
       */
      struct GearSamples
      {
        GearSamples(const unsigned int teeth)
          : n(std::max(64u, 16u * teeth))
          , h(2. * M_PI / n)
        {
          for (unsigned int k = 0; k < n; ++k)
            {
              c.push_back(std::cos(k * h));
              s.push_back(std::sin(k * h));
              cn.push_back(std::cos(teeth * (k * h)));
              sn.push_back(std::sin(teeth * (k * h)));
            }
        }

        unsigned int        n;
        double              h;
        std::vector<double> c, s, cn, sn;
      };



      /// cos and sin of n a from those of a: (c + i s)^n by squaring
      /// (about log2 n complex products; its round-off, a few n ulp, is
      /// that of evaluating cos(n a) at the rounded n a).
      inline void
      multiple_angle(const double       c,
                     const double       s,
                     const unsigned int n,
                     double            &cn,
                     double            &sn)
      {
        double       rc = 1., rs = 0., bc = c, bs = s;
        unsigned int k = n;
        while (true)
          {
            if (k & 1u)
              {
                const double t = rc * bc - rs * bs;
                rs             = rc * bs + rs * bc;
                rc             = t;
              }
            k >>= 1;
            if (k == 0)
              break;
            const double t = bc * bc - bs * bs;
            bs             = 2. * bc * bs;
            bc             = t;
          }
        cn = rc;
        sn = rs;
      }



      /**
       * The signed distance of the point p of the plane to the gear's
       * profile C(a) = r(a) (cos a, sin a): the nearest angle in doubles
       * (samples, then Newton safeguarded by the bracket of the best
       * sample, on f(a) = |p - C(a)|^2 / 2), then one Newton step in
       * Number (see Gear). Negative inside (|p| < r(polar angle of
       * p): the profile is star-shaped about the centre). One cos and sin
       * per Newton iteration: those of n a follow from them
       * (multiple_angle()), the samples' from the table.
       */
      template <typename Number>
      Number
      gear_distance(const Number      *p,
                    const double       R,
                    const double       A,
                    const unsigned int teeth,
                    const GearSamples &table)
      {
        using std::cos;
        using std::sin;
        const double n  = teeth;
        const double px = ShapeTools::scalar(p[0]),
                     py = ShapeTools::scalar(p[1]);
        // f_a and f_aa at the angle a, in doubles.
        const auto derivatives =
          [&](const double a, double &f, double &fa, double &faa) {
            const double c = std::cos(a), s = std::sin(a);
            double       cn, sn;
            multiple_angle(c, s, teeth, cn, sn);
            const double r = R + A * cn, dr = -A * n * sn,
                         ddr = -A * n * n * cn;
            const double ex = px - r * c, ey = py - r * s;
            const double tx = dr * c - r * s, ty = dr * s + r * c;
            const double kx = ddr * c - 2. * dr * s - r * c,
                         ky = ddr * s + 2. * dr * c - r * s;
            f               = 0.5 * (ex * ex + ey * ey);
            fa              = -(ex * tx + ey * ty);
            faa             = tx * tx + ty * ty - (ex * kx + ey * ky);
          };
        const long   samples = table.n;
        const double h       = table.h;
        // The profile's point on p's own ray, at the polar angle phi, is
        // |rho - r(phi)| =: d0 away, and a point C(a) is at least rho
        // sin|a - phi| away (|a - phi| < pi/2; rho beyond): the nearest
        // point lies within asin(d0/rho) of phi. Only the samples of that
        // window are taken (a few for a point near the teeth instead of
        // 16 per tooth), with phi itself among them.
        const double rho = std::hypot(px, py), phi = std::atan2(py, px);
        double best = 0., best_f = std::numeric_limits<double>::infinity();
        double lo = 0., hi = 0.;
        long   first = 0, last = samples - 1;
        double d0 = 0., r_phi = R + A;
        if (rho > 0.)
          {
            double r, dr, ddr;
            gear_radius(R, A, n, phi, r, dr, ddr);
            r_phi = r;
            d0    = std::abs(rho - r);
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
        if (!window || last - first + 1 >= samples)
          {
            first = 0;
            last  = samples - 1;
          }
        long k = ((first % samples) + samples) % samples;
        for (long j = first; j <= last; ++j, k = (k + 1 == samples ? 0 : k + 1))
          {
            const double r  = R + A * table.cn[k];
            const double ex = px - r * table.c[k], ey = py - r * table.s[k];
            const double f = 0.5 * (ex * ex + ey * ey);
            if (f < best_f)
              {
                best_f = f;
                best   = j * h;
              }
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
        double f = 0., fa = 0., faa = 0.;
        // f_a at the bracket's ends once evaluated there (NaN: not yet).
        double fa_lo = std::numeric_limits<double>::quiet_NaN(), fa_hi = fa_lo;
        unsigned int small_steps = 0;
        for (unsigned int iteration = 0; iteration < 100; ++iteration)
          {
            derivatives(a, f, fa, faa);
            if (fa > 0.)
              {
                hi    = a;
                fa_hi = fa;
              }
            else if (fa < 0.)
              {
                lo    = a;
                fa_lo = fa;
              }
            else
              break;
            double next = lo - 1.;
            if (faa > 0.)
              {
                const double newton = -fa / faa;
                // Converged: the step is below the angle's round-off (a
                // + newton would not leave a, which is one of the bracket's
                // ends, and the fallback below would jump away from it).
                if (std::abs(newton) <= 1e-15 * (1. + std::abs(a)))
                  break;
                next = a + newton;
              }
            // Where Newton leaves the bracket (f_aa <= 0 beyond a centre of
            // curvature, or an overshoot): the secant of f_a through the
            // bracket's ends once both are known, else bisection. (Bisection
            // alone took 30 to 45 halvings for a tenth of the points.)
            if (!(next > lo && next < hi) && fa_lo < 0. && fa_hi > 0.)
              next = lo - fa_lo * (hi - lo) / (fa_hi - fa_lo);
            if (!(next > lo && next < hi))
              next = 0.5 * (lo + hi);
            const double step = std::abs(next - a);
            a                 = next;
            // At round-off: a step of 1e-15, or, where f_a's noise keeps
            // the steps above that, three steps below 1e-12 (convergence is
            // quadratic: the angle is then at its noise).
            small_steps =
              (step <= 1e-12 * (1. + std::abs(a)) ? small_steps + 1 : 0);
            if (step <= 1e-15 * (1. + std::abs(a)) || small_steps >= 3 ||
                hi - lo <= 1e-15 * (1. + std::abs(a)))
              break;
          }
        // f_aa's sign (below) is that of the last evaluation: at a (the
        // converged exit) or at most a round-off step from it.
        const bool inside = rho < r_phi;
        if constexpr (std::is_same_v<Number, double>)
          {
            // The value alone: the angle has converged, one more step
            // would move it by round-off.
            const double c = std::cos(a), s = std::sin(a);
            double       cn, sn;
            multiple_angle(c, s, teeth, cn, sn);
            const double r = R + A * cn;
            const double d = std::hypot(px - r * c, py - r * s);
            return inside ? -d : d;
          }
        // The step in Number, where f_aa > 0 (off the profile's centres of
        // curvature, where the nearest point is not unique).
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
        const Number e[2] = {p[0] - r * cos(angle), p[1] - r * sin(angle)};
        const Number d    = ShapeTools::norm(e, 2);
        return inside ? -d : d;
      }
    } // namespace



    /**
     * The gear has no closed form: its profile's nearest point is found by
     * sampling the polar angle (16 samples per tooth, at least 64) and a
     * safeguarded Newton iteration on the squared distance, to round-off.
     * The derivatives then come from one more Newton step taken in the
     * automatic-differentiation numbers: at a converged angle a*, the step
     * a* - f_a / f_aa has the derivative -f_ax / f_aa of the nearest angle
     * (the implicit function theorem), so the distance's gradient and
     * Hessian are exact (the Hessian includes the profile's curvature).
     */
    template <int dim>
    class Gear : public ShapeModel<Gear<dim>, dim>
    {
    public:
      static constexpr const char *shape_name = "gear";

      explicit Gear(const ShapeSizes &sizes)
        : radius(sizes.positive("Radius", shape_name))
        , tooth_height(sizes.number("Tooth height"))
        , half_length(dim == 3 ? sizes.positive("Half length", shape_name) : 0.)
      {
        const double n = sizes.number("Teeth");
        if (!(n >= 1.) || n != std::floor(n) || !(n <= 1e6))
          throw InputError(sizes.path("Teeth") +
                           ": a gear needs a whole number of teeth, at "
                           "least one.");
        teeth   = static_cast<unsigned int>(n);
        samples = std::make_shared<const GearSamples>(teeth);
        if (!(tooth_height >= 0.) || !(tooth_height < radius))
          throw InputError(sizes.path("Tooth height") +
                           ": the tooth height of a gear must lie in "
                           "[0, radius).");
      }

      static std::vector<SizeEntry>
      size_entries(const unsigned int dim_)
      {
        std::vector<SizeEntry> entries{
          ShapeTools::length_entry("Radius", "1", "(m)"),
          ShapeTools::length_entry("Tooth height",
                                   "0.1",
                                   "the amplitude of the radius (m), below "
                                   "Radius"),
          {"Teeth",
           "12",
           "12",
           std::make_shared<Patterns::Integer>(1, 1000),
           "the number of teeth"}};
        if (dim_ == 3)
          entries.push_back(
            ShapeTools::length_entry("Half length", "1", "(m)"));
        return entries;
      }

      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const
      {
        using std::abs;
        const Number d =
          gear_distance(y, radius, tooth_height, teeth, *samples);
        if (dim == 2)
          return d;
        // The extrusion of the profile: a box in (d, z).
        const Number q[2] = {d, abs(y[dim - 1]) - half_length};
        return ShapeTools::box_distance(q, 2);
      }

      double
      size() const override
      {
        return std::max(radius + tooth_height, dim == 3 ? half_length : 0.);
      }

      /// The centre (2D); the axis inset by the root radius (3D).
      std::vector<Point<dim>>
      core_points() const override
      {
        if (dim == 2)
          return {Point<dim>()};
        std::vector<Point<dim>> points;
        ShapeTools::axis<dim>(half_length -
                                std::min(radius - tooth_height, half_length),
                              points);
        return points;
      }

      /// A tooth's tip, its width at the root circle and the disc within
      /// the roots; inside, the gaps between teeth.
      double
      thickness(const bool body_outside) const override
      {
        const double infinite = std::numeric_limits<double>::infinity();
        const double R = radius, A = tooth_height, n = teeth;
        const double root = R - A, tip = R + A;
        const double width = M_PI * root / (2. * n);
        const double curvature_radius =
          body_outside ?
            tip * tip / (tip + A * n * n) :
            (A * n * n > root ? root * root / (A * n * n - root) : infinite);
        double smallest = std::min(curvature_radius, width);
        if (body_outside)
          smallest = std::min(smallest, root);
        if (dim == 3 && body_outside)
          smallest = std::min(smallest, half_length);
        return smallest;
      }

      SurfaceMesh<dim>
      surface(const Point<dim> &, const double) const override
      {
        SurfaceMesh<dim> mesh;
        const auto       add = [&](const Point<dim> &p) {
          mesh.points.push_back(p);
          return static_cast<unsigned int>(mesh.points.size() - 1);
        };
        // The profile at 24 points per tooth (at least 96); in 3D its
        // extrusion and the two caps as fans about the axis (the profile
        // is star-shaped about it).
        const unsigned int      m = std::max(96u, 24u * teeth);
        std::vector<Point<dim>> outline(m);
        for (unsigned int k = 0; k < m; ++k)
          {
            const double a = 2. * M_PI * k / m;
            const double r = radius + tooth_height * std::cos(teeth * a);
            outline[k][0]  = r * std::cos(a);
            outline[k][1]  = r * std::sin(a);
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
            const unsigned int first = mesh.points.size();
            for (const double z : {-half_length, half_length})
              for (Point<dim> q : outline)
                {
                  q[dim - 1] = z;
                  add(q);
                }
            unsigned int centre[2];
            for (unsigned int side = 0; side < 2; ++side)
              {
                Point<dim> c;
                c[dim - 1]   = (side == 0 ? -1. : 1.) * half_length;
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
        return mesh;
      }

    private:
      double       radius;
      double       tooth_height;
      double       half_length;
      unsigned int teeth = 1;
      /// Shared by the copies of the shape (its placements).
      std::shared_ptr<const GearSamples> samples;
    };

    INVERTIBLE_ELASTICITY_REGISTER_SHAPE(
      Gear,
      "gear: the disc rho < Radius + Tooth height cos(Teeth a), a the polar "
      "angle, extruded to |z| < Half length (in 2D its profile in the "
      "plane).")
  } // namespace Contact
} // namespace InvertibleElasticity
