#ifndef invertible_elasticity_contact_contact_surface_h
#define invertible_elasticity_contact_contact_surface_h

#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/base/vector_types.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Solid
  {
    template <int dim>
    class ElasticSolid;
  }

  namespace Contact
  {
    using namespace dealii;

    /**
     * The body's side of contact: the boundary nodes that may touch (of the
     * faces with `Contact/Boundary ids`, every boundary face if empty),
     * each with its DoFs, its reference position and its area weight, and
     * the flat facets of those faces through their nodes. It knows nothing
     * about what it touches: the obstacles (ObstacleSet), the barrier
     * (BarrierTerm) and friction (FrictionTerm) read it, and so will the
     * body's own surface as a collider of its own (self-contact).
     *
     * The area weights are the HRZ lumping of each face's scalar mass
     * matrix (component 0), summed over the cells and sent to the owners
     * of the DoFs: a node's weight is its share of the surface's area, so
     * that the barrier's pressure does not depend on the mesh size. Each
     * rank holds the nodes whose DoFs it owns and the facets of the faces
     * of its owned cells.
     */
    template <int dim>
    class ContactSurface
    {
    public:
      /// A contact point: the DoFs of its components, its reference
      /// position and its weight (m^(dim-1)).
      struct Node
      {
        std::array<types::global_dof_index, dim> dofs;
        Point<dim>                               X;
        double                                   weight = 0.;
      };

      /// A flat piece of a boundary face through its nodes (a segment in
      /// 2D, a triangle in 3D): its corners' DoFs and reference positions.
      struct Facet
      {
        std::array<std::array<types::global_dof_index, dim>, dim> dofs;
        std::array<Point<dim>, dim>                               X;
        /// The body of the facet's cell (Discretization::body()) and its
        /// material id.
        unsigned int body     = 0;
        unsigned int material = 0;
      };

      /// The nodes and facets of the faces with @p boundary_ids (every
      /// boundary face if empty); an id the mesh does not have is refused
      /// (InputError naming Contact/Boundary ids and the ids it has).
      ContactSurface(const Solid::ElasticSolid<dim>        &solid,
                     const std::vector<types::boundary_id> &boundary_ids);

      /// This rank's nodes.
      const std::vector<Node> &
      nodes() const
      {
        return node_list;
      }

      /// This rank's facets.
      const std::vector<Facet> &
      facets() const
      {
        return facet_list;
      }

      /// The position of @p node for the displacement @p u.
      static Point<dim>
      position(const Node &node, const VectorType &u);

      /// The position of corner @p v of @p facet for @p u.
      static Point<dim>
      position(const Facet &facet, const unsigned int v, const VectorType &u);

      /// The number of nodes on all ranks (collective).
      unsigned int
      n_points() const;

      /// The box of all ranks' nodes at @p u (at the reference positions
      /// if null; collective).
      void
      bounding_box(const VectorType *u,
                   Point<dim>       &lower,
                   Point<dim>       &upper) const;

      /// The centre and the diagonal of the reference box of the nodes
      /// (where the obstacles' surfaces are drawn for the output, and the
      /// length scale of the contact zone).
      const Point<dim> &
      focus() const
      {
        return box_centre;
      }
      double
      extent() const
      {
        return box_diagonal;
      }

      /// The node of the cell's shape function @p i (of component 0): its
      /// reference support point and the DoFs of every component there
      /// (@p dofs, the cell's DoF indices).
      static std::pair<Point<dim>, std::array<types::global_dof_index, dim>>
      node_of(const Solid::ElasticSolid<dim>                       &solid,
              const typename DoFHandler<dim>::active_cell_iterator &cell,
              const unsigned int                                    i,
              const std::vector<types::global_dof_index>           &dofs);

      const Solid::ElasticSolid<dim> &solid;

    private:
      std::vector<Node>  node_list;
      std::vector<Facet> facet_list;
      Point<dim>         box_centre;
      double             box_diagonal = 1.;
    };

    /**
     * What a contact term adds at the contact points, gathered and handed
     * to the assembler's output at once: the residual entries of each
     * node's force (not at constrained DoFs where the request applies the
     * constraints) and the tangent blocks (never at constrained rows or
     * columns). finish() adds and compresses them: collective, on every
     * rank, also where nothing was added.
     */
    template <int dim>
    class NodalContributions
    {
    public:
      NodalContributions(const Solid::ElasticSolid<dim>  &solid,
                         const Assembly::AssemblyRequest &request,
                         Assembly::AssemblyOutput        &output);

      /// The residual's entries of @p force at @p node.
      void
      add_force(const typename ContactSurface<dim>::Node &node,
                const Tensor<1, dim>                     &force);

      /// The tangent block @p block at @p node.
      void
      add_block(const typename ContactSurface<dim>::Node &node,
                const SymmetricTensor<2, dim>            &block);

      void
      finish();

    private:
      const Solid::ElasticSolid<dim>      &solid;
      const Assembly::AssemblyRequest     &request;
      Assembly::AssemblyOutput            &output;
      std::vector<types::global_dof_index> rows;
      std::vector<double>                  values;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
