#ifndef invertible_elasticity_postprocessing_postprocessor_h
#define invertible_elasticity_postprocessing_postprocessor_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/postprocessing/state_summary.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/timer.h>
#include <deal.II/lac/vector.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    template <int dim>
    class ContactModel;
  }

  namespace Postprocessing
  {
    using namespace dealii;

    /**
     * What a state is, computed through the assembler and its terms: the
     * summary (the stored energy through an assembler that holds the
     * ElasticTerm alone, inverted cells at quadrature points and at
     * vertices, min J), the cell fields, the values at the probe points
     * (u, v, the signed singular values σ and J of F), the reaction forces
     * per Dirichlet subsection (the raw residual of the full assembler)
     * and the final report. Computes; writes no file. Collective.
     */
    template <int dim>
    class Postprocessor
    {
    public:
      /// @p energy_assembler holds the elastic term only; @p assembler all
      /// the terms (the reactions). Throws InputError naming a probe point
      /// outside the mesh.
      Postprocessor(const Solid::ElasticSolid<dim>         &solid,
                    const Assembly::Assembler<dim>         &assembler,
                    const Assembly::Assembler<dim>         &energy_assembler,
                    const std::vector<std::vector<double>> &probe_points,
                    TimerOutput                            &timer);

      /// The summary of @p u at time @p t (the obstacles' positions), with
      /// the cell fields into @p fields if given.
      StateSummary
      summarize(const VectorType &u,
                const double      t,
                CellFields       *fields = nullptr);

      /// The summary summarize() computed last (the final state once a
      /// stepper has finished).
      const StateSummary &
      latest_summary() const
      {
        return latest;
      }

      /// Per probe, in order: u, v (zero without @p v; dim each), the signed
      /// singular values of F (the sign convention of
      /// Kinematics::compute_signed_svd) and J: 3 dim + 1 values each, on
      /// every rank.
      std::vector<double>
      probe_values(const VectorType &u, const VectorType *v) const;

      /// The raw residual at @p state (constrained rows kept): the reaction
      /// forces on the Dirichlet DoFs. False where a term is undefined.
      bool
      boundary_forces(const Assembly::AssemblyState &state,
                      VectorType                    &forces) const;

      /// The reaction force on each Dirichlet subsection (@p forces summed
      /// over its DoFs, per prescribed component): the subsection's name
      /// and (component, force) of each prescribed component.
      std::vector<
        std::pair<std::string, std::vector<std::pair<unsigned int, double>>>>
      reactions(const VectorType &forces) const;

      /**
       * Print the final state to @p out: time, energy, inverted cells,
       * min J, the reaction on each Dirichlet subsection, the
       * @p extra_lines, and, if @p reference_displacement (the expressions
       * of Output/Reference displacement) is not empty, the largest nodal
       * error against it; to @p warnings, if @p warn_inverted, the warning
       * that the body did not recover (inverted cells at the end; the
       * parameter file does not require none). Rank 0 prints.
       */
      /**
       * "stability of the final state: ..." for the final report: the
       * extreme eigenvalues of the exact stiffness of the potential energy
       * (elastic, loads and, for a static free body, the rigid body
       * constraint's @p penalty with its low-rank term) at @p u on the
       * free DoFs, the rigid motions of the current configuration that the
       * stiffness maps to zero removed (a free body without the penalty),
       * the norm of its residual, and the verdict: a strict local minimum
       * (smallest eigenvalue above 1e-8 of the largest), degenerate (within),
       * or a saddle (below). Dense (LAPACK); on one rank and for at most 4000
       * free DoFs, else the line says why it was not computed. Collective.
       */
      std::string
      stability_line(
        const VectorType                          &u,
        const double                               time,
        const Assembly::RigidBodyPenaltyTerm<dim> *penalty = nullptr) const;

      void
      report_final_state(const Assembly::AssemblyState  &state,
                         const StateSummary             &summary,
                         const std::vector<std::string> &extra_lines,
                         const std::string              &reference_displacement,
                         const bool                      warn_inverted,
                         std::ostream                   &out,
                         std::ostream                   &warnings) const;

      /// Report the obstacles' contact in the final state (null: none).
      void
      set_contact(const Contact::ContactModel<dim> *term)
      {
        contact = term;
      }

    private:
      const Contact::ContactModel<dim> *contact = nullptr;
      const Solid::ElasticSolid<dim>   &solid;
      const Assembly::Assembler<dim>   &assembler;
      const Assembly::Assembler<dim>   &energy_assembler;
      TimerOutput                      &timer;
      const unsigned int                n_probes;
      /// The locally owned cell and its reference point of each probe
      /// found on this rank, and the probe's number.
      std::vector<
        std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
                                probe_cells;
      std::vector<unsigned int> probe_index;
      StateSummary              latest;
      /// The energy of each cell (by active cell index), scratch.
      Vector<double> cell_energy;
    };
  } // namespace Postprocessing
} // namespace InvertibleElasticity

#endif
