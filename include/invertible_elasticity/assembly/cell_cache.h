#ifndef invertible_elasticity_assembly_cell_cache_h
#define invertible_elasticity_assembly_cell_cache_h

#include <invertible_elasticity/base/vector_types.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    using namespace dealii;

    /**
     * The reference configuration's data of the locally owned cells, kept
     * between assemblies. The formulation is total Lagrangian: shape
     * functions, their gradients and the quadrature weights live on the
     * reference mesh and never change, so evaluating them (FEValues'
     * mapping, manifold and shape-value work) on every assembly repeats the
     * same arithmetic. Per cell the cache holds
     *   - the DoF indices and their positions in the ghosted displacement
     *     and in the owned vectors (always; 16 bytes a DoF),
     *   - at the elastic rule: JxW and the gradient of every scalar shape
     *     function ("node") at every point,
     *   - at the load rule: JxW and the points (the shape values are those
     *     of the reference cell, the same for every cell),
     * as long as all of it fits the budget (`Finite element/Cell cache
     * (MiB)`); otherwise Geometry is filled per cell from FEValues, with the
     * same numbers. The cells are visited in the DoFHandler's order, as the
     * assembly always has.
     */
    template <int dim>
    class CellCache
    {
    public:
      using CellIterator = typename DoFHandler<dim>::active_cell_iterator;

      explicit CellCache(const Solid::ElasticSolid<dim> &solid);

      /// A ghosted vector that is never written: each assembly copies its
      /// layout (much cheaper than a reinit from the index sets) for the
      /// displacement with ghosts, whose storage ghosted_indices() index.
      const VectorType &
      ghosted_layout() const;

      /// The geometry of one cell at one rule: pointers into the cache or
      /// into a scratch that FEValues filled.
      struct Geometry
      {
        /// n_q weights.
        const double *JxW = nullptr;
        /// n_q × n_nodes gradients, point-major.
        const Tensor<1, dim> *gradients = nullptr;
        /// n_q points (only at the load rule).
        const Point<dim> *points = nullptr;
      };

      /// What one thread needs to evaluate a cell's geometry that is not
      /// cached.
      class Scratch
      {
      public:
        explicit Scratch(const CellCache &cache);
        Scratch(const Scratch &other);

      private:
        friend class CellCache;
        std::unique_ptr<FEValues<dim>> elastic_values, load_values;
        std::vector<double>            elastic_JxW, load_JxW;
        std::vector<Tensor<1, dim>>    elastic_gradients;
        std::vector<Point<dim>>        load_points;
      };

      /// The number of locally owned cells, and each one's iterator.
      unsigned int
      n_cells() const;
      /// 0, 1, ..., n_cells() - 1 (the range the assembly's WorkStream runs
      /// over).
      const std::vector<unsigned int> &
      cell_numbers() const;
      const CellIterator &
      cell(const unsigned int c) const;

      /// Cell DoFs, scalar shape functions per cell, and each DoF's node and
      /// vector component; dof_of(node, component) the other way round.
      unsigned int
      n_dofs() const;
      unsigned int
      n_nodes() const;
      unsigned int
      node(const unsigned int i) const;
      unsigned int
      component(const unsigned int i) const;
      unsigned int
      dof_of(const unsigned int node, const unsigned int component) const;
      /// The vector component of each cell DoF.
      const std::vector<unsigned int> &
      components() const;

      /// The global DoF indices of cell @p c.
      const types::global_dof_index *
      dofs(const unsigned int c) const;
      /// Their local indices in the ghosted displacement's storage.
      const int *
      ghosted_indices(const unsigned int c) const;
      /// Their local indices in an owned vector's storage (-1: not owned).
      const int *
      owned_indices(const unsigned int c) const;
      /// Whether any DoF of cell @p c has a (Dirichlet) constraint.
      bool
      has_constraints(const unsigned int c) const;
      /// The material id of cell @p c.
      types::material_id
      material_id(const unsigned int c) const;

      const Quadrature<dim> &
      elastic_rule() const;
      const Quadrature<dim> &
      load_rule() const;
      /// The scalar shape functions' values at the load rule's points,
      /// point-major (the same on every cell).
      const double *
      load_shape_values() const;

      /// Cell @p c's JxW and gradients at the elastic rule.
      Geometry
      elastic(const unsigned int c, Scratch &scratch) const;
      /// Cell @p c's JxW and points at the load rule.
      Geometry
      load(const unsigned int c, Scratch &scratch) const;

      /// Whether the geometry is kept, and the memory the cache holds.
      bool
      geometry_cached() const;
      std::size_t
      memory_bytes() const;
      /// The budget it was given (bytes).
      std::size_t
      budget_bytes() const;

    private:
      /// Cell @p c's JxW and gradients at the elastic rule (points at the
      /// load rule) from @p values: the cache's and the fallback's one
      /// source.
      void
      fill_elastic(FEValues<dim>     &values,
                   const unsigned int c,
                   double            *JxW,
                   Tensor<1, dim>    *gradients) const;
      void
      fill_load(FEValues<dim>     &values,
                const unsigned int c,
                double            *JxW,
                Point<dim>        *points) const;

      const Solid::ElasticSolid<dim>      &solid;
      VectorType                           ghosted;
      std::vector<CellIterator>            cells;
      std::vector<unsigned int>            cell_indices;
      unsigned int                         n_dofs_per_cell = 0, n_scalar = 0;
      std::vector<unsigned int>            node_of, component_of, dof_index_of;
      std::vector<types::global_dof_index> dof_indices;
      std::vector<int>                     ghosted_lid, owned_lid;
      std::vector<bool>                    constrained;
      std::vector<types::material_id>      material_ids;
      std::vector<double>                  reference_load_values;
      bool                                 cached = false;
      std::vector<double>                  elastic_JxW, load_JxW;
      std::vector<Tensor<1, dim>>          elastic_gradients;
      std::vector<Point<dim>>              load_points;
      std::size_t                          budget = 0;
    };



    // The accessors of the cell loop's inner loops, inline.

    template <int dim>
    inline unsigned int
    CellCache<dim>::n_cells() const
    {
      return cells.size();
    }



    template <int dim>
    inline const std::vector<unsigned int> &
    CellCache<dim>::cell_numbers() const
    {
      return cell_indices;
    }



    template <int dim>
    inline const typename CellCache<dim>::CellIterator &
    CellCache<dim>::cell(const unsigned int c) const
    {
      return cells[c];
    }



    template <int dim>
    inline unsigned int
    CellCache<dim>::n_dofs() const
    {
      return n_dofs_per_cell;
    }



    template <int dim>
    inline unsigned int
    CellCache<dim>::n_nodes() const
    {
      return n_scalar;
    }



    template <int dim>
    inline unsigned int
    CellCache<dim>::node(const unsigned int i) const
    {
      return node_of[i];
    }



    template <int dim>
    inline unsigned int
    CellCache<dim>::component(const unsigned int i) const
    {
      return component_of[i];
    }



    template <int dim>
    inline unsigned int
    CellCache<dim>::dof_of(const unsigned int node,
                           const unsigned int component) const
    {
      return dof_index_of[node * dim + component];
    }



    template <int dim>
    inline const std::vector<unsigned int> &
    CellCache<dim>::components() const
    {
      return component_of;
    }



    template <int dim>
    inline const types::global_dof_index *
    CellCache<dim>::dofs(const unsigned int c) const
    {
      return dof_indices.data() + std::size_t(c) * n_dofs_per_cell;
    }



    template <int dim>
    inline const int *
    CellCache<dim>::ghosted_indices(const unsigned int c) const
    {
      return ghosted_lid.data() + std::size_t(c) * n_dofs_per_cell;
    }



    template <int dim>
    inline const int *
    CellCache<dim>::owned_indices(const unsigned int c) const
    {
      return owned_lid.data() + std::size_t(c) * n_dofs_per_cell;
    }



    template <int dim>
    inline bool
    CellCache<dim>::has_constraints(const unsigned int c) const
    {
      return constrained[c];
    }



    template <int dim>
    inline types::material_id
    CellCache<dim>::material_id(const unsigned int c) const
    {
      return material_ids[c];
    }



    /**
     * Where each cell's matrix entries sit in one tangent matrix's storage:
     * the index into the values of its compressed rows, so that adding a
     * cell matrix is n_dofs² additions instead of a search per entry
     * (Epetra's SumIntoGlobalValues looks up every column). Kept for the
     * cells without constraints; their rows on other ranks (-1) and the
     * constrained cells take the general path. Valid for the matrix it was
     * made from while its sparsity stays: matches() compares the Epetra
     * matrix's address, its number of entries and a checksum of its rows'
     * lengths (a reinit to another pattern that keeps all three is the one
     * case it would miss: TangentSystem, which widens a tangent's pattern
     * for self-contact, makes its positions again when it does).
     */
    class MatrixPositions
    {
    public:
      /// Empty where the matrix's storage is not one array or the budget
      /// left by @p cache does not hold n_dofs² indices per cell.
      template <int dim>
      MatrixPositions(const CellCache<dim>                 &cache,
                      const TrilinosWrappers::SparseMatrix &matrix);

      bool
      empty() const;
      /// Whether these positions are those of @p matrix.
      bool
      matches(const TrilinosWrappers::SparseMatrix &matrix) const;
      /// The n_dofs² positions of cell @p c (row-major), or null where the
      /// cell takes the general path.
      const std::int32_t *
      of_cell(const unsigned int c) const;
      /// The matrix's values (for writing).
      static double *
      values(TrilinosWrappers::SparseMatrix &matrix);

      std::size_t
      memory_bytes() const;

    private:
      const void               *graph       = nullptr;
      int                       n_nonzeros  = 0;
      std::uint64_t             row_lengths = 0;
      unsigned int              n_per_cell  = 0;
      std::vector<std::int64_t> first_entry; // per cell, -1: none
      std::vector<std::int32_t> positions;
    };
  } // namespace Assembly
} // namespace InvertibleElasticity

#endif
