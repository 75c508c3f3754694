#ifndef invertible_elasticity_contact_contact_parameters_h
#define invertible_elasticity_contact_contact_parameters_h

#include <invertible_elasticity/contact/obstacle.h>
#include <invertible_elasticity/contact/surface_obstacle.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    using namespace dealii;

    /// `subsection Contact/Obstacle k`, as read (dimension-free).
    struct ObstacleParameters
    {
      /// A registered shape's name (ShapeRegistry).
      std::string shape       = "half-space";
      bool        body_inside = false;
      /// The values of the shape's own size entries, by entry name.
      std::map<std::string, std::vector<double>> sizes;
      /// The direction of the shape's own axis (the frame's last axis) in
      /// the world before the motion turns it (dim values).
      std::vector<double> shape_axis{0., 0., 1.};
      /// Vector expression of t (components separated by ';').
      std::string centre = "0; 0; 0";
      /// The rotation axis (3D; in 2D the rotation is about z).
      std::vector<double> axis{0., 0., 1.};
      /// Expression of t: the angle in radians about the axis.
      std::string angle = "0";
      /// Coulomb's coefficient mu between the body and this obstacle.
      double friction = 0.;
    };

    /// `subsection Contact/Surface obstacle k`, as read.
    struct SurfaceObstacleParameters
    {
      /// The surface's file (STL, or a Gmsh .msh of triangles, quadrilaterals
      /// or, in 2D, lines).
      std::string file;
      /// The motion: Centre, Rotation axis and Rotation angle as for the
      /// analytic obstacles (the file's coordinates are the frame's).
      std::string         centre = "0; 0; 0";
      std::vector<double> axis{0., 0., 1.};
      std::string         angle    = "0";
      double              friction = 0.;
    };



    /**
     * `subsection Contact`: rigid obstacles the body's boundary must not
     * reach, through the barrier energy of Incremental Potential Contact
     * (Li et al. 2020): `Number of obstacles` (0: no contact), the barrier
     * stiffness kappa (Pa) and activation distance d_hat (m), the boundary
     * that touches, and `Obstacle 1` ... `Obstacle 8`.
     */
    struct ContactParameters
    {
      static constexpr unsigned int max_obstacles         = 8;
      static constexpr unsigned int max_surface_obstacles = 4;
      /// Rigid obstacles given by a triangulated surface (SurfaceObstacle):
      /// colliders of the self-contact barrier.
      unsigned int                           n_surface_obstacles = 0;
      std::vector<SurfaceObstacleParameters> surface_obstacles;

      unsigned int n_obstacles = 0;
      /// Contact of the body's surface with itself and the mesh's other
      /// bodies (SelfContactTerm).
      bool self_contact = false;
      /// Coulomb's mu of self-contact: between two parts of one body's
      /// surface, and between two bodies' surfaces (Self friction
      /// coefficient, Body-body friction coefficient).
      double self_friction = 0.;
      double body_friction = 0.;
      /// Friction by material ids: mu of the pairs between two material
      /// ids (the smaller first), before the two coefficients above.
      std::map<std::pair<unsigned int, unsigned int>, double> material_friction;
      /// kappa in Pa; 0: the largest Young's modulus of the body.
      double barrier_stiffness = 0.;
      /// IPC's adaptive kappa (once per step): doubled after a step whose
      /// smallest gap is below adaptive_gap_fraction d_hat and shrinking,
      /// up to maximum_barrier_stiffness (Pa; 0: 1e4 times the initial).
      bool   adaptive_stiffness        = false;
      double adaptive_gap_fraction     = 1e-2;
      double maximum_barrier_stiffness = 0.;
      /// d_hat in m; 0: 1e-2 of the mean cell size.
      double activation_distance = 0.;
      /// The share of a contact point's gap a Newton step may close.
      double step_fraction = 0.9;
      /// eps_v (m/s): below this slip velocity friction is smoothed.
      double friction_velocity = 1e-3;
      /// The friction lagging loop: at most this many solves per step (1:
      /// the normal forces of the step's start only), until the normal
      /// forces change by less than the tolerance (relative).
      unsigned int friction_iterations = 1;
      double       friction_tolerance  = 1e-2;
      /// Empty: every boundary face.
      std::vector<types::boundary_id> boundary_ids;
      std::vector<ObstacleParameters> obstacles;
      /// The entries whose declared (3D) default stands for another value
      /// in 2D, with that value, by path ("Contact/Obstacle 1/Centre" ->
      /// "0; 0"): a restart compares what they mean, not how they are
      /// spelled (Simulation::Parameters::physics).
      std::map<std::string, std::string> resolved_defaults;

      static void
      declare_parameters(ParameterHandler &prm);
      /// Read and check; throws InputError naming the entry.
      void
      parse_parameters(ParameterHandler &prm, const unsigned int dim);

      bool
      enabled() const
      {
        return n_obstacles > 0 || self_contact || n_surface_obstacles > 0;
      }

      /// Whether the surface barrier (SelfContactTerm) is needed: self-
      /// contact, or a surface obstacle.
      bool
      surface_contact() const
      {
        return self_contact || n_surface_obstacles > 0;
      }

      /// Whether an obstacle, or self-contact, has a friction coefficient
      /// above 0.
      bool
      friction() const
      {
        for (const auto &o : obstacles)
          if (o.friction > 0.)
            return true;
        for (const auto &o : surface_obstacles)
          if (o.friction > 0.)
            return true;
        bool by_material = false;
        for (const auto &[ids, mu] : material_friction)
          by_material = by_material || mu > 0.;
        return self_contact &&
               (self_friction > 0. || body_friction > 0. || by_material);
      }

      /// The obstacles for the simulation: shapes checked, motions compiled
      /// (throws InputError naming the entry).
      template <int dim>
      std::vector<Obstacle<dim>>
      make_obstacles() const;

      /// The surface obstacles: files read, motions compiled (throws
      /// InputError naming the entry).
      template <int dim>
      std::vector<SurfaceObstacle<dim>>
      make_surface_obstacles() const;
    };
  } // namespace Contact
} // namespace InvertibleElasticity

#endif
