// The one assembly loop of the program: every scheme asks it, through an
// AssemblyRequest, for the energy, the residual and the tangent of the sum
// of its terms.
#include <invertible_elasticity/assembly/assembler.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/work_stream.h>
#include <deal.II/dofs/dof_tools.h>

#include <algorithm>
#include <atomic>
#include <limits>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    template <int dim>
    Assembler<dim>::Assembler(const Solid::ElasticSolid<dim>       &solid,
                              std::shared_ptr<const CellCache<dim>> cache)
      : solid(solid)
      , cache(cache != nullptr ? std::move(cache) :
                                 std::make_shared<CellCache<dim>>(solid))
    {}



    template <int dim>
    const std::shared_ptr<const CellCache<dim>> &
    Assembler<dim>::cell_cache() const
    {
      return cache;
    }



    template <int dim>
    std::unique_ptr<MatrixPositions>
    Assembler<dim>::matrix_positions(
      const TrilinosWrappers::SparseMatrix &matrix) const
    {
      return std::make_unique<MatrixPositions>(*cache, matrix);
    }



    template <int dim>
    void
    Assembler<dim>::add_term(std::shared_ptr<const AssemblyTerm<dim>> term)
    {
      terms.push_back(std::move(term));
    }



    template <int dim>
    std::vector<std::string>
    Assembler<dim>::term_names() const
    {
      std::vector<std::string> names;
      for (const auto &term : terms)
        names.push_back(term->name());
      return names;
    }



    template <int dim>
    bool
    Assembler<dim>::assemble(const AssemblyRequest &request,
                             const AssemblyState   &state,
                             AssemblyOutput        &output) const
    {
      Assert(state.displacement != nullptr, ExcInternalError());
      Assert(!request.residual || output.residual != nullptr,
             ExcInternalError());
      Assert(!request.tangent || output.tangent != nullptr, ExcInternalError());
      const AffineConstraints<double> &zero =
        solid.discretization().zero_constraints;
      const AffineConstraints<double> &constraints =
        request.inhomogeneous_constraints != nullptr ?
          *request.inhomogeneous_constraints :
          zero;
      VectorType ghosted(cache->ghosted_layout());
      ghosted = *state.displacement;
      if (request.residual)
        solid.reinit_vector(*output.residual);
      if (request.tangent)
        *output.tangent = 0.;

      // The owned entries of the residual and the matrix are written where
      // they are stored; what belongs to other ranks, and the cells with
      // constraints, go through deal.II's general paths.
      const unsigned int n_dofs    = cache->n_dofs();
      const double      *u_storage = ghosted.trilinos_vector()[0];
      double            *r_storage =
        request.residual ? output.residual->trilinos_vector()[0] : nullptr;
      const MatrixPositions *positions =
        (request.tangent && output.tangent_positions != nullptr &&
         output.tangent_positions->matches(*output.tangent)) ?
          output.tangent_positions :
          nullptr;
      double *matrix_values = positions != nullptr ?
                                MatrixPositions::values(*output.tangent) :
                                nullptr;
      // Without constraints to apply (or with the zero ones on a cell that
      // has none), a cell's share is added as it is.
      const bool plain_cells = !request.apply_constraints ||
                               request.inhomogeneous_constraints == nullptr;

      // The cells' shares are computed by WorkStream's workers (threads,
      // each with its own scratch) and added by its copier, which runs on
      // one thread at a time and in the cells' order: the sums are the
      // serial loop's, bit for bit. Once a cell is undefined (and no cell
      // energies are asked for) the rest is skipped.
      struct Scratch
      {
        Scratch(const CellCache<dim>           &cache,
                const Solid::ElasticSolid<dim> &solid)
          : geometry(cache)
          , face_values(*solid.discretization().mapping,
                        *solid.discretization().fe,
                        solid.discretization().face_quadrature,
                        update_values | update_quadrature_points |
                          update_JxW_values)
          , u_local(cache.n_dofs())
        {
          scratch.per_face_point.resize(
            solid.discretization().face_quadrature.size());
          scratch.components.reinit(dim);
          scratch.contracted.resize(cache.n_nodes() * dim * dim * dim);
          scratch.blocks.resize(cache.n_nodes() * cache.n_nodes() * dim * dim);
        }
        Scratch(const Scratch &other)
          : geometry(other.geometry)
          , scratch(other.scratch)
          , face_values(other.face_values.get_mapping(),
                        other.face_values.get_fe(),
                        other.face_values.get_quadrature(),
                        update_values | update_quadrature_points |
                          update_JxW_values)
          , u_local(other.u_local)
        {}
        typename CellCache<dim>::Scratch geometry;
        typename CellData<dim>::Scratch  scratch;
        FEFaceValues<dim>                face_values;
        std::vector<double>              u_local;
      };
      struct Copy
      {
        unsigned int     cell    = 0;
        bool             skipped = false;
        bool             defined = true;
        CellContribution contribution;
      };
      Copy sample_copy;
      sample_copy.contribution.residual.reinit(n_dofs);
      sample_copy.contribution.tangent.reinit(n_dofs, n_dofs);

      std::atomic<bool> stop(false);
      const auto        worker =
        [&](const std::vector<unsigned int>::const_iterator &it,
            Scratch                                         &scratch,
            Copy                                            &copy) {
          const unsigned int c = *it;
          copy.cell            = c;
          copy.skipped         = stop.load(std::memory_order_relaxed);
          if (copy.skipped)
            return;
          const int *ghosted_index = cache->ghosted_indices(c);
          for (unsigned int i = 0; i < n_dofs; ++i)
            scratch.u_local[i] = u_storage[ghosted_index[i]];
          CellData<dim> data;
          data.cell                      = cache->cell(c);
          data.cache                     = cache.get();
          data.index                     = c;
          data.geometry                  = &scratch.geometry;
          data.scratch                   = &scratch.scratch;
          data.fe_face_values            = &scratch.face_values;
          data.ghosted_displacement      = &ghosted;
          data.local_displacement        = scratch.u_local.data();
          data.time                      = state.time;
          CellContribution &contribution = copy.contribution;
          contribution.energy            = 0.;
          if (request.residual)
            contribution.residual = 0.;
          if (request.tangent)
            contribution.tangent = 0.;
          copy.defined = true;
          for (const auto &term : terms)
            if (!term->add_cell(data, request, contribution))
              {
                copy.defined = false;
                break;
              }
        };

      bool                                 defined      = true;
      double                               local_energy = 0.;
      std::vector<types::global_dof_index> dofs(n_dofs);
      const auto                           copier = [&](const Copy &copy) {
        if (copy.skipped || (!defined && output.cell_energy == nullptr))
          return;
        const unsigned int      c = copy.cell;
        const CellContribution &contribution = copy.contribution;
        if (output.cell_energy != nullptr)
          (*output.cell_energy)[cache->cell(c)->active_cell_index()] =
            copy.defined ? contribution.energy :
                                                     std::numeric_limits<double>::quiet_NaN();
        if (!copy.defined)
          {
            defined = false;
            if (output.cell_energy == nullptr)
              stop.store(true, std::memory_order_relaxed);
            return;
          }
        local_energy += contribution.energy;
        if (!request.residual && !request.tangent)
          return;
        const types::global_dof_index *cell_dofs = cache->dofs(c);

        if (plain_cells &&
            (!request.apply_constraints || !cache->has_constraints(c)))
          {
            if (request.residual)
              {
                const int *owned = cache->owned_indices(c);
                for (unsigned int i = 0; i < n_dofs; ++i)
                  if (owned[i] >= 0)
                    r_storage[owned[i]] += contribution.residual(i);
                  else
                    output.residual->add(1,
                                         &cell_dofs[i],
                                         contribution.residual.begin() + i);
              }
            if (request.tangent)
              {
                const std::int32_t *at =
                  positions != nullptr ? positions->of_cell(c) : nullptr;
                for (unsigned int i = 0; i < n_dofs; ++i)
                  if (at != nullptr && at[i * n_dofs] >= 0)
                    {
                      const std::int32_t *row = at + i * n_dofs;
                      for (unsigned int j = 0; j < n_dofs; ++j)
                        matrix_values[row[j]] += contribution.tangent(i, j);
                    }
                  else
                    output.tangent->add(cell_dofs[i],
                                        n_dofs,
                                        cell_dofs,
                                        &contribution.tangent(i, 0),
                                        false);
              }
            return;
          }

        std::copy(cell_dofs, cell_dofs + n_dofs, dofs.begin());
        if (request.residual && request.tangent)
          constraints.distribute_local_to_global(
            contribution.tangent,
            contribution.residual,
            dofs,
            *output.tangent,
            *output.residual,
            request.inhomogeneous_constraints != nullptr);
        else if (request.residual)
          zero.distribute_local_to_global(contribution.residual,
                                          dofs,
                                          *output.residual);
        else
          zero.distribute_local_to_global(contribution.tangent,
                                          dofs,
                                          *output.tangent);
      };
      const std::vector<unsigned int> &cells = cache->cell_numbers();
      WorkStream::run(cells.cbegin(),
                      cells.cend(),
                      worker,
                      copier,
                      Scratch(*cache, solid),
                      sample_copy);

      defined = (Utilities::MPI::min(defined ? 1 : 0, solid.communicator) == 1);
      // A load that became non-finite is the user's input, not a state the
      // solver could avoid by a shorter step.
      solid.check_expressions();
      if (request.residual)
        output.residual->compress(VectorOperation::add);
      if (request.tangent)
        output.tangent->compress(VectorOperation::add);
      if (!defined)
        return false;

      // Every term on every rank (they may be collective), then one answer.
      bool global_defined = true;
      for (const auto &term : terms)
        global_defined =
          term->add_global(request, state, local_energy, output) &&
          global_defined;
      if (Utilities::MPI::min(global_defined ? 1 : 0, solid.communicator) == 0)
        return false;
      if (request.residual && request.apply_constraints &&
          request.inhomogeneous_constraints == nullptr)
        zero.set_zero(*output.residual);
      if (request.energy)
        output.energy = Utilities::MPI::sum(local_energy, solid.communicator);
      return true;
    }



    template <int dim>
    std::vector<std::vector<types::global_dof_index>>
    Assembler<dim>::couplings(const AssemblyState &state,
                              const bool           margin) const
    {
      std::vector<std::vector<types::global_dof_index>> groups;
      for (const auto &term : terms)
        term->couplings(state, margin, groups);
      return groups;
    }



    template <int dim>
    void
    Assembler<dim>::make_pattern(
      const std::vector<std::vector<types::global_dof_index>> &groups,
      TrilinosWrappers::SparsityPattern                       &pattern) const
    {
      const auto &disc = solid.discretization();
      pattern.reinit(disc.locally_owned_dofs,
                     disc.locally_owned_dofs,
                     disc.locally_relevant_dofs,
                     solid.communicator);
      DoFTools::make_sparsity_pattern(disc.dof_handler,
                                      pattern,
                                      disc.zero_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        solid.communicator));
      std::vector<types::global_dof_index> columns;
      for (const auto &group : groups)
        {
          columns.clear();
          for (const auto column : group)
            if (!disc.zero_constraints.is_constrained(column))
              columns.push_back(column);
          std::sort(columns.begin(), columns.end());
          for (const auto row : group)
            if (disc.locally_owned_dofs.is_element(row) &&
                !disc.zero_constraints.is_constrained(row))
              pattern.add_entries(row, columns.begin(), columns.end(), true);
        }
      pattern.compress();
    }



    template class Assembler<2>;
    template class Assembler<3>;
  } // namespace Assembly
} // namespace InvertibleElasticity
