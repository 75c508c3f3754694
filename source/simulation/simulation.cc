// Where the parts of doc/architecture.md are put together.
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/resources.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/output/checkpoint.h>
#include <invertible_elasticity/output/results_writer.h>
#include <invertible_elasticity/postprocessing/postprocessor.h>
#include <invertible_elasticity/simulation/simulation.h>
#include <invertible_elasticity/solid/elastic_solid.h>
#include <invertible_elasticity/time_integration/stepper.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace InvertibleElasticity
{
  namespace Simulation
  {
    namespace
    {
      /**
       * Refuse a run whose output cannot fit on the disk that holds its
       * folder, before anything is written: the field files (VTU at about
       * 300 bytes per cell, measured 134 for default.prm's 64 cells, plus a
       * PVTU per output), statistics.csv and probes.csv rows and the
       * checkpoint (16 bytes per unknown for u and v, twice while it is
       * replaced).
       */
      void
      check_output_size(const Parameters  &parameters,
                        const double       n_cells,
                        const double       n_dofs,
                        const unsigned int n_ranks)
      {
        const auto  &time_axis = parameters.time_integration;
        const auto  &output    = parameters.output;
        const double steps =
          std::ceil(time_axis.end_time / time_axis.time_step * (1. - 1e-12));
        double outputs = 0.;
        if (output.write_vtu)
          outputs = (output.time_interval > 0. ?
                       std::ceil(time_axis.end_time / output.time_interval) :
                       std::ceil(steps / output.interval)) +
                    2.;
        const double field_bytes = outputs * (300. * n_cells + 2000. * n_ranks);
        const double row_bytes =
          steps * (300. + 250. * output.probe_points.size());
        const double checkpoint_bytes =
          (output.checkpoint_interval > 0 ? 32. * n_dofs : 0.);
        const double      bytes = field_bytes + row_bytes + checkpoint_bytes;
        const double      available = Resources::available_disk(output.folder);
        const std::string entry     = output.time_interval > 0. ?
                                        "Output/Output time interval" :
                                        "Output/Output interval";
        if (bytes > available)
          {
            // Name what writes the most.
            std::string driver, advice;
            if (field_bytes >= row_bytes && field_bytes >= checkpoint_bytes)
              {
                driver = entry;
                advice = "raise Output interval or Output time interval, or "
                         "set Write fields = false";
              }
            else if (row_bytes >= checkpoint_bytes)
              {
                driver = "Time integration/Time step";
                advice = output.probe_points.empty() ?
                           "take fewer, larger steps" :
                           "take fewer, larger steps or fewer Output/Probe "
                           "points";
              }
            else
              {
                driver = "Output/Checkpoint interval";
                advice = "set Checkpoint interval = 0";
              }
            throw InputError(
              driver + ": the run would write " +
              Resources::format_count(outputs) + " field outputs and " +
              Resources::format_count(steps) + " rows of statistics" +
              (output.probe_points.empty() ? std::string() : " and probes") +
              ", about " + Resources::format_bytes(bytes) +
              ", and the disk of '" + output.folder + "' has " +
              Resources::format_bytes(available) + " free (" + advice + ").");
          }
        if (outputs * (n_ranks + 1) > 1e6)
          throw InputError(entry + ": the run would write " +
                           Resources::format_count(outputs * (n_ranks + 1)) +
                           " files into one folder, more than 1e6 (raise "
                           "Output interval or Output time interval).");
      }



      /**
       * The parts of a run, built in the order they need each other: the
       * solid (mesh, FE, DoFs, Dirichlet data, loads, materials), the mass
       * and damping of a dynamic scheme, the assemblers with their terms
       * (the energy, residual and tangent of the elastic body, the loads,
       * inertia and damping, the rigid-body penalty of a free body,
       * contact), the initial state, the tangent solver, the postprocessor
       * and the results writer.
       */
      template <int dim>
      struct Model
      {
        /// @p restart: the initial state is read from a checkpoint later
        /// (contact's feasibility check of t = 0 is skipped).
        Model(const Parameters   &parameters,
              ParameterHandler   &prm,
              const MPI_Comm      communicator,
              TimerOutput        &timer,
              ConditionalOStream &pcout,
              const bool          restart);

        /// The parts as the steppers see them.
        TimeIntegration::SimulationParts<dim>
        parts(const Parameters   &parameters,
              TimerOutput        &timer,
              ConditionalOStream &pcout);

        std::unique_ptr<Solid::ElasticSolid<dim>>            solid;
        std::unique_ptr<Assembly::MassMatrix<dim>>           mass;
        std::unique_ptr<Assembly::DampingMatrix<dim>>        damping;
        std::unique_ptr<Assembly::Assembler<dim>>            assembler;
        std::unique_ptr<Assembly::Assembler<dim>>            load_assembler;
        std::unique_ptr<Assembly::Assembler<dim>>            energy_assembler;
        std::shared_ptr<Assembly::RigidBodyPenaltyTerm<dim>> rigid;
        std::unique_ptr<Contact::ContactModel<dim>>          contact;
        std::unique_ptr<Solver::TangentSolver>               tangent_solver;
        std::unique_ptr<Postprocessing::Postprocessor<dim>>  postprocessor;
        std::unique_ptr<Output::ResultsWriter<dim>>          writer;
        VectorType                                           u, v;

      private:
        void
        add_terms(const Parameters &parameters, TimerOutput &timer);
        void
        add_contact(const Parameters   &parameters,
                    TimerOutput        &timer,
                    ConditionalOStream &pcout,
                    const bool          restart);
      };



      template <int dim>
      Model<dim>::Model(const Parameters   &parameters,
                        ParameterHandler   &prm,
                        const MPI_Comm      communicator,
                        TimerOutput        &timer,
                        ConditionalOStream &pcout,
                        const bool          restart)
      {
        const auto &time_axis = parameters.time_integration;
        {
          TimerOutput::Scope scope(timer, "setup");
          solid =
            std::make_unique<Solid::ElasticSolid<dim>>(parameters.solid,
                                                       parameters.free_body(),
                                                       time_axis.end_time,
                                                       prm,
                                                       communicator);
        }
        const unsigned int n_ranks =
          Utilities::MPI::n_mpi_processes(communicator);
        check_output_size(
          parameters,
          solid->discretization().triangulation->n_global_active_cells(),
          solid->discretization().dof_handler.n_dofs(),
          n_ranks);
        pcout << "mesh: "
              << solid->discretization().triangulation->n_global_active_cells()
              << (solid->discretization().simplex ? " simplex" :
                                                    " tensor-product")
              << " cells, " << solid->discretization().dof_handler.n_dofs()
              << " degrees of freedom ("
              << (solid->discretization().simplex ? "FE_SimplexP" : "FE_Q")
              << " degree " << parameters.solid.finite_element.degree << "), "
              << n_ranks << " MPI rank(s)" << std::endl;
        add_terms(parameters, timer);

        solid->reinit_vector(u);
        solid->reinit_vector(v);
        solid->initial_displacement(u);
        if (const std::string why = solid->unresolved_displacement(u);
            !why.empty())
          throw InputError("Initial state (or a Dirichlet displacement at "
                           "t = 0): " +
                           why + "; put the mesh where the body starts.");
        if (time_axis.dynamic())
          solid->initial_velocity(v);
        if (parameters.rigid_body_constraint())
          {
            rigid =
              std::make_shared<Assembly::RigidBodyPenaltyTerm<dim>>(*solid, u);
            assembler->add_term(rigid);
          }

        tangent_solver =
          std::make_unique<Solver::TangentSolver>(parameters.linear);
        postprocessor = std::make_unique<Postprocessing::Postprocessor<dim>>(
          *solid,
          *assembler,
          *energy_assembler,
          parameters.output.probe_points,
          timer);
        writer = std::make_unique<Output::ResultsWriter<dim>>(
          *solid, parameters.output, time_axis.dynamic(), timer);
        if (parameters.contact.enabled())
          add_contact(parameters, timer, pcout, restart);
      }



      template <int dim>
      void
      Model<dim>::add_terms(const Parameters &parameters, TimerOutput &timer)
      {
        const auto &time_axis = parameters.time_integration;
        if (time_axis.dynamic())
          {
            TimerOutput::Scope scope(timer, "setup");
            mass = std::make_unique<Assembly::MassMatrix<dim>>(
              *solid, time_axis.mass_matrix);
            damping = std::make_unique<Assembly::DampingMatrix<dim>>(
              *solid,
              *mass,
              time_axis.mass_damping,
              time_axis.stiffness_damping);
          }
        // The loads see the mass: with a lumped one the weight is M_L g.
        // The work of the loads (load_assembler) uses the same vector.
        // The stored energy the output reports (energy_assembler) is the
        // elastic term's.
        // All three read the cells' reference data of one cache.
        assembler = std::make_unique<Assembly::Assembler<dim>>(*solid);
        load_assembler =
          std::make_unique<Assembly::Assembler<dim>>(*solid,
                                                     assembler->cell_cache());
        energy_assembler =
          std::make_unique<Assembly::Assembler<dim>>(*solid,
                                                     assembler->cell_cache());
        const auto elastic =
          std::make_shared<Assembly::ElasticTerm<dim>>(*solid);
        assembler->add_term(elastic);
        energy_assembler->add_term(elastic);
        const auto loads =
          std::make_shared<Assembly::ExternalLoadTerm<dim>>(*solid, mass.get());
        assembler->add_term(loads);
        load_assembler->add_term(loads);
        if (time_axis.dynamic())
          {
            assembler->add_term(
              std::make_shared<Assembly::InertiaTerm<dim>>(*mass));
            assembler->add_term(
              std::make_shared<Assembly::DampingTerm<dim>>(*damping));
          }
      }



      template <int dim>
      void
      Model<dim>::add_contact(const Parameters   &parameters,
                              TimerOutput        &timer,
                              ConditionalOStream &pcout,
                              const bool          restart)
      {
        {
          TimerOutput::Scope scope(timer, "setup");
          contact =
            std::make_unique<Contact::ContactModel<dim>>(*solid,
                                                         parameters.contact);
        }
        for (const auto &term : contact->terms())
          assembler->add_term(term);
        if (contact->n_points() == 0)
          throw InputError(
            "Contact/Boundary ids: no boundary node has these ids, so "
            "no point of the body would touch anything.");
        contact->check_scales();
        // A restart's state was feasible when it was written.
        if (!restart)
          {
            contact->obstacles().check_feasible(u, 0.);
            if (const auto *self = contact->self_contact())
              {
                contact->obstacles().check_outside(u, self->rigid_probes(0.));
                self->check_initial(u);
              }
          }
        postprocessor->set_contact(contact.get());
        writer->set_contact(*contact);
        pcout << "contact: " << contact->n_points() << " boundary points, "
              << parameters.contact.n_obstacles << " obstacle(s), "
              << (parameters.contact.n_surface_obstacles > 0 ?
                    std::to_string(parameters.contact.n_surface_obstacles) +
                      " surface obstacle(s), " :
                    std::string())
              << "barrier stiffness " << contact->barrier().stiffness()
              << " Pa, activation distance "
              << contact->barrier().activation_distance() << " m" << std::endl;
      }



      template <int dim>
      TimeIntegration::SimulationParts<dim>
      Model<dim>::parts(const Parameters   &parameters,
                        TimerOutput        &timer,
                        ConditionalOStream &pcout)
      {
        return {*solid,
                *assembler,
                *load_assembler,
                *tangent_solver,
                *writer,
                *postprocessor,
                timer,
                pcout,
                mass.get(),
                damping.get(),
                rigid.get(),
                contact.get(),
                parameters.time_integration,
                parameters.nonlinear,
                parameters.linear,
                parameters.output,
                parameters.physics};
      }



      template <int dim>
      void
      run(const Parameters  &parameters,
          ParameterHandler  &prm,
          const MPI_Comm     communicator,
          const std::string &restart_folder)
      {
        ConditionalOStream pcout(
          std::cout, Utilities::MPI::this_mpi_process(communicator) == 0);
        // Without a communicator: the MPI statistics are gathered explicitly
        // at the end, and a failed run must not meet a collective call in
        // the destructor.
        TimerOutput timer(pcout, TimerOutput::never, TimerOutput::wall_times);
        Model<dim>  model(
          parameters, prm, communicator, timer, pcout, !restart_folder.empty());
        const TimeIntegration::SimulationParts<dim> parts =
          model.parts(parameters, timer, pcout);
        const auto stepper = TimeIntegration::make_stepper(parts);
        auto      &writer  = *model.writer;

        // A restart takes the folder's lock, then reads and verifies its
        // checkpoint and each part its record, and only then prepares the
        // folder (which holds the checkpoint): nothing is changed before
        // all of it is checked.
        writer.lock_folder(restart_folder);
        std::unique_ptr<Output::Checkpoint> restart;
        if (!restart_folder.empty())
          {
            restart = std::make_unique<Output::Checkpoint>();
            Output::read_checkpoint(restart_folder,
                                    scheme_name(
                                      parameters.time_integration.scheme),
                                    *restart,
                                    model.u,
                                    model.v,
                                    stepper->checkpoint_vector());
            Output::check_same_problem(
              *restart,
              parameters.physics,
              restart_folder,
              [&parameters](const std::string &path) {
                return parameters.is_free_on_restart(path);
              },
              Simulation::Parameters::added_entries());
            stepper->restore(*restart, model.u, model.v);
          }
        writer.prepare_folder(restart.get(), restart_folder);
        stepper->run(model.u, model.v);

        // A run that fails the file's requirement keeps its results in
        // FOLDER.partial like any other failed run: only exit status 0
        // publishes (and replaces an earlier FOLDER).
        const Postprocessing::StateSummary &final =
          model.postprocessor->latest_summary();
        if (parameters.output.require_no_inverted &&
            (final.inverted_cells > 0 || final.inverted_at_vertices > 0))
          throw RequirementFailure(
            "Output/Require no inverted elements: " +
            Postprocessing::inverted_verdict(final) +
            " at the end of the run (its results are in '" +
            writer.partial_folder() + "').");
        writer.publish();
        if (parameters.output.timer_summary)
          timer.print_wall_time_statistics(communicator);
      }
    } // namespace



    void
    run_simulation(const Parameters  &parameters,
                   ParameterHandler  &prm,
                   const MPI_Comm     communicator,
                   const std::string &restart_folder)
    {
      // The assembly's threads: the cores of this node shared among its
      // ranks unless the user gives a number (DEAL_II_NUM_THREADS, where
      // set, bounds either).
      unsigned int threads = parameters.solid.finite_element.threads;
      if (threads == 0)
        {
          MPI_Comm node;
          MPI_Comm_split_type(
            communicator, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
          const unsigned int ranks_here = Utilities::MPI::n_mpi_processes(node);
          MPI_Comm_free(&node);
          threads = std::max(1u, MultithreadInfo::n_cores() / ranks_here);
        }
      MultithreadInfo::set_thread_limit(threads);
      if (parameters.solid.dimension == 2)
        run<2>(parameters, prm, communicator, restart_folder);
      else
        run<3>(parameters, prm, communicator, restart_folder);
    }
  } // namespace Simulation
} // namespace InvertibleElasticity
