#include <invertible_elasticity/material/energy_registry.h>
#include <invertible_elasticity/material/extended_energy.h>
#include <invertible_elasticity/material/hyperelastic_material.h>

#include <algorithm>

namespace InvertibleElasticity
{
  namespace Material
  {
    namespace
    {
      /// Whether the symmetric matrix is positive definite, by its leading
      /// principal minors (Sylvester's criterion).
      inline bool
      is_positive_definite(const SymmetricTensor<2, 2> &A)
      {
        return A[0][0] > 0 && A[0][0] * A[1][1] - A[0][1] * A[0][1] > 0;
      }

      inline bool
      is_positive_definite(const SymmetricTensor<2, 3> &A)
      {
        const double m2 = A[0][0] * A[1][1] - A[0][1] * A[0][1];
        return A[0][0] > 0 && m2 > 0 && determinant(A) > 0;
      }

      /// The nearest positive semidefinite matrix: negative eigenvalues -> 0.
      template <int dim>
      SymmetricTensor<2, dim>
      clamp_to_semidefinite(const SymmetricTensor<2, dim> &A)
      {
        if (is_positive_definite(A))
          return A;
        Tensor<1, dim> lambda;
        Tensor<2, dim> Q;
        Kinematics::compute_symmetric_eigensystem(A, lambda, Q);
        SymmetricTensor<2, dim> result;
        for (unsigned int k = 0; k < dim; ++k)
          if (lambda[k] > 0)
            for (unsigned int i = 0; i < dim; ++i)
              for (unsigned int j = i; j < dim; ++j)
                result[i][j] += lambda[k] * Q[i][k] * Q[j][k];
        return result;
      }
    } // namespace



    template <int dim>
    void
    principal_stress_derivative(const Kinematics::SignedSVD<dim>       &svd,
                                const PrincipalStretchDerivatives<dim> &d,
                                const TangentProjection projection,
                                Tensor<4, dim>         &result)
    {
      // dP/dF as a dim^2 x dim^2 matrix C = sum_t X_t Y_t^T over the
      // n_terms = dim + 2 n_pairs rank-one terms of the block structure:
      // (G_l, D_l) with D_l = u_l v_l^T, G_l = sum_k A_kl D_k, and per pair
      // (m/2 T, T), (p/2 L, L), T, L = u_i v_j^T +- u_j v_i^T.
      constexpr unsigned int n       = dim * dim;
      constexpr unsigned int n_terms = dim + 2 * n_stretch_pairs<dim>;
      const bool project = (projection == TangentProjection::blocks);
      // Plain arrays: SymmetricTensor's element access is not free.
      double A[dim][dim];
      {
        const SymmetricTensor<2, dim> A_sym =
          project ? clamp_to_semidefinite(d.hessian) : d.hessian;
        for (unsigned int k = 0; k < dim; ++k)
          for (unsigned int l = 0; l < dim; ++l)
            A[k][l] = A_sym[k][l];
      }
      const Tensor<2, dim> &U = svd.U;
      const Tensor<2, dim> &V = svd.V;

      // X[I][t], Y[I][t]: entry I = a dim + b of the two factors of term t.
      double X[n][n_terms], Y[n][n_terms];
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          {
            const unsigned int I = a * dim + b;
            for (unsigned int l = 0; l < dim; ++l)
              Y[I][l] = U[a][l] * V[b][l];
            for (unsigned int l = 0; l < dim; ++l)
              {
                double sum = 0;
                for (unsigned int k = 0; k < dim; ++k)
                  sum += A[k][l] * Y[I][k];
                X[I][l] = sum;
              }
          }
      for (unsigned int k = 0; k < n_stretch_pairs<dim>; ++k)
        {
          const auto         ij = stretch_pair<dim>(k);
          const unsigned int i = ij[0], j = ij[1];
          double             half_m = 0.5 * d.difference_quotient[k];
          double             half_p = 0.5 * d.sum_quotient[k];
          if (project)
            {
              half_m = std::max(half_m, 0.);
              half_p = std::max(half_p, 0.);
            }
          const unsigned int t = dim + 2 * k;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              {
                const unsigned int I = a * dim + b;
                const double       x = U[a][i] * V[b][j], y = U[a][j] * V[b][i];
                Y[I][t]     = x + y;
                Y[I][t + 1] = x - y;
                X[I][t]     = half_m * (x + y);
                X[I][t + 1] = half_p * (x - y);
              }
        }

      // C is symmetric (it is the Hessian of Psi): compute the upper
      // triangle straight into the tensor's storage, whose row-major layout
      // puts dP_ij/dF_kl at (i dim + j) n + (k dim + l), and mirror it.
      double *const C = result.begin_raw();
      for (unsigned int I = 0; I < n; ++I)
        for (unsigned int J = I; J < n; ++J)
          {
            double sum = 0.;
            for (unsigned int t = 0; t < n_terms; ++t)
              sum += X[I][t] * Y[J][t];
            C[I * n + J] = sum;
            C[J * n + I] = sum;
          }
    }



    template <int dim>
    HyperelasticMaterial<dim>::HyperelasticMaterial(
      std::shared_ptr<const PrincipalStretchEnergy<dim>> energy,
      const TangentProjection                            projection)
      : energy(std::move(energy))
      , projection(projection)
    {}



    template <int dim>
    HyperelasticMaterial<dim>
    HyperelasticMaterial<dim>::create(const MaterialParameters &parameters,
                                      const ParameterHandler   &prm)
    {
      std::shared_ptr<const PrincipalStretchEnergy<dim>> energy =
        EnergyRegistry::create<dim>(parameters.model, parameters.moduli, prm);
      switch (parameters.extension)
        {
          case Extension::c1:
            energy = std::make_shared<ExtendedEnergyC1<dim>>(
              energy,
              parameters.threshold,
              parameters.c1_stiffness * parameters.moduli.youngs_modulus);
            break;
          case Extension::c2:
            energy =
              std::make_shared<ExtendedEnergyC2<dim>>(energy,
                                                      parameters.threshold);
            break;
          case Extension::ife:
            energy =
              std::make_shared<StressExtensionIFE<dim>>(energy,
                                                        parameters.threshold);
            break;
          case Extension::none:
            break;
        }
      return HyperelasticMaterial<dim>(energy, parameters.tangent_projection);
    }



    template <int dim>
    bool
    HyperelasticMaterial<dim>::evaluate(const Tensor<2, dim>       &F,
                                        MaterialPointResponse<dim> &response,
                                        const bool compute_tangent) const
    {
      if ((projection == TangentProjection::none || !compute_tangent) &&
          energy->evaluate_without_svd(F,
                                       0.,
                                       response.J,
                                       response.psi,
                                       response.P,
                                       compute_tangent ? &response.dPdF :
                                                         nullptr))
        {
          response.has_svd    = false;
          response.has_energy = true;
          return true;
        }
      response.has_svd            = true;
      response.svd                = Kinematics::compute_signed_svd(F);
      const Tensor<1, dim> &sigma = response.svd.sigma;
      response.J                  = 1.;
      for (unsigned int i = 0; i < dim; ++i)
        response.J *= sigma[i];
      if (!energy->is_defined_at(sigma))
        return false;

      PrincipalStretchDerivatives<dim> d;
      energy->evaluate(sigma, d);
      response.has_energy = d.has_energy;
      response.psi        = d.psi;

      const Tensor<2, dim> &U = response.svd.U;
      const Tensor<2, dim> &V = response.svd.V;
      for (unsigned int a = 0; a < dim; ++a)
        for (unsigned int b = 0; b < dim; ++b)
          {
            double sum = 0;
            for (unsigned int k = 0; k < dim; ++k)
              sum += U[a][k] * d.gradient[k] * V[b][k];
            response.P[a][b] = sum;
          }
      if (compute_tangent)
        principal_stress_derivative(response.svd, d, projection, response.dPdF);
      return true;
    }



    template <int dim>
    const PrincipalStretchEnergy<dim> &
    HyperelasticMaterial<dim>::get_energy() const
    {
      return *energy;
    }



    template <int dim>
    TangentProjection
    HyperelasticMaterial<dim>::get_tangent_projection() const
    {
      return projection;
    }



    template class HyperelasticMaterial<2>;
    template class HyperelasticMaterial<3>;
    template void
    principal_stress_derivative(const Kinematics::SignedSVD<2> &,
                                const PrincipalStretchDerivatives<2> &,
                                const TangentProjection,
                                Tensor<4, 2> &);
    template void
    principal_stress_derivative(const Kinematics::SignedSVD<3> &,
                                const PrincipalStretchDerivatives<3> &,
                                const TangentProjection,
                                Tensor<4, 3> &);
  } // namespace Material
} // namespace InvertibleElasticity
