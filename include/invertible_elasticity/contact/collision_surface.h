#ifndef invertible_elasticity_contact_collision_surface_h
#define invertible_elasticity_contact_collision_surface_h

#include <invertible_elasticity/base/vector_types.h>
#include <invertible_elasticity/contact/contact_surface.h>
#include <invertible_elasticity/contact/primitive_distance.h>
#include <invertible_elasticity/contact/surface_obstacle.h>

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <array>
#include <map>
#include <tuple>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * The body's surface as a collider of its own (self- and body-body
     * contact): the vertices, edges and faces of the ContactSurface's
     * facets (triangles in 3D, a quadrilateral face as two, a Q2 face as
     * the triangles of its nodes; segments in 2D), on every rank the whole
     * surface of all bodies of the mesh.
     *
     * Distributed rule: every rank holds the whole collision surface (its
     * reference state, gathered once at construction, O(surface)), and
     * the vertices' positions at a state are gathered again for each
     * evaluation (positions(): each rank reads its own vertices' DoFs, a
     * sum over the ranks fills in the rest). A rank finds the pairs that
     * have a vertex it owns (candidates() with only_local). A point's
     * group of pairs (and an edge-edge pair) is evaluated by one rank, the
     * owner of its first vertex (a point on a surface obstacle: of its
     * first vertex that is a body's), which counts its energy, adds the
     * residual entries and tangent rows of its own DoFs and sends those
     * of other ranks' DoFs to their owners (PairGroup). So a pair whose
     * primitives lie on several ranks is computed once, and every entry is
     * added exactly once, by the owner of its row.
     *
     * The weights make the contact pressure independent of the mesh size
     * (a pair's barrier is an area times an energy per area): a vertex's
     * weight is a third of its incident triangles' area (2D: half of its
     * segments' length), an edge's a third of its (two) triangles' area.
     * A point-triangle (point-edge) pair has half its point's weight,
     * since the other side's points see this side's faces too, and an
     * edge-edge pair a quarter of its edges' weights.
     *
     * Surface obstacles (SurfaceObstacle, rigid parts of a user's file)
     * are more vertices, edges and faces of the same surface, after the
     * bodies' (rigid()): their positions come from their motions at the
     * state's time, not from DoFs (a direction moves them not at all), no
     * rank owns them, and a pair of one's primitives with a body's is
     * assembled as any other, its energy counted by the owner of its
     * first vertex that is a body's (counter()). Pairs of two rigid
     * primitives are left out; without self pairs (Self contact off),
     * so are the pairs of two bodies' primitives.
     */
    template <int dim>
    class CollisionSurface
    {
    public:
      struct Vertex
      {
        std::array<types::global_dof_index, dim> dofs;
        Point<dim>                               X;
        double                                   weight = 0.;
        /// The rank that owns the vertex's DoFs.
        unsigned int owner = 0;
        /// The body it is on (Solid::Discretization::body()), and the
        /// material id of the cells it is on (at an interface of
        /// materials, the smallest).
        unsigned int body     = 0;
        unsigned int material = numbers::invalid_unsigned_int;
        /// The surface obstacle it is a vertex of (numbers::
        /// invalid_unsigned_int: a body's): its dofs are invalid, its X
        /// is the point of the obstacle's frame, its owner is
        /// numbers::invalid_unsigned_int and its body n_bodies + k.
        unsigned int rigid = numbers::invalid_unsigned_int;
      };

      /// A candidate pair: its kind, its points' vertex indices in the
      /// pair's order (PrimitiveDistance), its weight (m^(dim-1); negative
      /// for an inclusion-exclusion term) and, for an edge-edge pair, the
      /// mollifier's threshold. The pairs of one point against the surface
      /// (its point-face pairs and their inclusion-exclusion terms) have
      /// the point's vertex index as @p group and come one after another;
      /// edge-edge pairs have none (numbers::invalid_unsigned_int).
      struct Pair
      {
        PrimitiveDistance::PairKind kind;
        std::array<unsigned int, 4> v;
        double                      weight    = 0.;
        double                      epsilon_x = 0.;
        unsigned int                group     = numbers::invalid_unsigned_int;
        /// Whether the pair is an inclusion-exclusion term.
        bool correction = false;
      };

      /// The surface of the bodies of @p surface and of the surface
      /// obstacles @p rigid; @p self_pairs: whether pairs of two bodies'
      /// primitives are kept. Collective.
      explicit CollisionSurface(
        const ContactSurface<dim>               &surface,
        const std::vector<SurfaceObstacle<dim>> &rigid      = {},
        const bool                               self_pairs = true);

      /// The surface obstacles.
      const std::vector<SurfaceObstacle<dim>> &
      rigid() const
      {
        return rigid_parts;
      }

      /// Whether vertex @p v is a surface obstacle's.
      bool
      is_rigid(const unsigned int v) const
      {
        return vertex_list[v].rigid != numbers::invalid_unsigned_int;
      }

      /// The number of the bodies' vertices (the rigid ones follow).
      unsigned int
      n_body_vertices() const
      {
        return n_body;
      }

      /// The rank that counts a pair of the vertices @p v (@p n of them):
      /// the owner of its first vertex that is a body's.
      unsigned int
      counter(const std::array<unsigned int, 4> &v, const unsigned int n) const
      {
        for (unsigned int k = 0; k < n; ++k)
          if (!is_rigid(v[k]))
            return vertex_list[v[k]].owner;
        return numbers::invalid_unsigned_int;
      }

      /// Whether some surface obstacle moves.
      bool
      rigid_moves() const;

      /// The surface obstacles' vertices at time @p t into @p x (sized to
      /// all vertices).
      void
      place_rigid(const double t, std::vector<Point<dim>> &x) const;

      const std::vector<Vertex> &
      vertices() const
      {
        return vertex_list;
      }

      /// Triangles (3D) or segments (2D) as vertex indices.
      const std::vector<std::array<unsigned int, dim>> &
      faces() const
      {
        return face_list;
      }

      /// The edges of the triangles (3D; empty in 2D).
      const std::vector<std::array<unsigned int, 2>> &
      edges() const
      {
        return edge_list;
      }

      /// The positions of all vertices at @p u and time @p t (X + u; the
      /// surface obstacles' placed at t). Collective.
      std::vector<Point<dim>>
      positions(const VectorType &u, const double t) const;

      /// The motion of all vertices along the direction @p d (its values;
      /// zero at the surface obstacles', held in a line search).
      /// Collective.
      std::vector<Point<dim>>
      directions(const VectorType &d) const;

      /**
       * The pairs whose primitives' boxes at the positions @p x, inflated
       * by @p radius, overlap; with @p motion, of the boxes swept from x
       * to x + motion. Pairs that share a vertex are left out; with
       * @p only_local, the pairs of a point against the surface where no
       * vertex of any of them is this rank's, and the edge-edge pairs
       * with no vertex of this rank's. Through a bounding-volume
       * hierarchy (deal.II's boost R-tree) of the faces (and edges),
       * queried with each vertex's (edge's) box: no loop over all pairs
       * of primitives.
       *
       * With @p corrections, each point's pairs with the faces are
       * followed by the inclusion-exclusion terms that make a point near
       * an edge or a vertex of the other surface count once, as over a
       * face (the "improved max approximator" of Huang et al.,
       * "Convergent Incremental Potential Contact", 2024): the sum over
       * the faces T near a point p, \f$\sum_T b(d(p, T))\f$, counts the
       * distance to an edge e once for each face that shares it and to a
       * vertex q once for each face around it, so point-edge terms of
       * weight -(n_T(e) - 1) and point-point terms of weight
       * \f$1 - k_T(q) + \sum_{e \ni q} (n_T(e) - 1)\f$ are added (in
       * 2D point-point terms of weight -(n(q) - 1)), n and k counted over
       * the faces near p. Over a flat surface the point's energy is then
       * the barrier of its distance to the surface, which has no pull
       * along it; without them a point over a vertex (conforming meshes)
       * counts that vertex twice or more and is pulled off it sideways.
       * Every face not found is farther than @p radius, and so are its
       * edges and vertices, so the counts over the faces found are exact
       * for the barrier when radius >= d_hat. Edge-edge pairs get no such
       * terms: where two surfaces' vertices lie over each other, the edges
       * at both add pairs at the same distance (in 3D a given pressure
       * keeps a wider gap; the same one under refinement of one layout,
       * doc/simulation.md).
       *
       * With @p only_evaluated (and only_local), only the pairs this rank
       * evaluates (PairGroup): a body's point's groups where the rank owns
       * the point; an edge-edge pair where it owns the first vertex of its
       * counting edge, which is then listed first (of the edges lo < hi
       * the lower where lo + hi is even, else the higher; the body's
       * where the other is a surface obstacle's), so that the pairs
       * between two ranks' parts are shared out. A surface obstacle's
       * point's groups are all kept (the assembly picks their rank). The
       * other ranks' points and edges are not queried at all.
       */
      std::vector<Pair>
      candidates(const std::vector<Point<dim>> &x,
                 const std::vector<Point<dim>> *motion,
                 const double                   radius,
                 const bool                     only_local,
                 const bool                     corrections    = false,
                 const bool                     only_evaluated = false) const;

      /**
       * The pairs of candidates(x, nullptr, radius, only_local,
       * corrections, only_evaluated) through a Verlet list: a list found
       * at earlier positions x0 within radius + skin (skin = radius) is
       * kept while no vertex has moved by more than skin / 2 in any
       * coordinate since. Each primitive's box has then moved by at most
       * that on each side, so the list holds every pair whose boxes at x,
       * inflated by radius, overlap, and more pairs, all farther than
       * radius apart (their boxes at x, inflated by radius, do not
       * overlap). The inclusion-exclusion terms of a point's group differ
       * from candidates()' only where such a farther face was found: on
       * its edges and vertices, also farther than radius. So a caller
       * that skips the pairs at or beyond radius, with radius >= d_hat
       * for the barrier, gets what candidates() gives, the same pairs in
       * the same order (both in the vertices' and edges' order; but for a
       * pair at radius to round-off, whose box test and distance may
       * disagree, there where the barrier and its derivatives vanish). With
       * only_local the list may also hold a group whose only vertex of this
       * rank's is on such a farther face (PairGroup::evaluates() and counter()
       * pick the rank as before). One list for each radius and flags asked for;
       * the positions are compared with x0 at each call (O(surface)). Not
       * thread-safe.
       */
      const std::vector<Pair> &
      nearby(const std::vector<Point<dim>> &x,
             const double                   radius,
             const bool                     only_local,
             const bool                     corrections,
             const bool                     only_evaluated = false) const;

      /// Whether at the positions @p x an edge of a surface obstacle
      /// passes through a face of a body or a body's edge through an
      /// obstacle's face (2D: their segments cross), by CCD::point_facet()
      /// of the edge's ends against the resting face; the surface
      /// obstacle's index and a point of the crossing edge in @p part and
      /// @p where. On every rank alike (all of the surface).
      bool
      rigid_crossing(const std::vector<Point<dim>> &x,
                     unsigned int                  &part,
                     Point<dim>                    &where) const;

      /// The points of @p pair at @p x.
      PrimitiveDistance::PairPoints<dim>
      points(const Pair &pair, const std::vector<Point<dim>> &x) const;

      /// Whether this rank owns vertex @p v.
      bool
      owns(const unsigned int v) const
      {
        return vertex_list[v].owner == rank;
      }

      /// The bodies' surface's area (length in 2D).
      double
      area() const
      {
        return total_area;
      }

      const Solid::ElasticSolid<dim> &solid;

    private:
      std::vector<Vertex>                        vertex_list;
      std::vector<std::array<unsigned int, dim>> face_list;
      std::vector<std::array<unsigned int, 2>>   edge_list;
      std::vector<double>                        edge_weight;
      std::vector<SurfaceObstacle<dim>>          rigid_parts;
      bool                                       self_pairs = true;
      unsigned int                               n_body     = 0;
      /// Vertex indices of the vertices this rank owns.
      std::vector<unsigned int> own;
      unsigned int              rank       = 0;
      double                    total_area = 0.;

      /// A list of nearby(): the positions it was found at, within which
      /// radius, and its pairs.
      struct NearbyList
      {
        std::vector<Point<dim>> x0;
        double                  reach = 0.;
        std::vector<Pair>       pairs;
      };
      /// nearby()'s lists by radius and flags.
      mutable std::map<std::tuple<double, bool, bool, bool>, NearbyList>
        nearby_lists;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
