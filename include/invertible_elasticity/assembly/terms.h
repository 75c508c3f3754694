#ifndef invertible_elasticity_assembly_terms_h
#define invertible_elasticity_assembly_terms_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/mass_matrix_type.h>

#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <memory>
#include <vector>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    /**
     * The stored energy \f$\int_\Omega \Psi(I + \nabla u)\,dX\f$: its
     * gradient \f$\int P : \nabla\delta u\f$ and the tangent
     * \f$\int \nabla\delta u : \partial P/\partial F : \nabla \Delta u\f$
     * (the blocks-projected one where the request asks for it). The
     * tangent of every energy is symmetric and computed as a lower
     * triangle. That of the stress-only IFE extension is symmetric too (the
     * base energy's Hessian at the clamped point, with the extrapolated
     * stress) but it is not the derivative of the IFE stress, which has a
     * non-symmetric part from the moving clamp point; it is computed in
     * full, and KINSOL runs an inexact Newton with it.
     */
    template <int dim>
    class ElasticTerm : public AssemblyTerm<dim>
    {
    public:
      explicit ElasticTerm(const Solid::ElasticSolid<dim> &solid);
      std::string
      name() const override;
      bool
      add_cell(const CellData<dim> &,
               const AssemblyRequest &,
               CellContribution &) const override;

    private:
      const Solid::ElasticSolid<dim> &solid;
    };

    template <int dim>
    class MassMatrix;

    /**
     * Dead loads: the body force b(X, t) plus the weight \f$\rho g\f$ per
     * reference volume, and the nominal tractions on their boundary ids.
     * Energy \f$-\int b\cdot u - \int_{\Gamma_t} t\cdot u\f$, residual
     * \f$-\int b\cdot\delta u - \ldots\f$, no tangent.
     *
     * With a lumped mass matrix the weight is the nodal \f$M_L g\f$ (a
     * global term) instead of the consistent \f$\int\rho g N_i\f$: the
     * load is then consistent with the inertia, \f$M_L a = M_L g\f$ gives
     * every node the acceleration g, and a free body falls rigidly for
     * every element (the consistent load of quadratic simplices is zero or
     * negative at the vertices, where HRZ lumps positive masses). With the
     * consistent mass, \f$M g\f$ is the consistent load itself. The body
     * force b is a force per volume, not proportional to the density, and
     * stays the consistent load.
     */
    template <int dim>
    class ExternalLoadTerm : public AssemblyTerm<dim>
    {
    public:
      /// @p mass: the mass matrix of a dynamic scheme (null: static).
      explicit ExternalLoadTerm(const Solid::ElasticSolid<dim> &solid,
                                const MassMatrix<dim>          *mass = nullptr);
      std::string
      name() const override;
      bool
      add_cell(const CellData<dim> &,
               const AssemblyRequest &,
               CellContribution &) const override;
      /// The lumped weight \f$M_L g\f$ (nothing without it).
      bool
      add_global(const AssemblyRequest &,
                 const AssemblyState &,
                 double &,
                 AssemblyOutput &) const override;

    private:
      const Solid::ElasticSolid<dim> &solid;
      /// The weight is the nodal \f$M_L g\f$ in add_global().
      bool       lumped_weight = false;
      VectorType weight;
      /// No body force and no weight per cell: only the tractions.
      bool volume_load_is_zero = false;
    };

    /**
     * The mass matrix \f$M_{ij} = \int \rho N_i N_j\f$, consistent or lumped
     * (HRZ: the diagonal of each cell's consistent matrix scaled per
     * component to the cell's mass, which stays positive for quadratic
     * elements). Kept in full (it acts on prescribed accelerations too) and
     * with the constrained rows and columns eliminated (for the tangent).
     */
    template <int dim>
    class MassMatrix
    {
    public:
      MassMatrix(const Solid::ElasticSolid<dim> &solid,
                 const MassMatrixType            type);

      /// dst = M src.
      void
      vmult(VectorType &dst, const VectorType &src) const;
      /// \f$x^T M x\f$.
      double
      norm_squared(const VectorType &x) const;
      /// The linear momentum \f$\sum_i (M v)_i\f$ per component.
      Tensor<1, dim>
      momentum(const VectorType &v) const;
      /// @p tangent += @p coefficient M, constrained rows eliminated.
      void
      add_to_tangent(TrilinosWrappers::SparseMatrix &tangent,
                     const double                    coefficient) const;
      /// Solve \f$M_{ff}\,dst_f = src_f\f$ on the free DoFs (zero on the
      /// constrained ones): CG with Jacobi on the consistent matrix.
      void
      solve_free(VectorType &dst, const VectorType &src) const;
      /// dst = M g_h, g_h the uniform acceleration @p g on every node.
      void
      uniform_acceleration_force(const Tensor<1, dim> &g,
                                 VectorType           &dst) const;
      /// The lumped diagonal (empty for the consistent matrix).
      const VectorType &
      lumped_diagonal() const;
      bool
      is_lumped() const;

    private:
      const Solid::ElasticSolid<dim> &solid;
      const bool                      lumped;
      VectorType                      diagonal;
      TrilinosWrappers::SparseMatrix  full, eliminated;
      /// The dim translations (one on every DoF of a component).
      std::vector<VectorType> translations;
    };

    /**
     * Rayleigh damping \f$C = a M + b K_0\f$, where \f$K_0\f$ is the elastic
     * tangent of the reference configuration (symmetric positive definite
     * for every model; constant, so that the dissipation \f$v^TCv \ge 0\f$
     * holds however the body deforms).
     */
    template <int dim>
    class DampingMatrix
    {
    public:
      DampingMatrix(const Solid::ElasticSolid<dim> &solid,
                    const MassMatrix<dim>          &mass,
                    const double                    mass_coefficient,
                    const double                    stiffness_coefficient);
      bool
      is_zero() const;
      void
      vmult(VectorType &dst, const VectorType &src) const;
      double
      norm_squared(const VectorType &x) const;
      void
      add_to_tangent(TrilinosWrappers::SparseMatrix &tangent,
                     const double                    coefficient) const;

    private:
      const MassMatrix<dim>         &mass;
      const double                   a, b;
      TrilinosWrappers::SparseMatrix full, eliminated;
    };

    /**
     * Inertia \f$M a\f$ with the acceleration of the state. As part of an
     * energy (backward Euler, where \f$a = (u - \tilde u)/\Delta t^2\f$ and
     * the request's mass coefficient is \f$1/\Delta t^2\f$):
     * \f$\frac{1}{2 c_M} a^T M a\f$; tangent \f$c_M M\f$.
     */
    template <int dim>
    class InertiaTerm : public AssemblyTerm<dim>
    {
    public:
      explicit InertiaTerm(const MassMatrix<dim> &mass);
      std::string
      name() const override;
      bool
      add_global(const AssemblyRequest &,
                 const AssemblyState &,
                 double &,
                 AssemblyOutput &) const override;

    private:
      const MassMatrix<dim> &mass;
    };

    /// Damping \f$C w\f$ with the velocity w of the state; energy
    /// \f$\frac{1}{2 c_C} w^T C w\f$, tangent \f$c_C C\f$ (as InertiaTerm).
    template <int dim>
    class DampingTerm : public AssemblyTerm<dim>
    {
    public:
      explicit DampingTerm(const DampingMatrix<dim> &damping);
      std::string
      name() const override;
      bool
      add_global(const AssemblyRequest &,
                 const AssemblyState &,
                 double &,
                 AssemblyOutput &) const override;

    private:
      const DampingMatrix<dim> &damping;
    };

    /**
     * The rigid body constraint of a static free body: the penalty
     * \f$\frac{c}{2}|Z^T(u - u_0)|^2\f$ on the orthonormal translations and
     * linearized rotations Z (zero on constrained DoFs), c = E h^{dim-2}.
     * Its tangent \f$c ZZ^T\f$ is not assembled (the tangent solver applies
     * it as a low-rank term); the assembled tangent is shifted by
     * \f$10^{-8}c\f$ on the diagonal so that AMG's coarse solve and KLU
     * stay regular.
     */
    template <int dim>
    class RigidBodyPenaltyTerm : public AssemblyTerm<dim>
    {
    public:
      RigidBodyPenaltyTerm(const Solid::ElasticSolid<dim> &solid,
                           const VectorType &initial_displacement);
      std::string
      name() const override;
      bool
      add_global(const AssemblyRequest &,
                 const AssemblyState &,
                 double &,
                 AssemblyOutput &) const override;

      const std::vector<VectorType> &
      modes() const;
      double
      coefficient() const;

    private:
      const Solid::ElasticSolid<dim> &solid;
      std::vector<VectorType>         z;
      double                          penalty = 0.;
      VectorType                      u0;
    };
  } // namespace Assembly
} // namespace InvertibleElasticity

#endif
