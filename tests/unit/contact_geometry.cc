// The contact geometry of issue 19 (source/contact/obstacle.cc and the
// shapes of source/contact/shapes/): the obstacles' signed distances, the IPC
// barrier and the feasible step.
//
// 1. Every shape in 2D and 3D at random points away from its singular sets:
//    the gradient and Hessian against central differences of the value and
//    of the gradient; |grad phi| = 1; the point y - phi grad phi lies on the
//    surface (phi = 0 there: phi is the distance, not just a level set);
//    inside points have phi < 0; |phi(a) - phi(b)| <= |a - b| (1-Lipschitz).
//    A wrong sign, a factor or a wrong branch of a closed form fails one of
//    these. The gear (no closed form: a nearest-point search) is held to
//    the same checks, and its distance to a brute-force search over 2^16
//    points of its profile, near it, far, near its centre and on it.
// 2. A moving, rotated obstacle: the gap's derivatives in world
//    coordinates against differences, the side (a body inside a sphere),
//    and the velocity of a material point against the closed form
//    dc/dt + omega x (x - c).
// 3. The barrier: b, b', b'' against differences, b = b' = b'' = 0 at
//    s = 1 (C2), b' < 0 < b'' on (0, 1), b = +inf for s <= 0.
// 4. The feasible step of moved and turned obstacles: the closed forms of
//    the half-space and the sphere (from outside and from inside) land on
//    the level (1 - c) g0; the
//    conservative advancement of the other shapes is feasible on the whole
//    segment and tight; a capsule of zero length agrees with the sphere's
//    closed form; a long step through a thin box stops before it although
//    both ends of the segment are outside.
// 5. The registry (every check here runs over every registered shape):
//    each shape made from its own declared size entries alone, at their
//    defaults (a shape reading a size it does not declare fails); an
//    unknown shape and sizes that make no shape are refused naming the
//    entry.
// 6. The surfaces drawn for the output, of a moved and turned obstacle:
//    every point on the surface (gap 0), every index valid.
// 7. The sweep of a moving obstacle over a step (continuous collision):
//    every shape, on both sides, on a screw motion (constant velocity and
//    angular velocity, 1.5 rad in the step about an oblique axis): the
//    samples span the step in order, no sub-interval turns by more than
//    pi/4; at random points and sub-spans the gap changes by no more than
//    motion_bound() (the gap is 1-Lipschitz in the obstacle's motion: a
//    shape credited with a symmetry it lacks, or a bound that misses the
//    turn, fails it); advance() stays within its budget and uses it up
//    unless it reaches the step's end; a sphere spinning about its centre
//    and a 3D cylinder spinning about its own axis do not move (bound 0),
//    a box spinning does; the thickness of each solid is positive; every
//    shape declares the rotations its distance is invariant under (found
//    at random points), no more and no fewer.
// 8. Continuous collision of a point against a moving facet (a segment in
//    2D, a triangle in 3D; source/contact/ccd.cc) and the obstacles' core
//    points: a point through a resting facet at the closed-form time, a
//    facet moving onto a resting point, near misses beside an edge, a
//    point moving within the facet's line (the degenerate polynomial);
//    random linear motions against a brute-force search (the determinant
//    evaluated from the positions at 2^14 times, bisected where it
//    changes sign): an expansion of the polynomial with a wrong term, or
//    a missed root, fails it. Every shape's core points lie inside its
//    solid at a depth of at least its thickness (in the moved frame);
//    none where the solid is unbounded.

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/ccd.h>
#include <invertible_elasticity/contact/obstacle.h>
#include <invertible_elasticity/contact/shape.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <tuple>
#include <vector>

#include "../tests.h"

using namespace dealii;
using namespace InvertibleElasticity;
using namespace InvertibleElasticity::Contact;

namespace
{
  Testing::Random random_numbers(20261221);

  double
  uniform(const double a, const double b)
  {
    return a + (b - a) * random_numbers.uniform();
  }

  /// A seed of its own for each shape and check (FNV-1a of the names):
  /// a new shape adds its lines to the output and leaves the others'.
  void
  reseed(const std::string &shape, const std::string &check, const int dim)
  {
    std::uint64_t hash = 1469598103934665603ull;
    for (const char c : shape + "/" + check + "/" + std::to_string(dim))
      hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    random_numbers = Testing::Random(hash);
  }

  /// The sizes of the tests' shapes (each takes those it uses).
  template <int dim>
  ShapeSizes
  sizes()
  {
    ShapeSizes s("Contact/Obstacle 1");
    s.set("Radius", 0.7);
    s.set("Inner radius", 0.4);
    s.set("Major radius", 1.1);
    s.set("Half length", 0.9);
    std::vector<double> half_sizes;
    for (unsigned int i = 0; i < dim; ++i)
      half_sizes.push_back(0.5 + 0.2 * i);
    s.set("Half sizes", half_sizes);
    s.set("Teeth", 8.);
    s.set("Tooth height", 0.1);
    return s;
  }

  /// Every registered shape: a new one is held to every check here.
  std::vector<std::string>
  registered_shapes()
  {
    std::vector<std::string> names;
    for (const auto &entry : ShapeRegistry::entries())
      names.push_back(entry.name);
    return names;
  }

  const std::vector<std::string> shapes = registered_shapes();

  template <int dim>
  std::shared_ptr<const Shape<dim>>
  make(const std::string &name, const ShapeSizes &s = sizes<dim>())
  {
    return ShapeRegistry::create<dim>(name, s);
  }

  /// Whether a point is near a set where the distance is not twice
  /// differentiable (medial surfaces, axis, edges' normal cones are fine):
  /// such points are skipped by the derivative checks.
  template <int dim>
  bool
  near_singular(const Shape<dim> &phi, const Point<dim> &y)
  {
    // Differences of the gradient over a small ball: a jump means a kink
    // (a medial surface) within it.
    const double             h = 1e-3;
    const DistanceValue<dim> c = phi.evaluate(y);
    for (unsigned int i = 0; i < dim; ++i)
      for (const double sign : {-1., 1.})
        {
          Point<dim> z = y;
          z[i] += sign * h;
          if ((phi.evaluate(z).gradient - c.gradient).norm() > 0.1)
            return true;
        }
    return false;
  }

  template <int dim>
  void
  check_shapes()
  {
    auto &out = Testing::output();
    out << "1. Shapes in " << dim << "D" << std::endl;
    for (const std::string &shape : shapes)
      {
        reseed(shape, "shapes", dim);
        const auto        made = make<dim>(shape);
        const Shape<dim> &phi  = *made;
        double gradient_error = 0., hessian_error = 0., unit_error = 0.,
               projection_error = 0., lipschitz = 0.;
        unsigned int inside = 0, checked = 0;
        bool         inside_negative = true;
        for (unsigned int n = 0; n < 400; ++n)
          {
            Point<dim> y;
            for (unsigned int i = 0; i < dim; ++i)
              y[i] = uniform(-2., 2.);
            const DistanceValue<dim> v = phi.evaluate(y);
            if (std::abs(v.value - phi.value(y)) > 1e-15)
              inside_negative = false;
            // Lipschitz against another random point.
            Point<dim> w;
            for (unsigned int i = 0; i < dim; ++i)
              w[i] = uniform(-2., 2.);
            lipschitz =
              std::max(lipschitz,
                       std::abs(phi.value(y) - phi.value(w)) / (y - w).norm());
            if (near_singular(phi, y))
              continue;
            ++checked;
            if (v.value < 0.)
              ++inside;
            const double h = 1e-6;
            for (unsigned int i = 0; i < dim; ++i)
              {
                Point<dim> a = y, b = y;
                a[i] += h;
                b[i] -= h;
                gradient_error =
                  std::max(gradient_error,
                           std::abs((phi.value(a) - phi.value(b)) / (2. * h) -
                                    v.gradient[i]));
                const Tensor<1, dim> dg =
                  (phi.evaluate(a).gradient - phi.evaluate(b).gradient) /
                  (2. * h);
                for (unsigned int j = 0; j < dim; ++j)
                  hessian_error =
                    std::max(hessian_error, std::abs(dg[j] - v.hessian[i][j]));
              }
            unit_error = std::max(unit_error, std::abs(v.gradient.norm() - 1.));
            const Point<dim> foot = y - v.value * v.gradient;
            projection_error =
              std::max(projection_error, std::abs(phi.value(foot)));
          }
        // Points known to be inside: the frame's origin for the solids
        // (not the pipe and the torus, whose solid is off the axis).
        Point<dim> centre;
        if (shape == "pipe" || shape == "torus")
          centre[0] = (shape == "pipe" ? 0.55 : 1.1);
        if (shape == "half-space")
          centre[dim - 1] = -0.5;
        inside_negative = inside_negative && phi.value(centre) < 0.;
        out << "  " << shape << ": " << checked << " points checked (" << inside
            << " inside)"
            << ", gradient error < 1e-7: "
            << (gradient_error < 1e-7 ? "yes" : "no")
            << ", Hessian error < 1e-5: "
            << (hessian_error < 1e-5 ? "yes" : "no")
            << ", |grad| = 1 (1e-12): " << (unit_error < 1e-12 ? "yes" : "no")
            << ", foot on the surface (1e-12): "
            << (projection_error < 1e-12 ? "yes" : "no")
            << ", 1-Lipschitz: " << (lipschitz <= 1. + 1e-12 ? "yes" : "no")
            << ", inside negative: " << (inside_negative ? "yes" : "no")
            << std::endl;
        if (gradient_error >= 1e-7 || hessian_error >= 1e-5 ||
            unit_error >= 1e-12 || projection_error >= 1e-12)
          std::cout << shape << " " << dim << "D: errors " << gradient_error
                    << " " << hessian_error << " " << unit_error << " "
                    << projection_error << std::endl;
      }
  }

  /// The gear's distance is the global one: |phi| against the smallest
  /// distance to 2^16 points of its profile (refined by golden section
  /// about the best), at points near the teeth (the search's window of a
  /// few samples about the point's polar angle), far outside, near the
  /// centre (the whole circle) and on the profile; a search that keeps a
  /// local nearest point, or a window that misses the nearest one, fails.
  void
  check_gear_nearest()
  {
    reseed("gear", "nearest", 2);
    auto            &out  = Testing::output();
    const ShapeSizes s    = sizes<2>();
    const auto       made = make<2>("gear", s);
    const Shape<2>  &phi  = *made;
    const double     R = s.number("Radius"), A = s.number("Tooth height");
    const double     n        = s.number("Teeth");
    const auto       distance = [&](const Point<2> &y, const double a) {
      const double r = R + A * std::cos(n * a);
      return std::hypot(y[0] - r * std::cos(a), y[1] - r * std::sin(a));
    };
    double             error = 0.;
    const unsigned int N     = 1u << 16;
    for (unsigned int k = 0; k < 120; ++k)
      {
        const double polar = uniform(-M_PI, M_PI);
        // Radii from the centre to far outside, a quarter of them within
        // two tooth heights of the profile.
        const double   rho = (k % 4 == 0) ? uniform(0., 0.3 * R) :
                             (k % 4 == 1) ? uniform(R - 2. * A, R + 2. * A) :
                             (k % 4 == 2) ? uniform(0.3 * R, 4. * R) :
                                            R + A * std::cos(n * polar);
        const Point<2> y(rho * std::cos(polar), rho * std::sin(polar));
        unsigned int   best   = 0;
        double         best_d = std::numeric_limits<double>::infinity();
        for (unsigned int j = 0; j < N; ++j)
          {
            const double d = distance(y, 2. * M_PI * j / N);
            if (d < best_d)
              {
                best_d = d;
                best   = j;
              }
          }
        double lo = 2. * M_PI * (best - 1.) / N,
               hi = 2. * M_PI * (best + 1.) / N;
        for (unsigned int i = 0; i < 100; ++i)
          {
            const double a = lo + 0.382 * (hi - lo), b = hi - 0.382 * (hi - lo);
            if (distance(y, a) < distance(y, b))
              hi = b;
            else
              lo = a;
          }
        best_d = std::min(best_d, distance(y, 0.5 * (lo + hi)));
        error  = std::max(error, std::abs(std::abs(phi.value(y)) - best_d));
      }
    out << "  gear: |phi| is the smallest distance to the profile at 120 "
           "points (1e-10): "
        << (error < 1e-10 ? "yes" : "no") << std::endl;
    if (!(error < 1e-10))
      std::cout << "gear nearest point: error " << error << std::endl;
  }

  /// A rotation by @p angle about @p axis (unit; in 2D about z).
  template <int dim>
  Tensor<2, dim>
  rotation(const double angle, const Tensor<1, 3> &axis)
  {
    Tensor<2, dim> R;
    const double   c = std::cos(angle), s = std::sin(angle);
    if (dim == 2)
      {
        R[0][0] = c;
        R[0][1] = -s;
        R[1][0] = s;
        R[1][1] = c;
        return R;
      }
    Tensor<2, 3> K, R3;
    K[0][1] = -axis[2];
    K[0][2] = axis[1];
    K[1][0] = axis[2];
    K[1][2] = -axis[0];
    K[2][0] = -axis[1];
    K[2][1] = axis[0];
    R3      = unit_symmetric_tensor<3>();
    R3 += s * K + (1. - c) * K * K;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        R[i][j] = R3[i][j];
    return R;
  }

  template <int dim>
  void
  check_motion()
  {
    auto &out = Testing::output();
    reseed("", "check_motion", dim);
    out << "2. A moving obstacle in " << dim << "D" << std::endl;
    Tensor<1, 3> axis;
    axis[0] = 1.;
    axis[1] = 2.;
    axis[2] = 2.;
    axis /= axis.norm();
    // c(t) = (t, 2 t^2, -t), angle 0.5 t + 0.3.
    const auto motion = [axis](const double t) {
      Placement<dim> p;
      p.centre[0] = t;
      p.centre[1] = 2. * t * t;
      if (dim == 3)
        p.centre[dim - 1] = -t;
      p.rotation = rotation<dim>(0.5 * t + 0.3, axis);
      return p;
    };
    double gradient_error = 0., hessian_error = 0., velocity_error = 0.;
    for (const std::string shape : {"box", "capsule", "torus", "gear"})
      {
        const Obstacle<dim> obstacle(make<dim>(shape), false, motion);
        for (unsigned int n = 0; n < 100; ++n)
          {
            const double t = uniform(0., 2.);
            Point<dim>   x;
            for (unsigned int i = 0; i < dim; ++i)
              x[i] = uniform(-2., 2.) + motion(t).centre[i];
            const DistanceValue<dim> g = obstacle.gap(x, t);
            const double             h = 1e-6;
            // Skip points near a medial surface of the box (kinks).
            bool smooth = true;
            for (unsigned int i = 0; i < dim; ++i)
              {
                Point<dim> a = x, b = x;
                a[i] += 1e-3;
                b[i] -= 1e-3;
                smooth =
                  smooth &&
                  (obstacle.gap(a, t).gradient - g.gradient).norm() < 0.1 &&
                  (obstacle.gap(b, t).gradient - g.gradient).norm() < 0.1;
              }
            if (!smooth)
              continue;
            for (unsigned int i = 0; i < dim; ++i)
              {
                Point<dim> a = x, b = x;
                a[i] += h;
                b[i] -= h;
                gradient_error = std::max(gradient_error,
                                          std::abs((obstacle.gap_value(a, t) -
                                                    obstacle.gap_value(b, t)) /
                                                     (2. * h) -
                                                   g.gradient[i]));
                const Tensor<1, dim> dg =
                  (obstacle.gap(a, t).gradient - obstacle.gap(b, t).gradient) /
                  (2. * h);
                for (unsigned int j = 0; j < dim; ++j)
                  hessian_error =
                    std::max(hessian_error, std::abs(dg[j] - g.hessian[i][j]));
              }
            // The closed-form velocity: dc/dt + omega x (x - c), omega =
            // 0.5 axis (in 2D about z).
            Tensor<1, dim> dc;
            dc[0] = 1.;
            dc[1] = 4. * t;
            if (dim == 3)
              dc[dim - 1] = -1.;
            const Tensor<1, dim> r = x - motion(t).centre;
            Tensor<1, dim>       v = dc;
            if (dim == 2)
              {
                v[0] += -0.5 * r[1];
                v[1] += 0.5 * r[0];
              }
            else
              {
                Tensor<1, 3> w = 0.5 * axis, r3;
                for (unsigned int i = 0; i < dim; ++i)
                  r3[i] = r[i];
                const Tensor<1, 3> wr = cross_product_3d(w, r3);
                for (unsigned int i = 0; i < dim; ++i)
                  v[i] += wr[i];
              }
            velocity_error =
              std::max(velocity_error, (obstacle.velocity(x, t) - v).norm());
          }
      }
    out << "  gap gradient error < 1e-7: "
        << (gradient_error < 1e-7 ? "yes" : "no")
        << ", Hessian error < 1e-5: " << (hessian_error < 1e-5 ? "yes" : "no")
        << ", velocity error < 1e-6: " << (velocity_error < 1e-6 ? "yes" : "no")
        << std::endl;
    // The side: a body inside a unit sphere centred at c has the gap
    // 1 - |x - c|.
    ShapeSizes unit;
    unit.set("Radius", 1.);
    const Obstacle<dim> shell(make<dim>("sphere", unit), true);
    Point<dim>          x;
    x[0] = 0.25;
    out << "  inside a unit sphere at |x| = 0.25: gap "
        << shell.gap_value(x, 0.) << ", gradient . x/|x| "
        << shell.gap(x, 0.).gradient[0] << std::endl;
  }

  template <int dim>
  void
  check_sweep()
  {
    auto &out = Testing::output();
    reseed("", "check_sweep", dim);
    out << "7. The sweep of a moving obstacle in " << dim << "D" << std::endl;
    Tensor<1, 3> axis;
    axis[0] = 0.3;
    axis[1] = -0.5;
    axis[2] = 0.8;
    axis /= axis.norm();
    const double   T = 0.3, omega = 5.;
    Tensor<1, dim> v;
    v[0]             = 2.;
    v[1]             = -1.;
    const auto screw = [&](const double t) {
      Placement<dim> p;
      for (unsigned int i = 0; i < dim; ++i)
        p.centre[i] = 0.1 * i + v[i] * t;
      p.rotation = rotation<dim>(omega * t + 0.2, axis);
      return p;
    };
    bool   ordered = true, bounded = true, advanced = true, thick = true;
    double worst = 0.;
    for (const std::string &shape : shapes)
      for (const bool inside : {false, true})
        {
          reseed(shape, inside ? "sweep inside" : "sweep", dim);
          const Obstacle<dim> obstacle(make<dim>(shape), inside, screw);
          thick                          = thick && obstacle.thickness() > 0.;
          const ObstacleSweep<dim> sweep = obstacle.sweep(0., T, 3., 1e-6);
          ordered = ordered && sweep.times.front() == 0. &&
                    sweep.times.back() == T && sweep.times.size() >= 5 &&
                    sweep.placements.size() == sweep.times.size() &&
                    sweep.angle.size() + 1 == sweep.times.size();
          for (unsigned int j = 0; j + 1 < sweep.times.size(); ++j)
            ordered = ordered && sweep.times[j] < sweep.times[j + 1] &&
                      sweep.angle[j] <= 0.25 * M_PI;
          for (unsigned int n = 0; n < 200; ++n)
            {
              Point<dim> x;
              for (unsigned int i = 0; i < dim; ++i)
                x[i] = uniform(-2., 2.);
              double ta = uniform(0., T), tb = uniform(0., T);
              if (ta > tb)
                std::swap(ta, tb);
              const double change =
                std::abs(obstacle.gap_value(x, tb) - obstacle.gap_value(x, ta));
              const double bound = sweep.motion_bound(x, ta, tb);
              bounded            = bounded && change <= bound + 1e-12;
              worst = std::max(worst, change / std::max(bound, 1e-300));
              const double budget = uniform(0., 1.), own = uniform(0., 2.);
              const double end = sweep.advance(x, ta, budget, own);
              const double used =
                sweep.motion_bound(x, ta, end) + own * (end - ta);
              advanced = advanced && end >= ta && end <= T &&
                         used <= budget * (1. + 1e-12) + 1e-15 &&
                         (end == T || used >= budget * (1. - 1e-9));
            }
        }
    out << "  samples span the step in order, each turn at most pi/4: "
        << (ordered ? "yes" : "no") << std::endl;
    out << "  gap change within motion_bound at random points and spans: "
        << (bounded ? "yes" : "no")
        << " (largest ratio below 1: " << (worst <= 1. + 1e-12 ? "yes" : "no")
        << ")" << std::endl;
    out << "  advance within its budget, used up before the step's end: "
        << (advanced ? "yes" : "no") << std::endl;
    out << "  every solid has a positive thickness: " << (thick ? "yes" : "no")
        << std::endl;
    // Spins that map the shape onto itself move nothing.
    const auto spin = [](const double t) {
      Placement<dim> p;
      Tensor<1, 3>   z;
      z[2]       = 1.;
      p.rotation = rotation<dim>(40. * t, z);
      return p;
    };
    Point<dim> x;
    x[0]                     = 1.3;
    const auto spun_distance = [&](const std::string &shape) {
      const Obstacle<dim> o(make<dim>(shape), false, spin);
      return o.sweep(0., 1., 2., 1e-6).motion_bound(x, 0., 1.);
    };
    out << "  a spinning sphere's surface moves by " << spun_distance("sphere");
    if (dim == 3)
      out << ", a cylinder spinning about its axis by "
          << spun_distance("cylinder");
    out << ", a spinning box's by more than 1 m: "
        << (spun_distance("box") > 1. ? "yes" : "no") << std::endl;
    // Every shape declares the symmetries it has: its distance is compared
    // at random points with the distance after a random rotation about the
    // frame's origin (all of them: Symmetry::centre) and about its axis z
    // (3D: Symmetry::axis). A shape that has one and does not declare it
    // only costs the sweep refinement (the motion_bound check above fails
    // the converse); this catches it.
    bool declared = true;
    for (const std::string &shape : shapes)
      {
        reseed(shape, "symmetry", dim);
        const auto   phi = make<dim>(shape);
        Tensor<1, 3> oblique, z;
        oblique[0]        = 0.48;
        oblique[1]        = 0.6;
        oblique[2]        = 0.64;
        z[2]              = 1.;
        bool about_centre = true, about_axis = true;
        for (unsigned int n = 0; n < 50; ++n)
          {
            Point<dim> y;
            for (unsigned int i = 0; i < dim; ++i)
              y[i] = uniform(-2., 2.);
            const double angle = uniform(0.1, 3.);
            const double value = phi->value(y);
            about_centre =
              about_centre && std::abs(phi->value(Point<dim>(
                                         rotation<dim>(angle, oblique) * y)) -
                                       value) < 1e-12;
            about_axis =
              about_axis &&
              std::abs(phi->value(Point<dim>(rotation<dim>(angle, z) * y)) -
                       value) < 1e-12;
          }
        using Symmetry       = typename Shape<dim>::Symmetry;
        const Symmetry found = about_centre             ? Symmetry::centre :
                               (dim == 3 && about_axis) ? Symmetry::axis :
                                                          Symmetry::none;
        // In 2D an axis symmetry has no rotation to leave out.
        Symmetry stated = phi->symmetry();
        if (dim == 2 && stated == Symmetry::axis)
          stated = Symmetry::none;
        if (found != stated)
          {
            declared = false;
            out << "  " << shape << ": the symmetry found is not the one "
                << "declared" << std::endl;
          }
      }
    out << "  every shape declares the symmetries its distance has: "
        << (declared ? "yes" : "no") << std::endl;
  }

  void
  check_barrier()
  {
    auto &out = Testing::output();
    reseed("", "check_barrier", 0);
    out << "3. Barrier" << std::endl;
    double first = 0., second = 0.;
    bool   signs = true;
    for (unsigned int n = 1; n < 1000; ++n)
      {
        const double s = n / 1000.;
        const double h = 1e-6 * s;
        first          = std::max(first,
                         std::abs((barrier(s + h) - barrier(s - h)) / (2. * h) -
                                  barrier_derivative(s)) /
                           (1. + std::abs(barrier_derivative(s))));
        second         = std::max(second,
                          std::abs((barrier_derivative(s + h) -
                                    barrier_derivative(s - h)) /
                                     (2. * h) -
                                   barrier_second_derivative(s)) /
                            (1. + std::abs(barrier_second_derivative(s))));
        signs = signs && barrier(s) > 0. && barrier_derivative(s) < 0. &&
                barrier_second_derivative(s) > 0.;
      }
    out << "  b' error < 1e-7: " << (first < 1e-7 ? "yes" : "no")
        << ", b'' error < 1e-7: " << (second < 1e-7 ? "yes" : "no")
        << ", b > 0, b' < 0 < b'' on (0, 1): " << (signs ? "yes" : "no")
        << std::endl;
    const double s = 1. - 1e-4;
    out << "  at s = 1 - 1e-4: b " << barrier(s) << ", b' "
        << barrier_derivative(s) << ", b'' " << barrier_second_derivative(s)
        << "; at 1: " << barrier(1.) << " " << barrier_derivative(1.) << " "
        << barrier_second_derivative(1.) << "; b(0) " << barrier(0.)
        << ", b(-1) " << barrier(-1.) << ", b(1e-8) " << barrier(1e-8)
        << std::endl;
  }

  template <int dim>
  void
  check_feasible_step()
  {
    auto &out = Testing::output();
    reseed("", "check_feasible_step", dim);
    out << "4. Feasible step in " << dim << "D" << std::endl;
    const double fraction     = 0.9;
    double       closed_error = 0., advancement_gap = 0., tightness = 0.;
    unsigned int clipped = 0, total = 0;
    for (const std::string &shape : shapes)
      for (const bool inside : {false, true})
        {
          if (inside && shape != "sphere")
            continue;
          reseed(shape, inside ? "feasible inside" : "feasible", dim);
          // Moved and turned: the closed forms work in the shape's frame
          // (y = R^T (x - c), e = R^T d), and a half-space whose normal is
          // not the world's z tells R from R^T.
          const auto placed = [](const double) {
            Placement<dim> p;
            Tensor<1, 3>   axis;
            axis[0]     = 0.6;
            axis[2]     = 0.8;
            p.centre[0] = 0.1;
            p.centre[1] = -0.05;
            p.rotation  = rotation<dim>(0.7, axis);
            return p;
          };
          const Obstacle<dim> obstacle(make<dim>(shape), inside, placed);
          for (unsigned int n = 0; n < 200; ++n)
            {
              Point<dim>     x;
              Tensor<1, dim> d;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  x[i] = uniform(inside ? -0.4 : -2.5, inside ? 0.4 : 2.5);
                  d[i] = uniform(-3., 3.);
                }
              const double g0 = obstacle.gap_value(x, 0.);
              if (!(g0 > 1e-3))
                continue;
              ++total;
              const double alpha = obstacle.feasible_step(x, d, 0., fraction);
              const double level = (1. - fraction) * g0;
              // Feasible along the whole segment [0, alpha].
              for (unsigned int k = 0; k <= 200; ++k)
                advancement_gap =
                  std::min(advancement_gap,
                           (obstacle.gap_value(x + (alpha * k / 200.) * d, 0.) -
                            level) /
                             g0);
              if (alpha < 1.)
                {
                  ++clipped;
                  const double at = obstacle.gap_value(x + alpha * d, 0.);
                  if (shape == "half-space" || shape == "sphere")
                    closed_error =
                      std::max(closed_error, std::abs(at - level) / g0);
                  else
                    tightness = std::max(tightness, (at - level) / g0);
                }
            }
        }
    out << "  " << total << " segments, "
        << (clipped > total / 4 ? "many" : "few")
        << " clipped; feasible on the whole segment: "
        << (advancement_gap > -1e-12 ? "yes" : "no")
        << "; closed forms on the level (1e-12): "
        << (closed_error < 1e-12 ? "yes" : "no")
        << "; conservative advancement within 1e-6 g0 of it: "
        << (tightness < 1e-6 ? "yes" : "no") << std::endl;

    // A zero-length capsule is a sphere: its advancement against the
    // sphere's closed form.
    reseed("capsule", "zero length", dim);
    ShapeSizes s = sizes<dim>();
    s.set("Half length", 1e-300);
    const Obstacle<dim> capsule(make<dim>("capsule", s), false);
    const Obstacle<dim> sphere(make<dim>("sphere", s), false);
    double              difference = 0.;
    for (unsigned int n = 0; n < 200; ++n)
      {
        Point<dim>     x;
        Tensor<1, dim> d;
        for (unsigned int i = 0; i < dim; ++i)
          {
            x[i] = uniform(-2.5, 2.5);
            d[i] = uniform(-3., 3.);
          }
        if (!(sphere.gap_value(x, 0.) > 1e-3))
          continue;
        difference =
          std::max(difference,
                   std::abs(capsule.feasible_step(x, d, 0., fraction) -
                            sphere.feasible_step(x, d, 0., fraction)));
      }
    out << "  zero-length capsule against the sphere's closed form: "
        << (difference < 1e-6 ? "agree (1e-6)" : "differ") << std::endl;

    // Through a thin plate: a box 0.02 thick, a point 1 above it moved by
    // 2 down (the end point is below the plate, outside again).
    ShapeSizes          plate;
    std::vector<double> half_sizes(dim, 1.);
    half_sizes[dim - 1] = 0.01;
    plate.set("Half sizes", half_sizes);
    const Obstacle<dim> thin(make<dim>("box", plate), false);
    Point<dim>          x;
    x[dim - 1] = 1.;
    Tensor<1, dim> d;
    d[dim - 1]         = -2.;
    const double alpha = thin.feasible_step(x, d, 0., fraction);
    out << "  through a thin plate: step " << alpha << " (closed form "
        << (0.99 - 0.1 * 0.99) / 2. << "), end point outside: "
        << (thin.gap_value(x + d, 0.) > 0. ? "yes" : "no") << std::endl;
  }
  template <int dim>
  void
  check_surface()
  {
    auto &out = Testing::output();
    out << "6. Surfaces for the output in " << dim << "D" << std::endl;
    Tensor<1, 3> axis;
    axis[2]           = 1.;
    const auto motion = [axis](const double t) {
      Placement<dim> p;
      p.centre[0] = 1. + t;
      p.rotation  = rotation<dim>(0.7 * t, axis);
      return p;
    };
    for (const std::string &shape : shapes)
      {
        const Obstacle<dim> obstacle(make<dim>(shape), false, motion);
        Point<dim>          focus;
        focus[0]                      = 3.;
        const SurfaceMesh<dim> mesh   = obstacle.surface(0.5, focus, 2.);
        double                 off    = 0.;
        bool                   inside = true;
        for (const auto &p : mesh.points)
          off = std::max(off, std::abs(obstacle.gap_value(p, 0.5)));
        for (const auto &cell : mesh.cells)
          for (const unsigned int v : cell)
            inside = inside && v < mesh.points.size();
        out << "  " << shape << ": " << mesh.cells.size()
            << " cells, points on the surface (1e-12): "
            << (off < 1e-12 ? "yes" : "no")
            << ", indices valid: " << (inside ? "yes" : "no") << std::endl;
      }
  }


  /// det[v_1 - v_0, ..., p - v_0] at s, from the positions.
  template <int dim>
  double
  coplanarity_at(const Point<dim>                  &p0,
                 const Point<dim>                  &p1,
                 const std::array<Point<dim>, dim> &v0,
                 const std::array<Point<dim>, dim> &v1,
                 const double                       s)
  {
    Tensor<2, dim>   M;
    const Point<dim> base = v0[0] + s * (v1[0] - v0[0]);
    for (unsigned int i = 1; i < dim; ++i)
      for (unsigned int c = 0; c < dim; ++c)
        M[c][i - 1] = v0[i][c] + s * (v1[i][c] - v0[i][c]) - base[c];
    for (unsigned int c = 0; c < dim; ++c)
      M[c][dim - 1] = p0[c] + s * (p1[c] - p0[c]) - base[c];
    return determinant(M);
  }

  /// The barycentric coordinates of p's projection onto the facet v.
  template <int dim>
  std::array<double, dim>
  barycentric(const Point<dim> &p, const std::array<Point<dim>, dim> &v)
  {
    std::array<double, dim> l;
    if constexpr (dim == 2)
      {
        const Tensor<1, 2> e = v[1] - v[0];
        l[1]                 = ((p - v[0]) * e) / (e * e);
        l[0]                 = 1. - l[1];
      }
    else
      {
        // Least squares: [e1 e2] (a, b) = p - v0.
        const Tensor<1, 3> e1 = v[1] - v[0], e2 = v[2] - v[0], q = p - v[0];
        const double       g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
        const double       d = g11 * g22 - g12 * g12;
        l[1]                 = (g22 * (e1 * q) - g12 * (e2 * q)) / d;
        l[2]                 = (g11 * (e2 * q) - g12 * (e1 * q)) / d;
        l[0]                 = 1. - l[1] - l[2];
      }
    return l;
  }

  /// The first s at which the point meets the facet, by brute force
  /// (-1: never); @p margin the smallest barycentric distance from the
  /// facet's border at the meetings (and at misses, the largest below 0),
  /// for leaving out grazing cases.
  template <int dim>
  double
  brute_force(const Point<dim>                  &p0,
              const Point<dim>                  &p1,
              const std::array<Point<dim>, dim> &v0,
              const std::array<Point<dim>, dim> &v1,
              double                            &margin)
  {
    const unsigned int n    = 1u << 14;
    double             prev = coplanarity_at<dim>(p0, p1, v0, v1, 0.);
    margin                  = 1.;
    for (unsigned int k = 1; k <= n; ++k)
      {
        const double s = double(k) / n;
        const double f = coplanarity_at<dim>(p0, p1, v0, v1, s);
        if ((prev < 0.) != (f < 0.))
          {
            double l = double(k - 1) / n, r = s, fl = prev;
            for (unsigned int i = 0; i < 60; ++i)
              {
                const double m  = 0.5 * (l + r);
                const double fm = coplanarity_at<dim>(p0, p1, v0, v1, m);
                if ((fm < 0.) == (fl < 0.))
                  {
                    l  = m;
                    fl = fm;
                  }
                else
                  r = m;
              }
            const double                m = 0.5 * (l + r);
            std::array<Point<dim>, dim> v;
            for (unsigned int i = 0; i < dim; ++i)
              v[i] = v0[i] + m * (v1[i] - v0[i]);
            const auto   lambda = barycentric<dim>(p0 + m * (p1 - p0), v);
            const double smallest =
              *std::min_element(lambda.begin(), lambda.end());
            margin = std::min(margin, std::abs(smallest));
            if (smallest >= 0.)
              return m;
          }
        prev = f;
      }
    return -1.;
  }

  template <int dim>
  void
  check_ccd()
  {
    auto &out = Testing::output();
    reseed("", "check_ccd", dim);
    out << "8. Continuous collision of a point and a facet in " << dim << "D"
        << std::endl;
    // A resting facet in z = 0 (a unit segment, a unit right triangle).
    std::array<Point<dim>, dim> facet;
    for (unsigned int i = 1; i < dim; ++i)
      facet[i][i - 1] = 1.;
    Point<dim> above, below;
    for (unsigned int i = 0; i + 1 < dim; ++i)
      above[i] = below[i] = 0.25;
    above[dim - 1] = 0.3;
    below[dim - 1] = -0.9;
    double s       = -1.;
    bool   hit     = CCD::point_facet<dim>(above, below, facet, facet, s);
    out << "  through the resting facet: " << (hit ? "met" : "missed")
        << " at s = " << s << " (closed form 0.25)" << std::endl;
    // Beside an edge: the same path moved off the facet.
    Point<dim> shift;
    shift[0] = 1.1;
    hit = CCD::point_facet<dim>(above + shift, below + shift, facet, facet, s);
    out << "  beside its edge: " << (hit ? "met" : "missed") << std::endl;
    // The facet rising at 2 onto the resting point 0.3 above it: s = 0.15.
    std::array<Point<dim>, dim> risen = facet;
    for (auto &v : risen)
      v[dim - 1] += 2.;
    hit = CCD::point_facet<dim>(above, above, facet, risen, s);
    out << "  the facet moving onto a resting point: "
        << (hit ? "met" : "missed") << " at s = " << s << " (closed form 0.15)"
        << std::endl;
    // Within the facet's line or plane: from outside onto it, and along
    // a parallel line that never meets it.
    Point<dim> outside, inside;
    outside[0]    = -1.;
    inside[0]     = 0.2;
    hit           = CCD::point_facet<dim>(outside, inside, facet, facet, s);
    const bool on = CCD::on_facet<dim>(inside, facet);
    out << "  within its plane onto it: " << (hit ? "met" : "missed")
        << " at s = " << s
        << " (first sample in it: 0.84375), on it at the end: "
        << (on ? "yes" : "no") << std::endl;

    // Random linear motions against the brute force.
    unsigned int agree = 0, compared = 0, met = 0;
    double       worst = 0.;
    for (unsigned int trial = 0; trial < 400; ++trial)
      {
        Point<dim>                  p0, p1;
        std::array<Point<dim>, dim> v0, v1;
        for (unsigned int c = 0; c < dim; ++c)
          {
            p0[c] = uniform(-1., 1.);
            p1[c] = uniform(-1., 1.);
            for (unsigned int i = 0; i < dim; ++i)
              {
                v0[i][c] = uniform(-1., 1.);
                v1[i][c] = v0[i][c] + uniform(-1.5, 1.5);
              }
          }
        double       margin = 0.;
        const double first  = brute_force<dim>(p0, p1, v0, v1, margin);
        if (margin < 1e-6)
          continue; // grazing an edge: either answer is right
        ++compared;
        const bool found = CCD::point_facet<dim>(p0, p1, v0, v1, s);
        met += found ? 1 : 0;
        if (found == (first >= 0.) && (!found || std::abs(s - first) < 1e-9))
          ++agree;
        if (found && first >= 0.)
          worst = std::max(worst, std::abs(s - first));
      }
    out << "  random motions: " << agree << " of " << compared
        << " agree with the brute force (" << (met > 20 ? "many" : "few")
        << " meetings, first times to 1e-9: " << (worst < 1e-9 ? "yes" : "no")
        << ")" << std::endl;

    // The core points: inside the solid, at least its thickness deep.
    Tensor<1, 3> axis;
    axis[0]           = 0.6;
    axis[2]           = 0.8;
    const auto motion = [axis](const double t) {
      Placement<dim> p;
      p.centre[0] = 0.5 + t;
      p.centre[1] = -0.3;
      p.rotation  = rotation<dim>(0.9 + t, axis);
      return p;
    };
    bool deep = true, unbounded_empty = true;
    for (const std::string &shape : shapes)
      for (const bool body_inside : {false, true})
        {
          const Obstacle<dim> obstacle(make<dim>(shape), body_inside, motion);
          const auto          points = obstacle.core_points(0.4);
          // The solid (the side the body does not live on) is unbounded
          // where it reaches 1e6 along an axis or diagonal of the frame.
          bool unbounded = body_inside;
          for (unsigned int k = 0; k < 3 * 3 * 3 && !unbounded; ++k)
            {
              Point<dim> y;
              for (unsigned int i = 0; i < dim; ++i)
                y[i] = 1e6 * (static_cast<int>(k /
                                               (i == 0 ? 1 :
                                                i == 1 ? 3 :
                                                         9) %
                                               3) -
                              1.);
              unbounded = y.norm() > 0. && obstacle.distance().value(y) < 0.;
            }
          if (unbounded)
            unbounded_empty = unbounded_empty && points.empty();
          else
            {
              deep = deep && !points.empty();
              for (const Point<dim> &p : points)
                deep = deep && obstacle.gap_value(p, 0.4) <=
                                 -obstacle.thickness() * (1. - 1e-12);
            }
        }
    // Gears of other proportions: Fig. 10's, many deep teeth, few wide
    // ones, many shallow ones.
    for (const auto &[teeth, height, radius] :
         std::vector<std::tuple<unsigned int, double, double>>{
           {12, 0.04, 0.6}, {24, 0.2, 1.}, {3, 0.3, 0.5}, {40, 0.01, 0.5}})
      {
        ShapeSizes g = sizes<dim>();
        g.set("Teeth", static_cast<double>(teeth));
        g.set("Tooth height", height);
        g.set("Radius", radius);
        const Obstacle<dim> gear(make<dim>("gear", g), false, motion);
        const auto          points = gear.core_points(0.4);
        deep                       = deep && !points.empty();
        for (const Point<dim> &p : points)
          deep =
            deep && gear.gap_value(p, 0.4) <= -gear.thickness() * (1. - 1e-12);
      }
    out << "  core points at least the thickness deep: "
        << (deep ? "yes" : "no") << ", none for the unbounded solids: "
        << (unbounded_empty ? "yes" : "no") << std::endl;
  }

  void
  check_input()
  {
    auto &out = Testing::output();
    out << "5. Input" << std::endl;
    out << "  registered:";
    for (const std::string &shape : shapes)
      out << " " << shape;
    out << std::endl;
    // Each shape made from its own declared size entries alone, at their
    // defaults: a shape that reads a size it does not declare fails here.
    for (const std::string &shape : shapes)
      for (const unsigned int dim : {2u, 3u})
        {
          ShapeSizes own("Contact/Obstacle 1");
          for (const auto &entry : ShapeRegistry::entries())
            if (entry.name == shape)
              for (const SizeEntry &e : entry.sizes(dim))
                {
                  std::vector<double> values;
                  for (const auto &item : Utilities::split_string_list(
                         dim == 2 ? e.default_2d : e.default_value, ','))
                    values.push_back(Utilities::string_to_double(item));
                  own.set(e.name, values);
                }
          try
            {
              const double size = dim == 2 ? make<2>(shape, own)->size() :
                                             make<3>(shape, own)->size();
              out << "  " << shape << " " << dim
                  << "D from its own sizes: size " << size << std::endl;
            }
          catch (const std::exception &e)
            {
              out << "  " << shape << " " << dim
                  << "D from its own sizes: FAILED " << e.what() << std::endl;
            }
        }
    const auto refused = [&](const std::function<void()> &f) {
      try
        {
          f();
        }
      catch (const InputError &e)
        {
          out << "  refused: " << e.what() << std::endl;
          return;
        }
      out << "  NOT refused" << std::endl;
    };
    ShapeSizes s("Contact/Obstacle 1");
    refused([&]() { make<3>("cone", s); });
    s = sizes<3>();
    s.set("Inner radius", 0.7);
    refused([&]() { make<3>("pipe", s); });
    s = sizes<3>();
    s.set("Major radius", 0.5);
    refused([&]() { make<3>("torus", s); });
    s = sizes<3>();
    s.set("Tooth height", 0.7);
    refused([&]() { make<3>("gear", s); });
    s = sizes<3>();
    s.set("Teeth", 2.5);
    refused([&]() { make<3>("gear", s); });
    s = sizes<3>();
    s.set("Radius", std::nan(""));
    refused([&]() { make<3>("sphere", s); });
    s = sizes<3>();
    s.set("Half sizes", std::vector<double>{1., 1.});
    refused([&]() { make<3>("box", s); });
    s.set("Half sizes", std::vector<double>{1., 0., 1.});
    refused([&]() { make<3>("box", s); });
  }
} // namespace

int
main()
{
  check_shapes<2>();
  check_shapes<3>();
  check_gear_nearest();
  check_motion<2>();
  check_motion<3>();
  check_barrier();
  check_feasible_step<2>();
  check_feasible_step<3>();
  check_input();
  check_surface<2>();
  check_surface<3>();
  check_sweep<2>();
  check_sweep<3>();
  check_ccd<2>();
  check_ccd<3>();
  return 0;
}
