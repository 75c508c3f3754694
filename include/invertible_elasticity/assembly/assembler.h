#ifndef invertible_elasticity_assembly_assembler_h
#define invertible_elasticity_assembly_assembler_h

#include <invertible_elasticity/assembly/cell_cache.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    using namespace dealii;

    /**
     * What one pass of the Assembler computes. The total "energy" is the
     * functional whose gradient is the residual: for the static scheme the
     * potential energy, for backward Euler the incremental potential. The
     * tangent is \f$K(u) + c_M M + c_C C\f$, where the coefficients say how
     * the acceleration and the velocity the state carries change with u
     * (backward Euler: \f$1/\Delta t^2\f$ and \f$1/\Delta t\f$; IDA:
     * \f$\alpha^2\f$ and \f$\alpha\f$ after the block reduction).
     */
    struct AssemblyRequest
    {
      bool energy   = false;
      bool residual = false;
      bool tangent  = false;
      /// Zero the constrained rows of the residual (the unknowns' equations);
      /// false: the raw forces there, for reactions and power.
      bool apply_constraints = true;
      /// Distribute the tangent and the residual together with these
      /// (inhomogeneous) constraints instead of the solid's zero ones, so
      /// that their inhomogeneities enter the residual (the predictor).
      const AffineConstraints<double> *inhomogeneous_constraints = nullptr;
      /// Use the blocks-projected tangent (`Tangent projection = adaptive`).
      bool projected_tangent = false;
      /// Use the exact tangent where `Tangent projection = blocks` (the
      /// energy Newton's finish once the projected one converges only
      /// linearly).
      bool   exact_tangent       = false;
      double mass_coefficient    = 0.;
      double damping_coefficient = 0.;
    };

    /// The state an assembly is evaluated at.
    struct AssemblyState
    {
      const VectorType *displacement = nullptr;
      /// The time of the loads.
      double time = 0.;
      /// The acceleration the inertia term sees, and the velocity the
      /// damping term sees (null: the term is not evaluated).
      const VectorType *acceleration = nullptr;
      const VectorType *velocity     = nullptr;
    };

    /// Where an assembly writes: the residual and the tangent are only
    /// touched where the request asks for them.
    struct AssemblyOutput
    {
      double                          energy   = 0.;
      VectorType                     *residual = nullptr;
      TrilinosWrappers::SparseMatrix *tangent  = nullptr;
      /// If given (sized to the active cells), the cell terms' energy of
      /// each locally owned cell by active cell index, NaN where a term is
      /// undefined; the loop then goes on past such a cell (the
      /// post-processing's energy density).
      Vector<double> *cell_energy = nullptr;
      /// If given and made from @p tangent (MatrixPositions::matches), the
      /// cell matrices are added through these positions.
      const MatrixPositions *tangent_positions = nullptr;
    };

    /// What a cell term sees of one locally owned cell.
    template <int dim>
    struct CellData
    {
      typename DoFHandler<dim>::active_cell_iterator cell;
      /// The cell's reference data (index: its number there), through
      /// CellCache::elastic() and load() with @p geometry.
      const CellCache<dim>             *cache    = nullptr;
      unsigned int                      index    = 0;
      typename CellCache<dim>::Scratch *geometry = nullptr;
      /// The displacement's values on the cell's DoFs, and the whole
      /// (ghosted) displacement for the faces.
      const double     *local_displacement   = nullptr;
      const VectorType *ghosted_displacement = nullptr;
      /// Face values for the term to reinit on the faces it needs.
      FEFaceValues<dim> *fe_face_values = nullptr;
      double             time           = 0.;
      /// Buffers for the terms' work on the cell, owned by the assembly's
      /// loop (so that the loop allocates nothing per cell and a term
      /// keeps no state of its own): their contents are undefined on entry.
      struct Scratch
      {
        /// One vector per face quadrature point.
        std::vector<Tensor<1, dim>> per_face_point;
        /// dim values (a load's components).
        Vector<double> components;
        /// ElasticTerm's dP/dF contracted with each shape gradient
        /// (n_nodes × dim³) and its node blocks of the cell matrix
        /// (n_nodes² × dim²).
        std::vector<double> contracted, blocks;
      };
      Scratch *scratch = nullptr;
    };

    /// A cell term's contributions, added up over the terms of a cell.
    struct CellContribution
    {
      double             energy = 0.;
      Vector<double>     residual;
      FullMatrix<double> tangent;
    };

    /**
     * One term of the discrete equations. Cell terms are visited in the
     * assembler's loop over the locally owned cells (and add to the cell's
     * vector and matrix); global terms act on whole vectors after the loop
     * (matrix-based terms such as inertia and damping, and the rigid-body
     * penalty). Contact will be the next term.
     */
    template <int dim>
    class AssemblyTerm
    {
    public:
      virtual ~AssemblyTerm() = default;

      /// A name for messages and the architecture page.
      virtual std::string
      name() const = 0;

      /// Add this term's share of one cell. Returns false where the term is
      /// not defined (an inverted element of an energy without
      /// extension).
      virtual bool
      add_cell(const CellData<dim> &,
               const AssemblyRequest &,
               CellContribution &) const
      {
        return true;
      }

      /// Add this term's whole-vector share (after the cell loop, with the
      /// residual and tangent compressed; constrained rows are zeroed after
      /// every global term has been added). @p local_energy is this rank's
      /// share of the energy. Returns false where the term is not defined
      /// on this rank (a contact point on or past an obstacle); every rank
      /// calls every term (they may be collective), and the assembler
      /// reduces the answers.
      virtual bool
      add_global(const AssemblyRequest &,
                 const AssemblyState &,
                 double &local_energy,
                 AssemblyOutput &) const
      {
        (void)local_energy;
        return true;
      }

      /// The DoFs this term's tangent couples at @p state beyond the mesh's
      /// sparsity pattern, in groups (all DoFs of a group coupled with each
      /// other), of the rows this rank adds; with @p margin, also those it
      /// may couple soon (the pattern is widened by them where the needed
      /// ones are missing). None by default. Collective where a term's
      /// add_global() is.
      virtual void
      couplings(const AssemblyState                               &state,
                const bool                                         margin,
                std::vector<std::vector<types::global_dof_index>> &groups) const
      {
        (void)state;
        (void)margin;
        (void)groups;
      }
    };

    /**
     * The one assembler: a loop over the locally owned cells that evaluates
     * the displacement there and lets each cell term add to the cell's
     * energy, residual and tangent, then the global terms. Collective.
     */
    template <int dim>
    class Assembler
    {
    public:
      /// With the cells' reference data of @p cache (made here if null:
      /// the program's assemblers share one).
      explicit Assembler(const Solid::ElasticSolid<dim>       &solid,
                         std::shared_ptr<const CellCache<dim>> cache = nullptr);

      /// The cells' reference data.
      const std::shared_ptr<const CellCache<dim>> &
      cell_cache() const;

      /// The positions of the cell matrices in @p matrix (a tangent made
      /// from the solid's sparsity, or one widened by couplings()), for
      /// AssemblyOutput::tangent_positions.
      std::unique_ptr<MatrixPositions>
      matrix_positions(const TrilinosWrappers::SparseMatrix &matrix) const;

      /// Append @p term (kept for the assembler's lifetime).
      void
      add_term(std::shared_ptr<const AssemblyTerm<dim>> term);

      /// The names of the terms, in order.
      std::vector<std::string>
      term_names() const;

      /// Assemble what @p request asks for at @p state into @p output.
      /// Returns false, collectively, where a term is undefined.
      bool
      assemble(const AssemblyRequest &request,
               const AssemblyState   &state,
               AssemblyOutput        &output) const;

      /// Every term's AssemblyTerm::couplings() at @p state. Collective.
      std::vector<std::vector<types::global_dof_index>>
      couplings(const AssemblyState &state, const bool margin) const;

      /// The solid's sparsity pattern of the tangent (constrained rows and
      /// columns eliminated) with the couplings of @p groups added on this
      /// rank's rows, into @p pattern. Collective.
      void
      make_pattern(
        const std::vector<std::vector<types::global_dof_index>> &groups,
        TrilinosWrappers::SparsityPattern                       &pattern) const;

    private:
      const Solid::ElasticSolid<dim>                       &solid;
      std::vector<std::shared_ptr<const AssemblyTerm<dim>>> terms;
      std::shared_ptr<const CellCache<dim>>                 cache;
    };
  } // namespace Assembly
} // namespace InvertibleElasticity

#endif
