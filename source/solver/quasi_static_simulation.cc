#include <invertible_elasticity/base/input_error.h>
#include <invertible_elasticity/solver/quasi_static_simulation.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Solver
  {
    namespace
    {
      std::string
      scientific(const double x, const int digits = 3)
      {
        std::ostringstream s;
        s << std::scientific << std::setprecision(digits) << x;
        return s.str();
      }



      /// A reproducible pseudo-random number in [0, 1) from a 64-bit key
      /// (splitmix64 finalizer), so that a node's scattered position depends
      /// on its coordinates and the seed only, not on the partition.
      double
      hash_to_unit(std::uint64_t key)
      {
        key += 0x9e3779b97f4a7c15ULL;
        key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
        key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
        key = key ^ (key >> 31);
        return (key >> 11) * (1.0 / 9007199254740992.0);
      }
    } // namespace



    template <int dim>
    QuasiStaticSimulation<dim>::QuasiStaticSimulation(
      const SimulationParameters &parameters,
      ParameterHandler           &prm,
      const MPI_Comm              communicator)
      : communicator(communicator)
      , parameters(parameters)
      , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
      // Without a communicator: the MPI statistics are gathered explicitly at
      // the end, and a failed run must not meet a collective call in the
      // destructor.
      , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
      , tangent_solver(parameters.linear)
    {
      TimerOutput::Scope scope(timer, "setup");
      make_mesh();
      setup_materials(prm);
      setup_system();
      setup_loads();
    }



    template <int dim>
    QuasiStaticSimulation<dim>::~QuasiStaticSimulation()
    {
      dof_handler.clear();
    }



    // The coarse mesh is built on every rank. Hexahedra go to p4est and are
    // refined there; simplices (which p4est cannot hold) are refined in
    // serial, partitioned with METIS and handed to a fully distributed
    // triangulation.
    template <int dim>
    void
    QuasiStaticSimulation<dim>::make_mesh()
    {
      Mesh::MeshParameters coarse_parameters = parameters.mesh;
      coarse_parameters.global_refinement    = 0;
      Triangulation<dim> serial(
        Triangulation<dim>::limit_level_difference_at_vertices);
      Mesh::create_mesh(coarse_parameters, serial);

      if (serial.all_reference_cells_are_hyper_cube())
        simplex = false;
      else if (serial.all_reference_cells_are_simplex())
        simplex = true;
      else
        throw InputError("Geometry/Mesh file: mixed cell types are not "
                         "supported; use only hexahedra (quadrilaterals) or "
                         "only tetrahedra (triangles).");

      // Every boundary id a boundary condition names must exist.
      const std::vector<types::boundary_id> mesh_ids =
        serial.get_boundary_ids();
      auto check_ids = [&](const std::vector<types::boundary_id> &ids,
                           const std::string                     &entry) {
        for (const auto id : ids)
          if (std::find(mesh_ids.begin(), mesh_ids.end(), id) == mesh_ids.end())
            {
              std::string present;
              for (const auto m : mesh_ids)
                present += (present.empty() ? "" : ", ") + std::to_string(m);
              throw InputError(entry + ": the mesh has no boundary id " +
                               std::to_string(id) + " (it has " + present +
                               ").");
            }
      };
      for (unsigned int k = 0; k < parameters.boundary.dirichlet.size(); ++k)
        check_ids(parameters.boundary.dirichlet[k].boundary_ids,
                  "Boundary conditions/Dirichlet " + std::to_string(k + 1) +
                    "/Boundary ids");
      for (unsigned int k = 0; k < parameters.boundary.traction.size(); ++k)
        check_ids(parameters.boundary.traction[k].boundary_ids,
                  "Boundary conditions/Traction " + std::to_string(k + 1) +
                    "/Boundary ids");

      double volume = 0.;
      for (const auto &cell : serial.active_cell_iterators())
        volume += cell->measure();
      mean_cell_size =
        std::pow(volume / serial.n_active_cells(), 1. / dim) /
        std::pow(2., static_cast<double>(parameters.mesh.global_refinement));

      if (!simplex)
        {
          auto distributed =
            std::make_unique<parallel::distributed::Triangulation<dim>>(
              communicator);
          distributed->copy_triangulation(serial);
          distributed->refine_global(parameters.mesh.global_refinement);
          triangulation = std::move(distributed);
        }
      else
        {
          serial.refine_global(parameters.mesh.global_refinement);
          GridTools::partition_triangulation(
            Utilities::MPI::n_mpi_processes(communicator), serial);
          const auto description = TriangulationDescription::Utilities::
            create_description_from_triangulation(serial, communicator);
          auto distributed =
            std::make_unique<parallel::fullydistributed::Triangulation<dim>>(
              communicator);
          distributed->create_triangulation(description);
          triangulation = std::move(distributed);
        }
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::setup_materials(ParameterHandler &prm)
    {
      auto add = [&](const Material::MaterialParameters &m,
                     const std::string                  &section) {
        prm.enter_subsection(section);
        materials.push_back(
          Material::HyperelasticMaterial<dim>::create(m, prm));
        // The twin with the projected tangent, for Tangent projection =
        // adaptive (for the other settings it equals the material).
        Material::MaterialParameters projected = m;
        if (m.adaptive_projection)
          projected.tangent_projection = Material::TangentProjection::blocks;
        projected_materials.push_back(
          Material::HyperelasticMaterial<dim>::create(projected, prm));
        prm.leave_subsection();
        adaptive_projection = adaptive_projection || m.adaptive_projection;
        energy_defined =
          energy_defined && m.extension != Material::Extension::ife;
        max_youngs_modulus =
          std::max(max_youngs_modulus, m.moduli.youngs_modulus);
      };
      add(parameters.default_material, "Material");
      for (unsigned int k = 0; k < parameters.extra_materials.size(); ++k)
        add(parameters.extra_materials[k],
            parameters.extra_material_sections[k]);
      for (const auto &[id, index] : parameters.material_of_id)
        material_of_id[id] = index + 1;
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::setup_system()
    {
      const unsigned int degree = parameters.finite_element.degree;
      const unsigned int n_points =
        parameters.finite_element.quadrature_points > 0 ?
          parameters.finite_element.quadrature_points :
          degree + 1;
      if (simplex && n_points > 4)
        throw InputError("Finite element/Quadrature points: simplex meshes "
                         "take at most 4 (QGaussSimplex), got " +
                         std::to_string(n_points) + ".");
      if (simplex)
        {
          fe = std::make_unique<FESystem<dim>>(FE_SimplexP<dim>(degree), dim);
          mapping    = std::make_unique<MappingFE<dim>>(FE_SimplexP<dim>(1));
          quadrature = QGaussSimplex<dim>(n_points);
          face_quadrature   = QGaussSimplex<dim - 1>(n_points);
          center_quadrature = QGaussSimplex<dim>(1);
        }
      else
        {
          fe         = std::make_unique<FESystem<dim>>(FE_Q<dim>(degree), dim);
          mapping    = std::make_unique<MappingQ<dim>>(1);
          quadrature = QGauss<dim>(n_points);
          face_quadrature   = QGauss<dim - 1>(n_points);
          center_quadrature = QGauss<dim>(1);
        }

      dof_handler.reinit(*triangulation);
      dof_handler.distribute_dofs(*fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      locally_relevant_dofs =
        DoFTools::extract_locally_relevant_dofs(dof_handler);

      zero_constraints.clear();
      zero_constraints.reinit(locally_relevant_dofs);
      for (const auto &d : parameters.boundary.dirichlet)
        for (const auto id : d.boundary_ids)
          VectorTools::interpolate_boundary_values(*mapping,
                                                   dof_handler,
                                                   id,
                                                   Functions::ZeroFunction<dim>(
                                                     dim),
                                                   zero_constraints,
                                                   ComponentMask(d.components));
      zero_constraints.close();

      TrilinosWrappers::SparsityPattern sparsity(locally_owned_dofs,
                                                 locally_owned_dofs,
                                                 locally_relevant_dofs,
                                                 communicator);
      DoFTools::make_sparsity_pattern(dof_handler,
                                      sparsity,
                                      zero_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        communicator));
      sparsity.compress();
      tangent_matrix.reinit(sparsity);

      solution.reinit(locally_owned_dofs, communicator);
      ghosted.reinit(locally_owned_dofs, locally_relevant_dofs, communicator);

      // Every used material id needs a material: ids without their own
      // subsection use subsection Material, so only the count is checked.
      const unsigned int n_cells = triangulation->n_global_active_cells();
      pcout << "mesh: " << n_cells << (simplex ? " simplex" : " tensor-product")
            << " cells, " << dof_handler.n_dofs() << " degrees of freedom ("
            << (simplex ? "FE_SimplexP" : "FE_Q") << " degree " << degree
            << "), " << Utilities::MPI::n_mpi_processes(communicator)
            << " MPI rank(s)" << std::endl;
    }



    template <int dim>
    std::unique_ptr<FunctionParser<dim>>
    make_vector_function(const std::string &expression,
                         const std::string &entry)
    {
      auto f = std::make_unique<FunctionParser<dim>>(dim);
      f->initialize(expression_variables(dim),
                    split_vector_expression(expression, dim, entry),
                    std::map<std::string, double>(),
                    true);
      return f;
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::interpolate(const Function<dim> &f,
                                            VectorType          &v) const
    {
      set_nodal_values([&f](const Point<dim> &X,
                            const Point<dim> &,
                            const unsigned int c) { return f.value(X, c); },
                       nullptr,
                       v);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::setup_loads()
    {
      auto make = [](const std::string &expression, const std::string &entry) {
        return make_vector_function<dim>(expression, entry);
      };
      body_force = make(parameters.loading.body_force, "Loading/Body force");
      for (unsigned int k = 0; k < parameters.boundary.traction.size(); ++k)
        {
          const auto &t = parameters.boundary.traction[k];
          tractions.push_back(make(t.traction, "Traction"));
          for (const auto id : t.boundary_ids)
            if (!traction_of_boundary.emplace(id, k).second)
              throw InputError("Boundary conditions/Traction " +
                               std::to_string(k + 1) + "/Boundary ids: id " +
                               std::to_string(id) +
                               " already carries a traction.");
        }
      for (const auto &d : parameters.boundary.dirichlet)
        dirichlet_functions.push_back(make(d.displacement, "Displacement"));

      const std::string &mode = parameters.boundary.rigid_body_constraint;
      rigid_body_constraint =
        (mode == "on" ||
         (mode == "auto" && parameters.boundary.dirichlet.empty()));
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::set_nodal_values(
      const std::function<
        double(const Point<dim> &, const Point<dim> &, const unsigned int)> &f,
      const VectorType *displacement,
      VectorType       &v) const
    {
      VectorType displacement_ghosted;
      if (displacement != nullptr)
        {
          displacement_ghosted.reinit(locally_owned_dofs,
                                      locally_relevant_dofs,
                                      communicator);
          displacement_ghosted = *displacement;
        }
      const Quadrature<dim> support(fe->get_unit_support_points());
      FEValues<dim> fe_values(*mapping, *fe, support, update_quadrature_points);
      std::vector<types::global_dof_index> dofs(fe->n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(dofs);
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                if (!locally_owned_dofs.is_element(dofs[i]))
                  continue;
                const auto [component, node] = fe->system_to_component_index(i);
                const Point<dim> X           = fe_values.quadrature_point(i);
                Point<dim>       x           = X;
                if (displacement != nullptr)
                  for (unsigned int c = 0; c < dim; ++c)
                    x[c] += displacement_ghosted
                      [dofs[fe->component_to_system_index(c, node)]];
                v[dofs[i]] = f(X, x, component);
              }
          }
      v.compress(VectorOperation::insert);
    }



    template <int dim>
    std::vector<VectorType>
    QuasiStaticSimulation<dim>::rigid_body_modes(
      const VectorType *displacement) const
    {
      std::vector<VectorType> modes;
      for (unsigned int c = 0; c < dim; ++c)
        {
          modes.emplace_back(locally_owned_dofs, communicator);
          set_nodal_values(
            [c](const Point<dim> &, const Point<dim> &, const unsigned int k) {
              return k == c ? 1. : 0.;
            },
            nullptr,
            modes.back());
        }
      // The centroid of the nodes keeps the rotations well conditioned; the
      // translation c picks the c-th coordinates out of the positions.
      VectorType position(locally_owned_dofs, communicator);
      set_nodal_values([](const Point<dim> &,
                          const Point<dim>  &x,
                          const unsigned int c) { return x[c]; },
                       displacement,
                       position);
      Point<dim> centroid;
      for (unsigned int c = 0; c < dim; ++c)
        centroid[c] = (position * modes[c]) / modes[c].l1_norm();

      // Rotation about axis a: e_a x (x - centroid); in 2D only a = z.
      const unsigned int n_rotations = (dim == 2 ? 1 : 3);
      for (unsigned int a = 0; a < n_rotations; ++a)
        {
          modes.emplace_back(locally_owned_dofs, communicator);
          set_nodal_values(
            [a, &centroid](const Point<dim> &,
                           const Point<dim>  &x,
                           const unsigned int k) -> double {
              const Tensor<1, dim> r = x - centroid;
              if (dim == 2)
                return k == 0 ? -r[1] : r[0];
              // (e_a x r)_k = eps_{a j k} r_j
              const unsigned int j1 = (a + 1) % 3, j2 = (a + 2) % 3;
              if (k == j2)
                return r[j1];
              if (k == j1)
                return -r[j2];
              return 0.;
            },
            displacement,
            modes.back());
        }
      return modes;
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::set_initial_state()
    {
      const auto &initial = parameters.initial_state;
      if (initial.type == "rest")
        solution = 0.;
      else if (initial.type == "displacement")
        {
          interpolate(*make_vector_function<dim>(initial.displacement,
                                                 "Initial state/Displacement"),
                      solution);
        }
      else if (initial.type == "collapsed")
        {
          const std::vector<double> &p = initial.collapse_point;
          set_nodal_values([&p](const Point<dim> &X,
                                const Point<dim> &,
                                const unsigned int c) { return p[c] - X[c]; },
                           nullptr,
                           solution);
        }
      else
        {
          // The scatter box and a length scale for hashing the coordinates.
          Point<dim> lower, upper;
          const auto box = GridTools::compute_bounding_box(*triangulation);
          Point<dim> box_lower = box.get_boundary_points().first;
          Point<dim> box_upper = box.get_boundary_points().second;
          for (unsigned int i = 0; i < dim; ++i)
            {
              box_lower[i] = Utilities::MPI::min(box_lower[i], communicator);
              box_upper[i] = Utilities::MPI::max(box_upper[i], communicator);
            }
          for (unsigned int i = 0; i < dim; ++i)
            {
              lower[i] = initial.scatter_lower.empty() ?
                           box_lower[i] :
                           initial.scatter_lower[i];
              upper[i] = initial.scatter_upper.empty() ?
                           box_upper[i] :
                           initial.scatter_upper[i];
            }
          const double        diameter = box_lower.distance(box_upper);
          const std::uint64_t seed     = initial.seed;
          set_nodal_values(
            [&](const Point<dim> &X, const Point<dim> &, const unsigned int c) {
              std::uint64_t key = seed * 0x100000001b3ULL + c;
              for (unsigned int i = 0; i < dim; ++i)
                {
                  const auto q = static_cast<std::int64_t>(
                    std::llround((X[i] - box_lower[i]) / diameter * 1e9));
                  key =
                    key * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(q);
                  key ^= key >> 29;
                }
              const double r = hash_to_unit(key);
              return lower[c] + r * (upper[c] - lower[c]) - X[c];
            },
            nullptr,
            solution);
        }
      apply_boundary_values(0., solution);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::apply_boundary_values(const double t,
                                                      VectorType  &u) const
    {
      std::map<types::global_dof_index, double> values;
      for (unsigned int k = 0; k < parameters.boundary.dirichlet.size(); ++k)
        {
          const auto &d = parameters.boundary.dirichlet[k];
          dirichlet_functions[k]->set_time(t);
          for (const auto id : d.boundary_ids)
            VectorTools::interpolate_boundary_values(*mapping,
                                                     dof_handler,
                                                     id,
                                                     *dirichlet_functions[k],
                                                     values,
                                                     ComponentMask(
                                                       d.components));
        }
      for (const auto &[dof, value] : values)
        if (locally_owned_dofs.is_element(dof))
          u[dof] = value;
      u.compress(VectorOperation::insert);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::setup_rigid_body_constraint()
    {
      if (!rigid_body_constraint)
        return;
      // Z: the rigid-body motions of the reference configuration, zero on
      // constrained DoFs, orthonormalized (modified Gram-Schmidt).
      rigid_modes = rigid_body_modes(nullptr);
      for (auto &z : rigid_modes)
        {
          for (const auto dof : locally_owned_dofs)
            if (zero_constraints.is_constrained(dof))
              z[dof] = 0.;
          z.compress(VectorOperation::insert);
        }
      std::vector<VectorType> orthonormal;
      for (auto &z : rigid_modes)
        {
          for (const auto &q : orthonormal)
            z.add(-(z * q), q);
          const double norm = z.l2_norm();
          if (norm > 1e-12 * std::sqrt(static_cast<double>(z.size())))
            {
              z /= norm;
              orthonormal.push_back(z);
            }
        }
      rigid_modes = std::move(orthonormal);
      // c ~ the stiffness of one node: E h^(dim-2).
      rigid_penalty = max_youngs_modulus * std::pow(mean_cell_size, dim - 2.);
      initial_displacement = solution;
    }



    // The first guess of a load step. Writing the new Dirichlet values into
    // the last state would shear the layer of elements next to a moving
    // boundary (and invert it for a large step); instead, one linearized
    // step K d = -r with d = g(t) - u on the constrained DoFs spreads the
    // boundary increment over the body. Where that guess leaves the energy
    // undefined, the plain boundary values are used.
    template <int dim>
    double
    QuasiStaticSimulation<dim>::predict(const double t)
    {
      if (parameters.boundary.dirichlet.empty())
        return 0.;
      VectorType target(solution);
      apply_boundary_values(t, target);
      VectorType increment(target);
      increment -= solution;
      if (increment.linfty_norm() == 0.)
        return 0.;

      TimerOutput::Scope scope(timer, "predictor");
      // Inhomogeneities -d on the constrained DoFs: the assembled right-hand
      // side is then r + K_fc d on the free rows, and the solution x of
      // K x = rhs is -d there, so that the increment is -x.
      AffineConstraints<double> constraints;
      constraints.reinit(locally_relevant_dofs);
      {
        VectorType increment_ghosted(locally_owned_dofs,
                                     locally_relevant_dofs,
                                     communicator);
        increment_ghosted = increment;
        for (const auto dof : locally_relevant_dofs)
          if (zero_constraints.is_constrained(dof))
            {
              constraints.add_line(dof);
              constraints.set_inhomogeneity(dof, -increment_ghosted[dof]);
            }
      }
      constraints.close();

      VectorType rhs;
      reinit_vector(rhs);
      if (!assemble(solution, nullptr, &rhs, true, true, &constraints))
        {
          solution = target;
          return 0.;
        }
      VectorType x;
      reinit_vector(x);
      try
        {
          initialize_tangent_solver(solution);
          tangent_solver.solve(rhs, x);
        }
      catch (const std::exception &)
        {
          solution = target;
          return rhs.l2_norm();
        }
      VectorType predicted(solution);
      predicted.add(-1., x);
      // Exactly the boundary values on the constrained DoFs.
      apply_boundary_values(t, predicted);
      double e = 0.;
      if ((energy_defined && energy(predicted, e) && std::isfinite(e)) ||
          (!energy_defined && residual(predicted, x)))
        solution = predicted;
      else
        solution = target;
      // The force scale of this step, for the relative tolerance.
      return rhs.l2_norm();
    }



    template <int dim>
    std::vector<VectorType>
    QuasiStaticSimulation<dim>::near_null_space_for(const VectorType &u) const
    {
      if (parameters.linear.type == "direct" ||
          parameters.linear.near_null_space == "none")
        return {};
      return rigid_body_modes(&u);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::run()
    {
      set_initial_state();
      setup_rigid_body_constraint();
      prepare_output_folder();

      const auto &loading   = parameters.loading;
      const auto &nonlinear = parameters.nonlinear;
      time                  = 0.;
      unsigned int step     = 0;
      StepRecord   record;
      // The summary of the last state; its pass over the cells also fills
      // the cell fields whenever they are written.
      StateSummary summary = summarize(solution, true);
      {
        write_statistics(record, summary);
        write_output(0, 0.);
        pcout << "step " << std::setw(4) << 0 << "  t = " << scientific(0.)
              << "  initial state  energy "
              << scientific(summary.elastic_energy, 10) << "  inverted cells "
              << summary.inverted_cells << "  min J "
              << scientific(summary.min_J) << std::endl;
      }

      double       dt       = loading.time_step;
      unsigned int halvings = 0;
      const double end      = loading.end_time;
      VectorType   saved(solution);
      while (time < end * (1. - 1e-12))
        {
          Timer        wall;
          const double dt_try = std::min(dt, end - time);
          saved               = solution;
          for (auto &f : tractions)
            f->set_time(time + dt_try);
          body_force->set_time(time + dt_try);
          const double step_force = predict(time + dt_try);

          NonlinearSolveResult result;
          {
            TimerOutput::Scope scope(timer, "nonlinear solve");
            result =
              (nonlinear.method == "newton" ?
                 solve_energy_newton(*this, nonlinear, solution, step_force) :
                 solve_kinsol(*this, nonlinear, solution, step_force));
          }
          if (!result.converged)
            {
              solution = saved;
              pcout << "step " << std::setw(4) << step + 1
                    << "  t = " << scientific(time + dt_try)
                    << "  not converged: " << result.failure << std::endl;
              if (halvings == nonlinear.max_step_halvings)
                {
                  if (last_written_step != step)
                    {
                      summarize(solution, true);
                      write_output(step, time);
                    }
                  throw SolverFailure(
                    "load step " + std::to_string(step + 1) +
                    " (t = " + scientific(time + dt_try) +
                    ") did not converge after " + std::to_string(halvings) +
                    " step halvings: " + result.failure +
                    ". The last converged state (t = " + scientific(time) +
                    ") is in " + partial_folder + "/.");
                }
              ++halvings;
              dt = dt_try / 2;
              continue;
            }
          halvings = 0;
          time += dt_try;
          ++step;
          // After a halving, grow back towards the requested step.
          dt = std::min(2 * dt_try, loading.time_step);

          record.step              = step;
          record.time              = time;
          record.dt                = dt_try;
          record.newton_iterations = result.iterations;
          record.linear_iterations = result.linear_iterations;
          const bool last          = !(time < end * (1. - 1e-12));
          const bool write    = last || step % parameters.output.interval == 0;
          summary             = summarize(solution, write);
          record.wall_seconds = wall.wall_time();
          write_statistics(record, summary);
          if (write)
            write_output(step, time);
          pcout << "step " << std::setw(4) << step
                << "  t = " << scientific(time)
                << "  dt = " << scientific(dt_try) << "  nonlinear "
                << std::setw(3) << result.iterations << "  linear "
                << std::setw(4) << result.linear_iterations << "  energy "
                << scientific(summary.elastic_energy, 10) << "  inverted cells "
                << summary.inverted_cells << "  min J "
                << scientific(summary.min_J) << std::endl;
        }
      report_final_state(summary);
      publish_output_folder();
      if (parameters.output.timer_summary)
        timer.print_wall_time_statistics(communicator);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::reinit_vector(VectorType &v) const
    {
      v.reinit(locally_owned_dofs, communicator);
    }



    template <int dim>
    bool
    QuasiStaticSimulation<dim>::has_energy() const
    {
      return energy_defined;
    }



    template <int dim>
    bool
    QuasiStaticSimulation<dim>::energy(const VectorType &u, double &value)
    {
      TimerOutput::Scope scope(timer, "assembly: energy");
      return assemble(u, &value, nullptr, false);
    }



    template <int dim>
    bool
    QuasiStaticSimulation<dim>::residual(const VectorType &u, VectorType &r)
    {
      TimerOutput::Scope scope(timer, "assembly: residual");
      return assemble(u, nullptr, &r, false);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::setup_jacobian(const VectorType &u)
    {
      {
        TimerOutput::Scope scope(timer, "assembly: tangent");
        AssertThrow(assemble(u, nullptr, nullptr, true),
                    ExcMessage("the tangent is not defined at this state"));
        if (rigid_body_constraint)
          {
            // The tangent of a free body is singular along the
            // translations; a shift far below the penalty keeps the AMG
            // coarse solve and KLU regular.
            const double shift = 1e-8 * rigid_penalty;
            for (const auto dof : locally_owned_dofs)
              tangent_matrix.add(dof, dof, shift);
            tangent_matrix.compress(VectorOperation::add);
          }
      }
      TimerOutput::Scope scope(timer, "linear solver setup");
      initialize_tangent_solver(u);
    }



    template <int dim>
    void
    QuasiStaticSimulation<dim>::initialize_tangent_solver(const VectorType &u)
    {
      // The state the near null space is computed at, kept for a rebuild
      // of the preconditioner during a later solve.
      tangent_state = u;
      tangent_solver.initialize(
        tangent_matrix,
        [this]() { return near_null_space_for(tangent_state); },
        rigid_modes,
        rigid_penalty,
        dim,
        parameters.finite_element.degree > 1);
    }



    template <int dim>
    bool
    QuasiStaticSimulation<dim>::project_tangent()
    {
      if (!adaptive_projection || use_projected_tangent)
        return false;
      use_projected_tangent = true;
      setup_jacobian(tangent_state);
      use_projected_tangent = false;
      ++n_projected_tangents;
      return true;
    }



    template <int dim>
    unsigned int
    QuasiStaticSimulation<dim>::solve_jacobian(const VectorType &rhs,
                                               VectorType       &x)
    {
      TimerOutput::Scope scope(timer, "linear solve");
      const unsigned int iterations = tangent_solver.solve(rhs, x);
      zero_constraints.set_zero(x);
      return iterations;
    }



    template <int dim>
    bool
    QuasiStaticSimulation<dim>::assemble(
      const VectorType                &u,
      double                          *energy,
      VectorType                      *residual,
      const bool                       assemble_matrix,
      const bool                       apply_constraints,
      const AffineConstraints<double> *predictor_constraints)
    {
      const AffineConstraints<double> &constraints =
        predictor_constraints != nullptr ? *predictor_constraints :
                                           zero_constraints;
      ghosted = u;
      if (residual != nullptr)
        {
          reinit_vector(*residual);
        }
      if (assemble_matrix)
        tangent_matrix = 0.;

      const UpdateFlags flags = update_values | update_gradients |
                                update_quadrature_points | update_JxW_values;
      FEValues<dim>     fe_values(*mapping, *fe, quadrature, flags);
      FEFaceValues<dim> fe_face_values(*mapping, *fe, face_quadrature, flags);
      const FEValuesExtractors::Vector displacement(0);

      const unsigned int                   n_dofs = fe->n_dofs_per_cell();
      const unsigned int                   n_q    = quadrature.size();
      FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
      Vector<double>                       cell_rhs(n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      std::vector<Tensor<2, dim>>          grad_u(n_q);
      std::vector<Tensor<1, dim>>          u_values(n_q);
      std::vector<Tensor<1, dim>>          face_u(face_quadrature.size());
      std::vector<unsigned int>            component(n_dofs);
      for (unsigned int i = 0; i < n_dofs; ++i)
        component[i] = fe->system_to_component_index(i).first;
      std::vector<Tensor<1, dim>> shape_gradient(n_dofs);
      std::vector<double>         shape_value(n_dofs);
      Vector<double>              load(dim);

      Material::MaterialPointResponse<dim> response;
      const bool                           symmetric    = energy_defined;
      bool                                 defined      = true;
      double                               local_energy = 0.;

      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          if (!cell->is_locally_owned())
            continue;
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          fe_values[displacement].get_function_gradients(ghosted, grad_u);
          fe_values[displacement].get_function_values(ghosted, u_values);
          const auto id       = cell->material_id();
          const auto material = material_of_id.find(id);
          const Material::HyperelasticMaterial<dim> &law =
            (use_projected_tangent && assemble_matrix ?
               projected_materials :
               materials)[material == material_of_id.end() ? 0 :
                                                             material->second];
          cell_matrix = 0.;
          cell_rhs    = 0.;

          for (unsigned int q = 0; q < n_q; ++q)
            {
              Tensor<2, dim> F = grad_u[q];
              for (unsigned int i = 0; i < dim; ++i)
                F[i][i] += 1.;
              if (!law.evaluate(F, response, assemble_matrix))
                {
                  defined = false;
                  break;
                }
              const double JxW = fe_values.JxW(q);
              body_force->vector_value(fe_values.quadrature_point(q), load);
              if (energy != nullptr)
                {
                  double work = 0.;
                  for (unsigned int c = 0; c < dim; ++c)
                    work += load[c] * u_values[q][c];
                  local_energy += (response.psi - work) * JxW;
                }
              if (residual == nullptr && !assemble_matrix)
                continue;
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  shape_gradient[i] =
                    fe_values.shape_grad_component(i, q, component[i]);
                  shape_value[i] =
                    fe_values.shape_value_component(i, q, component[i]);
                }
              if (residual != nullptr)
                for (unsigned int i = 0; i < n_dofs; ++i)
                  cell_rhs(i) += (response.P[component[i]] * shape_gradient[i] -
                                  load[component[i]] * shape_value[i]) *
                                 JxW;
              if (assemble_matrix)
                for (unsigned int i = 0; i < n_dofs; ++i)
                  {
                    const unsigned int a = component[i];
                    for (unsigned int j = 0; j < (symmetric ? i + 1 : n_dofs);
                         ++j)
                      {
                        const unsigned int b     = component[j];
                        double             value = 0.;
                        for (unsigned int k = 0; k < dim; ++k)
                          for (unsigned int l = 0; l < dim; ++l)
                            value += response.dPdF[a][k][b][l] *
                                     shape_gradient[i][k] *
                                     shape_gradient[j][l];
                        cell_matrix(i, j) += value * JxW;
                      }
                  }
            }
          if (!defined)
            break;
          if (symmetric && assemble_matrix)
            for (unsigned int i = 0; i < n_dofs; ++i)
              for (unsigned int j = i + 1; j < n_dofs; ++j)
                cell_matrix(i, j) = cell_matrix(j, i);

          // Dead tractions on the faces that carry one.
          if (!tractions.empty())
            for (const auto f : cell->face_indices())
              {
                if (!cell->face(f)->at_boundary())
                  continue;
                const auto t =
                  traction_of_boundary.find(cell->face(f)->boundary_id());
                if (t == traction_of_boundary.end())
                  continue;
                fe_face_values.reinit(cell, f);
                fe_face_values[displacement].get_function_values(ghosted,
                                                                 face_u);
                for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                  {
                    tractions[t->second]->vector_value(
                      fe_face_values.quadrature_point(q), load);
                    const double JxW = fe_face_values.JxW(q);
                    if (energy != nullptr)
                      for (unsigned int c = 0; c < dim; ++c)
                        local_energy -= load[c] * face_u[q][c] * JxW;
                    if (residual != nullptr)
                      for (unsigned int i = 0; i < n_dofs; ++i)
                        cell_rhs(i) -=
                          load[component[i]] *
                          fe_face_values.shape_value_component(i,
                                                               q,
                                                               component[i]) *
                          JxW;
                  }
              }

          if (residual != nullptr && !apply_constraints)
            residual->add(dofs, cell_rhs);
          else if (residual != nullptr && assemble_matrix)
            constraints.distribute_local_to_global(cell_matrix,
                                                   cell_rhs,
                                                   dofs,
                                                   tangent_matrix,
                                                   *residual,
                                                   &constraints !=
                                                     &zero_constraints);
          else if (residual != nullptr)
            zero_constraints.distribute_local_to_global(cell_rhs,
                                                        dofs,
                                                        *residual);
          else if (assemble_matrix)
            zero_constraints.distribute_local_to_global(cell_matrix,
                                                        dofs,
                                                        tangent_matrix);
        }

      defined = (Utilities::MPI::min(defined ? 1 : 0, communicator) == 1);
      if (residual != nullptr)
        residual->compress(VectorOperation::add);
      if (assemble_matrix)
        tangent_matrix.compress(VectorOperation::add);
      if (!defined)
        return false;

      // The rigid body constraint's penalty (c/2)|Z^T (u - u_0)|^2.
      if (rigid_body_constraint && (energy != nullptr || residual != nullptr))
        {
          VectorType difference(u);
          difference -= initial_displacement;
          double penalty_energy = 0.;
          for (const auto &z : rigid_modes)
            {
              const double projection = z * difference;
              penalty_energy += 0.5 * rigid_penalty * projection * projection;
              if (residual != nullptr && apply_constraints)
                residual->add(rigid_penalty * projection, z);
            }
          local_energy += (Utilities::MPI::this_mpi_process(communicator) == 0 ?
                             penalty_energy :
                             0.);
        }
      if (energy != nullptr)
        *energy = Utilities::MPI::sum(local_energy, communicator);
      return true;
    }



    template <int dim>
    void
    run_simulation(const SimulationParameters &parameters,
                   ParameterHandler           &prm,
                   const MPI_Comm              communicator)
    {
      QuasiStaticSimulation<dim> simulation(parameters, prm, communicator);
      simulation.run();
    }



    void
    run_quasi_static_simulation(const SimulationParameters &parameters,
                                ParameterHandler           &prm,
                                const MPI_Comm              communicator)
    {
      if (parameters.dimension == 2)
        run_simulation<2>(parameters, prm, communicator);
      else
        run_simulation<3>(parameters, prm, communicator);
    }



    template class QuasiStaticSimulation<2>;
    template class QuasiStaticSimulation<3>;
    template std::unique_ptr<FunctionParser<2>>
    make_vector_function<2>(const std::string &, const std::string &);
    template std::unique_ptr<FunctionParser<3>>
    make_vector_function<3>(const std::string &, const std::string &);
  } // namespace Solver
} // namespace InvertibleElasticity
