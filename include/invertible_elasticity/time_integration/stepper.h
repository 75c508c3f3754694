#ifndef invertible_elasticity_time_integration_stepper_h
#define invertible_elasticity_time_integration_stepper_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/output/results_writer.h>
#include <invertible_elasticity/postprocessing/postprocessor.h>
#include <invertible_elasticity/solid/elastic_solid.h>
#include <invertible_elasticity/solver/nonlinear_solvers.h>
#include <invertible_elasticity/solver/solver_parameters.h>
#include <invertible_elasticity/solver/tangent_solver.h>
#include <invertible_elasticity/time_integration/step_hooks.h>
#include <invertible_elasticity/time_integration/time_control.h>
#include <invertible_elasticity/time_integration/time_integration_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace TimeIntegration
  {
    using namespace dealii;

    template <int dim>
    class StepReporter;

    /**
     * The parts of a simulation every stepper works with; built by
     * run_simulation() and only borrowed here. @p mass, @p damping are null
     * for the static scheme, @p rigid_body_penalty is null unless the
     * rigid body constraint holds. The parameters are those of the parts
     * a stepper drives (the solid's are in @p solid); @p physics are the
     * entries that define the problem, for the checkpoints.
     */
    template <int dim>
    struct SimulationParts
    {
      const Solid::ElasticSolid<dim> &solid;
      const Assembly::Assembler<dim> &assembler;
      /// An assembler with the external loads only: their work.
      const Assembly::Assembler<dim>            &load_assembler;
      Solver::TangentSolver                     &tangent_solver;
      Output::ResultsWriter<dim>                &writer;
      Postprocessing::Postprocessor<dim>        &postprocessor;
      TimerOutput                               &timer;
      ConditionalOStream                        &pcout;
      const Assembly::MassMatrix<dim>           *mass;
      const Assembly::DampingMatrix<dim>        *damping;
      const Assembly::RigidBodyPenaltyTerm<dim> *rigid_body_penalty;
      /// The obstacles' term, or null without contact (the steppers set
      /// its lagged friction at the start of each step).
      Contact::ContactModel<dim>              *contact;
      const TimeIntegrationParameters         &time_integration;
      const Solver::NonlinearSolverParameters &nonlinear;
      const Solver::LinearSolverParameters    &linear;
      const Output::OutputParameters          &output;
      const std::vector<std::string>          &physics;
    };

    /**
     * The tangent every stepper's Newton iterations share: assembles
     * \f$K(u) + c_M M + c_C C\f$ and hands it, with the near null space of
     * the current configuration and the rigid-body penalty's low-rank
     * term, to the tangent solver.
     */
    template <int dim>
    class TangentSystem
    {
    public:
      explicit TangentSystem(const SimulationParts<dim> &parts);

      /// Let the solver drop what refers to @p matrix (the factorization,
      /// the AMG hierarchy).
      ~TangentSystem();

      TangentSystem(const TangentSystem &) = delete;
      TangentSystem &
      operator=(const TangentSystem &) = delete;

      /// Assemble at @p state (only displacement and time are used) and set
      /// up the solver; throws SolverFailure where the tangent is undefined.
      void
      setup(const Assembly::AssemblyState &state,
            const double                   mass_coefficient,
            const double                   damping_coefficient,
            const bool                     projected,
            const bool                     exact = false);

      /// Solve with the last set-up tangent (an iterative solver to the
      /// relative residual @p relative_tolerance, at least as tight as
      /// the configured one); zero on constrained DoFs. Throws
      /// SolverFailure when the linear solver fails.
      unsigned int
      solve(const VectorType &rhs,
            VectorType       &x,
            const double      relative_tolerance = 0.);

      /// Hand the assembled @p matrix (the predictor's) to the solver at
      /// the state @p u.
      void
      initialize_solver(const VectorType &u);

      /**
       * Make sure the matrix's sparsity pattern has every coupling the
       * assembler's terms add at @p state (Assembler::couplings(): the
       * pairs of self-contact couple DoFs the mesh does not): where one is
       * missing on any rank, the pattern is made again from the mesh's and
       * the couplings with margin, the solver's hold on the old matrix is
       * released and the cell matrices' positions are made again; a
       * widened pattern is also made again at the first tangent of a step
       * (a state of another time), so that it does not keep the couplings
       * of pairs long apart. Called before every assembly of the tangent.
       * Collective.
       */
      void
      prepare(const Assembly::AssemblyState &state);

      TrilinosWrappers::SparseMatrix matrix;

    private:
      const SimulationParts<dim> &parts;
      VectorType                  tangent_state;
      /// Where the cell matrices go in @p matrix.
      std::unique_ptr<Assembly::MatrixPositions> positions;
      /// The time of the state prepare() last made the pattern for, and
      /// whether it has couplings beyond the mesh's.
      double pattern_time = std::numeric_limits<double>::quiet_NaN();
      bool   widened      = false;
    };

    /**
     * One step of the static or the backward Euler scheme as a
     * NonlinearProblem in u: the energy is the potential energy plus, for
     * backward Euler, \f$\frac{1}{2\Delta t^2}\|u - \tilde u\|_M^2 +
     * \frac{1}{2\Delta t}\|u - u_n\|_C^2\f$, whose gradient is the residual
     * \f$M a + C v + f_{int}(u) - f_{ext}(t)\f$ with \f$a = (u - \tilde u)/
     * \Delta t^2\f$, \f$v = (u - u_n)/\Delta t\f$.
     */
    template <int dim>
    class IncrementalProblem : public Solver::NonlinearProblem
    {
    public:
      IncrementalProblem(const SimulationParts<dim> &parts,
                         TangentSystem<dim>         &tangent);

      /// The step to t; with @p dt > 0 (backward Euler) from the previous
      /// displacement @p u_n with the inertial guess @p u_tilde (both kept
      /// by reference).
      void
      set_step(const double      t,
               const double      dt,
               const VectorType *u_n,
               const VectorType *u_tilde);

      /**
       * The step of a scheme whose acceleration and velocity are affine in
       * the unknown x: \f$a = (x - x_a)/d_M\f$, \f$v = (x - x_v)/d_C +
       * v_b\f$ (@p velocity_base may be null: zero), the loads evaluated
       * at @p t. The incremental potential is then \f$\frac{1}{2 d_M}
       * \|x - x_a\|_M^2 + \frac{d_C}{2}\|v\|_C^2 + E(x; t)\f$, whose
       * gradient is \f$M a + C v + f_{int}(x) - f_{ext}(t)\f$. Backward
       * Euler: \f$d_M = \Delta t^2\f$, \f$x_a = u_n + \Delta t v_n\f$,
       * \f$d_C = \Delta t\f$, \f$x_v = u_n\f$ (the other set_step()).
       * The vectors are kept by reference.
       */
      void
      set_step(const double      t,
               const double      mass_divisor,
               const double      damping_divisor,
               const VectorType *inertial_guess,
               const VectorType *velocity_origin,
               const VectorType *velocity_base);

      /// The state at @p u (acceleration and velocity in @p a, @p w).
      Assembly::AssemblyState
      state_at(const VectorType &u, VectorType &a, VectorType &w) const;

      void
      reinit_vector(VectorType &v) const override;
      bool
      has_energy() const override;
      bool
      energy(const VectorType &u, double &value) override;
      /// \f$10^3\epsilon\,E_{max}|\Omega|\f$: the stored energy sums terms
      /// of the size of the moduli that cancel near rest.
      double
      energy_round_off() const override;
      /// \f$E_{max}|\Omega|\f$.
      double
      energy_scale() const override;
      /// \f$10^{-12}E_{max}|\Omega|^{(d-1)/d}\f$: the nodal forces are of
      /// the size of the moduli times areas.
      double
      residual_round_off() const override;
      /// \f$10\epsilon\,(\|M\,|x|\|/d_M + E_{max} h \|u\|)\f$, |x| the
      /// larger of |u| and the inertial guess per DoF, h the mean cell
      /// size: the inertial force is a difference of positions, the
      /// strain one of nodal displacements, each rounded to epsilon
      /// times their size.
      double
      residual_noise(const VectorType &u) const override;
      bool
      residual(const VectorType &u, VectorType &r) override;
      bool
      energy_and_residual(const VectorType &u,
                          double           &value,
                          VectorType       &r) override;
      /// With contact, ContactModel::maximum_step() at the step's time.
      double
      maximum_step(const VectorType &u, const VectorType &d) override;
      void
      setup_jacobian(const VectorType &u) override;
      bool
      project_tangent() override;
      bool
      set_exact_tangent(const bool exact) override;
      unsigned int
      solve_jacobian(const VectorType &rhs,
                     VectorType       &x,
                     const double      relative_tolerance) override;

      /// Newton iterations that used the projected tangent.
      unsigned int n_projected_tangents = 0;
      /// Newton iterations that used the exact tangent in place of the
      /// blocks projection.
      unsigned int n_exact_tangents = 0;

    private:
      /// The energy at @p u, with the residual into @p r where given (one
      /// pass of the assembler).
      bool
      energy_pass(const VectorType &u, double &value, VectorType *r);

      const SimulationParts<dim> &parts;
      TangentSystem<dim>         &tangent;
      double                      time = 0.;
      /// d_M and d_C of set_step(); zero: a static step.
      double            mass_divisor    = 0.;
      double            damping_divisor = 0.;
      const VectorType *x_a             = nullptr;
      const VectorType *x_v             = nullptr;
      const VectorType *v_b             = nullptr;
      VectorType        a, w, last_u;
      bool              projected = false;
      bool              exact     = false;
    };

    /**
     * A time integration scheme's stepper as the program drives it: made
     * by make_stepper() from the scheme table's entry, restored from a
     * checkpoint (each part's record read back and checked before the
     * results folder is prepared), then run to the End time.
     */
    template <int dim>
    class Stepper
    {
    public:
      /// A stepper with the time control of @p parts' time axis
      /// (@p max_halvings, @p growth_iterations: TimeControl) and a
      /// reporter (@p dynamic: the scheme has a velocity).
      Stepper(const SimulationParts<dim> &parts,
              const unsigned int          max_halvings,
              const unsigned int          growth_iterations,
              const bool                  dynamic);
      virtual ~Stepper();

      /// The vector a checkpoint stores besides u and v (the acceleration
      /// of a second-order scheme), laid out, or null; a restart reads it
      /// there.
      virtual VectorType *
      checkpoint_vector()
      {
        return nullptr;
      }

      /**
       * Continue from @p checkpoint, whose state is (@p u, @p v) (and
       * checkpoint_vector()): every part of the stepper reads its record
       * (the time control, the energy account, the step hooks), refusing a
       * damaged entry or a state it cannot go on from (InputError naming
       * the entry, before any file is changed).
       */
      virtual void
      restore(const Output::Checkpoint &checkpoint,
              const VectorType         &u,
              const VectorType         &v) = 0;

      /// Run from @p u (and @p v, dynamic schemes) to the end time: from
      /// t = 0, or from the state restore() read.
      virtual void
      run(VectorType &u, VectorType &v) = 0;

    protected:
      /// The time control's record of @p checkpoint (first: a checkpoint
      /// after End time is refused before anything else is read).
      void
      restore_time(const Output::Checkpoint &checkpoint);

      /// The reporter's record of @p checkpoint, whose state is (@p u,
      /// @p v); after the parts that the state's summary sees (contact's
      /// barrier stiffness).
      void
      restore_account(const Output::Checkpoint &checkpoint,
                      const VectorType         &u,
                      const VectorType         &v);

      /// At the start of run(): the lines of a restart ("restart at step",
      /// and the time control's about a changed Time step).
      void
      announce_restart() const;

      const SimulationParts<dim>        &parts;
      std::unique_ptr<StepReporter<dim>> reporter;
      TimeControl                        control;
      /// Whether restore() read a checkpoint, and the time control's line
      /// about it (a changed Time step).
      bool        restarted = false;
      std::string restart_line;
    };

    /// The stepper of the scheme of @p parts' time integration section.
    template <int dim>
    std::unique_ptr<Stepper<dim>>
    make_stepper(const SimulationParts<dim> &parts);

    /**
     * The time axis shared by the static and backward Euler schemes: steps
     * of `Time step` to `End time`, each solved by the energy Newton or
     * KINSOL from the scheme's first guess; a step that fails is retried
     * with half the step, up to `Maximum step halvings` times in a row
     * (then SolverFailure: exit status 4, the last converged state in
     * FOLDER.partial); after a success the step grows back by 2. Each
     * accepted step adds its work and dissipation to the StepReporter's
     * energy account, which reports it.
     */
    template <int dim>
    class IncrementalStepper : public Stepper<dim>
    {
    public:
      IncrementalStepper(const SimulationParts<dim> &parts);

      /// The time control's record, the energy account's and each step
      /// hook's.
      void
      restore(const Output::Checkpoint &checkpoint,
              const VectorType         &u,
              const VectorType         &v) override;

      void
      run(VectorType &u, VectorType &v) override;

    protected:
      /// Prepare the step of length @p dt from the converged (@p u, @p v)
      /// to @p t_new (given, not t + dt, so that the last step ends
      /// exactly at End time): set the problem's step and overwrite @p u
      /// with the first guess. Returns the force scale of the relative
      /// tolerance.
      virtual double
      begin_step(const double t_new, const double dt, VectorType &u) = 0;
      /// Whether the scheme has a velocity (backward Euler).
      virtual bool
      dynamic() const = 0;
      /// A fresh run from (@p u, @p v) is about to start (a scheme with an
      /// acceleration computes the initial one).
      virtual void
      start(const VectorType &u, const VectorType &v);
      /// The step to @p t_new of length @p dt has converged to the
      /// problem's unknown in @p u: make (@p u, @p v) the state at t_new.
      /// Backward Euler: v = (u - u_n)/dt; static: nothing.
      virtual void
      end_step(const double t_new,
               const double dt,
               VectorType  &u,
               VectorType  &v);
      /// The state (@p u, @p v) at @p t as the assembler sees it (the
      /// reactions and the work of the boundaries), with scratch @p a, @p w.
      virtual Assembly::AssemblyState
      end_state(const double      t,
                const VectorType &u,
                const VectorType &v,
                VectorType       &a,
                VectorType       &w) const;

      using Stepper<dim>::parts;
      TangentSystem<dim>      tangent;
      IncrementalProblem<dim> problem;
      /// The converged state at the start of the current step.
      VectorType u_n, v_n;

    private:
      /// "time step N (t = T)" or "load step N (t = T)".
      std::string
      step_name(const unsigned int step, const double t) const;

      /// One attempt at the step @p state of length @p dt: the scheme's
      /// guess, the hooks' begin_step(), the nonlinear solve and again
      /// while a hook asks for it, the hooks' check_step().
      Solver::NonlinearSolveResult
      solve_step(const StepState               &state,
                 const double                   dt,
                 Postprocessing::EnergyAccount &account);

      /// The attempt @p trial failed with @p failure: the state back at
      /// the step's start, the hooks told, the step halved; throws
      /// SolverFailure, the last converged state saved, where no halving
      /// is left.
      void
      reject_step(const StepState          &state,
                  const TimeControl::Trial &trial,
                  const std::string        &failure,
                  VectorType               &v);

      /// The accepted step's end (the scheme's end_step()), its work and
      /// dissipation, and the hooks' accepted_step().
      void
      book_step(const StepState               &state,
                const double                   dt,
                VectorType                    &v,
                Postprocessing::EnergyAccount &account);

      /// The checkpoint of the step just reported, if it is due: the time
      /// control's and the hooks' records, then the reporter's.
      void
      checkpoint_if_due(const VectorType &u, const VectorType &v);

      /// The final report at the control's time.
      void
      finish(const VectorType &u, const VectorType &v);

      /// The parts that act around each step, in the order they act
      /// (StepHook): contact's, where there is contact.
      std::vector<std::unique_ptr<StepHook>> hooks;

      using Stepper<dim>::reporter;
      using Stepper<dim>::control;
      using Stepper<dim>::restarted;
    };

    /**
     * The rate of work on @p w of the loads and of the Dirichlet boundaries
     * at @p state: \f$f_{ext}(t)\cdot w + r_c\cdot w_c\f$ with the raw
     * residual r (the reactions) on the constrained DoFs. With w = v the
     * power, with w = u_{n+1} - u_n the work of a backward Euler step.
     */
    template <int dim>
    double
    external_work_rate(const SimulationParts<dim>    &parts,
                       const Assembly::AssemblyState &state,
                       const VectorType              &w);

    /**
     * The consistent acceleration of the state (@p u, @p v) at @p t into
     * @p a: the prescribed accelerations on the Dirichlet DoFs (they act on
     * the free rows through \f$M_{fc}\f$) and \f$M a = f_{ext} - f_{int}(u)
     * - C v\f$ on the free ones (one mass solve); @p force and @p scratch
     * are work vectors. Throws SolverFailure where the residual is not
     * defined. Used by IDA's initial condition and by Newmark's.
     */
    template <int dim>
    void
    consistent_acceleration(const SimulationParts<dim> &parts,
                            const double                t,
                            const VectorType           &u,
                            const VectorType           &v,
                            VectorType                 &a,
                            VectorType                 &force,
                            VectorType                 &scratch);

    /// A number in the progress lines' format; "n/a" for a NaN (a
    /// quantity that is not defined, as the energy with Extension = ife).
    std::string
    scientific(const double x, const int digits = 3);
  } // namespace TimeIntegration
} // namespace InvertibleElasticity

#endif
