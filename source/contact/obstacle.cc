// The obstacles (a shape of source/contact/shapes/ placed by a rigid
// motion), the barrier of Incremental Potential Contact and the feasible
// step of its line search (issue 19).

#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/obstacle.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    template <int dim>
    Obstacle<dim>::Obstacle(
      std::shared_ptr<const Shape<dim>>           shape,
      const bool                                  body_inside,
      std::function<Placement<dim>(const double)> placement)
      : shape(std::move(shape))
      , side(body_inside ? -1. : 1.)
      , motion(std::move(placement))
    {}



    template <int dim>
    Placement<dim>
    Obstacle<dim>::placement(const double t) const
    {
      return motion ? motion(t) : Placement<dim>();
    }



    template <int dim>
    PlacedObstacle<dim>
    Obstacle<dim>::at(const double t) const
    {
      return PlacedObstacle<dim>(*shape, side, placement(t));
    }



    template <int dim>
    std::vector<PlacedObstacle<dim>>
    place(const std::vector<Obstacle<dim>> &obstacles, const double t)
    {
      std::vector<PlacedObstacle<dim>> placed;
      placed.reserve(obstacles.size());
      for (const Obstacle<dim> &obstacle : obstacles)
        placed.push_back(obstacle.at(t));
      return placed;
    }



    template <int dim>
    PlacedObstacle<dim>::PlacedObstacle(const Shape<dim>     &shape,
                                        const double          side,
                                        const Placement<dim> &frame)
      : shape(&shape)
      , side(side)
      , frame_(frame)
    {}



    template <int dim>
    DistanceValue<dim>
    PlacedObstacle<dim>::gap(const Point<dim> &x) const
    {
      const Tensor<2, dim>    &R = frame_.rotation;
      const Point<dim>         y(transpose(R) * (x - frame_.centre));
      const DistanceValue<dim> local = shape->evaluate(y);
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
    PlacedObstacle<dim>::gap_value(const Point<dim> &x) const
    {
      return side * shape->value(Point<dim>(transpose(frame_.rotation) *
                                            (x - frame_.centre)));
    }



    template <int dim>
    DistanceValue<dim>
    Obstacle<dim>::gap(const Point<dim> &x, const double t) const
    {
      return at(t).gap(x);
    }



    template <int dim>
    double
    Obstacle<dim>::gap_value(const Point<dim> &x, const double t) const
    {
      return at(t).gap_value(x);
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
      return at(t).feasible_step(x, d, fraction);
    }



    template <int dim>
    double
    PlacedObstacle<dim>::feasible_step(const Point<dim>     &x,
                                       const Tensor<1, dim> &d,
                                       const double          fraction) const
    {
      const double g0 = gap_value(x);
      Assert(g0 > 0., ExcMessage("feasible_step needs a positive gap"));
      Assert(fraction > 0. && fraction < 1., ExcMessage("fraction"));
      const double length = d.norm();
      if (length == 0.)
        return 1.;
      // The level the gap may fall to.
      const double level = (1. - fraction) * g0;
      {
        // The shape's closed form, in its frame.
        const Point<dim> y(transpose(frame_.rotation) * (x - frame_.centre));
        const Tensor<1, dim> e = transpose(frame_.rotation) * d;
        double               alpha;
        if (shape->feasible_step(y, e, side, g0, level, alpha))
          return alpha;
      }
      double alpha = 0.;
      for (unsigned int advance = 0; advance < 1000; ++advance)
        {
          const double g    = gap_value(x + alpha * d);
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
      const auto symmetry = shape->symmetry();
      if (symmetry == Shape<dim>::Symmetry::centre)
        return 0.;
      if (dim == 3 && symmetry == Shape<dim>::Symmetry::axis)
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
      const auto         at = [&](const double t) { return placement(t); };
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
      if (side < 0.)
        return {};
      return shape->core_points();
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
      return shape->thickness(side > 0.);
    }



    template <int dim>
    SurfaceMesh<dim>
    Obstacle<dim>::surface(const double      t,
                           const Point<dim> &focus,
                           const double      extent) const
    {
      const Placement<dim> frame = placement(t);
      SurfaceMesh<dim>     mesh  = shape->surface(
        Point<dim>(transpose(frame.rotation) * (focus - frame.centre)), extent);
      for (auto &p : mesh.points)
        p = frame.centre + frame.rotation * p;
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



    template class Obstacle<2>;
    template class Obstacle<3>;
    template class PlacedObstacle<2>;
    template class PlacedObstacle<3>;
    template std::vector<PlacedObstacle<2>>
    place(const std::vector<Obstacle<2>> &, const double);
    template std::vector<PlacedObstacle<3>>
    place(const std::vector<Obstacle<3>> &, const double);
    template struct ObstacleSweep<2>;
    template struct ObstacleSweep<3>;
  } // namespace Contact
} // namespace InvertibleElasticity
