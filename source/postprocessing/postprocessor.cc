// What a state is: its summary, cell fields, probe values, reactions and
// final report, computed through the assembler and its terms.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/kinematics/signed_svd.h>
#include <invertible_elasticity/postprocessing/postprocessor.h>

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Postprocessing
  {
    std::string
    inverted_verdict(const StateSummary &summary)
    {
      return std::to_string(summary.inverted_cells) + " of " +
             std::to_string(summary.n_cells) +
             " cells are inverted at their quadrature points and " +
             std::to_string(summary.inverted_at_vertices) + " at a vertex";
    }



    template <int dim>
    Postprocessor<dim>::Postprocessor(
      const Solid::ElasticSolid<dim>         &solid,
      const Assembly::Assembler<dim>         &assembler,
      const Assembly::Assembler<dim>         &energy_assembler,
      const std::vector<std::vector<double>> &probe_points,
      TimerOutput                            &timer)
      : solid(solid)
      , assembler(assembler)
      , energy_assembler(energy_assembler)
      , timer(timer)
      , n_probes(probe_points.size())
    {
      // The probes: each is evaluated by the rank that owns a cell around it.
      for (unsigned int k = 0; k < probe_points.size(); ++k)
        {
          Point<dim> p;
          for (unsigned int c = 0; c < dim; ++c)
            p[c] = probe_points[k][c];
          unsigned int found = 0;
          try
            {
              const auto cell_and_point =
                GridTools::find_active_cell_around_point(
                  *solid.discretization().mapping,
                  solid.discretization().dof_handler,
                  p);
              if (cell_and_point.first.state() == IteratorState::valid &&
                  cell_and_point.first->is_locally_owned())
                found = 1;
              if (found)
                {
                  probe_cells.emplace_back(cell_and_point.first,
                                           cell_and_point.second);
                  probe_index.push_back(k);
                }
            }
          catch (const ExceptionBase &)
            {}
          // Exactly one rank evaluates each probe: the lowest that found it.
          const unsigned int rank =
            Utilities::MPI::this_mpi_process(solid.communicator);
          const unsigned int owner =
            Utilities::MPI::min(found ? rank : numbers::invalid_unsigned_int,
                                solid.communicator);
          if (owner == numbers::invalid_unsigned_int)
            throw InputError("Output/Probe points: point " +
                             std::to_string(k + 1) + " lies outside the mesh.");
          if (found && owner != rank)
            {
              probe_cells.pop_back();
              probe_index.pop_back();
            }
        }
    }



    template <int dim>
    StateSummary
    Postprocessor<dim>::summarize(const VectorType &u,
                                  const double      t,
                                  CellFields       *fields)
    {
      TimerOutput::Scope scope(timer, "postprocessing");
      const unsigned int n_cells =
        solid.discretization().triangulation->n_active_cells();

      // The stored energy, and that of each cell for the energy density:
      // the ElasticTerm's, through the assembler (its loop goes on past a
      // cell the energy is not defined on, which gets NaN). The energy does
      // not depend on the time of the loads.
      cell_energy.reinit(fields != nullptr ? n_cells : 0);
      double energy = std::numeric_limits<double>::quiet_NaN();
      {
        Assembly::AssemblyRequest request;
        request.energy = true;
        Assembly::AssemblyState state;
        state.displacement = &u;
        Assembly::AssemblyOutput output;
        if (fields != nullptr)
          output.cell_energy = &cell_energy;
        if (energy_assembler.assemble(request, state, output))
          energy = output.energy;
      }

      if (fields != nullptr)
        {
          fields->J.reinit(n_cells);
          fields->inverted.reinit(n_cells);
          fields->energy_density.reinit(n_cells);
          fields->material_id.reinit(n_cells);
          fields->rank.reinit(n_cells);
          fields->singular_values.assign(dim, Vector<float>(n_cells));
        }
      VectorType ghosted;
      solid.reinit_ghosted(ghosted);
      ghosted = u;
      FEValues<dim>               fe_values(*solid.discretization().mapping,
                              *solid.discretization().fe,
                              solid.discretization().quadrature,
                              update_gradients | update_JxW_values);
      FEValues<dim>               center_values(*solid.discretization().mapping,
                                  *solid.discretization().fe,
                                  solid.discretization().center_quadrature,
                                  update_gradients);
      FEValues<dim>               vertex_values(*solid.discretization().mapping,
                                  *solid.discretization().fe,
                                  solid.discretization().vertex_quadrature,
                                  update_gradients);
      std::vector<Tensor<2, dim>> grad_u_vertex(
        solid.discretization().vertex_quadrature.size());
      const FEValuesExtractors::Vector displacement(0);
      std::vector<Tensor<2, dim>>      grad_u(
        solid.discretization().quadrature.size());
      std::vector<Tensor<2, dim>> grad_u_center(1);

      unsigned int inverted = 0, inverted_at_vertices = 0;
      double       min_J = std::numeric_limits<double>::max();
      const auto   rank  = Utilities::MPI::this_mpi_process(solid.communicator);
      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(ghosted, grad_u);
          bool   cell_inverted = false;
          double cell_volume   = 0.;
          for (unsigned int q = 0; q < solid.discretization().quadrature.size();
               ++q)
            {
              Tensor<2, dim> F = grad_u[q];
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              const double J = determinant(F);
              min_J          = std::min(min_J, J);
              cell_inverted  = cell_inverted || !(J > 0);
              cell_volume += fe_values.JxW(q);
            }
          inverted += cell_inverted ? 1 : 0;
          vertex_values.reinit(cell);
          vertex_values[displacement].get_function_gradients(ghosted,
                                                             grad_u_vertex);
          bool vertex_inverted = false;
          for (const auto &G : grad_u_vertex)
            {
              Tensor<2, dim> F = G;
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              // The mapping's Jacobian too: J of x(X(xi)) relative to the
              // reference cell's orientation is det(F) det(dX/dxi), and the
              // mesh's cells are checked to have det(dX/dxi) > 0.
              vertex_inverted = vertex_inverted || !(determinant(F) > 0);
            }
          inverted_at_vertices += vertex_inverted ? 1 : 0;
          if (fields == nullptr)
            continue;
          center_values.reinit(cell);
          center_values[displacement].get_function_gradients(ghosted,
                                                             grad_u_center);
          Tensor<2, dim> F = grad_u_center[0];
          for (unsigned int i = 0; i < dim; ++i)
            F[i][i] += 1.;
          const auto svd   = Kinematics::compute_signed_svd(F);
          const auto index = cell->active_cell_index();
          fields->J[index] = determinant(F);
          for (unsigned int i = 0; i < dim; ++i)
            fields->singular_values[i][index] = svd.sigma[i];
          fields->inverted[index]       = cell_inverted ? 1 : 0;
          fields->energy_density[index] = cell_energy[index] / cell_volume;
          fields->material_id[index]    = cell->material_id();
          fields->rank[index]           = rank;
        }
      StateSummary summary;
      summary.elastic_energy = energy;
      summary.inverted_cells =
        Utilities::MPI::sum(inverted, solid.communicator);
      summary.inverted_at_vertices =
        Utilities::MPI::sum(inverted_at_vertices, solid.communicator);
      summary.n_cells =
        solid.discretization().triangulation->n_global_active_cells();
      summary.min_J = Utilities::MPI::min(min_J, solid.communicator);
      if (contact != nullptr)
        {
          const auto c            = contact->summary(u, t);
          summary.has_contact     = true;
          summary.contact_energy  = c.energy;
          summary.contact_columns = contact->columns(c);
        }
      latest = summary;
      return summary;
    }



    template <int dim>
    std::vector<double>
    Postprocessor<dim>::probe_values(const VectorType &u,
                                     const VectorType *v) const
    {
      // Per probe: u, v (dim each), then the signed singular values of F
      // there and J: the trajectory of the point in sigma space (paper
      // Figs. 1, 2).
      const unsigned int  width = 3 * dim + 1;
      std::vector<double> values(n_probes * width, 0.);
      if (n_probes == 0)
        return values;
      VectorType ghosted, ghosted_velocity;
      solid.reinit_ghosted(ghosted);
      ghosted = u;
      if (v != nullptr)
        {
          solid.reinit_ghosted(ghosted_velocity);
          ghosted_velocity = *v;
        }
      std::vector<types::global_dof_index> dofs(
        solid.discretization().fe->n_dofs_per_cell());
      for (unsigned int p = 0; p < probe_cells.size(); ++p)
        {
          const auto &[cell, reference] = probe_cells[p];
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const unsigned int c =
                solid.discretization().fe->system_to_component_index(i).first;
              const double phi =
                solid.discretization().fe->shape_value_component(i,
                                                                 reference,
                                                                 c);
              const unsigned int k = probe_index[p];
              values[k * width + c] += phi * ghosted[dofs[i]];
              if (v != nullptr)
                values[k * width + dim + c] += phi * ghosted_velocity[dofs[i]];
            }
          const Quadrature<dim> at_probe(std::vector<Point<dim>>{reference});
          FEValues<dim>         probe_fe_values(*solid.discretization().mapping,
                                        *solid.discretization().fe,
                                        at_probe,
                                        update_gradients);
          probe_fe_values.reinit(cell);
          std::vector<Tensor<2, dim>> grad_u(1);
          probe_fe_values[FEValuesExtractors::Vector(0)].get_function_gradients(
            ghosted, grad_u);
          Tensor<2, dim> F = grad_u[0];
          for (unsigned int i = 0; i < dim; ++i)
            F[i][i] += 1.;
          const auto         svd = Kinematics::compute_signed_svd(F);
          const unsigned int k   = probe_index[p];
          for (unsigned int i = 0; i < dim; ++i)
            values[k * width + 2 * dim + i] = svd.sigma[i];
          values[k * width + 3 * dim] = determinant(F);
        }
      Utilities::MPI::sum(values, solid.communicator, values);
      return values;
    }



    template <int dim>
    bool
    Postprocessor<dim>::boundary_forces(const Assembly::AssemblyState &state,
                                        VectorType &forces) const
    {
      solid.reinit_vector(forces);
      Assembly::AssemblyRequest request;
      request.residual          = true;
      request.apply_constraints = false;
      Assembly::AssemblyOutput output;
      output.residual = &forces;
      return assembler.assemble(request, state, output);
    }



    template <int dim>
    std::vector<
      std::pair<std::string, std::vector<std::pair<unsigned int, double>>>>
    Postprocessor<dim>::reactions(const VectorType &forces) const
    {
      const auto &dirichlet = solid.parameters.boundary.dirichlet;
      std::vector<
        std::pair<std::string, std::vector<std::pair<unsigned int, double>>>>
        result;
      if (dirichlet.empty())
        return result;
      std::vector<IndexSet> component_dofs;
      for (unsigned int c = 0; c < dim; ++c)
        {
          std::vector<bool> mask(dim, false);
          mask[c] = true;
          component_dofs.push_back(
            DoFTools::extract_dofs(solid.discretization().dof_handler,
                                   ComponentMask(mask)));
        }
      for (unsigned int k = 0; k < dirichlet.size(); ++k)
        {
          const auto                        &d = dirichlet[k];
          const std::set<types::boundary_id> ids(d.boundary_ids.begin(),
                                                 d.boundary_ids.end());
          // An empty set of ids would mean every boundary to deal.II.
          IndexSet boundary_dofs(solid.discretization().dof_handler.n_dofs());
          if (!ids.empty())
            boundary_dofs = DoFTools::extract_boundary_dofs(
              solid.discretization().dof_handler, ComponentMask(), ids);
          for (const auto &vertex : solid.dirichlet_vertex_dofs(k))
            boundary_dofs.add_index(vertex.first);
          result.emplace_back(d.section,
                              std::vector<std::pair<unsigned int, double>>());
          for (unsigned int c = 0; c < dim; ++c)
            if (d.components[c])
              {
                double sum = 0.;
                for (const auto dof : boundary_dofs)
                  if (solid.discretization().locally_owned_dofs.is_element(
                        dof) &&
                      component_dofs[c].is_element(dof))
                    sum += forces[dof];
                result.back().second.emplace_back(
                  c, Utilities::MPI::sum(sum, solid.communicator));
              }
        }
      return result;
    }



    template <int dim>
    std::string
    Postprocessor<dim>::stability_line(
      const VectorType                          &u,
      const double                               time,
      const Assembly::RigidBodyPenaltyTerm<dim> *penalty) const
    {
      const std::string head = "stability of the final state: ";
      if (!solid.materials().energy_defined())
        return head + "not computed (Extension = ife has no energy)";
      if (Utilities::MPI::n_mpi_processes(solid.communicator) > 1)
        return head + "not computed (Output/Stability check runs on one "
                      "rank)";
      const unsigned int max_free = 4000;
      std::vector<int>   index(solid.discretization().dof_handler.n_dofs(), -1);
      std::vector<types::global_dof_index> free;
      for (types::global_dof_index i = 0;
           i < solid.discretization().dof_handler.n_dofs();
           ++i)
        if (!solid.discretization().zero_constraints.is_constrained(i))
          {
            index[i] = static_cast<int>(free.size());
            free.push_back(i);
          }
      const unsigned int n = free.size();
      if (n > max_free)
        return head + "not computed (" + std::to_string(n) +
               " free DoFs, more than " + std::to_string(max_free) +
               " for the dense eigenvalue solver)";
      if (n == 0)
        return head + "not computed (no free DoF)";

      // The exact stiffness and the residual of the potential energy (the
      // state has no velocity or acceleration: no inertia or damping).
      Assembly::AssemblyState state;
      state.displacement = &u;
      state.time         = time;
      // With self-contact the pattern has its pairs' couplings too.
      TrilinosWrappers::SparseMatrix stiffness;
      const auto couplings = assembler.couplings(state, false);
      if (couplings.empty())
        stiffness.reinit(solid.discretization().sparsity);
      else
        {
          TrilinosWrappers::SparsityPattern pattern;
          assembler.make_pattern(couplings, pattern);
          stiffness.reinit(pattern);
        }
      VectorType residual;
      solid.reinit_vector(residual);
      Assembly::AssemblyRequest request;
      request.tangent       = true;
      request.residual      = true;
      request.exact_tangent = true;
      Assembly::AssemblyOutput output;
      output.tangent  = &stiffness;
      output.residual = &residual;
      if (!assembler.assemble(request, state, output))
        return head + "not computed (the stiffness is not defined at the "
                      "final state)";
      FullMatrix<double> a(n, n);
      for (unsigned int i = 0; i < n; ++i)
        for (auto entry = stiffness.begin(free[i]);
             entry != stiffness.end(free[i]);
             ++entry)
          if (index[entry->column()] >= 0)
            a(i, index[entry->column()]) = entry->value();
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < i; ++j)
          a(i, j) = a(j, i) = 0.5 * (a(i, j) + a(j, i));
      // A bound of the spectrum (Gershgorin), the shift that moves the
      // rigid motions out of the way.
      double bound = 0.;
      for (unsigned int i = 0; i < n; ++i)
        {
          double row = 0.;
          for (unsigned int j = 0; j < n; ++j)
            row += std::abs(a(i, j));
          bound = std::max(bound, row);
        }
      if (!(bound > 0) || !std::isfinite(bound))
        return head + "not computed (the stiffness is zero or not finite)";

      // The rigid motions of the current configuration on the free DoFs,
      // orthonormalized; those the stiffness maps to (nearly) zero are
      // null directions of the energy (all six for a free body at rest)
      // and are shifted to 2 x bound.
      std::vector<Vector<double>> modes;
      if (penalty != nullptr)
        for (const auto &mode : penalty->modes())
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = 0; j < n; ++j)
              a(i, j) += penalty->coefficient() * mode[free[i]] * mode[free[j]];
      for (const auto &mode : solid.rigid_body_modes(&u))
        {
          Vector<double> z(n);
          for (unsigned int i = 0; i < n; ++i)
            z[i] = mode[free[i]];
          for (const auto &q : modes)
            z.add(-(z * q), q);
          const double norm = z.l2_norm();
          if (penalty == nullptr &&
              norm > 1e-8 * std::sqrt(static_cast<double>(n)))
            {
              z /= norm;
              Vector<double> az(n);
              a.vmult(az, z);
              if (az.l2_norm() <= 1e-6 * bound)
                modes.push_back(z);
            }
        }
      for (const auto &z : modes)
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            a(i, j) += 2. * bound * z[i] * z[j];

      LAPACKFullMatrix<double> dense(n, n);
      dense = a;
      Vector<double>     eigenvalues;
      FullMatrix<double> eigenvectors;
      dense.compute_eigenvalues_symmetric(
        -4. * bound, 4. * bound, 0., eigenvalues, eigenvectors);
      std::vector<double> sorted(eigenvalues.begin(), eigenvalues.end());
      std::sort(sorted.begin(), sorted.end());
      // The shifted rigid motions are the largest ones.
      if (sorted.size() <= modes.size())
        return head + "not computed (no eigenvalue found)";
      sorted.resize(sorted.size() - modes.size());
      const double smallest = sorted.front(), largest = sorted.back();
      const double ratio = smallest / std::max(std::abs(largest), 1e-300);
      const char  *verdict =
        ratio > 1e-8 ?
           "a strict local minimum of the discrete energy" :
           (ratio >= -1e-8 ? "degenerate (a flat direction)" :
                             "a saddle, not a minimum (negative curvature)");
      char text[256];
      std::snprintf(text,
                    sizeof(text),
                    "eigenvalues of the exact stiffness on %u free DoFs "
                    "(%zu rigid motions removed) from %.4e to %.4e (ratio "
                    "%.2e), residual %.2e N: ",
                    n,
                    modes.size(),
                    smallest,
                    largest,
                    ratio,
                    residual.l2_norm());
      return head + text + verdict;
    }



    template <int dim>
    void
    Postprocessor<dim>::report_final_state(
      const Assembly::AssemblyState  &state,
      const StateSummary             &summary,
      const std::vector<std::string> &extra_lines,
      const std::string              &reference_displacement,
      const bool                      warn_inverted,
      std::ostream                   &stream,
      std::ostream                   &warnings) const
    {
      const auto        &parameters = solid.parameters;
      std::ostringstream out;
      out << std::scientific << std::setprecision(12);
      out << "final state: t = " << state.time << ", elastic energy = ";
      if (std::isfinite(summary.elastic_energy))
        out << summary.elastic_energy;
      else
        out << "n/a (Extension = ife has no energy below its threshold)";
      out << ", inverted cells = " << summary.inverted_cells
          << ", min J = " << std::setprecision(6) << summary.min_J << '\n';

      // Reaction forces: the internal minus the external force (plus
      // inertia and damping in dynamics), summed over the DoFs of each
      // Dirichlet subsection, per prescribed component.
      if (!parameters.boundary.dirichlet.empty())
        {
          VectorType forces;
          if (!boundary_forces(state, forces))
            forces = std::numeric_limits<double>::quiet_NaN();
          for (const auto &[section, components] : reactions(forces))
            {
              out << "reaction force on " << section << ":";
              for (const auto &[c, force] : components)
                out << ' ' << "xyz"[c] << ' ' << std::setprecision(10) << force;
              out << '\n';
            }
        }
      if (contact != nullptr)
        {
          const auto c = contact->summary(*state.displacement, state.time);
          // A point near two obstacles makes two pairs.
          if (contact->n_obstacles() > 0)
            out << "contact: " << c.active
                << " (boundary point, obstacle) pairs within the activation "
                   "distance, of "
                << contact->n_points() << " boundary points; smallest gap "
                << std::setprecision(10) << c.min_gap << " m, barrier energy "
                << c.energy - c.self.energy << " J\n";
          if (const auto *self = contact->self_contact())
            out << "self-contact: " << c.self.active
                << " pairs of the surface within the activation distance, of "
                << self->collision_surface().n_body_vertices()
                << " surface vertices"
                << (self->collision_surface().rigid().empty() ?
                      std::string() :
                      " (and " +
                        std::to_string(
                          self->collision_surface().vertices().size() -
                          self->collision_surface().n_body_vertices()) +
                        " of surface obstacles)")
                << "; smallest distance " << std::setprecision(10)
                << std::min(c.self.min_distance,
                            10. * contact->barrier().activation_distance())
                << " m (10 d_hat: none closer), barrier energy "
                << c.self.energy << " J\n";
          for (unsigned int k = 0; k < c.force.size(); ++k)
            {
              out << "contact force of Obstacle " << k + 1 << " on the body:";
              for (unsigned int i = 0; i < dim; ++i)
                out << ' ' << "xyz"[i] << ' ' << c.force[k][i];
              out << '\n';
            }
          for (unsigned int k = 0; k < c.self.rigid_force.size(); ++k)
            {
              out << "contact force of Surface obstacle " << k + 1
                  << " on the bodies:";
              for (unsigned int i = 0; i < dim; ++i)
                out << ' ' << "xyz"[i] << ' ' << c.self.rigid_force[k][i];
              out << '\n';
            }
        }
      for (const auto &line : extra_lines)
        out << line << '\n';

      if (!reference_displacement.empty())
        {
          const auto exact =
            Solid::make_vector_function<dim>(reference_displacement,
                                             "Output/Reference displacement");
          exact->set_time(state.time);
          VectorType error;
          solid.reinit_vector(error);
          solid.interpolate(*exact, error);
          error -= *state.displacement;
          if (!std::isfinite(error.linfty_norm()))
            throw InputError("Output/Reference displacement: not finite at "
                             "some node at t = " +
                             std::to_string(state.time) +
                             " (a division by zero, a root of a negative "
                             "number, an overflow?).");
          out << "largest nodal error against Output/Reference displacement: "
              << std::setprecision(1) << error.linfty_norm() << '\n';
        }
      if (Utilities::MPI::this_mpi_process(solid.communicator) == 0)
        {
          stream << out.str() << std::flush;
          if ((summary.inverted_cells > 0 ||
               summary.inverted_at_vertices > 0) &&
              warn_inverted)
            warnings << "invertible-elasticity: warning: "
                     << inverted_verdict(summary)
                     << " at the end of the run: the body did not recover "
                        "(Output/Require no inverted elements = true makes "
                        "this an error)."
                     << std::endl;
          // Cells folded at a vertex with J > 0 at every quadrature point:
          // the energy does not see those folds, and a folded body can be a
          // strict minimum of the discrete energy (measured: the 3D
          // hexahedral collapse of the robustness study with 2 Gauss points
          // per direction, doc/results.md).
          if (summary.inverted_at_vertices > summary.inverted_cells &&
              warn_inverted)
            warnings << "invertible-elasticity: warning: "
                     << summary.inverted_at_vertices - summary.inverted_cells
                     << " or more cells are folded at a vertex while J > 0 at "
                        "all their quadrature points: the quadrature does "
                        "not see these folds; more points per direction "
                        "(Finite element/Quadrature points) sample nearer "
                        "the vertices."
                     << std::endl;
        }
    }



    template class Postprocessor<2>;
    template class Postprocessor<3>;
  } // namespace Postprocessing
} // namespace InvertibleElasticity
