#ifndef invertible_elasticity_contact_surface_obstacle_h
#define invertible_elasticity_contact_surface_obstacle_h

#include <invertible_elasticity/contact/obstacle.h>

#include <deal.II/base/point.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    /**
     * A rigid obstacle given by a triangulated surface (a user's CAD part:
     * `subsection Contact/Surface obstacle k`): its vertices in its frame
     * (the file's coordinates), its faces (triangles in 3D, a
     * quadrilateral of a Gmsh file as two; segments in 2D) and a rigid
     * motion, x = c(t) + R(t) y, the same Centre, Rotation axis and
     * Rotation angle as an analytic obstacle's. It is no Shape: its
     * primitives join the body's CollisionSurface, moved by the motion,
     * not solved for, so that the self-contact barrier and its CCD keep
     * the body clear of its faces, edges and vertices alike (a sharp
     * corner cannot pass between the body's nodes).
     */
    template <int dim>
    struct SurfaceObstacle
    {
      /// "Contact/Surface obstacle 1", for messages.
      std::string                                 name;
      std::string                                 file;
      std::vector<Point<dim>>                     points;
      std::vector<std::array<unsigned int, dim>>  faces;
      std::function<Placement<dim>(const double)> motion;
      /// Coulomb's mu between the body and this surface.
      double friction = 0.;
      /// Whether the motion may move it (a Centre or an angle whose
      /// expressions have the letter t).
      bool moving = false;

      /// The point @p y of the frame at the placement @p p.
      static Point<dim>
      place(const Placement<dim> &p, const Point<dim> &y)
      {
        return p.centre + p.rotation * y;
      }
    };

    /**
     * The surface in @p file: an STL file (ASCII or binary; 3D), or a Gmsh
     * .msh surface mesh (text) of triangles and quadrilaterals (3D) or of
     * lines (2D) (deal.II's reader refuses cells of the space's own
     * dimension). STL's repeated vertices are merged
     * where their coordinates are equal. Throws InputError naming @p entry
     * where the file is missing or cannot be read, holds no faces, has a
     * coordinate that is not finite or or a face of zero area (length).
     */
    template <int dim>
    void
    read_surface_mesh(const std::string                          &file,
                      const std::string                          &entry,
                      std::vector<Point<dim>>                    &points,
                      std::vector<std::array<unsigned int, dim>> &faces);
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
