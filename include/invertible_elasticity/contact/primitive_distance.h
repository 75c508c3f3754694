#ifndef invertible_elasticity_contact_primitive_distance_h
#define invertible_elasticity_contact_primitive_distance_h

#include <deal.II/base/point.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <limits>

namespace InvertibleElasticity
{
  namespace Contact
  {
    using namespace dealii;

    /**
     * Distances between the primitives of a collision surface and the
     * barrier of a primitive pair, after Incremental Potential Contact (Li
     * et al., "Incremental Potential Contact", SIGGRAPH 2020, Sec. 4 and
     * its supplement): in 3D point-triangle and edge-edge pairs, in 2D
     * point-edge (point-segment) pairs. A pair's points are listed in a
     * fixed order: point-triangle (p, t0, t1, t2), edge-edge (a0, a1, b0,
     * b1), point-edge (p, e0, e1).
     *
     * The squared distance of a pair is that of its closest features
     * (closest()): point-point \f$|p - q|^2\f$, point-line
     * \f$|(e_0 - p) \times (e_1 - p)|^2 / |e_1 - e_0|^2\f$ (in 2D the
     * cross product is a number), point-plane \f$((p - t_0) \cdot n)^2 /
     * |n|^2\f$ with \f$n = (t_1 - t_0) \times (t_2 - t_0)\f$ and line-line
     * \f$((b_0 - a_0) \cdot n)^2 / |n|^2\f$ with \f$n = (a_1 - a_0) \times
     * (b_1 - b_0)\f$. The closest features are the face (the two lines)
     * where the projection falls inside the triangle (both lines' closest
     * points inside the segments, the edges not parallel), and otherwise
     * the nearest of the point-segment distances of the boundary: the
     * squared distance to a convex set is continuously differentiable, so
     * the barrier's gradient does not jump where the type changes (tested
     * by finite differences across the switches).
     *
     * The barrier of a pair is IPC's barrier on the squared distance,
     * \f$E = \frac12 w \kappa \hat d\, b(d^2/\hat d^2)\, m\f$, with
     * \f$b(y) = -(y - 1)^2 \ln y\f$ for 0 < y < 1 and 0 beyond (the
     * obstacles' barrier(), here of the squared distance), so that the
     * pressure of a pair of weight w (an area) is
     * \f$-\frac{1}{w}\partial E/\partial d \approx \kappa \hat d / d\f$ for
     * \f$d \ll \hat d\f$, as for the rigid obstacles (BarrierTerm). For
     * edge-edge pairs m is IPC's mollifier of nearly parallel edges (Li et
     * al. 2020, Sec. 4.3): with \f$x = |(a_1 - a_0) \times (b_1 - b_0)|^2\f$
     * and \f$\epsilon_x = 10^{-3} |A_1 - A_0|^2 |B_1 - B_0|^2\f$ from the
     * rest positions, \f$m = (2 - x/\epsilon_x) x/\epsilon_x\f$ for
     * \f$x < \epsilon_x\f$ and 1 beyond; it keeps the energy C1 where the
     * edges turn parallel and the line-line distance gives way to the
     * point-edge ones. Elsewhere m = 1. Its gradient and Hessian with
     * respect to all the pair's coordinates are exact (closed forms,
     * pair_energy(); tested against automatic differentiation and finite
     * differences).
     */
    namespace PrimitiveDistance
    {
      /// What a pair is made of.
      enum class PairKind
      {
        point_triangle,
        edge_edge,
        point_edge,
        /// The inclusion-exclusion terms of a point against a surface
        /// (CollisionSurface::candidates()): (p, q).
        point_point
      };

      /// The number of points of a pair of @p kind.
      constexpr unsigned int
      n_points(const PairKind kind)
      {
        return kind == PairKind::point_edge ?
                 3 :
                 (kind == PairKind::point_point ? 2 : 4);
      }

      /// The formula of the squared distance.
      enum class Type
      {
        point_point,
        point_line,
        point_plane,
        line_line
      };

      /// The closest features of a pair: the formula and the pair's points
      /// it takes, in the formula's order (point-line: the point, then the
      /// line's two points).
      struct Closest
      {
        Type                        type = Type::point_point;
        std::array<unsigned int, 4> points{{0, 1, 2, 3}};
      };

      /// A pair's points (the first n_points(kind) entries are used).
      template <int dim>
      using PairPoints = std::array<Point<dim>, 4>;

      /// The closest features of the pair @p x of @p kind.
      template <int dim>
      Closest
      closest(const PairKind kind, const PairPoints<dim> &x);

      /// The squared distance of the features @p c of @p x.
      template <int dim>
      double
      squared_distance(const Closest &c, const PairPoints<dim> &x);

      /// The squared distance of the pair @p x of @p kind.
      template <int dim>
      double
      squared_distance(const PairKind kind, const PairPoints<dim> &x)
      {
        return squared_distance(closest(kind, x), x);
      }

      /// The edge-edge mollifier's threshold from the rest positions
      /// @p X: 1e-3 |A1 - A0|^2 |B1 - B0|^2.
      double
      mollifier_threshold(const PairPoints<3> &X);

      /// A pair's barrier energy, and its gradient and Hessian with respect
      /// to the n_points(kind) * dim coordinates (point-major).
      struct PairEnergy
      {
        double             value = 0.;
        Vector<double>     gradient;
        FullMatrix<double> hessian;
      };

      /**
       * The barrier energy of the pair @p x of @p kind with the features
       * @p c (closest(), kept while they are evaluated), the factor
       * \f$w\kappa\f$ @p weight_stiffness, the activation distance
       * @p d_hat and, for edge-edge pairs, the mollifier threshold
       * @p epsilon_x (mollifier_threshold(); ignored otherwise). The
       * gradient is filled where @p derivatives > 0, the Hessian where it
       * is 2. Zero where the squared distance is d_hat^2 or more.
       *
       * The derivatives are in closed form: those of the squared distance
       * from its minimum over the features' parameters (the envelope
       * theorem for the gradient, the implicit function theorem for the
       * Hessian: a Schur complement of at most 2 x 2), those of the
       * mollifier from \f$x = |u|^2 |v|^2 - (u \cdot v)^2\f$, combined by
       * the chain rule.
       */
      template <int dim>
      void
      pair_energy(const PairKind         kind,
                  const Closest         &c,
                  const PairPoints<dim> &x,
                  const double           weight_stiffness,
                  const double           d_hat,
                  const double           epsilon_x,
                  const unsigned int     derivatives,
                  PairEnergy            &result);

      /// pair_energy() by nested forward automatic differentiation
      /// (Sacado) of the formulas: the reference the closed form is tested
      /// and benchmarked against.
      template <int dim>
      void
      pair_energy_automatic(const PairKind         kind,
                            const Closest         &c,
                            const PairPoints<dim> &x,
                            const double           weight_stiffness,
                            const double           d_hat,
                            const double           epsilon_x,
                            const unsigned int     derivatives,
                            PairEnergy            &result);

      /**
       * The coefficients beta of the difference of the closest points of
       * the pair @p x of @p kind with the features @p c, \f$r = \sum_k
       * \beta_k x_k\f$ (the first primitive's closest point minus the
       * second's), over the pair's n_points(kind) points (0 for a point
       * that is not among the features): |r|^2 is the squared distance,
       * and beta, held fixed, maps the points' displacements to their
       * relative displacement at the contact (the lagged friction of IPC,
       * Li et al. 2020, Sec. 5, whose tangent bases span the plane normal
       * to r).
       */
      template <int dim>
      std::array<double, 4>
      difference_coefficients(const PairKind         kind,
                              const Closest         &c,
                              const PairPoints<dim> &x);

      /**
       * The normal force of a pair, \f$\lambda = -\partial E/\partial d\f$
       * with the mollifier held fixed: \f$-w\kappa\, m\, (d/\hat d)\,
       * b'(d^2/\hat d^2)\f$ for the pair_energy() of the same arguments
       * (N; negative for a negative weight, 0 beyond d_hat).
       */
      template <int dim>
      double
      normal_force(const PairKind         kind,
                   const Closest         &c,
                   const PairPoints<dim> &x,
                   const double           weight_stiffness,
                   const double           d_hat,
                   const double           epsilon_x);

      /// The positive semidefinite part of the symmetric @p matrix (its
      /// negative eigenvalues set to zero), in place: the eigenpairs of the
      /// negative eigenvalues, from Eigen's symmetric eigensolver (cyclic
      /// Jacobi rotations where it fails), are subtracted; a matrix without
      /// a negative eigenvalue is left as it is.
      void
      project_to_psd(FullMatrix<double> &matrix);

      /**
       * Additive continuous collision detection (Li, Kaufman and Jiang,
       * "Codimensional Incremental Potential Contact", 2021, Alg. 1, ACCD)
       * of the pair @p x of @p kind, whose points move on the straight
       * lines x_i + s dx_i, s in [0, @p s_max]: the largest s up to s_max
       * (s_max itself if the pair stays clear) such that the pair's
       * distance stays positive on [0, s] and is at least @p fraction of
       * its distance at s = 0 there. The relative motion (the mean
       * displacement removed) bounds how fast the distance can shrink,
       * \f$l = \max_{\text{side A}} |dx_i| + \max_{\text{side B}} |dx_j|\f$;
       * s is advanced by steps that cannot close the remaining distance.
       * After @p max_iterations steps (a pair that grazes with a motion
       * much longer than its distance) the s reached so far is returned:
       * still safe, only conservative. Zero where the pair touches at
       * s = 0. With @p stop, the search ends at the first safe s at or
       * past it and returns that s (whatever lies beyond): min(result,
       * stop) is the same as without it, at the cost of the advances up
       * to stop (the smallest step over many pairs, each pair's own
       * step, not capped by the others').
       */
      template <int dim>
      double
      additive_ccd(const PairKind         kind,
                   const PairPoints<dim> &x,
                   const PairPoints<dim> &dx,
                   const double           fraction,
                   const double           s_max = 1.,
                   const double stop = std::numeric_limits<double>::infinity(),
                   const unsigned int max_iterations = 100000);
    } // namespace PrimitiveDistance
  }   // namespace Contact
} // namespace InvertibleElasticity

#endif
