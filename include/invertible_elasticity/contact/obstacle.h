#ifndef invertible_elasticity_contact_obstacle_h
#define invertible_elasticity_contact_obstacle_h

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <functional>
#include <limits>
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
    /**
     * The analytic shapes. Every shape is given in its own frame, where the
     * last coordinate z is its axis and rho = |(y_0, ..., y_{d-2})| the
     * distance from that axis; in 2D the frame's (x, y) plane is the
     * section of the 3D shape through its axis (a sphere is a disc, a
     * cylinder a rectangle, a pipe two walls, a torus two discs).
     */
    enum class Shape
    {
      /// The half-space z < 0 (the solid side); the free side is z > 0.
      half_space,
      /// |y| <= radius.
      sphere,
      /// |y_i| <= half_sizes[i].
      box,
      /// rho <= radius, |z| <= half_length.
      cylinder,
      /// The wall of a pipe: inner_radius <= rho <= radius, |z| <=
      /// half_length (a body inside it is outside of the wall).
      pipe,
      /// The points within radius of the segment |z| <= half_length of
      /// the axis.
      capsule,
      /// The points within radius (the tube's) of the circle rho =
      /// major_radius in z = 0.
      torus,
      /// A smooth gear: the disc whose radius varies with the polar angle
      /// a of the (y_0, y_1) plane as r(a) = radius + tooth_height
      /// cos(teeth a), extruded to |z| <= half_length in 3D. In 2D the
      /// gear is its profile in the plane (its axis is normal to it), not
      /// a section through the axis.
      gear
    };

    /// The name of a shape in parameter files ("half-space", "sphere", ...)
    /// and back; the latter throws InputError naming @p entry.
    std::string
    shape_name(const Shape shape);
    Shape
    parse_shape(const std::string &name, const std::string &entry);

    /// The sizes of a shape (those it does not use are ignored).
    template <int dim>
    struct ShapeSizes
    {
      double         radius       = 1.;
      double         inner_radius = 0.;
      double         major_radius = 1.;
      double         half_length  = 1.;
      Tensor<1, dim> half_sizes;
      unsigned int   teeth        = 12;
      double         tooth_height = 0.1;
    };

    /// A signed distance and its first and second derivatives.
    template <int dim>
    struct DistanceValue
    {
      double                  value = 0.;
      Tensor<1, dim>          gradient;
      SymmetricTensor<2, dim> hessian;
    };

    /**
     * The signed distance phi of a shape in its own frame: negative inside
     * the solid, positive outside, |grad phi| = 1 wherever it is
     * differentiable, and 1-Lipschitz everywhere (the feasible step's
     * conservative advancement relies on it). The derivatives are those of
     * the closed form, by forward automatic differentiation (Sacado), so
     * they are exact wherever phi is twice differentiable. On the shape's
     * singular sets (the centre of a sphere, the axis of a pipe, the
     * medial surfaces inside a box) the derivatives of one side are
     * returned; those sets lie at a distance of the shape's size from its
     * surface, where no barrier is active.
     *
     * The gear has no closed form: its profile's nearest point is found
     * by sampling the polar angle (16 samples per tooth, at least 64) and
     * a safeguarded Newton iteration on the squared distance, to round-off.
     * The derivatives then come from one more Newton step taken in the
     * automatic-differentiation numbers: at a converged angle a*, the step
     * a* - f_a / f_aa has the derivative -f_ax / f_aa of the nearest angle
     * (the implicit function theorem), so the distance's gradient and
     * Hessian are exact (the Hessian includes the profile's curvature).
     */
    template <int dim>
    class ShapeDistance
    {
    public:
      ShapeDistance(const Shape shape, const ShapeSizes<dim> &sizes);

      /// Throws InputError (naming @p entry) for sizes that make no shape:
      /// a radius that is not positive and finite, an inner radius not in
      /// [0, radius), a torus whose tube radius exceeds its major radius,
      /// a gear without teeth or with a tooth height not in [0, radius).
      void
      check(const std::string &entry) const;

      double
      value(const Point<dim> &y) const;

      /// The largest of the sizes the shape uses (0 for a half-space): with
      /// the frame's distance from the origin, the scale of the gap's
      /// round-off.
      double
      size() const;

      DistanceValue<dim>
      evaluate(const Point<dim> &y) const;

      Shape
      shape() const
      {
        return shape_;
      }

      const ShapeSizes<dim> &
      sizes() const
      {
        return sizes_;
      }

    private:
      template <typename Number>
      Number
      distance(const Number (&y)[dim]) const;

      Shape           shape_;
      ShapeSizes<dim> sizes_;
    };

    /// A drawing of an obstacle's surface: triangles in 3D, segments in
    /// 2D (dim point indices per cell).
    template <int dim>
    struct SurfaceMesh
    {
      std::vector<Point<dim>>                    points;
      std::vector<std::array<unsigned int, dim>> cells;
    };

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
      Obstacle(const ShapeDistance<dim>                   &shape,
               const bool                                  body_inside,
               std::function<Placement<dim>(const double)> placement = {});

      Placement<dim>
      placement(const double t) const;

      /// The gap and its derivatives at @p x at time @p t.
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
      /**
       * The surface at time @p t for the output (ParaView): the shapes of
       * revolution from their profile in (rho, z), turned about the axis
       * in 48 sectors (3D) or mirrored (2D); a box from its faces; a
       * half-space as a square (a segment in 2D) of half-width @p extent
       * about the point of its plane nearest @p focus (the body).
       */
      SurfaceMesh<dim>
      surface(const double      t,
              const Point<dim> &focus,
              const double      extent) const;

      const ShapeDistance<dim> &
      distance() const
      {
        return shape;
      }

      double
      feasible_step(const Point<dim>     &x,
                    const Tensor<1, dim> &d,
                    const double          t,
                    const double          fraction) const;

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
       * leaving out the rotations that map it onto itself: 0 for a
       * sphere; in 3D for the shapes of revolution about their axis z
       * (half-space, cylinder, pipe, capsule, torus) the angle between
       * the axis's two directions; else (boxes, gears, and every shape
       * but the sphere in 2D) the angle of R_b R_a^T, in [0, pi].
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
      ShapeDistance<dim>                          shape;
      double                                      side;
      std::function<Placement<dim>(const double)> motion;
      /// The last placement computed and its time: the contact term asks
      /// for the same t at every node of an assembly, and each evaluation
      /// of the motion runs muParser (the contact term runs after the cell
      /// loop, on one thread, so the cache is not shared between threads).
      mutable double cached_time = std::numeric_limits<double>::quiet_NaN();
      mutable Placement<dim> cached_placement;
    };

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
