#ifndef invertible_elasticity_kinematics_signed_svd_h
#define invertible_elasticity_kinematics_signed_svd_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace InvertibleElasticity
{
  namespace Kinematics
  {
    using namespace dealii;

    /**
     * The rotation-variant singular value decomposition
     * \f$F = U \Sigma V^T\f$ of the invertible-FEM papers (Irving, Teran,
     * Fedkiw 2004): \f$U\f$ and \f$V\f$ are rotations (determinant +1),
     * the singular values are sorted by decreasing magnitude and only the
     * last one may be negative, so that
     * \f$\sigma_1\cdots\sigma_d = \det F\f$.
     */
    template <int dim>
    struct SignedSVD
    {
      /// Left rotation; column i is the left singular vector of sigma[i].
      Tensor<2, dim> U;
      /// Signed singular values, \f$|\sigma_1| \ge \dots \ge |\sigma_d|\f$.
      Tensor<1, dim> sigma;
      /// Right rotation; column i is the right singular vector of sigma[i].
      Tensor<2, dim> V;
    };

    /**
     * Compute the rotation-variant SVD of @p F (2x2 or 3x3, double).
     *
     * Accuracy: \f$\|U\Sigma V^T - F\| \lesssim 10^{-14}\|F\|\f$ and
     * \f$\|U^TU - I\| \lesssim 10^{-14}\f$ for every finite @p F, including
     * zero, rank-deficient and reflected matrices, repeated singular values
     * and scales from 1e-12 to 1e12 (the input is scaled by a power of two,
     * which is exact). The algorithm: cyclic Jacobi on \f$F^TF\f$ for V, a
     * Givens QR of \f$FV\f$ for U, and an exact 2x2 SVD of the trailing
     * block of R, which restores the accuracy that \f$F^TF\f$ loses for
     * small singular values.
     */
    template <int dim>
    SignedSVD<dim>
    compute_signed_svd(const Tensor<2, dim> &F);

    /**
     * Eigenvalues and orthonormal eigenvectors (as the columns of a rotation)
     * of a symmetric 2x2 or 3x3 matrix: \f$A = Q\,\mathrm{diag}(\lambda)Q^T\f$,
     * by cyclic Jacobi. The eigenvalues are not sorted.
     */
    template <int dim>
    void
    compute_symmetric_eigensystem(const SymmetricTensor<2, dim> &A,
                                  Tensor<1, dim>                &eigenvalues,
                                  Tensor<2, dim>                &Q);
  } // namespace Kinematics
} // namespace InvertibleElasticity

#endif
