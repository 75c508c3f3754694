// Distances between collision-surface primitives, IPC's barrier of a pair
// with its exact derivatives, and additive CCD.

#include <invertible_elasticity/contact/obstacle.h>
#include <invertible_elasticity/contact/primitive_distance.h>

#include <Eigen/Eigenvalues>
#include <Sacado.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace PrimitiveDistance
    {
      namespace
      {
        /// A point of coordinates of number type T.
        template <typename T, int dim>
        using Vec = std::array<T, dim>;

        template <typename T, int dim>
        Vec<T, dim>
        minus(const Vec<T, dim> &a, const Vec<T, dim> &b)
        {
          Vec<T, dim> r;
          for (int i = 0; i < dim; ++i)
            r[i] = a[i] - b[i];
          return r;
        }

        template <typename T, int dim>
        T
        dot(const Vec<T, dim> &a, const Vec<T, dim> &b)
        {
          T r = a[0] * b[0];
          for (int i = 1; i < dim; ++i)
            r += a[i] * b[i];
          return r;
        }

        template <typename T>
        Vec<T, 3>
        cross(const Vec<T, 3> &a, const Vec<T, 3> &b)
        {
          return {{a[1] * b[2] - a[2] * b[1],
                   a[2] * b[0] - a[0] * b[2],
                   a[0] * b[1] - a[1] * b[0]}};
        }

        /// The formulas of the squared distance on the points @p p of the
        /// features (in the formula's order).
        template <typename T, int dim>
        T
        formula(const Type type, const std::array<Vec<T, dim>, 4> &p)
        {
          switch (type)
            {
                case Type::point_point: {
                  const auto d = minus<T, dim>(p[0], p[1]);
                  return dot<T, dim>(d, d);
                }
                case Type::point_line: {
                  const auto a = minus<T, dim>(p[1], p[0]);
                  const auto b = minus<T, dim>(p[2], p[0]);
                  const auto e = minus<T, dim>(p[2], p[1]);
                  if constexpr (dim == 2)
                    {
                      const T c = a[0] * b[1] - a[1] * b[0];
                      return c * c / dot<T, dim>(e, e);
                    }
                  else
                    {
                      const auto c = cross<T>(a, b);
                      return dot<T, dim>(c, c) / dot<T, dim>(e, e);
                    }
                }
              case Type::point_plane:
                case Type::line_line: {
                  if constexpr (dim == 3)
                    {
                      // point-plane: q = p - t0, n = (t1 - t0) x (t2 - t0);
                      // line-line: q = b0 - a0, n = (a1 - a0) x (b1 - b0).
                      const bool plane = (type == Type::point_plane);
                      const auto q     = plane ? minus<T, dim>(p[0], p[1]) :
                                                 minus<T, dim>(p[2], p[0]);
                      const auto n     = plane ?
                                           cross<T>(minus<T, dim>(p[2], p[1]),
                                                minus<T, dim>(p[3], p[1])) :
                                           cross<T>(minus<T, dim>(p[1], p[0]),
                                                minus<T, dim>(p[3], p[2]));
                      const T    f     = dot<T, dim>(q, n);
                      return f * f / dot<T, dim>(n, n);
                    }
                  break;
                }
            }
          return T(std::numeric_limits<double>::quiet_NaN());
        }

        template <int dim>
        Vec<double, dim>
        vec(const Point<dim> &x)
        {
          Vec<double, dim> r;
          for (int i = 0; i < dim; ++i)
            r[i] = x[i];
          return r;
        }

        /// The closest features of the point x[p] and the segment x[e0],
        /// x[e1]: an end point where the projection falls outside.
        template <int dim>
        Closest
        point_segment(const PairPoints<dim> &x,
                      const unsigned int     p,
                      const unsigned int     e0,
                      const unsigned int     e1)
        {
          const Tensor<1, dim> e  = x[e1] - x[e0];
          const double         ee = e * e;
          const double         s  = ee > 0. ? ((x[p] - x[e0]) * e) / ee : 0.;
          Closest              c;
          if (s <= 0.)
            {
              c.type   = Type::point_point;
              c.points = {{p, e0, 0, 0}};
            }
          else if (s >= 1.)
            {
              c.type   = Type::point_point;
              c.points = {{p, e1, 0, 0}};
            }
          else
            {
              c.type   = Type::point_line;
              c.points = {{p, e0, e1, 0}};
            }
          return c;
        }

        /// The nearest of @p candidates.
        template <int dim, std::size_t n>
        Closest
        nearest(const std::array<Closest, n> &candidates,
                const PairPoints<dim>        &x)
        {
          Closest best   = candidates[0];
          double  best_d = squared_distance(best, x);
          for (std::size_t k = 1; k < n; ++k)
            {
              const double d = squared_distance(candidates[k], x);
              if (d < best_d)
                {
                  best   = candidates[k];
                  best_d = d;
                }
            }
          return best;
        }
      } // namespace



      template <int dim>
      Closest
      closest(const PairKind kind, const PairPoints<dim> &x)
      {
        if (kind == PairKind::point_edge)
          return point_segment<dim>(x, 0, 1, 2);
        if (kind == PairKind::point_point)
          {
            Closest c;
            c.points = {{0, 1, 0, 0}};
            return c;
          }
        if constexpr (dim == 3)
          {
            if (kind == PairKind::point_triangle)
              {
                // Inside: the barycentric coordinates of the projection
                // are all positive (a degenerate triangle has none).
                const Tensor<1, 3> e1 = x[2] - x[1], e2 = x[3] - x[1],
                                   q = x[0] - x[1];
                const double g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
                const double det = g11 * g22 - g12 * g12;
                // (Below 1e-12: a sliver whose plane is round-off; its
                // edges give the distance.)
                if (det > 1e-12 * g11 * g22)
                  {
                    const double b1 = (g22 * (e1 * q) - g12 * (e2 * q)) / det;
                    const double b2 = (g11 * (e2 * q) - g12 * (e1 * q)) / det;
                    if (b1 > 0. && b2 > 0. && b1 + b2 < 1.)
                      {
                        Closest c;
                        c.type = Type::point_plane;
                        return c;
                      }
                  }
                return nearest<3, 3>({{point_segment<3>(x, 0, 1, 2),
                                       point_segment<3>(x, 0, 2, 3),
                                       point_segment<3>(x, 0, 3, 1)}},
                                     x);
              }
            // Edge-edge: the lines' closest points, where both fall inside
            // the segments and the edges are not parallel.
            const Tensor<1, 3> ea = x[1] - x[0], eb = x[3] - x[2],
                               w = x[0] - x[2];
            const double a = ea * ea, b = ea * eb, c = eb * eb;
            const double d = ea * w, e = eb * w;
            const double det = a * c - b * b;
            // Parallel to round-off (sin^2 of the angle below 1e-10, where
            // det carries errors of 1e-16 a c): the point-edge distances.
            if (det > 1e-10 * a * c)
              {
                const double s = (b * e - c * d) / det;
                const double t = (a * e - b * d) / det;
                if (s > 0. && s < 1. && t > 0. && t < 1.)
                  {
                    Closest result;
                    result.type = Type::line_line;
                    return result;
                  }
              }
            return nearest<3, 4>({{point_segment<3>(x, 0, 2, 3),
                                   point_segment<3>(x, 1, 2, 3),
                                   point_segment<3>(x, 2, 0, 1),
                                   point_segment<3>(x, 3, 0, 1)}},
                                 x);
          }
        (void)kind;
        return Closest();
      }



      template <int dim>
      double
      squared_distance(const Closest &c, const PairPoints<dim> &x)
      {
        std::array<Vec<double, dim>, 4> p;
        for (unsigned int k = 0; k < 4; ++k)
          p[k] = vec<dim>(x[c.points[k]]);
        return formula<double, dim>(c.type, p);
      }



      double
      mollifier_threshold(const PairPoints<3> &X)
      {
        return 1e-3 * (X[1] - X[0]).norm_square() * (X[3] - X[2]).norm_square();
      }



      namespace
      {
        /// The value of a (nested) Sacado number.
        inline double
        plain(const double x)
        {
          return x;
        }
        template <typename T, int N>
        double
        plain(const Sacado::Fad::SFad<T, N> &x)
        {
          return plain(x.val());
        }

        /// The energy of the pair on the coordinates @p z (point-major) in
        /// number type T.
        template <typename T, int dim, int N>
        T
        energy_of(const PairKind          kind,
                  const Closest          &c,
                  const std::array<T, N> &z,
                  const double            weight_stiffness,
                  const double            d_hat,
                  const double            epsilon_x)
        {
          std::array<Vec<T, dim>, 4> all;
          for (unsigned int k = 0; k < N / dim; ++k)
            for (int i = 0; i < dim; ++i)
              all[k][i] = z[k * dim + i];
          std::array<Vec<T, dim>, 4> p;
          for (unsigned int k = 0; k < 4; ++k)
            p[k] = all[c.points[k] < N / dim ? c.points[k] : 0];
          using std::log;
          const T y = formula<T, dim>(c.type, p) / (d_hat * d_hat);
          T       e = -(y - 1.) * (y - 1.) * log(y);
          if constexpr (dim == 3)
            if (kind == PairKind::edge_edge)
              {
                const auto n = cross<T>(minus<T, 3>(all[1], all[0]),
                                        minus<T, 3>(all[3], all[2]));
                const T    s = dot<T, 3>(n, n);
                if (plain(s) < epsilon_x)
                  e *= (2. - s / epsilon_x) * s / epsilon_x;
              }
          (void)kind;
          (void)epsilon_x;
          return 0.5 * weight_stiffness * d_hat * e;
        }
      } // namespace



      template <int dim>
      void
      pair_energy_automatic(const PairKind         kind,
                            const Closest         &c,
                            const PairPoints<dim> &x,
                            const double           weight_stiffness,
                            const double           d_hat,
                            const double           epsilon_x,
                            const unsigned int     derivatives,
                            PairEnergy            &result)
      {
        constexpr int      N = (dim == 3 ? 12 : 6);
        const unsigned int n = n_points(kind) * dim;
        result.value         = 0.;
        if (derivatives > 0)
          result.gradient.reinit(n);
        if (derivatives > 1)
          result.hessian.reinit(n, n);
        if (!(squared_distance(c, x) < d_hat * d_hat))
          return;
        if (derivatives == 0)
          {
            std::array<double, N> z{};
            for (unsigned int k = 0; k < n; ++k)
              z[k] = x[k / dim][k % dim];
            result.value = energy_of<double, dim, N>(
              kind, c, z, weight_stiffness, d_hat, epsilon_x);
            return;
          }
        using Inner = Sacado::Fad::SFad<double, N>;
        using Outer = Sacado::Fad::SFad<Inner, N>;
        std::array<Outer, N> z;
        for (unsigned int k = 0; k < static_cast<unsigned int>(N); ++k)
          {
            const double v = k < n ? x[k / dim][k % dim] : 0.;
            z[k]           = Outer(N, k, Inner(N, k, v));
          }
        // A pair with three points: the fourth's coordinates are unused.
        const Outer e = energy_of<Outer, dim, N>(
          kind, c, z, weight_stiffness, d_hat, epsilon_x);
        result.value = e.val().val();
        for (unsigned int i = 0; i < n && derivatives > 0; ++i)
          {
            result.gradient[i] = e.dx(i).val();
            if (derivatives > 1)
              for (unsigned int j = 0; j < n; ++j)
                result.hessian(i, j) = e.dx(i).dx(j);
          }
        if (derivatives > 1)
          // Symmetric to round-off; symmetric exactly for the projection.
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < i; ++j)
              result.hessian(i, j) = result.hessian(j, i) =
                0.5 * (result.hessian(i, j) + result.hessian(j, i));
      }



      namespace
      {
        /**
         * The squared distance of the features @p c of @p x and its
         * gradient @p g and Hessian @p H with respect to the pair's
         * coordinates (sized and zeroed by the caller), in closed form.
         *
         * Each formula is the minimum over the unbounded features'
         * parameters u (point-line t; point-plane b1, b2; line-line s, t)
         * of |r|^2, r = sum_k f_k(u) x_k the difference of the closest
         * points, with coefficients f affine in u. At the minimum r . g_a
         * = 0 for g_a = dr/du_a, so (envelope theorem) the gradient is
         * 2 f_k r, and with du/dx from the optimality condition
         * (implicit function theorem) the Hessian is
         * \f$2 f f^T \otimes I - 2 M G^{-1} M^T\f$, \f$G_{ab} = g_a \cdot
         * g_b\f$, \f$M_{(k,i),a} = f_k g_{a,i} + (\partial f_k/\partial
         * u_a) r_i\f$ (the Schur complement of the Hessian of |r|^2 in
         * (x, u)). The features chosen are non-degenerate, so G is
         * invertible.
         */
        /// The coordinates (alpha, beta) of @p w in the plane of @p a and
        /// @p b, w = alpha a + beta b + h n / |n| with n = a x b, from triple
        /// products (the Gram determinant |a|^2 |b|^2 - (a.b)^2 would lose
        /// all its digits on a sliver or nearly parallel edges, |n|^2 does
        /// not); n, (w . n) / |n|^2 and |n|^2 in @p normal, @p normal_part
        /// and @p gram.
        std::pair<double, double>
        plane_coordinates(const Tensor<1, 3> &w,
                          const Tensor<1, 3> &a,
                          const Tensor<1, 3> &b,
                          Tensor<1, 3>       &normal,
                          double             &normal_part,
                          double             &gram)
        {
          normal = cross_product_3d(a, b);
          gram   = normal * normal;
          if (!(gram > 0.))
            {
              normal_part = 0.;
              return {0., 0.};
            }
          normal_part = (w * normal) / gram;
          return {(cross_product_3d(w, b) * normal) / gram,
                  (cross_product_3d(a, w) * normal) / gram};
        }

        template <int dim>
        void
        squared_distance_derivatives(const Closest         &c,
                                     const PairPoints<dim> &x,
                                     Vector<double>        &g,
                                     FullMatrix<double>    &H)
        {
          const auto                          &q = c.points;
          unsigned int                         m = 2, n_u = 0;
          std::array<double, 4>                f{{1., -1., 0., 0.}};
          std::array<std::array<double, 2>, 4> df{};
          // Point-plane and line-line: the normal n, r's component along
          // it, (r . n) / |n|^2, and |n|^2.
          Tensor<1, dim> normal;
          double         normal_part = 0., gram = 0.;
          switch (c.type)
            {
              case Type::point_point:
                break;
                case Type::point_line: {
                  const Tensor<1, dim> e  = x[q[2]] - x[q[1]];
                  const double         ee = e * e;
                  const double         t =
                    ee > 0. ? ((x[q[0]] - x[q[1]]) * e) / ee : 0.;
                  m        = 3;
                  n_u      = 1;
                  f        = {{1., -(1. - t), -t, 0.}};
                  df[1][0] = 1.;
                  df[2][0] = -1.;
                  break;
                }
                case Type::point_plane: {
                  // w = b1 e1 + b2 e2 + h n / |n|.
                  if constexpr (dim == 3)
                    {
                      const auto [b1, b2] = plane_coordinates(x[q[0]] - x[q[1]],
                                                              x[q[2]] - x[q[1]],
                                                              x[q[3]] - x[q[1]],
                                                              normal,
                                                              normal_part,
                                                              gram);
                      f                   = {{1., -(1. - b1 - b2), -b1, -b2}};
                    }
                  m     = 4;
                  n_u   = 2;
                  df[1] = {{1., 1.}};
                  df[2] = {{-1., 0.}};
                  df[3] = {{0., -1.}};
                  break;
                }
                case Type::line_line: {
                  // w = -s u + t v + h n / |n| (w + s u - t v is r).
                  if constexpr (dim == 3)
                    {
                      const auto [minus_s, t] =
                        plane_coordinates(x[q[0]] - x[q[2]],
                                          x[q[1]] - x[q[0]],
                                          x[q[3]] - x[q[2]],
                                          normal,
                                          normal_part,
                                          gram);
                      const double s = -minus_s;
                      f              = {{1. - s, s, -(1. - t), -t}};
                    }
                  m     = 4;
                  n_u   = 2;
                  df[0] = {{-1., 0.}};
                  df[1] = {{1., 0.}};
                  df[2] = {{0., 1.}};
                  df[3] = {{0., -1.}};
                  break;
                }
            }
          Tensor<1, dim>                r;
          std::array<Tensor<1, dim>, 2> dr;
          for (unsigned int k = 0; k < m; ++k)
            {
              r += f[k] * x[q[k]];
              for (unsigned int a = 0; a < n_u; ++a)
                dr[a] += df[k][a] * x[q[k]];
            }
          // The plane's and the lines' r along their normal, without the
          // cancellation of the sum (r is normal to both dr).
          if (n_u == 2)
            r = normal_part * normal;
          // G^{-1} (1 x 1 or 2 x 2; det G = |dr_0 x dr_1|^2 = |n|^2).
          double Gi[2][2] = {{0., 0.}, {0., 0.}};
          if (n_u == 1)
            Gi[0][0] = 1. / (dr[0] * dr[0]);
          else if (n_u == 2)
            {
              const double g00 = dr[0] * dr[0], g01 = dr[0] * dr[1],
                           g11 = dr[1] * dr[1];
              const double det = gram;
              Gi[0][0]         = g11 / det;
              Gi[1][1]         = g00 / det;
              Gi[0][1] = Gi[1][0] = -g01 / det;
            }
          // M's rows of the features' coordinates (slot k, component i),
          // and then G^{-1} M^T.
          double M[4 * dim][2] = {}, GM[4 * dim][2] = {};
          for (unsigned int k = 0; k < m; ++k)
            for (int i = 0; i < dim; ++i)
              for (unsigned int a = 0; a < n_u; ++a)
                M[k * dim + i][a] = f[k] * dr[a][i] + df[k][a] * r[i];
          for (unsigned int K = 0; K < m * dim; ++K)
            for (unsigned int a = 0; a < n_u; ++a)
              for (unsigned int b = 0; b < n_u; ++b)
                GM[K][a] += Gi[a][b] * M[K][b];
          for (unsigned int k = 0; k < m; ++k)
            for (int i = 0; i < dim; ++i)
              {
                const unsigned int I = q[k] * dim + i;
                g[I] += 2. * f[k] * r[i];
                for (unsigned int l = 0; l < m; ++l)
                  for (int j = 0; j < dim; ++j)
                    {
                      const unsigned int J = q[l] * dim + j;
                      double             h = (i == j ? 2. * f[k] * f[l] : 0.);
                      for (unsigned int a = 0; a < n_u; ++a)
                        h -= 2. * M[k * dim + i][a] * GM[l * dim + j][a];
                      H(I, J) += h;
                    }
              }
        }
      } // namespace



      template <int dim>
      void
      pair_energy(const PairKind         kind,
                  const Closest         &c,
                  const PairPoints<dim> &x,
                  const double           weight_stiffness,
                  const double           d_hat,
                  const double           epsilon_x,
                  const unsigned int     derivatives,
                  PairEnergy            &result)
      {
        const unsigned int n = n_points(kind) * dim;
        result.value         = 0.;
        if (derivatives > 0)
          result.gradient.reinit(n);
        if (derivatives > 1)
          result.hessian.reinit(n, n);
        const double d2 = squared_distance(c, x);
        if (!(d2 < d_hat * d_hat))
          return;
        // E = C b(y) m, y = d^2 / d_hat^2, C = w kappa d_hat / 2.
        const double C  = 0.5 * weight_stiffness * d_hat;
        const double y  = d2 / (d_hat * d_hat);
        const double b  = barrier(y);
        double       mo = 1., m1 = 0., m2 = 0.;
        // The mollifier's argument s = |u x v|^2, u = x1 - x0, v = x3 - x2.
        Tensor<1, dim> u, v;
        bool           mollified = false;
        if constexpr (dim == 3)
          if (kind == PairKind::edge_edge)
            {
              u              = x[1] - x[0];
              v              = x[3] - x[2];
              const double s = cross_product_3d(u, v).norm_square();
              if (s < epsilon_x)
                {
                  mollified = true;
                  mo        = (2. - s / epsilon_x) * s / epsilon_x;
                  m1        = 2. * (1. - s / epsilon_x) / epsilon_x;
                  m2        = -2. / (epsilon_x * epsilon_x);
                }
            }
        (void)epsilon_x;
        result.value = C * b * mo;
        if (derivatives == 0)
          return;
        Vector<double>     gd(n);
        FullMatrix<double> Hd(n, n);
        squared_distance_derivatives<dim>(c, x, gd, Hd);
        const double b1 = barrier_derivative(y) / (d_hat * d_hat);
        const double b2 = barrier_second_derivative(y) / std::pow(d_hat, 4);
        // The mollifier's s: its gradient and Hessian on the pair's points
        // (x0, x1 move u by -1, +1; x2, x3 move v), from
        // d s/du = 2 (|v|^2 u - (u.v) v), d^2 s/du^2 = 2 (|v|^2 I - v v^T),
        // d^2 s/du dv = 4 u v^T - 2 v u^T - 2 (u.v) I.
        Vector<double> gs(n);
        if (mollified)
          {
            const double   uu = u * u, vv = v * v, uv = u * v;
            Tensor<1, dim> su    = 2. * (vv * u - uv * v),
                           sv    = 2. * (uu * v - uv * u);
            const double sign[4] = {-1., 1., -1., 1.};
            const bool   on_u[4] = {true, true, false, false};
            for (unsigned int P = 0; P < 4; ++P)
              for (int i = 0; i < dim; ++i)
                gs[P * dim + i] = sign[P] * (on_u[P] ? su[i] : sv[i]);
            for (unsigned int i = 0; i < n && derivatives > 0; ++i)
              result.gradient[i] = C * (b1 * mo * gd[i] + b * m1 * gs[i]);
            if (derivatives > 1)
              for (unsigned int P = 0; P < 4; ++P)
                for (unsigned int Q = 0; Q < 4; ++Q)
                  for (int i = 0; i < dim; ++i)
                    for (int j = 0; j < dim; ++j)
                      {
                        double hs;
                        if (on_u[P] && on_u[Q])
                          hs = 2. * ((i == j ? vv : 0.) - v[i] * v[j]);
                        else if (!on_u[P] && !on_u[Q])
                          hs = 2. * ((i == j ? uu : 0.) - u[i] * u[j]);
                        else if (on_u[P])
                          hs = 4. * u[i] * v[j] - 2. * v[i] * u[j] -
                               (i == j ? 2. * uv : 0.);
                        else
                          hs = 4. * v[i] * u[j] - 2. * u[i] * v[j] -
                               (i == j ? 2. * uv : 0.);
                        const unsigned int I = P * dim + i, J = Q * dim + j;
                        result.hessian(I, J) =
                          C * (b2 * mo * gd[I] * gd[J] + b1 * mo * Hd(I, J) +
                               b1 * m1 * (gd[I] * gs[J] + gs[I] * gd[J]) +
                               b * (m2 * gs[I] * gs[J] +
                                    m1 * sign[P] * sign[Q] * hs));
                      }
          }
        else
          {
            for (unsigned int i = 0; i < n; ++i)
              result.gradient[i] = C * b1 * gd[i];
            if (derivatives > 1)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  result.hessian(i, j) =
                    C * (b2 * gd[i] * gd[j] + b1 * Hd(i, j));
          }
        if (derivatives > 1)
          // Symmetric to round-off; symmetric exactly for the projection.
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < i; ++j)
              result.hessian(i, j) = result.hessian(j, i) =
                0.5 * (result.hessian(i, j) + result.hessian(j, i));
      }



      template <int dim>
      std::array<double, 4>
      difference_coefficients(const PairKind         kind,
                              const Closest         &c,
                              const PairPoints<dim> &x)
      {
        // The features' coefficients, in the formula's order.
        std::array<double, 4> f{{1., -1., 0., 0.}};
        const auto           &q = c.points;
        switch (c.type)
          {
            case Type::point_point:
              break;
              case Type::point_line: {
                // p - ((1 - t) e0 + t e1), t of the projection.
                const Tensor<1, dim> e  = x[q[2]] - x[q[1]];
                const double         ee = e * e;
                const double         t =
                  ee > 0. ? std::clamp(((x[q[0]] - x[q[1]]) * e) / ee, 0., 1.) :
                                    0.;
                f = {{1., -(1. - t), -t, 0.}};
                break;
              }
              case Type::point_plane: {
                // p - (b0 t0 + b1 t1 + b2 t2), the projection's barycentric
                // coordinates.
                const Tensor<1, dim> e1 = x[q[2]] - x[q[1]],
                                     e2 = x[q[3]] - x[q[1]],
                                     w  = x[q[0]] - x[q[1]];
                const double g11 = e1 * e1, g12 = e1 * e2, g22 = e2 * e2;
                const double det = g11 * g22 - g12 * g12;
                const double b1 =
                  det > 0. ? (g22 * (e1 * w) - g12 * (e2 * w)) / det : 0.;
                const double b2 =
                  det > 0. ? (g11 * (e2 * w) - g12 * (e1 * w)) / det : 0.;
                f = {{1., -(1. - b1 - b2), -b1, -b2}};
                break;
              }
              case Type::line_line: {
                // (1 - s) a0 + s a1 - ((1 - t) b0 + t b1), the lines'
                // closest points.
                const Tensor<1, dim> u = x[q[1]] - x[q[0]],
                                     v = x[q[3]] - x[q[2]],
                                     w = x[q[0]] - x[q[2]];
                const double a = u * u, b = u * v, cc = v * v, d = u * w,
                             e   = v * w;
                const double det = a * cc - b * b;
                const double s   = det > 0. ? (b * e - cc * d) / det : 0.;
                const double t   = det > 0. ? (a * e - b * d) / det : 0.;
                f                = {{1. - s, s, -(1. - t), -t}};
                break;
              }
          }
        std::array<double, 4> beta{{0., 0., 0., 0.}};
        const unsigned int    n = n_points(kind);
        const unsigned int    m = c.type == Type::point_point ?
                                    2 :
                                    (c.type == Type::point_line ? 3 : 4);
        for (unsigned int k = 0; k < m; ++k)
          if (q[k] < n)
            beta[q[k]] += f[k];
        // The first primitive's point first: its coefficients sum to 1.
        double first = 0.;
        for (unsigned int k = 0; k < (kind == PairKind::edge_edge ? 2u : 1u);
             ++k)
          first += beta[k];
        if (first < 0.)
          for (auto &b : beta)
            b = -b;
        return beta;
      }



      template <int dim>
      double
      normal_force(const PairKind         kind,
                   const Closest         &c,
                   const PairPoints<dim> &x,
                   const double           weight_stiffness,
                   const double           d_hat,
                   const double           epsilon_x)
      {
        const double d2 = squared_distance(c, x);
        if (!(d2 < d_hat * d_hat) || !(d2 > 0.))
          return 0.;
        double m = 1.;
        if constexpr (dim == 3)
          if (kind == PairKind::edge_edge)
            {
              const double s =
                cross_product_3d(x[1] - x[0], x[3] - x[2]).norm_square();
              if (s < epsilon_x)
                m = (2. - s / epsilon_x) * s / epsilon_x;
            }
        (void)kind;
        (void)epsilon_x;
        return -weight_stiffness * m * (std::sqrt(d2) / d_hat) *
               barrier_derivative(d2 / (d_hat * d_hat));
      }



      namespace
      {
        /// The projection by cyclic Jacobi rotations (the fallback where
        /// LAPACK fails).
        void
        project_by_jacobi(FullMatrix<double> &A);
      } // namespace



      void
      project_to_psd(FullMatrix<double> &A)
      {
        // A+ = A - sum over the negative eigenvalues of lambda v v^T, the
        // eigenpairs from Eigen's symmetric solver (Householder
        // tridiagonalization and the implicit symmetric QR algorithm): at
        // the groups' sizes (about 12) in about half the time of the
        // reference LAPACK's dsyev (doc/benchmarks.md).
        const unsigned int n = A.m();
        if (n == 0)
          return;
        double scale  = 0.;
        bool   finite = true;
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              scale  = std::max(scale, std::abs(A(i, j)));
              finite = finite && std::isfinite(A(i, j));
            }
        if (scale == 0.)
          return;
        if (!finite)
          {
            project_by_jacobi(A);
            return;
          }
        // Reused between calls (one per pair group).
        thread_local Eigen::MatrixXd                                a;
        thread_local Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
        a.resize(n, n);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            a(i, j) = 0.5 * (A(i, j) + A(j, i));
        solver.compute(a);
        if (solver.info() != Eigen::Success)
          {
            project_by_jacobi(A);
            return;
          }
        const auto &w = solver.eigenvalues();
        if (!(w[0] < 0.))
          return;
        const auto  &V        = solver.eigenvectors();
        unsigned int negative = 0;
        while (negative < n && w[negative] < 0.)
          ++negative;
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j <= i; ++j)
            {
              double sum = a(i, j);
              for (unsigned int k = 0; k < negative; ++k)
                sum -= V(i, k) * w[k] * V(j, k);
              A(i, j) = A(j, i) = sum;
            }
      }



      namespace
      {
        void
        project_by_jacobi(FullMatrix<double> &A)
        {
          const unsigned int n = A.m();
          FullMatrix<double> V(n, n);
          for (unsigned int i = 0; i < n; ++i)
            V(i, i) = 1.;
          double scale = 0.;
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              scale = std::max(scale, std::abs(A(i, j)));
          if (scale == 0.)
            return;
          // Cyclic Jacobi (Golub and Van Loan, Sec. 8.5): each rotation
          // zeroes one off-diagonal entry.
          for (unsigned int sweep = 0; sweep < 50; ++sweep)
            {
              double off = 0.;
              for (unsigned int p = 0; p < n; ++p)
                for (unsigned int q = p + 1; q < n; ++q)
                  off += A(p, q) * A(p, q);
              if (off <= 1e-32 * scale * scale)
                break;
              for (unsigned int p = 0; p < n; ++p)
                for (unsigned int q = p + 1; q < n; ++q)
                  {
                    if (std::abs(A(p, q)) <= 1e-300)
                      continue;
                    const double theta = (A(q, q) - A(p, p)) / (2. * A(p, q));
                    const double t =
                      (theta >= 0. ? 1. : -1.) /
                      (std::abs(theta) + std::sqrt(theta * theta + 1.));
                    const double cs = 1. / std::sqrt(t * t + 1.), sn = t * cs;
                    for (unsigned int k = 0; k < n; ++k)
                      {
                        const double akp = A(k, p), akq = A(k, q);
                        A(k, p) = cs * akp - sn * akq;
                        A(k, q) = sn * akp + cs * akq;
                      }
                    for (unsigned int k = 0; k < n; ++k)
                      {
                        const double apk = A(p, k), aqk = A(q, k);
                        A(p, k) = cs * apk - sn * aqk;
                        A(q, k) = sn * apk + cs * aqk;
                      }
                    for (unsigned int k = 0; k < n; ++k)
                      {
                        const double vkp = V(k, p), vkq = V(k, q);
                        V(k, p) = cs * vkp - sn * vkq;
                        V(k, q) = sn * vkp + cs * vkq;
                      }
                  }
            }
          // A = V diag(max(lambda, 0)) V^T.
          Vector<double> lambda(n);
          for (unsigned int i = 0; i < n; ++i)
            lambda[i] = std::max(A(i, i), 0.);
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              {
                double sum = 0.;
                for (unsigned int k = 0; k < n; ++k)
                  sum += V(i, k) * lambda[k] * V(j, k);
                A(i, j) = sum;
              }
        }



      } // namespace



      template <int dim>
      double
      additive_ccd(const PairKind         kind,
                   const PairPoints<dim> &x0,
                   const PairPoints<dim> &dx0,
                   const double           fraction,
                   const double           s_max,
                   const double           stop,
                   const unsigned int     max_iterations)
      {
        const unsigned int n = n_points(kind);
        // The sides whose relative motion bounds the distance's rate:
        // the point against the triangle (segment), edge against edge.
        const unsigned int first_b = (kind == PairKind::edge_edge ? 2 : 1);
        PairPoints<dim>    dx      = dx0;
        Tensor<1, dim>     mean;
        for (unsigned int k = 0; k < n; ++k)
          mean += dx[k];
        mean /= n;
        double la = 0., lb = 0.;
        for (unsigned int k = 0; k < n; ++k)
          {
            dx[k] -= mean;
            (k < first_b ? la : lb) =
              std::max(k < first_b ? la : lb, dx[k].norm());
          }
        const double l = la + lb;
        double       d = std::sqrt(squared_distance<dim>(kind, x0));
        if (!(d > 0.))
          return 0.;
        if (!(l > 0.))
          return s_max;
        const double target = fraction * d;
        double       s      = 0.;
        double       step   = (1. - fraction) * d / l;
        for (unsigned int it = 0; it < max_iterations; ++it)
          {
            const double    next = s + step;
            PairPoints<dim> x;
            for (unsigned int k = 0; k < n; ++k)
              x[k] = x0[k] + std::min(next, s_max) * dx0[k];
            d = std::sqrt(squared_distance<dim>(kind, x));
            if (s > 0. && d < target)
              return s;
            if (next >= s_max)
              // The last advance reached s_max without the distance
              // falling below the target at s_max: the motion over [s,
              // s_max] is shorter than the distance's bound. The first
              // advance, (1 - fraction) d / l, is safe by the bound itself
              // (the distance falls by at most l s): a distance a round-off
              // below the target there (s_max the pair's own first advance,
              // found by another pair of the same point) is not a reason
              // to stop at 0.
              return (s > 0. && d < target) ? s : s_max;
            s = next;
            if (s >= stop)
              return s;
            step = 0.9 * d / l;
          }
        return s;
      }



      template Closest
      closest<2>(const PairKind, const PairPoints<2> &);
      template Closest
      closest<3>(const PairKind, const PairPoints<3> &);
      template double
      squared_distance<2>(const Closest &, const PairPoints<2> &);
      template double
      squared_distance<3>(const Closest &, const PairPoints<3> &);
      template void
      pair_energy<2>(const PairKind,
                     const Closest &,
                     const PairPoints<2> &,
                     const double,
                     const double,
                     const double,
                     const unsigned int,
                     PairEnergy &);
      template void
      pair_energy_automatic<2>(const PairKind,
                               const Closest &,
                               const PairPoints<2> &,
                               const double,
                               const double,
                               const double,
                               const unsigned int,
                               PairEnergy &);
      template void
      pair_energy<3>(const PairKind,
                     const Closest &,
                     const PairPoints<3> &,
                     const double,
                     const double,
                     const double,
                     const unsigned int,
                     PairEnergy &);
      template void
      pair_energy_automatic<3>(const PairKind,
                               const Closest &,
                               const PairPoints<3> &,
                               const double,
                               const double,
                               const double,
                               const unsigned int,
                               PairEnergy &);
      template std::array<double, 4>
      difference_coefficients<2>(const PairKind,
                                 const Closest &,
                                 const PairPoints<2> &);
      template std::array<double, 4>
      difference_coefficients<3>(const PairKind,
                                 const Closest &,
                                 const PairPoints<3> &);
      template double
      normal_force<2>(const PairKind,
                      const Closest &,
                      const PairPoints<2> &,
                      const double,
                      const double,
                      const double);
      template double
      normal_force<3>(const PairKind,
                      const Closest &,
                      const PairPoints<3> &,
                      const double,
                      const double,
                      const double);
      template double
      additive_ccd<2>(const PairKind,
                      const PairPoints<2> &,
                      const PairPoints<2> &,
                      const double,
                      const double,
                      const double,
                      const unsigned int);
      template double
      additive_ccd<3>(const PairKind,
                      const PairPoints<3> &,
                      const PairPoints<3> &,
                      const double,
                      const double,
                      const double,
                      const unsigned int);
    } // namespace PrimitiveDistance
  }   // namespace Contact
} // namespace InvertibleElasticity
