#ifndef invertible_elasticity_contact_ccd_h
#define invertible_elasticity_contact_ccd_h

#include <deal.II/base/point.h>

#include <array>
#include <vector>

namespace InvertibleElasticity
{
  using namespace dealii;

  namespace Contact
  {
    /**
     * Continuous collision detection of a point against a facet (a segment
     * in 2D, a triangle in 3D), every vertex moving on a straight line
     * over the interval s in [0, 1] (the linear trajectories of Provot
     * 1997 and of Bridson, Fedkiw and Anderson 2002, which IPC's CCD
     * assumes too). The point lies on the facet's line (plane) where the
     * polynomial det[e_1(s), ..., e_{d-1}(s), q(s)] vanishes, e_i = v_i -
     * v_0 and q = p - v_0: a quadratic in 2D, a cubic in 3D. Its roots in
     * [0, 1] are bracketed between the roots of its derivative and found
     * by bisection to round-off; at each, in the order of time, the point
     * is tested against the facet itself (its barycentric coordinates in
     * [-@p tolerance, 1 + @p tolerance]). Where the polynomial vanishes
     * identically (the point moves within the facet's line or plane; its
     * coefficients below 1e-14 of their scale), the point is tested at 65
     * times of the interval instead. Facets that degenerate (zero length
     * or area) at a root are not touched there.
     */
    namespace CCD
    {
      /// The roots in [0, 1] of c[0] + c[1] s + c[2] s^2 + c[3] s^3,
      /// ascending, to round-off; @p identically set where every
      /// coefficient is below 1e-14 of @p scale (then none are returned).
      std::vector<double>
      unit_interval_roots(const std::array<double, 4> &c,
                          const double                 scale,
                          bool                        &identically);

      /// Whether the point @p p0 -> @p p1 meets the facet with vertices
      /// @p v0[i] -> @p v1[i] (dim of them) at some s in [0, 1]; the first
      /// such s in @p s.
      template <int dim>
      bool
      point_facet(const Point<dim>                  &p0,
                  const Point<dim>                  &p1,
                  const std::array<Point<dim>, dim> &v0,
                  const std::array<Point<dim>, dim> &v1,
                  double                            &s,
                  const double                       tolerance = 1e-9);

      /// Whether the resting point @p p lies on the resting facet @p v:
      /// point_facet() with no motion (in its line or plane to 1e-14 of
      /// the scale, within it to @p tolerance).
      template <int dim>
      bool
      on_facet(const Point<dim>                  &p,
               const std::array<Point<dim>, dim> &v,
               const double                       tolerance = 1e-9);
    } // namespace CCD
  }   // namespace Contact
} // namespace InvertibleElasticity

#endif
