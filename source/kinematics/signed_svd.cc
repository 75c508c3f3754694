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
          t = (tau >= 0 ? 1. : -1.) / (std::abs(tau) + std::sqrt(1. + tau * tau));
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
                    q[k][p]          = c * qkp - s * qkq;
                    q[k][q_]         = s * qkp + c * qkq;
                  }
              }
            if (!rotated)
              break;
          }
      }

      /**
       * Rotation-variant SVD of the 2x2 matrix m = [[a, b], [c, d]]:
       * m = R(u) diag(s0, s1) R(v)^T with rotations given by their cosine
       * and sine, s0 >= |s1|. First a rotation from the left makes the
       * matrix symmetric with non-negative trace, then a Jacobi rotation
       * diagonalises it.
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
        // R(beta)^T m is symmetric for (cos beta, sin beta) ~ (a + d, c - b).
        double       cb = a + d, sb = c - b;
        const double n2 = cb * cb + sb * sb;
        if (n2 > 1e-280)
          {
            const double inv = 1. / std::sqrt(n2);
            cb *= inv;
            sb *= inv;
          }
        else
          {
            cb = 1.;
            sb = 0.;
          }
        // S = R(beta)^T m, symmetric.
        const double s00 = cb * a + sb * c;
        const double s01 = 0.5 * ((cb * b + sb * d) + (-sb * a + cb * c));
        const double s11 = -sb * b + cb * d;

        // Jacobi: J = [[cj, sj], [-sj, cj]], J^T S J = diag(e0, e1), so
        // S = J diag J^T and J = R(-gamma) with (cos, sin) = (cj, -sj).
        double cj = 1., sj = 0., e0 = s00, e1 = s11;
        if (std::abs(s01) > 1e-300 &&
            std::abs(s01) > 0.25 * epsilon * epsilon *
                              (std::abs(s00) + std::abs(s11)))
          {
            double t;
            symmetric_schur_rotation(s00, s01, s11, cj, sj, t);
            e0 = s00 - t * s01;
            e1 = s11 + t * s01;
          }
        // V = J, U = R(beta) J, in (cos, sin) form: R(-gamma) has
        // (cos, sin) = (cj, -sj).
        v_cos = cj;
        v_sin = -sj;
        u_cos = cb * v_cos - sb * v_sin;
        u_sin = sb * v_cos + cb * v_sin;

        // Sort by magnitude: right-multiplying U and V by the 90-degree
        // rotation P = [[0, -1], [1, 0]] swaps the two singular values.
        if (std::abs(e0) < std::abs(e1))
          {
            std::swap(e0, e1);
            // R(phi) P = R(phi + 90 degrees).
            double tmp = u_cos;
            u_cos      = -u_sin;
            u_sin      = tmp;
            tmp        = v_cos;
            v_cos      = -v_sin;
            v_sin      = tmp;
          }
        // Only the last one may be negative: U -> -U (a rotation in 2D).
        if (e0 < 0)
          {
            e0    = -e0;
            e1    = -e1;
            u_cos = -u_cos;
            u_sin = -u_sin;
          }
        s0 = e0;
        s1 = e1;
      }

      /// Scale exponent that brings max |F_ij| into [0.5, 1); false if F = 0.
      template <int dim>
      inline bool
      scaling_exponent(const Tensor<2, dim> &F, int &exponent)
      {
        double max_entry = 0;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int j = 0; j < dim; ++j)
            max_entry = std::max(max_entry, std::abs(F[i][j]));
        if (max_entry == 0.)
          return false;
        std::frexp(max_entry, &exponent);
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

      /// Givens rotation of rows p, q of R zeroing R[q][col]; Q accumulates.
      inline void
      givens_rows(double       R[3][3],
                  double       Q[3][3],
                  unsigned int p,
                  unsigned int q,
                  unsigned int col)
      {
        const double x = R[p][col], y = R[q][col];
        const double r2 = x * x + y * y;
        if (!(r2 > 1e-280))
          return;
        const double inv = 1. / std::sqrt(r2);
        const double c = x * inv, s = y * inv;
        for (unsigned int k = 0; k < 3; ++k)
          {
            const double rp = R[p][k], rq = R[q][k];
            R[p][k]         = c * rp + s * rq;
            R[q][k]         = -s * rp + c * rq;
            const double qp = Q[k][p], qq = Q[k][q];
            Q[k][p]         = c * qp + s * qq;
            Q[k][q]         = -s * qp + c * qq;
          }
        R[q][col] = 0.;
      }
    } // namespace



    template <>
    SignedSVD<2>
    compute_signed_svd(const Tensor<2, 2> &F)
    {
      SignedSVD<2> result;
      int          exponent;
      if (!scaling_exponent(F, exponent))
        {
          result.U = result.V = unit_symmetric_tensor<2>();
          return result;
        }
      const double scale = std::ldexp(1., -exponent);
      double       uc, us, s0, s1, vc, vs;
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
      result.U[0][0] = uc;
      result.U[0][1] = -us;
      result.U[1][0] = us;
      result.U[1][1] = uc;
      result.V[0][0] = vc;
      result.V[0][1] = -vs;
      result.V[1][0] = vs;
      result.V[1][1] = vc;
      result.sigma[0] = std::ldexp(s0, exponent);
      result.sigma[1] = std::ldexp(s1, exponent);
      return result;
    }



    template <>
    SignedSVD<3>
    compute_signed_svd(const Tensor<2, 3> &F)
    {
      SignedSVD<3> result;
      int          exponent;
      if (!scaling_exponent(F, exponent))
        {
          result.U = result.V = unit_symmetric_tensor<3>();
          return result;
        }
      const double scale = std::ldexp(1., -exponent);
      double       f[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          f[i][j] = F[i][j] * scale;

      // 1. V from the eigenvectors of F^T F. Off-diagonal entries below
      // epsilon * trace leave errors of order epsilon * |F| in R's first row.
      double S[3][3], V[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          S[i][j] = S[j][i] =
            f[0][i] * f[0][j] + f[1][i] * f[1][j] + f[2][i] * f[2][j];
      jacobi_eigen_3x3(S, V, 0.5 * epsilon);

      // 2. Order the columns of V by decreasing eigenvalue, keeping det V = 1
      // (U is still the identity and takes no part in this).
      double lambda[3] = {S[0][0], S[1][1], S[2][2]};
      if (lambda[0] < lambda[1])
        swap_singular_pair(nullptr, V, lambda, 0, 1);
      if (lambda[1] < lambda[2])
        swap_singular_pair(nullptr, V, lambda, 1, 2);
      if (lambda[0] < lambda[1])
        swap_singular_pair(nullptr, V, lambda, 0, 1);
      double U[3][3] = {{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}};

      // 3. Givens QR of B = F V: F V = U R with U a rotation.
      double R[3][3];
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          R[i][j] = f[i][0] * V[0][j] + f[i][1] * V[1][j] + f[i][2] * V[2][j];
      givens_rows(R, U, 0, 1, 0);
      givens_rows(R, U, 0, 2, 0);
      givens_rows(R, U, 1, 2, 1);

      // 4. Exact 2x2 SVD of the trailing block [[R11, R12], [0, R22]]:
      // F^T F cannot resolve singular values below sqrt(epsilon) |F|, this
      // block can.
      double uc, us, s1, s2, vc, vs;
      svd_2x2(R[1][1], R[1][2], 0., R[2][2], uc, us, s1, s2, vc, vs);
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double u1 = U[k][1], u2 = U[k][2];
          U[k][1]         = uc * u1 + us * u2;
          U[k][2]         = -us * u1 + uc * u2;
          const double v1 = V[k][1], v2 = V[k][2];
          V[k][1]         = vc * v1 + vs * v2;
          V[k][2]         = -vs * v1 + vc * v2;
        }

      // 5. Sort by magnitude, then move a negative sign to the last value by
      // flipping a pair of signs (negating two columns of U keeps det U).
      double sigma[3] = {R[0][0], s1, s2};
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

      for (unsigned int i = 0; i < 3; ++i)
        {
          result.sigma[i] = std::ldexp(sigma[i], exponent);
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
