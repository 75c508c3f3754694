// The terms of the discrete equations: the stored energy, the dead loads,
// inertia, Rayleigh damping and the rigid-body penalty of a static free body.
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/base/errors.h>

#include <deal.II/base/mpi.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/vector.h>

#include <cmath>

namespace InvertibleElasticity
{
  namespace Assembly
  {
    namespace
    {
      bool
      is_root(const MPI_Comm communicator)
      {
        return Utilities::MPI::this_mpi_process(communicator) == 0;
      }
    } // namespace



    // ------------------------------ elastic --------------------------------

    template <int dim>
    ElasticTerm<dim>::ElasticTerm(const Solid::ElasticSolid<dim> &solid)
      : solid(solid)
    {}



    template <int dim>
    std::string
    ElasticTerm<dim>::name() const
    {
      return "elastic";
    }



    namespace
    {
      /**
       * The cell matrix \f$\sum_q w_q\, \nabla N_s \cdot \partial P/\partial F
       * \cdot \nabla N_t\f$ of one point, by node blocks: dP/dF is first
       * contracted with each node's gradient and the weight,
       * \f$A_s[l][a][b] = w \sum_k C[a][k][b][l]\, g_s[k]\f$ (n_nodes dim⁴
       * products), then each block is
       * \f$K_{st}[a][b] \mathrel{+}= \sum_l g_t[l]\, A_s[l][a][b]\f$
       * (dim³ per block, t ≤ s where the tangent is symmetric): about half
       * the arithmetic of contracting each pair of DoFs with the full dP/dF,
       * in loops over the dim² entries of a block that the compiler
       * vectorizes.
       */
      template <int dim>
      void
      add_point_blocks(const Tensor<4, dim>    &dPdF,
                       const Tensor<1, dim>    *gradients,
                       const unsigned int       n_nodes,
                       const double             JxW,
                       const bool               symmetric,
                       double *DEAL_II_RESTRICT contracted,
                       double *DEAL_II_RESTRICT blocks)
      {
        constexpr unsigned int d2 = dim * dim, d3 = dim * dim * dim;
        const double          *C = &dPdF[0][0][0][0];
        for (unsigned int s = 0; s < n_nodes; ++s)
          {
            double *A = contracted + s * d3;
            for (unsigned int a = 0; a < dim; ++a)
              {
                // v[b][l] = w sum_k C[a][k][b][l] g_s[k]
                double v[d2] = {};
                for (unsigned int k = 0; k < dim; ++k)
                  {
                    const double  g   = gradients[s][k] * JxW;
                    const double *row = C + (a * dim + k) * d2;
                    for (unsigned int bl = 0; bl < d2; ++bl)
                      v[bl] += row[bl] * g;
                  }
                for (unsigned int b = 0; b < dim; ++b)
                  for (unsigned int l = 0; l < dim; ++l)
                    A[l * d2 + a * dim + b] = v[b * dim + l];
              }
          }
        for (unsigned int s = 0; s < n_nodes; ++s)
          {
            const double *A = contracted + s * d3;
            for (unsigned int t = 0; t < (symmetric ? s + 1 : n_nodes); ++t)
              {
                double *DEAL_II_RESTRICT K = blocks + (s * n_nodes + t) * d2;
                const Tensor<1, dim>    &g = gradients[t];
                for (unsigned int l = 0; l < dim; ++l)
                  for (unsigned int ab = 0; ab < d2; ++ab)
                    K[ab] += g[l] * A[l * d2 + ab];
              }
          }
      }
    } // namespace



    template <int dim>
    bool
    ElasticTerm<dim>::add_cell(const CellData<dim>   &data,
                               const AssemblyRequest &request,
                               CellContribution      &contribution) const
    {
      const CellCache<dim> &cache     = *data.cache;
      const unsigned int    n_dofs    = cache.n_dofs();
      const unsigned int    n_nodes   = cache.n_nodes();
      const unsigned int    n_q       = cache.elastic_rule().size();
      const bool            symmetric = solid.materials().energy_defined();
      // The tangent variant the nonlinear problem asks for.
      const Solid::TangentVariant variant =
        request.tangent && request.projected_tangent ?
          Solid::TangentVariant::projected :
          (request.tangent && request.exact_tangent ?
             Solid::TangentVariant::exact :
             Solid::TangentVariant::configured);
      const Material::HyperelasticMaterial<dim> &law =
        solid.materials().material(cache.material_id(data.index), variant);
      const typename CellCache<dim>::Geometry geometry =
        cache.elastic(data.index, *data.geometry);
      const double *u = data.local_displacement;

      double *blocks = data.scratch->blocks.data();
      if (request.tangent)
        std::fill(blocks, blocks + n_nodes * n_nodes * dim * dim, 0.);
      Material::MaterialPointResponse<dim> response;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const Tensor<1, dim> *gradient = geometry.gradients + q * n_nodes;
          // grad u summed over the DoFs in their order, as FEValues does.
          Tensor<2, dim> F;
          for (unsigned int i = 0; i < n_dofs; ++i)
            F[cache.component(i)] += u[i] * gradient[cache.node(i)];
          for (unsigned int i = 0; i < dim; ++i)
            F[i][i] += 1.;
          if (!law.evaluate(F, response, request.tangent))
            return false;
          const double JxW = geometry.JxW[q];
          if (request.energy)
            contribution.energy += response.psi * JxW;
          if (request.residual)
            for (unsigned int i = 0; i < n_dofs; ++i)
              contribution.residual(i) +=
                response.P[cache.component(i)] * gradient[cache.node(i)] * JxW;
          if (request.tangent)
            add_point_blocks<dim>(response.dPdF,
                                  gradient,
                                  n_nodes,
                                  JxW,
                                  symmetric,
                                  data.scratch->contracted.data(),
                                  blocks);
        }
      if (!request.tangent)
        return true;
      // No cell term before this one has a tangent. A symmetric tangent is
      // mirrored from its lower triangle (in DoF order), so that it is
      // symmetric to the last bit.
      FullMatrix<double> &K = contribution.tangent;
      for (unsigned int s = 0; s < n_nodes; ++s)
        for (unsigned int t = 0; t < (symmetric ? s + 1 : n_nodes); ++t)
          {
            const double *block = blocks + (s * n_nodes + t) * dim * dim;
            for (unsigned int a = 0; a < dim; ++a)
              for (unsigned int b = 0; b < dim; ++b)
                {
                  const unsigned int i = cache.dof_of(s, a);
                  const unsigned int j = cache.dof_of(t, b);
                  if (!symmetric)
                    K(i, j) += block[a * dim + b];
                  else if (s != t || i >= j)
                    {
                      K(i, j) += block[a * dim + b];
                      if (i != j)
                        K(j, i) += block[a * dim + b];
                    }
                }
          }
      return true;
    }



    // ------------------------------ loads ----------------------------------

    template <int dim>
    ExternalLoadTerm<dim>::ExternalLoadTerm(
      const Solid::ElasticSolid<dim> &solid,
      const MassMatrix<dim>          *mass)
      : solid(solid)
      , lumped_weight(mass != nullptr && mass->is_lumped())
    {
      volume_load_is_zero = solid.loads().body_force->is_zero();
      if (!lumped_weight)
        for (unsigned int c = 0; c < dim; ++c)
          volume_load_is_zero =
            volume_load_is_zero && solid.loads().gravity[c] == 0.;
      if (lumped_weight)
        mass->uniform_acceleration_force(solid.loads().gravity, weight);
    }



    template <int dim>
    std::string
    ExternalLoadTerm<dim>::name() const
    {
      return "external load";
    }



    template <int dim>
    bool
    ExternalLoadTerm<dim>::add_cell(const CellData<dim>   &data,
                                    const AssemblyRequest &request,
                                    CellContribution      &contribution) const
    {
      if (!request.energy && !request.residual)
        return true;
      const CellCache<dim> &cache   = *data.cache;
      const unsigned int    n_dofs  = cache.n_dofs();
      const unsigned int    n_nodes = cache.n_nodes();
      Vector<double>       &load    = data.scratch->components;
      AssertDimension(load.size(), dim);
      if (!volume_load_is_zero)
        {
          const double density =
            solid.materials().density(cache.material_id(data.index));
          const typename CellCache<dim>::Geometry geometry =
            cache.load(data.index, *data.geometry);
          const double *u = data.local_displacement;
          for (unsigned int q = 0; q < cache.load_rule().size(); ++q)
            {
              const double *N = cache.load_shape_values() + q * n_nodes;
              solid.loads().body_force->vector_value(geometry.points[q],
                                                     data.time,
                                                     load);
              if (!lumped_weight)
                for (unsigned int c = 0; c < dim; ++c)
                  load[c] += density * solid.loads().gravity[c];
              const double JxW = geometry.JxW[q];
              if (request.energy)
                {
                  // u at the point summed over the DoFs in their order, as
                  // FEValues does.
                  Tensor<1, dim> u_q;
                  for (unsigned int i = 0; i < n_dofs; ++i)
                    u_q[cache.component(i)] += u[i] * N[cache.node(i)];
                  double work = 0.;
                  for (unsigned int c = 0; c < dim; ++c)
                    work += load[c] * u_q[c];
                  contribution.energy -= work * JxW;
                }
              if (request.residual)
                for (unsigned int i = 0; i < n_dofs; ++i)
                  contribution.residual(i) -=
                    load[cache.component(i)] * N[cache.node(i)] * JxW;
            }
        }

      // Dead tractions on the faces that carry one.
      if (solid.loads().tractions.empty())
        return true;
      const std::vector<unsigned int> &component      = cache.components();
      FEFaceValues<dim>               &fe_face_values = *data.fe_face_values;
      const FEValuesExtractors::Vector displacement(0);
      std::vector<Tensor<1, dim>>     &face_u = data.scratch->per_face_point;
      AssertDimension(face_u.size(), fe_face_values.n_quadrature_points);
      for (const auto f : data.cell->face_indices())
        {
          if (!data.cell->face(f)->at_boundary())
            continue;
          const auto t = solid.loads().traction_of_boundary.find(
            data.cell->face(f)->boundary_id());
          if (t == solid.loads().traction_of_boundary.end())
            continue;
          fe_face_values.reinit(data.cell, f);
          fe_face_values[displacement].get_function_values(
            *data.ghosted_displacement, face_u);
          for (unsigned int q = 0; q < fe_face_values.n_quadrature_points; ++q)
            {
              solid.loads().tractions[t->second]->vector_value(
                fe_face_values.quadrature_point(q), data.time, load);
              const double JxW = fe_face_values.JxW(q);
              if (request.energy)
                for (unsigned int c = 0; c < dim; ++c)
                  contribution.energy -= load[c] * face_u[q][c] * JxW;
              if (request.residual)
                for (unsigned int i = 0; i < n_dofs; ++i)
                  contribution.residual(i) -=
                    load[component[i]] *
                    fe_face_values.shape_value_component(i, q, component[i]) *
                    JxW;
            }
        }
      return true;
    }



    template <int dim>
    bool
    ExternalLoadTerm<dim>::add_global(const AssemblyRequest &request,
                                      const AssemblyState   &state,
                                      double                &local_energy,
                                      AssemblyOutput        &output) const
    {
      if (!lumped_weight)
        return true;
      if (request.residual)
        output.residual->add(-1., weight);
      if (request.energy)
        {
          const double work = weight * *state.displacement;
          if (is_root(solid.communicator))
            local_energy -= work;
        }
      return true;
    }



    // ------------------------------ mass -----------------------------------

    template <int dim>
    MassMatrix<dim>::MassMatrix(const Solid::ElasticSolid<dim> &solid,
                                const MassMatrixType            type)
      : solid(solid)
      , lumped(type == MassMatrixType::lumped)
    {
      translations = solid.rigid_body_modes(nullptr);
      translations.resize(dim);
      if (lumped)
        solid.reinit_vector(diagonal);
      else
        {
          full.reinit(solid.discretization().full_sparsity);
          eliminated.reinit(solid.discretization().sparsity);
        }
      const FiniteElement<dim> &fe = *solid.discretization().fe;
      FEValues<dim>             fe_values(*solid.discretization().mapping,
                              fe,
                              solid.discretization().quadrature,
                              update_values | update_JxW_values);
      const unsigned int        n_dofs = fe.n_dofs_per_cell();
      FullMatrix<double>        cell_matrix(n_dofs, n_dofs);
      Vector<double>            cell_diagonal(n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<unsigned int>            component(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        component[i] = fe.system_to_component_index(i).first;

      for (const auto &cell :
           solid.discretization().dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          const double rho = solid.materials().density(cell->material_id());
          cell_matrix      = 0.;
          double cell_mass = 0.;
          for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
            {
              const double JxW = fe_values.JxW(q);
              cell_mass += rho * JxW;
              for (unsigned int i = 0; i < n_dofs; ++i)
                for (unsigned int j = 0; j < n_dofs; ++j)
                  if (component[i] == component[j])
                    cell_matrix(i, j) += rho * fe_values.shape_value(i, q) *
                                         fe_values.shape_value(j, q) * JxW;
            }
          if (lumped)
            {
              // HRZ: the diagonal, scaled per component to the cell's mass.
              std::vector<double> trace(dim, 0.);
              for (unsigned int i = 0; i < n_dofs; ++i)
                trace[component[i]] += cell_matrix(i, i);
              for (unsigned int i = 0; i < n_dofs; ++i)
                cell_diagonal(i) =
                  cell_matrix(i, i) * cell_mass / trace[component[i]];
              diagonal.add(dofs, cell_diagonal);
            }
          else
            {
              full.add(dofs, cell_matrix);
              solid.discretization()
                .zero_constraints.distribute_local_to_global(cell_matrix,
                                                             dofs,
                                                             eliminated);
            }
        }
      if (lumped)
        diagonal.compress(VectorOperation::add);
      else
        {
          full.compress(VectorOperation::add);
          eliminated.compress(VectorOperation::add);
        }
    }



    template <int dim>
    void
    MassMatrix<dim>::vmult(VectorType &dst, const VectorType &src) const
    {
      if (lumped)
        {
          dst = src;
          dst.scale(diagonal);
        }
      else
        full.vmult(dst, src);
    }



    template <int dim>
    double
    MassMatrix<dim>::norm_squared(const VectorType &x) const
    {
      VectorType mx(x);
      vmult(mx, x);
      return mx * x;
    }



    template <int dim>
    Tensor<1, dim>
    MassMatrix<dim>::momentum(const VectorType &v) const
    {
      VectorType mv(v);
      vmult(mv, v);
      Tensor<1, dim> p;
      for (unsigned int c = 0; c < dim; ++c)
        p[c] = translations[c] * mv;
      return p;
    }



    template <int dim>
    void
    MassMatrix<dim>::add_to_tangent(TrilinosWrappers::SparseMatrix &tangent,
                                    const double coefficient) const
    {
      if (coefficient == 0.)
        return;
      if (lumped)
        {
          for (const auto dof : diagonal.locally_owned_elements())
            tangent.add(dof, dof, coefficient * diagonal[dof]);
          tangent.compress(VectorOperation::add);
        }
      else
        tangent.add(coefficient, eliminated);
    }



    template <int dim>
    void
    MassMatrix<dim>::solve_free(VectorType &dst, const VectorType &src) const
    {
      VectorType rhs(src);
      solid.discretization().zero_constraints.set_zero(rhs);
      if (lumped)
        {
          dst = rhs;
          for (const auto dof : diagonal.locally_owned_elements())
            dst[dof] /= diagonal[dof];
          dst.compress(VectorOperation::insert);
        }
      else
        {
          dst = 0.;
          SolverControl control(1000, 1e-12 * rhs.l2_norm(), false, false);
          SolverCG<VectorType>                 cg(control);
          TrilinosWrappers::PreconditionJacobi jacobi;
          jacobi.initialize(eliminated);
          try
            {
              cg.solve(eliminated, dst, rhs, jacobi);
            }
          catch (const SolverControl::NoConvergence &)
            {
              throw SolverFailure("the mass matrix solve for the initial "
                                  "acceleration did not converge");
            }
        }
      solid.discretization().zero_constraints.set_zero(dst);
    }



    template <int dim>
    void
    MassMatrix<dim>::uniform_acceleration_force(const Tensor<1, dim> &g,
                                                VectorType           &dst) const
    {
      VectorType nodal(translations[0]);
      nodal = 0.;
      for (unsigned int c = 0; c < dim; ++c)
        nodal.add(g[c], translations[c]);
      solid.reinit_vector(dst);
      vmult(dst, nodal);
    }



    template <int dim>
    const VectorType &
    MassMatrix<dim>::lumped_diagonal() const
    {
      return diagonal;
    }



    template <int dim>
    bool
    MassMatrix<dim>::is_lumped() const
    {
      return lumped;
    }



    // ------------------------------ damping --------------------------------

    template <int dim>
    DampingMatrix<dim>::DampingMatrix(const Solid::ElasticSolid<dim> &solid,
                                      const MassMatrix<dim>          &mass,
                                      const double mass_coefficient,
                                      const double stiffness_coefficient)
      : mass(mass)
      , a(mass_coefficient)
      , b(stiffness_coefficient)
    {
      if (b == 0.)
        return;
      // K0: the elastic tangent at u = 0, in full and eliminated.
      Assembler<dim> assembler(solid);
      assembler.add_term(std::make_shared<ElasticTerm<dim>>(solid));
      VectorType zero;
      solid.reinit_vector(zero);
      AssemblyState state;
      state.displacement = &zero;
      AssemblyRequest request;
      request.tangent = true;
      full.reinit(solid.discretization().full_sparsity);
      eliminated.reinit(solid.discretization().sparsity);
      AssemblyOutput output;
      request.apply_constraints = false;
      output.tangent            = &full;
      const bool defined        = assembler.assemble(request, state, output);
      request.apply_constraints = true;
      output.tangent            = &eliminated;
      AssertThrow(defined && assembler.assemble(request, state, output),
                  ExcInternalError());
    }



    template <int dim>
    bool
    DampingMatrix<dim>::is_zero() const
    {
      return a == 0. && b == 0.;
    }



    template <int dim>
    void
    DampingMatrix<dim>::vmult(VectorType &dst, const VectorType &src) const
    {
      dst = 0.;
      if (a != 0.)
        {
          mass.vmult(dst, src);
          dst *= a;
        }
      if (b != 0.)
        {
          VectorType k(src);
          full.vmult(k, src);
          dst.add(b, k);
        }
    }



    template <int dim>
    double
    DampingMatrix<dim>::norm_squared(const VectorType &x) const
    {
      VectorType cx(x);
      vmult(cx, x);
      return cx * x;
    }



    template <int dim>
    void
    DampingMatrix<dim>::add_to_tangent(TrilinosWrappers::SparseMatrix &tangent,
                                       const double coefficient) const
    {
      if (coefficient == 0.)
        return;
      mass.add_to_tangent(tangent, coefficient * a);
      if (b != 0.)
        tangent.add(coefficient * b, eliminated);
    }



    // ------------------------------ inertia, damping -----------------------

    template <int dim>
    InertiaTerm<dim>::InertiaTerm(const MassMatrix<dim> &mass)
      : mass(mass)
    {}



    template <int dim>
    std::string
    InertiaTerm<dim>::name() const
    {
      return "inertia";
    }



    template <int dim>
    bool
    InertiaTerm<dim>::add_global(const AssemblyRequest &request,
                                 const AssemblyState   &state,
                                 double                &local_energy,
                                 AssemblyOutput        &output) const
    {
      if (state.acceleration == nullptr)
        return true;
      if (request.energy || request.residual)
        {
          VectorType force(*state.acceleration);
          mass.vmult(force, *state.acceleration);
          if (request.residual)
            output.residual->add(1., force);
          if (request.energy)
            {
              Assert(request.mass_coefficient > 0, ExcInternalError());
              const double value =
                0.5 * (force * *state.acceleration) / request.mass_coefficient;
              if (is_root(state.acceleration->get_mpi_communicator()))
                local_energy += value;
            }
        }
      if (request.tangent)
        mass.add_to_tangent(*output.tangent, request.mass_coefficient);
      return true;
    }



    template <int dim>
    DampingTerm<dim>::DampingTerm(const DampingMatrix<dim> &damping)
      : damping(damping)
    {}



    template <int dim>
    std::string
    DampingTerm<dim>::name() const
    {
      return "damping";
    }



    template <int dim>
    bool
    DampingTerm<dim>::add_global(const AssemblyRequest &request,
                                 const AssemblyState   &state,
                                 double                &local_energy,
                                 AssemblyOutput        &output) const
    {
      if (state.velocity == nullptr || damping.is_zero())
        return true;
      if (request.energy || request.residual)
        {
          VectorType force(*state.velocity);
          damping.vmult(force, *state.velocity);
          if (request.residual)
            output.residual->add(1., force);
          if (request.energy)
            {
              Assert(request.damping_coefficient > 0, ExcInternalError());
              const double value =
                0.5 * (force * *state.velocity) / request.damping_coefficient;
              if (is_root(state.velocity->get_mpi_communicator()))
                local_energy += value;
            }
        }
      if (request.tangent)
        damping.add_to_tangent(*output.tangent, request.damping_coefficient);
      return true;
    }



    // ------------------------------ rigid body penalty ---------------------

    template <int dim>
    RigidBodyPenaltyTerm<dim>::RigidBodyPenaltyTerm(
      const Solid::ElasticSolid<dim> &solid,
      const VectorType               &initial_displacement)
      : solid(solid)
      , u0(initial_displacement)
    {
      // Z: the rigid-body motions of the reference configuration, zero on
      // constrained DoFs, orthonormalized (modified Gram-Schmidt).
      std::vector<VectorType> modes = solid.rigid_body_modes(nullptr);
      for (auto &m : modes)
        {
          for (const auto dof : solid.discretization().locally_owned_dofs)
            if (solid.discretization().zero_constraints.is_constrained(dof))
              m[dof] = 0.;
          m.compress(VectorOperation::insert);
        }
      for (auto &m : modes)
        {
          for (const auto &q : z)
            m.add(-(m * q), q);
          const double norm = m.l2_norm();
          if (norm > 1e-12 * std::sqrt(static_cast<double>(m.size())))
            {
              m /= norm;
              z.push_back(m);
            }
        }
      // c ~ the stiffness of one node: E h^(dim-2).
      penalty = solid.materials().max_youngs_modulus() *
                std::pow(solid.discretization().mean_cell_size, dim - 2.);
    }



    template <int dim>
    std::string
    RigidBodyPenaltyTerm<dim>::name() const
    {
      return "rigid body penalty";
    }



    template <int dim>
    bool
    RigidBodyPenaltyTerm<dim>::add_global(const AssemblyRequest &request,
                                          const AssemblyState   &state,
                                          double                &local_energy,
                                          AssemblyOutput        &output) const
    {
      if (request.energy || request.residual)
        {
          VectorType difference(*state.displacement);
          difference -= u0;
          double penalty_energy = 0.;
          for (const auto &zk : z)
            {
              const double projection = zk * difference;
              penalty_energy += 0.5 * penalty * projection * projection;
              if (request.residual && request.apply_constraints)
                output.residual->add(penalty * projection, zk);
            }
          if (request.energy && is_root(solid.communicator))
            local_energy += penalty_energy;
        }
      if (request.tangent)
        {
          // The tangent of a free body is singular along the translations;
          // a shift far below the penalty keeps the AMG coarse solve and KLU
          // regular.
          const double shift = 1e-8 * penalty;
          for (const auto dof : solid.discretization().locally_owned_dofs)
            output.tangent->add(dof, dof, shift);
          output.tangent->compress(VectorOperation::add);
        }
      return true;
    }



    template <int dim>
    const std::vector<VectorType> &
    RigidBodyPenaltyTerm<dim>::modes() const
    {
      return z;
    }



    template <int dim>
    double
    RigidBodyPenaltyTerm<dim>::coefficient() const
    {
      return penalty;
    }



    template class ElasticTerm<2>;
    template class ElasticTerm<3>;
    template class ExternalLoadTerm<2>;
    template class ExternalLoadTerm<3>;
    template class MassMatrix<2>;
    template class MassMatrix<3>;
    template class DampingMatrix<2>;
    template class DampingMatrix<3>;
    template class InertiaTerm<2>;
    template class InertiaTerm<3>;
    template class DampingTerm<2>;
    template class DampingTerm<3>;
    template class RigidBodyPenaltyTerm<2>;
    template class RigidBodyPenaltyTerm<3>;
  } // namespace Assembly
} // namespace InvertibleElasticity
