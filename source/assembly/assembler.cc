// The one assembly loop of the program: every scheme asks it, through an
// AssemblyRequest, for the energy, the residual and the tangent of the sum
// of its terms.
#include <invertible_elasticity/assembly/assembler.h>

#include <deal.II/base/mpi.h>

#include <limits>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    template <int dim>
    Assembler<dim>::Assembler(const Solid::ElasticSolid<dim> &solid)
      : solid(solid)
    {
      solid.reinit_ghosted(ghosted_layout);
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
      VectorType ghosted(ghosted_layout);
      ghosted = *state.displacement;
      if (request.residual)
        solid.reinit_vector(*output.residual);
      if (request.tangent)
        *output.tangent = 0.;

      const UpdateFlags flags = update_values | update_gradients |
                                update_quadrature_points | update_JxW_values;
      FEValues<dim>     fe_values(*solid.discretization().mapping,
                              *solid.discretization().fe,
                              solid.discretization().quadrature,
                              flags);
      FEFaceValues<dim> fe_face_values(*solid.discretization().mapping,
                                       *solid.discretization().fe,
                                       solid.discretization().face_quadrature,
                                       flags);
      const FEValuesExtractors::Vector displacement(0);

      const unsigned int n_dofs = solid.discretization().fe->n_dofs_per_cell();
      const unsigned int n_q    = solid.discretization().quadrature.size();
      CellContribution   contribution;
      contribution.residual.reinit(n_dofs);
      contribution.tangent.reinit(n_dofs, n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<Tensor<1, dim>>          u_values(n_q);
      std::vector<unsigned int>            component(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        component[i] =
          solid.discretization().fe->system_to_component_index(i).first;

      typename CellData<dim>::Scratch scratch;
      scratch.per_dof.resize(n_dofs);
      scratch.per_face_point.resize(
        solid.discretization().face_quadrature.size());
      scratch.components.reinit(dim);
      CellData<dim> data;
      data.scratch              = &scratch;
      data.fe_values            = &fe_values;
      data.fe_face_values       = &fe_face_values;
      data.ghosted_displacement = &ghosted;
      data.u_values             = &u_values;
      data.grad_u               = &grad_u;
      data.component            = &component;
      data.time                 = state.time;

      bool   defined      = true;
      double local_energy = 0.;
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          fe_values[displacement].get_function_gradients(ghosted, grad_u);
          fe_values[displacement].get_function_values(ghosted, u_values);
          data.cell             = cell;
          contribution.energy   = 0.;
          contribution.residual = 0.;
          contribution.tangent  = 0.;
          bool cell_defined     = true;
          for (const auto &term : terms)
            if (!term->add_cell(data, request, contribution))
              {
                cell_defined = false;
                break;
              }
          if (output.cell_energy != nullptr)
            (*output.cell_energy)[cell->active_cell_index()] =
              cell_defined ? contribution.energy :
                             std::numeric_limits<double>::quiet_NaN();
          if (!cell_defined)
            {
              defined = false;
              if (output.cell_energy == nullptr)
                break;
              continue;
            }
          local_energy += contribution.energy;

          if (!request.apply_constraints)
            {
              if (request.residual)
                output.residual->add(dofs, contribution.residual);
              if (request.tangent)
                output.tangent->add(dofs, contribution.tangent);
            }
          else if (request.residual && request.tangent)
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
          else if (request.tangent)
            zero.distribute_local_to_global(contribution.tangent,
                                            dofs,
                                            *output.tangent);
        }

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



    template class Assembler<2>;
    template class Assembler<3>;
  } // namespace Assembly
} // namespace InvertibleElasticity
