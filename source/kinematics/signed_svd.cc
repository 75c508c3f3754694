#include <invertible_elasticity/kinematics/signed_svd.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace InvertibleElasticity
{
  namespace Kinematics
  {
    namespace
    {
      constexpr double epsilon = std::numeric_limits<double>::epsilon();

      /**
       * Plane rotation (c, s) that diagonalises the symmetric 2x2 matrix
       * [[app, apq], [apq, aqq]] with the smaller of the two possible angles
       * (Golub and Van Loan, Algorithm 8.4.1). With J = [[c, s], [-s, c]],
       * J^T A J is diagonal.
       */
      inline void
      symmetric_schur_rotation(const double app,
                               const double apq,
                               const double aqq,
                               double      &c,
                               double      &s,
                               double      &t)
      {
        const double tau = (aqq - app) / (2. * apq);
        // For |tau| > 1e150, tau^2 would overflow; t = 1/(2 tau) is exact
        // to double precision there.
        if (std::abs(tau) > 1e150)
          t = 0.5 / tau;
        else
          t =
            (tau >= 0 ? 1. : -1.) / (std::abs(tau) + std::sqrt(1. + tau * tau));
        c = 1. / std::sqrt(1. + t * t);
        s = t * c;
      }

      /**
       * Cyclic Jacobi on the symmetric 3x3 matrix a (row-major, only the
       * entries (0,0), (1,1), (2,2), (0,1), (0,2), (1,2) are used); on exit
       * the diagonal of a holds the eigenvalues and the columns of q the
       * eigenvectors. Rotations stop once every off-diagonal entry is below
       * tolerance * (|a_00| + |a_11| + |a_22|).
       */
      inline void
      jacobi_eigen_3x3(double a[3][3], double q[3][3], const double tolerance)
      {
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            q[i][j] = (i == j ? 1. : 0.);

        constexpr unsigned int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
        // Cyclic Jacobi converges quadratically: 3-5 sweeps in practice;
        // the bound only guards against an endless loop.
        for (unsigned int sweep = 0; sweep < 12; ++sweep)
          {
            const double scale =
              std::abs(a[0][0]) + std::abs(a[1][1]) + std::abs(a[2][2]);
            const double threshold = tolerance * scale;
            bool         rotated   = false;
            for (const auto &pq : pairs)
              {
                const unsigned int p = pq[0], q_ = pq[1], r = 3 - p - q_;
                const double       apq = a[p][q_];
                if (!(std::abs(apq) > threshold))
                  continue;
                rotated = true;
                double c, s, t;
                symmetric_schur_rotation(a[p][p], apq, a[q_][q_], c, s, t);
                a[p][p] -= t * apq;
                a[q_][q_] += t * apq;
                a[p][q_] = a[q_][p] = 0.;
                const double arp = a[r][p], arq = a[r][q_];
                a[r][p] = a[p][r] = c * arp - s * arq;
                a[r][q_] = a[q_][r] = s * arp + c * arq;
                for (unsigned int k = 0; k < 3; ++k)
                  {
                    const double qkp = q[k][p], qkq = q[k][q_];
                    q[k][p]  = c * qkp - s * qkq;
                    q[k][q_] = s * qkp + c * qkq;
                  }
              }
            if (!rotated)
              break;
          }
      }

      /**
       * Rotation-variant SVD of the 2x2 matrix m = [[a, b], [c, d]]:
       * m = R(theta) diag(s0, s1) R(psi)^T, rotations given by cosine and
       * sine, s0 = Q + R >= |s1| = |Q - R|. With E = (a + d)/2,
       * F = (a - d)/2, G = (c + b)/2, H = (c - b)/2, Q = |(E, H)|,
       * R = |(F, G)|, a1 = arg(F, G) and a2 = arg(E, H):
       * theta = (a1 + a2)/2, found as the bisector of the unit vectors
       * e^{i a1} and e^{i a2} (no trigonometric function), and
       * psi = theta - a2. Both angles are defined modulo pi together, so
       * the bisector's sign does not matter.
       */
      inline void
      svd_2x2(const double a,
              const double b,
              const double c,
              const double d,
              double      &u_cos,
              double      &u_sin,
              double      &s0,
              double      &s1,
              double      &v_cos,
              double      &v_sin)
      {
        const double E = 0.5 * (a + d), F = 0.5 * (a - d), G = 0.5 * (c + b),
                     H = 0.5 * (c - b);
        const double Q = std::sqrt(E * E + H * H), R = std::sqrt(F * F + G * G);
        // Below 1e-150 the squares are no longer accurate; such a part of
        // the matrix is negligible and its angle arbitrary.
        double z1c = 1., z1s = 0., z2c = 1., z2s = 0.;
        if (R > 1e-150)
          {
            const double inv = 1. / R;
            z1c              = F * inv;
            z1s              = G * inv;
          }
        if (Q > 1e-150)
          {
            const double inv = 1. / Q;
            z2c              = E * inv;
            z2s              = H * inv;
          }
        // Bisector: z1 + z2, or -i (z1 - z2) when the two nearly cancel.
        double       wc = z1c + z2c, ws = z1s + z2s;
        const double dc = z1c - z2c, ds = z1s - z2s;
        if (wc * wc + ws * ws < dc * dc + ds * ds)
          {
            wc = ds;
            ws = -dc;
          }
        const double inv = 1. / std::sqrt(wc * wc + ws * ws);
        u_cos            = wc * inv;
        u_sin            = ws * inv;
        // e^{i psi} = e^{i theta} conj(e^{i a2}).
        v_cos = u_cos * z2c + u_sin * z2s;
        v_sin = u_sin * z2c - u_cos * z2s;
        s0    = Q + R;
        s1    = Q - R;
      }

      /**
       * The power of two that the algorithm scales F by, exact in binary:
       * 1 for max |F_ij| in [1e-30, 1e30], where no intermediate (up to the
       * sixth power of an entry) can overflow or underflow, else the one
       * that brings max |F_ij| into [0.5, 1). Returns false for F = 0.
       */
      template <int dim>
      inline bool
      scaling_factor(const Tensor<2, dim> &F, double &scale, double &unscale)
      {
        double max_entry = 0;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            max_entry = std::max(max_entry, std::abs(F[i][j]));
        if (max_entry == 0.)
          return false;
        if (max_entry >= 1e-30 && max_entry <= 1e30)
          {
            scale = unscale = 1.;
            return true;
          }
        int exponent;
        std::frexp(max_entry, &exponent);
        scale   = std::ldexp(1., -exponent);
        unscale = std::ldexp(1., exponent);
        return true;
      }

      /// Swap columns i and j of U (unless null) and V, negating one so both
      /// stay rotations, and swap the values sigma[i] and sigma[j].
      inline void
      swap_singular_pair(double       U[3][3],
                         double       V[3][3],
                         double       sigma[3],
                         unsigned int i,
                         unsigned int j)
      {
        std::swap(sigma[i], sigma[j]);
        for (unsigned int k = 0; k < 3; ++k)
          {
            const double vi = V[k][i];
            V[k][i]         = V[k][j];
            V[k][j]         = -vi;
            if (U != nullptr)
              {
                const double ui = U[k][i];
                U[k][i]         = U[k][j];
                U[k][j]         = -ui;
              }
          }
      }

    } // namespace



    template <>
    SignedSVD<2>
    compute_signed_svd(const Tensor<2, 2> &F)
    {
      SignedSVD<2> result;
      double       scale, unscale;
      if (!scaling_factor(F, scale, unscale))
        {
          result.U = result.V = unit_symmetric_tensor<2>();
          return result;
        }
      double uc, us, s0, s1, vc, vs;
      svd_2x2(F[0][0] * scale,
              F[0][1] * scale,
              F[1][0] * scale,
              F[1][1] * scale,
              uc,
              us,
              s0,
              s1,
              vc,
              vs);
      result.U[0][0]  = uc;
      result.U[0][1]  = -us;
      result.U[1][0]  = us;
      result.U[1][1]  = uc;
      result.V[0][0]  = vc;
      result.V[0][1]  = -vs;
      result.V[1][0]  = vs;
      result.V[1][1]  = vc;
      result.sigma[0] = s0 * unscale;
      result.sigma[1] = s1 * unscale;
      return result;
    }



    namespace
    {
      /// Unit vectors w, z such that (v, w, z) is a rotation, for a unit v:
      /// w = v x e_k normalised, for the axis k on which v is smallest.
      inline void
      orthonormal_completion(const double v[3], double w[3], double z[3])
      {
        const unsigned int k    = (std::abs(v[0]) <= std::abs(v[1]) &&
                                std::abs(v[0]) <= std::abs(v[2])) ?
                                    0 :
                                    (std::abs(v[1]) <= std::abs(v[2]) ? 1 : 2);
        double             e[3] = {0., 0., 0.};
        e[k]                    = 1.;
        w[0]                    = v[1] * e[2] - v[2] * e[1];
        w[1]                    = v[2] * e[0] - v[0] * e[2];
        w[2]                    = v[0] * e[1] - v[1] * e[0];
        const double inv =
          1. / std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        for (unsigned int i = 0; i < 3; ++i)
          w[i] *= inv;
        z[0] = v[1] * w[2] - v[2] * w[1];
        z[1] = v[2] * w[0] - v[0] * w[2];
        z[2] = v[0] * w[1] - v[1] * w[0];
      }

      /**
       * Given the scaled F (f) and a rotation V whose first column
       * approximates the dominant right singular vector, finish the SVD: a
       * Givens QR of f V = U R, an exact 2x2 SVD of R's trailing block, and
       * the sorting and sign convention. Returns R01^2 + R02^2, the squared
       * Frobenius norm of what dropping R's off-diagonal first row costs: an
       * a-posteriori bound of the reconstruction error.
       */
      inline double
      finish_svd_3x3(const double f[3][3],
                     double       V[3][3],
                     double       U[3][3],
                     double       sigma[3])
      {
        // u_0 = f v_0 / |f v_0|, completed to a rotation; then in the
        // frames (u, v) f is [[sigma_0, r01, r02], [0, M]] up to round-off.
        double b[3][3];
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            b[i][j] = f[i][0] * V[0][j] + f[i][1] * V[1][j] + f[i][2] * V[2][j];
        const double n2 =
          b[0][0] * b[0][0] + b[1][0] * b[1][0] + b[2][0] * b[2][0];
        double u0[3] = {1., 0., 0.}, u1[3], u2[3];
        double n0    = 0.;
        if (n2 > 1e-300)
          {
            n0               = std::sqrt(n2);
            const double inv = 1. / n0;
            for (unsigned int i = 0; i < 3; ++i)
              u0[i] = b[i][0] * inv;
          }
        orthonormal_completion(u0, u1, u2);
        double m[2][2], r0[2];
        for (unsigned int j = 0; j < 2; ++j)
          {
            r0[j] =
              u0[0] * b[0][j + 1] + u0[1] * b[1][j + 1] + u0[2] * b[2][j + 1];
            m[0][j] =
              u1[0] * b[0][j + 1] + u1[1] * b[1][j + 1] + u1[2] * b[2][j + 1];
            m[1][j] =
              u2[0] * b[0][j + 1] + u2[1] * b[1][j + 1] + u2[2] * b[2][j + 1];
          }

        // Exact 2x2 SVD of the trailing block M: this resolves the two
        // smaller singular values to full accuracy, which F^T F cannot do
        // below sqrt(epsilon) |F|.
        double uc, us, s1, s2, vc, vs;
        svd_2x2(m[0][0], m[0][1], m[1][0], m[1][1], uc, us, s1, s2, vc, vs);
        for (unsigned int k = 0; k < 3; ++k)
          {
            U[k][0]         = u0[k];
            U[k][1]         = uc * u1[k] + us * u2[k];
            U[k][2]         = -us * u1[k] + uc * u2[k];
            const double v1 = V[k][1], v2 = V[k][2];
            V[k][1] = vc * v1 + vs * v2;
            V[k][2] = -vs * v1 + vc * v2;
          }

        // Sort by magnitude, then move a negative sign to the last value by
        // flipping a pair of signs (negating two columns of U keeps det U).
        sigma[0] = n0;
        sigma[1] = s1;
        sigma[2] = s2;
        if (std::abs(sigma[0]) < std::abs(sigma[1]))
          swap_singular_pair(U, V, sigma, 0, 1);
        if (std::abs(sigma[1]) < std::abs(sigma[2]))
          swap_singular_pair(U, V, sigma, 1, 2);
        if (std::abs(sigma[0]) < std::abs(sigma[1]))
          swap_singular_pair(U, V, sigma, 0, 1);
        for (unsigned int k = 0; k < 2; ++k)
          if (sigma[k] < 0)
            {
              sigma[k] = -sigma[k];
              sigma[2] = -sigma[2];
              for (unsigned int i = 0; i < 3; ++i)
                {
                  U[i][k] = -U[i][k];
                  U[i][2] = -U[i][2];
                }
            }
        // The dropped first row (r01, r02) bounds the reconstruction error.
        return r0[0] * r0[0] + r0[1] * r0[1];
      }

      /**
       * A rotation V whose first column is the eigenvector of the largest
       * eigenvalue of the symmetric S: the eigenvalue in closed form
       * (trigonometric solution of the characteristic cubic), the
       * eigenvector as the largest cross product of two rows of
       * S - lambda I, the other columns any orthonormal completion (the
       * trailing 2x2 SVD in finish_svd_3x3 makes them exact).
       */
      inline void
      dominant_eigenvector_frame(const double S[3][3], double V[3][3])
      {
        const double q   = (S[0][0] + S[1][1] + S[2][2]) / 3.;
        const double b00 = S[0][0] - q, b11 = S[1][1] - q, b22 = S[2][2] - q;
        const double off =
          S[0][1] * S[0][1] + S[0][2] * S[0][2] + S[1][2] * S[1][2];
        const double p2   = (b00 * b00 + b11 * b11 + b22 * b22 + 2. * off) / 6.;
        double       v[3] = {1., 0., 0.};
        if (p2 > 1e-300)
          {
            const double p     = std::sqrt(p2);
            const double det_b = b00 * (b11 * b22 - S[1][2] * S[1][2]) -
                                 S[0][1] * (S[0][1] * b22 - S[1][2] * S[0][2]) +
                                 S[0][2] * (S[0][1] * S[1][2] - b11 * S[0][2]);
            const double r      = std::clamp(0.5 * det_b / (p2 * p), -1., 1.);
            const double lambda = q + 2. * p * std::cos(std::acos(r) / 3.);

            const double m[3][3]   = {{S[0][0] - lambda, S[0][1], S[0][2]},
                                      {S[0][1], S[1][1] - lambda, S[1][2]},
                                      {S[0][2], S[1][2], S[2][2] - lambda}};
            double       best      = -1.;
            double       row_norm2 = 0.;
            unsigned int best_row  = 0;
            constexpr unsigned int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
            for (const auto &ab : pairs)
              {
                const double *x = m[ab[0]], *y = m[ab[1]];
                const double  c[3] = {x[1] * y[2] - x[2] * y[1],
                                      x[2] * y[0] - x[0] * y[2],
                                      x[0] * y[1] - x[1] * y[0]};
                const double  n2   = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
                if (n2 > best)
                  {
                    best = n2;
                    v[0] = c[0];
                    v[1] = c[1];
                    v[2] = c[2];
                  }
              }
            for (unsigned int i = 0; i < 3; ++i)
              {
                const double n2 =
                  m[i][0] * m[i][0] + m[i][1] * m[i][1] + m[i][2] * m[i][2];
                if (n2 > row_norm2)
                  {
                    row_norm2 = n2;
                    best_row  = i;
                  }
              }
            if (!(best > 1e-24 * row_norm2 * row_norm2))
              {
                // S - lambda I has rank <= 1: the largest eigenvalue is
                // double, and any unit vector orthogonal to the range works.
                double x[3] = {1., 0., 0.}, unused[3];
                if (row_norm2 > 1e-300)
                  {
                    const double inv = 1. / std::sqrt(row_norm2);
                    for (unsigned int i = 0; i < 3; ++i)
                      x[i] = m[best_row][i] * inv;
                  }
                orthonormal_completion(x, v, unused);
              }
            const double inv =
              1. / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            for (double &x : v)
              x *= inv;
          }
        double w[3], z[3];
        orthonormal_completion(v, w, z);
        for (unsigned int i = 0; i < 3; ++i)
          {
            V[i][0] = v[i];
            V[i][1] = w[i];
            V[i][2] = z[i];
          }
      }
    } // namespace



    template <>
    SignedSVD<3>
    compute_signed_svd(const Tensor<2, 3> &F)
    {
      SignedSVD<3> result;
      double       scale, unscale;
      if (!scaling_factor(F, scale, unscale))
        {
          result.U = result.V = unit_symmetric_tensor<3>();
          return result;
        }
      double f[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          f[i][j] = F[i][j] * scale;

      double S[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          S[i][j] = S[j][i] =
            f[0][i] * f[0][j] + f[1][i] * f[1][j] + f[2][i] * f[2][j];
      const double norm2 = S[0][0] + S[1][1] + S[2][2];

      // Fast path: only the dominant right singular vector must be accurate;
      // the a-posteriori residual says whether it was.
      double U[3][3], V[3][3], sigma[3];
      dominant_eigenvector_frame(S, V);
      const double residual = finish_svd_3x3(f, V, U, sigma);

      // Robust path, for the rare matrices whose dominant eigenvalue is
      // nearly double (there the closed form loses accuracy): cyclic Jacobi
      // on F^T F for all of V, sorted by decreasing eigenvalue.
      if (!(residual <= 1e-30 * norm2))
        {
          jacobi_eigen_3x3(S, V, 0.5 * epsilon);
          double lambda[3] = {S[0][0], S[1][1], S[2][2]};
          if (lambda[0] < lambda[1])
            swap_singular_pair(nullptr, V, lambda, 0, 1);
          if (lambda[1] < lambda[2])
            swap_singular_pair(nullptr, V, lambda, 1, 2);
          if (lambda[0] < lambda[1])
            swap_singular_pair(nullptr, V, lambda, 0, 1);
          finish_svd_3x3(f, V, U, sigma);
        }

      for (unsigned int i = 0; i < 3; ++i)
        {
          result.sigma[i] = sigma[i] * unscale;
          for (unsigned int j = 0; j < 3; ++j)
            {
              result.U[i][j] = U[i][j];
              result.V[i][j] = V[i][j];
            }
        }
      return result;
    }



    template <>
    void
    compute_symmetric_eigensystem(const SymmetricTensor<2, 2> &A,
                                  Tensor<1, 2>                &eigenvalues,
                                  Tensor<2, 2>                &Q)
    {
      double c = 1., s = 0., t = 0.;
      if (A[0][1] != 0.)
        symmetric_schur_rotation(A[0][0], A[0][1], A[1][1], c, s, t);
      eigenvalues[0] = A[0][0] - t * A[0][1];
      eigenvalues[1] = A[1][1] + t * A[0][1];
      Q[0][0]        = c;
      Q[0][1]        = s;
      Q[1][0]        = -s;
      Q[1][1]        = c;
    }



    template <>
    void
    compute_symmetric_eigensystem(const SymmetricTensor<2, 3> &A,
                                  Tensor<1, 3>                &eigenvalues,
                                  Tensor<2, 3>                &Q)
    {
      double a[3][3], q[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          a[i][j] = A[i][j];
      jacobi_eigen_3x3(a, q, 0.25 * epsilon * epsilon);
      for (unsigned int i = 0; i < 3; ++i)
        {
          eigenvalues[i] = a[i][i];
          for (unsigned int j = 0; j < 3; ++j)
            Q[i][j] = q[i][j];
        }
    }
  } // namespace Kinematics
} // namespace InvertibleElasticity
