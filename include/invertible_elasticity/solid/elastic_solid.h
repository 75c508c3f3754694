#ifndef invertible_elasticity_solid_elastic_solid_h
#define invertible_elasticity_solid_elastic_solid_h

#include <invertible_elasticity/base/vector_types.h>
#include <invertible_elasticity/material/hyperelastic_material.h>
#include <invertible_elasticity/solid/material_table.h>
#include <invertible_elasticity/solid/solid_parameters.h>

#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solid
  {
    using namespace dealii;

    template <int dim>
    class TimedParser;

    /**
     * A vector expression of x, y, (z), t from the parameter file (a load,
     * a prescribed displacement), evaluated at a point and a time given
     * with each call (no state of its own: safe to share between threads
     * and between callers at different times). It watches its values: the
     * first non-finite value it returns (1/(t-1) at t = 1, sqrt(0.4-t)
     * after t = 0.4) is recorded with the entry, the component, the point
     * and the time, and 0 returned in its place; that record is its only
     * change, a diagnostic guarded by a mutex.
     * ElasticSolid::check_expressions() turns a recorded value into an
     * InputError on every rank, so that no NaN is silently dropped or surfaces
     * later as a solver failure.
     */
    template <int dim>
    class ExpressionFunction
    {
    public:
      ExpressionFunction(const std::string &expression,
                         const std::string &entry);
      ~ExpressionFunction();

      /// Component @p component at @p p and time @p t.
      double
      value(const Point<dim>  &p,
            const double       t,
            const unsigned int component) const;

      /// Every component at @p p and time @p t into @p values (of size
      /// dim).
      void
      vector_value(const Point<dim> &p,
                   const double      t,
                   Vector<double>   &values) const;

      /**
       * The expression at the time @p t as a deal.II Function (for
       * VectorTools): a view of this object, valid while it lives.
       */
      class AtTime : public Function<dim>
      {
      public:
        AtTime(const ExpressionFunction &expression, const double t);

        double
        value(const Point<dim> &p, const unsigned int component) const override;

        void
        vector_value(const Point<dim> &p,
                     Vector<double>   &values) const override;

      private:
        const ExpressionFunction &expression;
        const double              t;
      };

      AtTime
      at(const double t) const
      {
        return AtTime(*this, t);
      }

      /// What was wrong with the first non-finite value, or "".
      std::string
      failure() const;

      /// Whether every component is the number 0 (written as a number, not
      /// an expression that happens to vanish).
      bool
      is_zero() const;

    private:
      double
      checked(const double       value,
              const Point<dim>  &p,
              const double       t,
              const unsigned int c) const;

      std::unique_ptr<TimedParser<dim>> parser;
      const std::string                 entry;
      /// The components where each is a plain number (else empty).
      std::vector<double> constant_values;
      mutable std::mutex  failure_mutex;
      mutable std::string first_failure;
    };

    /**
     * The boundary id of the faces of a simplex mesh's ghost layer that
     * have no neighbour on this rank but one in the whole mesh (a
     * parallel::fullydistributed::Triangulation holds them at its
     * boundary): the id of no boundary of the body, so that no Dirichlet
     * value, load or contact surface takes them.
     */
    constexpr types::boundary_id ghost_layer_boundary_id =
      numbers::internal_face_boundary_id - 1;

    /**
     * The discretization of the body: the mesh, the finite element and its
     * mapping, the quadratures, the DoFs, the constraints of the
     * homogeneous Dirichlet problem and the sparsity patterns, with the
     * mesh's sizes. Built by ElasticSolid and read through
     * ElasticSolid::discretization().
     */
    template <int dim>
    struct Discretization
    {
      std::unique_ptr<Triangulation<dim>> triangulation;
      /// Whether the cells are simplices (else hypercubes).
      bool                                simplex = false;
      std::unique_ptr<FiniteElement<dim>> fe;
      std::unique_ptr<Mapping<dim>>       mapping;
      /// The rule of the mass matrix, the loads and the output fields.
      Quadrature<dim> quadrature;
      /// The rule of the stored energy: that of `quadrature`, except for
      /// linear simplices under the default `Quadrature points`, whose
      /// deformation gradient is constant on a cell and whose energy one
      /// point integrates exactly.
      Quadrature<dim>     elastic_quadrature;
      Quadrature<dim - 1> face_quadrature;
      /// One point per cell, for the cell fields of the output.
      Quadrature<dim> center_quadrature;
      /// The vertices of the reference cell, where a hexahedron may be
      /// inverted although J > 0 at all its Gauss points.
      Quadrature<dim>           vertex_quadrature;
      DoFHandler<dim>           dof_handler;
      IndexSet                  locally_owned_dofs;
      IndexSet                  locally_relevant_dofs;
      AffineConstraints<double> zero_constraints;
      /// The pattern with the constrained rows and columns eliminated (the
      /// tangent), and the full one (mass and damping matrices that act on
      /// prescribed velocities and accelerations too).
      TrilinosWrappers::SparsityPattern sparsity;
      TrilinosWrappers::SparsityPattern full_sparsity;
      /// The mean cell diameter of the refined mesh (m).
      double mean_cell_size = 1.;
      /// The volume of the reference configuration (m^dim).
      double volume = 0.;
      /// The spacing of the closest nodes of the refined mesh: the shortest
      /// vertex distance of a cell over the polynomial degree (m).
      double smallest_node_spacing = 1.;
      /// The locally owned nodes (all dim DoFs of a node have one owner):
      /// each one's reference support point, as the mapping places it on
      /// the last owned cell that holds the node, and its DoFs by
      /// component. ElasticSolid::set_nodal_values() evaluates on it, so
      /// that the rigid body modes of every AMG set-up need no cell loop.
      std::vector<Point<dim>>                               node_points;
      std::vector<std::array<types::global_dof_index, dim>> node_dofs;
      /// The bodies of the mesh (its connected parts: coarse cells that
      /// share a vertex, directly or through others, are one body),
      /// numbered from 0 in the order of their first coarse cell: the
      /// body of each coarse cell, by its coarse cell id.
      std::vector<unsigned int> body_of_coarse_cell;
      unsigned int              n_bodies = 1;

      /// The body of @p cell (of any level, on any rank).
      template <class CellIterator>
      unsigned int
      body(const CellIterator &cell) const
      {
        return body_of_coarse_cell[cell->id().get_coarse_cell_id()];
      }
    };

    /// The loads of `subsection Loading`: the body force density b(x, t)
    /// (N/m^3) with gravity (m/s^2, times the density), and the tractions
    /// (N/m^2) by boundary id. Read through ElasticSolid::loads().
    template <int dim>
    struct Loads
    {
      std::unique_ptr<ExpressionFunction<dim>>              body_force;
      Tensor<1, dim>                                        gravity;
      std::vector<std::unique_ptr<ExpressionFunction<dim>>> tractions;
      /// The index into tractions of a boundary id's traction.
      std::map<types::boundary_id, unsigned int> traction_of_boundary;
    };

    /// Per Dirichlet subsection: the locally relevant DoFs that its
    /// Vertices prescribe, each with its component and its vertex.
    template <int dim>
    using VertexDoFs =
      std::map<types::global_dof_index, std::pair<unsigned int, Point<dim>>>;

    /**
     * The discretized elastic body, and nothing about time: the distributed
     * mesh, the finite element space, the Dirichlet constraints, the
     * materials (with their densities) of every material id, and the loads
     * (body force, gravity, tractions, prescribed displacements) as
     * functions of a time the caller sets. Every time stepper and the
     * assembler share one ElasticSolid; it is built once, from the checked
     * parameters, and only read afterwards.
     *
     * The coarse mesh is built on every rank. Hexahedra go to p4est and are
     * refined there; simplices (which p4est cannot hold) are refined in
     * serial, partitioned with METIS and handed to a fully distributed
     * triangulation. Vectors hold the locally owned DoFs.
     */
    template <int dim>
    class ElasticSolid
    {
    public:
      /// Build everything from @p parameters (@p prm is needed for the
      /// models' own entries). Unless @p free_body (a dynamic scheme, or a
      /// rigid-body penalty holds the body), the Dirichlet boundaries must
      /// fix every rigid motion. The expressions of the loads and of the
      /// prescribed displacements are evaluated on [0, @p end_time] only.
      /// Throws InputError for input the mesh contradicts (an unknown
      /// boundary id, ...); writes nothing.
      ElasticSolid(const SolidParameters &parameters,
                   const bool             free_body,
                   const double           end_time,
                   ParameterHandler      &prm,
                   const MPI_Comm         communicator);
      ~ElasticSolid();

      /// The materials by material id (MaterialTable: each in every
      /// tangent variant, with its density).
      const MaterialTable<dim> &
      materials() const
      {
        return *material_table;
      }

      /// A vector of locally owned entries, and one with ghosts.
      void
      reinit_vector(VectorType &v) const;
      void
      reinit_ghosted(VectorType &v) const;

      /// Call @p f(X, x, c) for every locally owned DoF with reference
      /// support point X, current position x (with @p displacement, or X
      /// when it is null) and component c, and store the result in @p v.
      void
      set_nodal_values(const std::function<double(const Point<dim> &,
                                                  const Point<dim> &,
                                                  const unsigned int)> &f,
                       const VectorType *displacement,
                       VectorType       &v) const;

      /// The nodal interpolant of the vector function @p f (of the
      /// reference coordinates) in @p v.
      void
      interpolate(const Function<dim> &f, VectorType &v) const;

      /// The dim translations and the rotations about the centroid, at the
      /// current positions for @p displacement (or the reference positions).
      std::vector<VectorType>
      rigid_body_modes(const VectorType *displacement) const;

      /// Write the Dirichlet values at @p t into @p u.
      void
      apply_boundary_values(const double t, VectorType &u) const;

      /// Write the time derivative of the Dirichlet values at @p t into
      /// @p v: a difference of the expressions with the step
      /// \f$h = 10^{-6}\max(1, |t|)\f$ s (at most End time / 4), error
      /// \f$O(h^2)\f$. Central inside [h, End time - h], one-sided of
      /// second order near the ends (at t, t + h, t + 2h or t, t - h,
      /// t - 2h), so that no expression is evaluated outside [0, End time]
      /// (e.g. 0.1*t^1.5 has no value at t < 0).
      void
      apply_boundary_velocities(const double t, VectorType &v) const;

      /// Write the second time derivative of the Dirichlet values at @p t
      /// into @p a: a second difference, step 1e-4 max(1, |t|) s (at most
      /// End time / 6), central inside the time axis and one-sided of
      /// second order (four points) near its ends.
      void
      apply_boundary_accelerations(const double t, VectorType &a) const;

      /// The initial displacement of `subsection Initial state` (rest,
      /// displacement, collapsed, scattered), with the Dirichlet values at
      /// t = 0.
      void
      initial_displacement(VectorType &u) const;

      /// Empty where the doubles of @p u resolve strains to 1e-6 of the
      /// smallest node spacing; else why not (a body drifted, or set, so far
      /// from its reference configuration that eps |u| is a noticeable part
      /// of a cell: every solve would converge to round-off).
      std::string
      unresolved_displacement(const VectorType &u) const;

      /// The initial velocity (`Initial state/Velocity`, and `Velocity by
      /// material ids` at their cells' nodes), with the velocity of the
      /// Dirichlet values at t = 0. Collective.
      void
      initial_velocity(VectorType &v) const;

      /// Throws InputError naming @p entry where an id of @p ids is no
      /// cell's material id, listing the mesh's. Collective.
      void
      check_material_ids(const std::set<unsigned int> &ids,
                         const std::string            &entry) const;

      const MPI_Comm         communicator;
      const SolidParameters &parameters;
      /// Whether the body may move rigidly (no check of the Dirichlet
      /// boundaries against the rigid motions).
      const bool free_body;
      /// The end of the time axis: the expressions are evaluated on
      /// [0, end_time].
      const double end_time;

      /// The mesh, finite element, quadratures, DoFs, constraints and
      /// patterns.
      const Discretization<dim> &
      discretization() const
      {
        return disc;
      }

      /// The loads (body force, gravity, tractions).
      const Loads<dim> &
      loads() const
      {
        return loads_;
      }

      /// The DoFs that the Vertices of Dirichlet subsection @p k prescribe.
      const VertexDoFs<dim> &
      dirichlet_vertex_dofs(const unsigned int k) const
      {
        return vertex_dofs[k];
      }

      /// Collective: throws InputError on every rank if a load or a
      /// prescribed displacement returned a non-finite value on any rank
      /// (the message of the lowest such rank: entry, point, time). Called
      /// after every assembly and every application of boundary values.
      void
      check_expressions() const;

      /// Collective: throws InputError with the @p failure of the lowest
      /// rank whose @p failure is not empty, on every rank.
      void
      throw_first_failure(std::string failure) const;

    private:
      /// The Dirichlet values of the prescribed DoFs at @p t.
      std::map<types::global_dof_index, double>
      boundary_values(const double t) const;
      void
      make_mesh();
      void
      setup_system();
      /// Finds the mesh vertex of every point of the Dirichlet subsections'
      /// Vertices (an InputError names a point that is not one), fills
      /// dirichlet_vertex_dofs and constrains those DoFs in zero_constraints.
      void
      constrain_dirichlet_vertices();
      /// Collective: the lower and upper corners of the whole mesh's
      /// bounding box.
      std::pair<Point<dim>, Point<dim>>
      global_bounding_box() const;
      /// A static problem whose Dirichlet boundaries leave a rigid motion
      /// free has a singular tangent: refused, naming the motion.
      void
      check_rigid_motions_fixed() const;
      void
      setup_loads();

      Discretization<dim>                                   disc;
      Loads<dim>                                            loads_;
      std::vector<std::unique_ptr<ExpressionFunction<dim>>> dirichlet_functions;
      /// Per Dirichlet subsection, its vertices' DoFs.
      std::vector<VertexDoFs<dim>>        vertex_dofs;
      std::unique_ptr<MaterialTable<dim>> material_table;
    };

    /// The FunctionParser of a vector expression of x, y, (z), t (entries
    /// are checked while parsing; @p entry names it in messages).
    template <int dim>
    std::unique_ptr<FunctionParser<dim>>
    make_vector_function(const std::string &expression,
                         const std::string &entry);
  } // namespace Solid
} // namespace InvertibleElasticity

#endif
