#ifndef invertible_elasticity_contact_obstacle_h
#define invertible_elasticity_contact_obstacle_h

#include <invertible_elasticity/contact/shape.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  using namespace dealii;

  /**
   * Contact with rigid obstacles (issue 19): the obstacles' geometry, the
   * barrier of Incremental Potential Contact (Li et al., "Incremental
   * Potential Contact", ACM TOG 39(4), 2020) and the feasible step of its
   * line search. Nothing here knows the mesh: a contact point is a point
   * of space.
   */
  namespace Contact
  {
    /// Where an obstacle is at a time: its frame's origin and its rotation
    /// (frame to world), y = R^T (x - c).
    template <int dim>
    struct Placement
    {
      Point<dim>     centre;
      Tensor<2, dim> rotation = Tensor<2, dim>(unit_symmetric_tensor<dim>());
    };

    /**
     * An obstacle's motion over a step [t0, t1], for the continuous
     * collision of ObstacleSet::carry(): the placements at sample times
     * t0 = times[0] < ... < times[m] = t1 and, for each sub-interval j, the
     * distance its frame's origin moves (|c_{j+1} - c_j|) and the angle
     * its shape turns by (Obstacle::turn_angle(): the rotations that map
     * the shape onto itself left out). Within a sub-interval the motion is
     * taken as one of constant velocity and angular velocity (a screw):
     * then no point of the obstacle's surface near x moves farther than
     * |dc| + angle (|x - c_j| + |dc|) over it, and motion_bound() returns
     * that (times a margin of 10 %) for a part of it. Obstacle::sweep()
     * refines the sub-intervals until each is such a motion to 1 %.
     */
    template <int dim>
    struct ObstacleSweep
    {
      std::vector<double>         times;
      std::vector<Placement<dim>> placements;
      std::vector<double>         translation;
      std::vector<double>         angle;

      /// Whether the obstacle's surface moves at all over the step.
      bool
      moves() const;

      /// A bound of the distance any point of the obstacle's surface near
      /// @p x moves between the times @p ta <= @p tb of the step.
      double
      motion_bound(const Point<dim> &x, const double ta, const double tb) const;

      /// The chord bound of sub-interval @p j near @p x, without the
      /// margin: |dc| + angle (|x - c_j| + |dc|).
      double
      path(const unsigned int j, const Point<dim> &x) const;

      /// The largest tb in [@p ta, t1] such that motion_bound(x, ta, tb)
      /// plus @p own_speed (tb - ta), a point's own motion, stays within
      /// @p allowed (>= 0).
      double
      advance(const Point<dim> &x,
              const double      ta,
              const double      allowed,
              const double      own_speed) const;
    };

    /**
     * An obstacle held at one time: its shape, the body's side and its
     * frame there, for the loops over the contact points at that time (the
     * motion's expressions are evaluated once, by Obstacle::at()). It
     * refers to the Obstacle's shape: it lives no longer than the
     * Obstacle.
     */
    template <int dim>
    class PlacedObstacle
    {
    public:
      PlacedObstacle(const Shape<dim>     &shape,
                     const double          side,
                     const Placement<dim> &frame);

      /// The gap and its derivatives at @p x.
      DistanceValue<dim>
      gap(const Point<dim> &x) const;

      double
      gap_value(const Point<dim> &x) const;

      /// Obstacle::feasible_step() at this time.
      double
      feasible_step(const Point<dim>     &x,
                    const Tensor<1, dim> &d,
                    const double          fraction) const;

      const Placement<dim> &
      frame() const
      {
        return frame_;
      }

    private:
      const Shape<dim> *shape;
      double            side;
      Placement<dim>    frame_;
    };

    /**
     * A rigid obstacle: a shape, the side of it the body lives on, and a
     * rigid motion. The gap of a point x at time t is
     * g = s phi(R(t)^T (x - c(t))), with s = +1 for a body outside of the
     * shape and -1 for a body inside it; grad g = s R grad phi and
     * grad^2 g = s R grad^2 phi R^T.
     */
    template <int dim>
    class Obstacle
    {
    public:
      /// @p placement gives the frame at a time; the default keeps the
      /// shape's frame at the origin for all t.
      Obstacle(std::shared_ptr<const Shape<dim>>           shape,
               const bool                                  body_inside,
               std::function<Placement<dim>(const double)> placement = {});

      Placement<dim>
      placement(const double t) const;

      /// The obstacle held at time @p t.
      PlacedObstacle<dim>
      at(const double t) const;

      /// The gap and its derivatives at @p x at time @p t (at(t).gap(x):
      /// a loop over points at one time takes at(t) once).
      DistanceValue<dim>
      gap(const Point<dim> &x, const double t) const;

      double
      gap_value(const Point<dim> &x, const double t) const;

      /// The velocity of the obstacle's material point at @p x:
      /// dc/dt + dR/dt R^T (x - c), by central differences of the motion
      /// (one-sided at t = 0) with steps of 1e-6 max(1, |t|).
      Tensor<1, dim>
      velocity(const Point<dim> &x, const double t) const;

      /**
       * The feasible step of the line search: the largest alpha in [0, 1]
       * such that the point x + a d keeps a gap of at least
       * (1 - @p fraction) g(x) for every a in [0, alpha], the obstacle held
       * at time @p t. Exact for a half-space (g is linear along the
       * segment) and a sphere (a quadratic); for the other shapes
       * conservative advancement (Mirtich 1996): g is 1-Lipschitz, so the
       * point may advance by (g(a) - (1 - fraction) g(x)) / |d| without
       * reaching the level, until it reaches alpha = 1 or stops advancing
       * (a step below 1e-12, or 1000 advances: the alpha reached is
       * returned, which is feasible). Requires g(x) > 0 and fraction in
       * (0, 1).
       */
      double
      feasible_step(const Point<dim>     &x,
                    const Tensor<1, dim> &d,
                    const double          t,
                    const double          fraction) const;

      /**
       * The surface at time @p t for the output (ParaView), the shape's
       * (Shape::surface()) moved: the shapes of revolution from their
       * profile in (rho, z), turned about the axis in 48 sectors (3D) or
       * mirrored (2D); a box from its faces; a half-space as a square (a
       * segment in 2D) of half-width @p extent about the point of its
       * plane nearest @p focus (the body).
       */
      SurfaceMesh<dim>
      surface(const double      t,
              const Point<dim> &focus,
              const double      extent) const;

      const Shape<dim> &
      distance() const
      {
        return *shape;
      }

      /// Whether the obstacle has a motion (else it stays at the origin).
      bool
      moving() const
      {
        return static_cast<bool>(motion);
      }

      /**
       * The motion over [@p t0, @p t1] (ObstacleSweep), sampled at 2^k + 1
       * times, k >= 2, each sub-interval halved while the paths over its
       * halves, |dc| + angle @p radius (the radius: the largest distance
       * of a body's point from the frame's origin), add up to more than
       * 1.01 times its own plus @p tolerance, or it turns by more than
       * pi/4, down to 1/4096 of the step.
       */
      ObstacleSweep<dim>
      sweep(const double t0,
            const double t1,
            const double radius,
            const double tolerance) const;

      /**
       * The angle by which the shape turns from placement @p a to @p b,
       * leaving out the rotations that map it onto itself
       * (Shape::symmetry()): 0 for a sphere; in 3D for the shapes of
       * revolution about their axis z (half-space, cylinder, pipe,
       * capsule, torus) the angle between the axis's two directions; else
       * (boxes, gears, and every shape but the sphere in 2D) the angle of
       * R_b R_a^T, in [0, pi].
       */
      double
      turn_angle(const Placement<dim> &a, const Placement<dim> &b) const;

      /**
       * The obstacle's core at time @p t: points deep in its solid, the
       * side the body does not live on, that no boundary of a body can
       * reach without having passed between its nodes. The frame's origin
       * for a sphere (and a 2D gear); for a box the origin and the corners
       * of the box inset by its smallest half size (the ends of a long
       * box's medial line); for a cylinder, capsule or 3D gear the origin
       * and the two points of the axis inset by the smallest of the
       * radius and the half length from its ends (a capsule's segment's
       * ends); for a torus, eight points of its core circle (the two
       * discs' centres in 2D), for a pipe eight of the circle in the
       * middle of its wall (the two walls' middles in 2D). None where the
       * solid is unbounded (a half-space, or a body inside the shape).
       * ObstacleSet::check_feasible() refuses a state with one of them in
       * a cell of the body, ObstacleSet::core_crossing() a step in which
       * one passes through the contact surface.
       */
      std::vector<Point<dim>>
      core_points(const double t) const;

      /// The core points in the shape's frame (core_points() at the
      /// origin).
      std::vector<Point<dim>>
      frame_core_points() const;

      /**
       * Half the thickness of the obstacle's solid, the side the body does
       * not live on, where it is thinnest: a point that an obstacle moving
       * by less than this has pushed inside it still has its nearest
       * surface point on the side it came from (ObstacleSet::carry()
       * projects it back). Infinite where the solid is unbounded and its
       * complement convex (a half-space; a body inside a sphere, box,
       * cylinder or capsule).
       */
      double
      thickness() const;

    private:
      std::shared_ptr<const Shape<dim>>           shape;
      double                                      side;
      std::function<Placement<dim>(const double)> motion;
    };

    /// Every obstacle of @p obstacles held at time @p t. It evaluates every
    /// motion at @p t on the rank that calls it, whatever points the rank
    /// has, so that a motion that is not finite there throws (InputError,
    /// naming the obstacle) on every rank, as ObstacleSet::check_motions()
    /// does.
    template <int dim>
    std::vector<PlacedObstacle<dim>>
    place(const std::vector<Obstacle<dim>> &obstacles, const double t);

    /**
     * The barrier of Incremental Potential Contact in its dimensionless
     * form, b(s) = -(s - 1)^2 ln s for 0 < s < 1 and 0 for s >= 1, with
     * s = g / d_hat; +infinity for s <= 0. It is C2 at s = 1 (b, b' and
     * b'' vanish there) and b' < 0, b'' > 0 on (0, 1). The contact energy
     * of a point of surface weight w is w kappa d_hat b(g / d_hat), kappa
     * a stiffness in pascals.
     */
    double
    barrier(const double s);

    /// b'(s) = (1 - s) (2 ln s - 1/s + 1) on (0, 1), 0 for s >= 1.
    double
    barrier_derivative(const double s);

    /// b''(s) = 1/s^2 + 2/s - 2 ln s - 3 on (0, 1), 0 for s >= 1.
    double
    barrier_second_derivative(const double s);
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
