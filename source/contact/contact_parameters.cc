#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>
#include <invertible_elasticity/contact/contact_parameters.h>

#include <deal.II/base/function_parser.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  namespace Contact
  {
    namespace
    {
      /// An obstacle's rigid motion (Centre, Rotation axis, Rotation angle:
      /// read_motion) and its Friction coefficient, the same entries for
      /// an analytic and a surface obstacle; @p centre_note ends the
      /// Centre's text, @p friction_between and @p friction_note name the
      /// surface and end the coefficient's.
      void
      declare_motion_entries(ParameterHandler  &prm,
                             const std::string &centre_note,
                             const std::string &friction_between,
                             const std::string &friction_note)
      {
        prm.declare_entry("Centre",
                          "0; 0; 0",
                          Patterns::Anything(),
                          "The frame's origin as expressions of t, "
                          "separated by ';' (m; the default stands for "
                          "0; 0 in 2D)" +
                            centre_note);
        prm.declare_entry("Rotation axis",
                          "0, 0, 1",
                          Patterns::List(Patterns::Double(), 3, 3),
                          "3D: the axis the frame turns about (in 2D "
                          "always z).");
        prm.declare_entry("Rotation angle",
                          "0",
                          Patterns::Anything(),
                          "The frame's angle about the axis as an "
                          "expression of t (radians).");
        prm.declare_entry("Friction coefficient",
                          "0",
                          Patterns::Double(0),
                          "Coulomb's mu between the body and this " +
                            friction_between +
                            " (0: frictionless): lagged, smoothed "
                            "friction" +
                            friction_note);
      }
    } // namespace



    void
    ContactParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Contact");
      prm.declare_entry(
        "Number of obstacles",
        "0",
        Patterns::Integer(0, max_obstacles),
        "Rigid obstacles (subsections Obstacle 1 .. Obstacle n) that the "
        "body's boundary may touch but not cross: the barrier energy of "
        "Incremental Potential Contact (Li et al. 2020) on the boundary "
        "nodes, with a line search that never lets a node reach an "
        "obstacle. 0: no contact. Needs an energy: Nonlinear solver/Method "
        "= newton, a Scheme other than ida, an Extension other than ife.");
      prm.declare_entry(
        "Self contact",
        "false",
        Patterns::Bool(),
        "true: the body's boundary (the faces of Boundary ids) may touch "
        "itself and the mesh's other bodies but not cross them: IPC's "
        "barrier between its primitives (point-triangle and edge-edge "
        "pairs in 3D, point-segment pairs in 2D, those that share a vertex "
        "left out) with the same kappa, d_hat and adaptive kappa as the "
        "obstacles, and additive continuous collision detection in the "
        "line search. Works with or without obstacles; needs what the "
        "obstacles need. The rest shape must be clear of itself by d_hat.");
      prm.declare_entry(
        "Self friction coefficient",
        "0",
        Patterns::Double(0),
        "Coulomb's mu between two parts of one body's surface that touch "
        "(Self contact): lagged, smoothed friction on the primitive pairs "
        "(IPC, Li et al. 2020, Sec. 5) with the obstacles' Friction "
        "smoothing velocity, iterations and tolerance. A body is a "
        "connected part of the mesh. Needs Self contact = true.");
      prm.declare_entry(
        "Body-body friction coefficient",
        "0",
        Patterns::Double(0),
        "Coulomb's mu between the surfaces of two different bodies of the "
        "mesh (its connected parts) that touch, as Self friction "
        "coefficient. Needs Self contact = true.");
      prm.declare_entry(
        "Friction by material ids",
        "",
        Patterns::Anything(),
        "Coulomb's mu of self-contact between the surfaces of two material "
        "ids, before Self friction coefficient and Body-body friction "
        "coefficient: entries 'a, b: mu' separated by ';' (the pair a, b "
        "either way round; a vertex at an interface of materials takes the "
        "smallest id). Needs Self contact = true. Empty: none.");
      prm.declare_entry(
        "Barrier stiffness",
        "0",
        Patterns::Double(0),
        "kappa (Pa): the barrier energy of a boundary node of area w at gap "
        "g < d_hat is w kappa d_hat b(g / d_hat), b(s) = -(s - 1)^2 ln s, "
        "so its pressure is about kappa d_hat / g near contact. 0: the "
        "largest Young's modulus of the body.");
      prm.declare_entry(
        "Adaptive barrier stiffness",
        "false",
        Patterns::Bool(),
        "true: kappa doubles after a step whose smallest gap is below "
        "Adaptive gap fraction times d_hat and smaller than after the step "
        "before (the update of Incremental Potential Contact, Li et al. "
        "2020, Sec. 4.3, once per step), up to Maximum barrier stiffness: "
        "points pressed ever closer to an obstacle are pushed back before "
        "their gaps reach round-off. The barrier energy the doubling adds "
        "at the step's state counts as work in the energy balance.");
      prm.declare_entry("Adaptive gap fraction",
                        "0.01",
                        Patterns::Double(0, 1),
                        "The share of d_hat below which a shrinking "
                        "smallest gap doubles kappa, in (0, 1).");
      prm.declare_entry("Maximum barrier stiffness",
                        "0",
                        Patterns::Double(0),
                        "The largest kappa (Pa) of Adaptive barrier "
                        "stiffness; 0: 1e4 times the initial kappa. At "
                        "least the initial kappa.");
      prm.declare_entry("Activation distance",
                        "0",
                        Patterns::Double(0),
                        "d_hat (m): the gap below which the barrier acts "
                        "(the gap of a node at rest on an obstacle lies in "
                        "(0, d_hat)). 0: 1e-2 of the mean cell size.");
      prm.declare_entry("Step fraction",
                        "0.9",
                        Patterns::Double(0, 1),
                        "The share of its gap a boundary node may close in "
                        "one Newton step (the line search starts at the "
                        "largest such step), in (0, 1).");
      prm.declare_entry(
        "Friction smoothing velocity",
        "1e-3",
        Patterns::Double(0),
        "eps_v (m/s): friction is Coulomb's above this slip velocity and "
        "smoothed to zero below it (IPC's mollifier f0 on the slip of a "
        "step, eps_v times the step; in static load steps the step's "
        "length in t). Must be positive.");
      prm.declare_entry(
        "Friction iterations",
        "1",
        Patterns::Integer(1, 100),
        "The lagging loop of friction: after a step converged, its normal "
        "forces and normals are taken again at its solution (nodes that "
        "touched during the step gain friction) and the step is solved "
        "again, at most this many solves in all, until the normal forces "
        "change by less than Friction tolerance. 1: the forces of the "
        "step's start only.");
      prm.declare_entry("Friction tolerance",
                        "1e-2",
                        Patterns::Double(0),
                        "The lagging loop stops when no normal force "
                        "changes by more than this share of the largest "
                        "(self-contact's pairs: the sum of their mu lambda "
                        "at a vertex).");
      declare_id_list(prm,
                      "Boundary ids",
                      "The boundary ids whose nodes touch the obstacles; "
                      "empty: the whole boundary.");
      for (unsigned int k = 1; k <= max_obstacles; ++k)
        {
          prm.enter_subsection("Obstacle " + std::to_string(k));
          prm.declare_entry(
            "Shape",
            "half-space",
            Patterns::Selection(ShapeRegistry::selection_pattern()),
            "In the obstacle's frame, whose z axis (y in 2D) is the "
            "shape's axis, where rho is the distance from it: " +
              ShapeRegistry::documentation() +
              " In 2D the section through the axis (a disc, a rectangle, "
              "two walls, two discs), except the gear: its profile in the "
              "plane. Each shape uses its own size entries; setting one it "
              "does not use is an error.");
          prm.declare_entry("Side",
                            "outside",
                            Patterns::Selection("outside|inside"),
                            "Where the body is: outside of the shape, or "
                            "inside it (a body in a spherical shell).");
          for (const SizeEntry &size : ShapeRegistry::all_size_entries())
            prm.declare_entry(size.name,
                              size.default_value,
                              *size.pattern,
                              size.documentation);
          prm.declare_entry("Axis",
                            "0, 0, 1",
                            Patterns::List(Patterns::Double(), 2, 3),
                            "The direction of the shape's axis (its frame's "
                            "z, y in 2D) in the world at rotation angle 0 "
                            "(dim values; the default stands for 0, 1 in "
                            "2D): 1, 0, 0 lays a cylinder along x. The "
                            "motion turns the frame from there.");
          declare_motion_entries(prm,
                                 ".",
                                 "obstacle",
                                 ", the normal force and direction of each "
                                 "node taken at the start of the step.");
          prm.leave_subsection();
        }
      prm.declare_entry(
        "Number of surface obstacles",
        "0",
        Patterns::Integer(0, max_surface_obstacles),
        "Rigid obstacles given by a triangulated surface (subsections "
        "Surface obstacle 1 .. n): a user's part from an STL or Gmsh file, "
        "moved by a prescribed rigid motion. Its faces, edges and vertices "
        "join the body's collision surface (the barrier and CCD of Self "
        "contact, with the same kappa and d_hat), so that no vertex, edge "
        "or face of it passes into the body, nor the body into it; without "
        "Self contact only the pairs with a surface obstacle are kept. "
        "Needs what the obstacles need.");
      for (unsigned int k = 1; k <= max_surface_obstacles; ++k)
        {
          prm.enter_subsection("Surface obstacle " + std::to_string(k));
          prm.declare_entry("Surface file",
                            "",
                            Patterns::Anything(),
                            "The surface: an STL file (.stl, ASCII or "
                            "binary; 3D), or a Gmsh file (.msh, text) of "
                            "triangles and quadrilaterals in 3D, of lines "
                            "in 2D. Its coordinates are the frame's; it "
                            "need not be closed.");
          declare_motion_entries(prm,
                                 ": the file's point y is at Centre + R(t) y.",
                                 "surface",
                                 " on its pairs, as Self friction "
                                 "coefficient.");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }



    namespace
    {
      /// The rotation by @p angle about the unit @p axis, by Rodrigues'
      /// formula R = I + sin K + (1 - cos) K^2, K the cross product with
      /// the axis.
      Tensor<2, 3>
      rodrigues(const Tensor<1, 3> &axis, const double angle)
      {
        Tensor<2, 3> K;
        K[0][1]        = -axis[2];
        K[0][2]        = axis[1];
        K[1][0]        = axis[2];
        K[1][2]        = -axis[0];
        K[2][0]        = -axis[1];
        K[2][1]        = axis[0];
        Tensor<2, 3> R = unit_symmetric_tensor<3>();
        R += std::sin(angle) * K + (1. - std::cos(angle)) * (K * K);
        return R;
      }



      std::vector<double>
      parse_list(const std::string &text)
      {
        std::vector<double> values;
        for (const auto &item : Utilities::split_string_list(text, ','))
          values.push_back(Utilities::string_to_double(item));
        return values;
      }

      /// Compile @p expression (n components separated by ';') as functions
      /// of t; throws InputError naming @p entry.
      std::unique_ptr<FunctionParser<1>>
      compile(const std::string &expression,
              const unsigned int n,
              const std::string &entry)
      {
        const auto parts = split_vector_expression(expression, n, entry);
        auto       f     = std::make_unique<FunctionParser<1>>(n);
        // muParser's report of a syntax error goes to std::cerr before
        // deal.II throws; the error is reported on one line.
        CaptureStandardError quiet;
        try
          {
            f->initialize("t", parts, expression_constants());
            // A first evaluation finds unknown names muParser reports late.
            for (unsigned int c = 0; c < n; ++c)
              (void)f->value(Point<1>(0.), c);
          }
        catch (const std::exception &)
          {
            throw InputError(entry + ": '" + expression +
                             "' is not an expression of t (with the "
                             "constant pi).");
          }
        return f;
      }



      /// The rotation that turns the frame's last axis e onto the unit
      /// @p shape_axis a: about e x a by the angle between them (by pi
      /// about the first axis when a = -e).
      Tensor<2, 3>
      axis_rotation(const std::vector<double> &shape_axis,
                    const unsigned int         dim)
      {
        Tensor<1, 3> a, e;
        for (unsigned int i = 0; i < dim; ++i)
          a[i] = shape_axis[i];
        a /= a.norm();
        e[dim - 1]           = 1.;
        const Tensor<1, 3> w = cross_product_3d(e, a);
        const double       s = w.norm(), c = e * a;
        Tensor<1, 3>       u;
        if (s > 1e-14)
          u = w / s;
        else
          u[dim == 3 ? 0 : 2] = 1.;
        return rodrigues(u, std::atan2(s, c));
      }



      /// The motion t -> (c(t), R(t) Q) of the expressions @p centre and
      /// @p angle about @p rotation_axis (3D; z in 2D), @p name's entries
      /// named in its messages; throws InputError where an expression
      /// does not compile. @p moving: whether either depends on t.
      template <int dim>
      std::function<Placement<dim>(const double)>
      make_motion(const std::string         &centre_text,
                  const std::string         &angle_text,
                  const std::vector<double> &rotation_axis,
                  const Tensor<2, 3>        &Q,
                  const std::string         &name,
                  bool                      *moving = nullptr)
      {
        std::shared_ptr<FunctionParser<1>> centre =
          compile(centre_text, dim, name + "/Centre");
        std::shared_ptr<FunctionParser<1>> angle =
          compile(angle_text, 1, name + "/Rotation angle");
        Tensor<1, 3> axis;
        if (dim == 3)
          for (unsigned int i = 0; i < 3; ++i)
            axis[i] =
              rotation_axis[i] /
              std::hypot(rotation_axis[0], rotation_axis[1], rotation_axis[2]);
        else
          axis[2] = 1.;
        const auto motion = [centre, angle, axis, Q, name](const double t) {
          Placement<dim> p;
          for (unsigned int i = 0; i < dim; ++i)
            p.centre[i] = centre->value(Point<1>(t), i);
          const double theta  = angle->value(Point<1>(t), 0);
          bool         finite = std::isfinite(theta);
          for (unsigned int i = 0; i < dim; ++i)
            finite = finite && std::isfinite(p.centre[i]);
          if (!finite)
            {
              std::ostringstream text;
              text << name << ": the motion is not finite at t = " << t << ".";
              throw InputError(text.str());
            }
          const Tensor<2, 3> R = rodrigues(axis, theta) * Q;
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int j = 0; j < dim; ++j)
              p.rotation[i][j] = R[i][j];
          return p;
        };
        if (moving != nullptr)
          {
            // Whether the motion may depend on t: an expression without
            // the letter t is constant (with one, "sqrt(2)" say, it is
            // taken for moving: only the sweep's work is wasted).
            *moving = centre_text.find('t') != std::string::npos ||
                      angle_text.find('t') != std::string::npos;
          }
        return motion;
      }
    } // namespace



    void
    ContactParameters::parse_parameters(ParameterHandler  &prm,
                                        const unsigned int dim)
    {
      prm.enter_subsection("Contact");
      n_obstacles   = prm.get_integer("Number of obstacles");
      self_contact  = prm.get_bool("Self contact");
      self_friction = prm.get_double("Self friction coefficient");
      body_friction = prm.get_double("Body-body friction coefficient");
      for (const auto &[entry, value] :
           {std::make_pair("Self friction coefficient", self_friction),
            std::make_pair("Body-body friction coefficient", body_friction)})
        {
          if (!std::isfinite(value))
            throw InputError(std::string("Contact/") + entry +
                             ": must be finite.");
          if (value > 0. && !self_contact)
            throw InputError(std::string("Contact/") + entry +
                             ": friction between surfaces needs their "
                             "contact: set Contact/Self contact = true, or "
                             "the coefficient to 0.");
        }
      material_friction.clear();
      const std::string friction_entry = "Contact/Friction by material ids";
      for_each_material_id_item(
        prm.get("Friction by material ids"),
        2,
        1,
        friction_entry,
        "'a, b: mu' (two material ids, a coefficient)",
        [&](const MaterialIdItem &item) {
          const std::string &entry = friction_entry;
          const auto        &mu    = item.values;
          if (!(mu[0] >= 0.) || !std::isfinite(mu[0]))
            throw InputError(entry + ": '" + item.text +
                             "' needs a finite coefficient >= 0.");
          const std::pair<unsigned int, unsigned int> key =
            std::minmax(item.ids[0], item.ids[1]);
          if (material_friction.count(key) > 0)
            throw InputError(entry + ": the pair " + std::to_string(key.first) +
                             ", " + std::to_string(key.second) +
                             " is given twice.");
          material_friction[key] = mu[0];
          if (mu[0] > 0. && !self_contact)
            throw InputError(entry + ": friction between surfaces needs "
                                     "their contact: set Contact/Self contact "
                                     "= true, or leave the entry empty.");
        });
      barrier_stiffness         = prm.get_double("Barrier stiffness");
      activation_distance       = prm.get_double("Activation distance");
      adaptive_stiffness        = prm.get_bool("Adaptive barrier stiffness");
      adaptive_gap_fraction     = prm.get_double("Adaptive gap fraction");
      maximum_barrier_stiffness = prm.get_double("Maximum barrier stiffness");
      if (!(adaptive_gap_fraction > 0. && adaptive_gap_fraction < 1.))
        throw InputError("Contact/Adaptive gap fraction: must lie in (0, 1).");
      if (!std::isfinite(maximum_barrier_stiffness))
        throw InputError("Contact/Maximum barrier stiffness: must be "
                         "finite.");
      step_fraction       = prm.get_double("Step fraction");
      friction_velocity   = prm.get_double("Friction smoothing velocity");
      friction_iterations = prm.get_integer("Friction iterations");
      friction_tolerance  = prm.get_double("Friction tolerance");
      if (!std::isfinite(friction_tolerance))
        throw InputError("Contact/Friction tolerance: must be finite.");
      if (!(friction_velocity > 0.) || !std::isfinite(friction_velocity))
        throw InputError("Contact/Friction smoothing velocity: must be "
                         "positive and finite.");
      if (!(step_fraction > 0. && step_fraction < 1.))
        throw InputError("Contact/Step fraction: must lie in (0, 1).");
      if (!std::isfinite(barrier_stiffness))
        throw InputError("Contact/Barrier stiffness: must be finite.");
      if (!std::isfinite(activation_distance))
        throw InputError("Contact/Activation distance: must be finite.");
      boundary_ids =
        parse_id_list(prm.get("Boundary ids"), "Contact/Boundary ids");
      // The motion and friction entries an analytic obstacle and a surface
      // obstacle share, in the subsection @p name entered.
      const auto read_motion = [&](const std::string &name, auto &o) {
        o.centre = prm.get("Centre");
        if (dim == 2 && o.centre == "0; 0; 0")
          {
            o.centre                            = "0; 0";
            resolved_defaults[name + "/Centre"] = "0; 0";
          }
        o.axis     = parse_list(prm.get("Rotation axis"));
        o.angle    = prm.get("Rotation angle");
        o.friction = prm.get_double("Friction coefficient");
        if (!(o.friction <= 1e3))
          throw InputError(name + "/Friction coefficient: at most 1e3 "
                                  "(Coulomb's coefficients are of order 1).");
        if (dim == 3 && !(std::hypot(o.axis[0], o.axis[1], o.axis[2]) > 0.))
          throw InputError(name + "/Rotation axis: must not be zero.");
      };
      obstacles.clear();
      resolved_defaults.clear();
      for (unsigned int k = 1; k <= n_obstacles; ++k)
        {
          const std::string name = "Contact/Obstacle " + std::to_string(k);
          prm.enter_subsection("Obstacle " + std::to_string(k));
          ObstacleParameters o;
          o.shape           = prm.get("Shape");
          const auto shapes = ShapeRegistry::entries();
          if (std::none_of(shapes.begin(), shapes.end(), [&](const auto &e) {
                return e.name == o.shape;
              }))
            throw InputError(name + "/Shape: unknown shape '" + o.shape +
                             "' (" + ShapeRegistry::name_list() + ").");
          o.body_inside = (prm.get("Side") == "inside");
          // The shape's own sizes; one it does not use, set in the file
          // (its text not the declared default), is a mistake: refused,
          // naming it.
          {
            const std::vector<std::string> used =
              ShapeRegistry::size_entries(o.shape, dim);
            for (const SizeEntry &size : ShapeRegistry::all_size_entries())
              {
                const std::string text = prm.get(size.name);
                // A declared default that stands for another value in 2D
                // (compared by what it means on a restart, used or not).
                const bool resolved = dim == 2 && text == size.default_value &&
                                      size.default_2d != size.default_value;
                if (resolved)
                  resolved_defaults[name + "/" + size.name] = size.default_2d;
                if (std::find(used.begin(), used.end(), size.name) !=
                    used.end())
                  {
                    o.sizes[size.name] =
                      parse_list(resolved ? size.default_2d : text);
                    continue;
                  }
                if (text == size.default_value)
                  continue;
                std::string list;
                for (const std::string &u : used)
                  list += (list.empty() ? "" : ", ") + u;
                throw InputError(
                  name + "/" + size.name + ": a " + o.shape +
                  (dim == 2 ? " in 2D" : "") + " does not use it (" +
                  (list.empty() ? std::string("it has no sizes") :
                                  "its sizes: " + list) +
                  "); remove the entry or choose the Shape that has it.");
              }
          }
          o.shape_axis = parse_list(prm.get("Axis"));
          if (dim == 2 && prm.get("Axis") == "0, 0, 1")
            {
              o.shape_axis                      = {0., 1.};
              resolved_defaults[name + "/Axis"] = "0, 1";
            }
          if (o.shape_axis.size() != dim)
            throw InputError(name + "/Axis: needs " + std::to_string(dim) +
                             " values.");
          {
            // hypot: 1e200, 1e200, 1e200 is a direction too.
            const double length =
              dim == 2 ?
                std::hypot(o.shape_axis[0], o.shape_axis[1]) :
                std::hypot(o.shape_axis[0], o.shape_axis[1], o.shape_axis[2]);
            if (!(length > 0.) || !std::isfinite(length))
              throw InputError(name + "/Axis: must be finite and not zero.");
            for (double &a : o.shape_axis)
              a /= length;
          }
          read_motion(name, o);
          prm.leave_subsection();
          obstacles.push_back(o);
        }
      n_surface_obstacles = prm.get_integer("Number of surface obstacles");
      surface_obstacles.clear();
      for (unsigned int k = 1; k <= n_surface_obstacles; ++k)
        {
          const std::string name =
            "Contact/Surface obstacle " + std::to_string(k);
          prm.enter_subsection("Surface obstacle " + std::to_string(k));
          SurfaceObstacleParameters o;
          o.file = prm.get("Surface file");
          if (o.file.empty())
            throw InputError(name + "/Surface file: empty; name the "
                                    "surface's STL or Gmsh file.");
          read_motion(name, o);
          prm.leave_subsection();
          surface_obstacles.push_back(o);
        }
      prm.leave_subsection();
      // Check the shapes and compile the motions now, so that an error
      // names its entry before the mesh is built.
      if (dim == 2)
        (void)make_obstacles<2>();
      else
        (void)make_obstacles<3>();
      if (dim == 2)
        (void)make_surface_obstacles<2>();
      else
        (void)make_surface_obstacles<3>();
    }



    template <int dim>
    std::vector<Obstacle<dim>>
    ContactParameters::make_obstacles() const
    {
      std::vector<Obstacle<dim>> result;
      for (unsigned int k = 0; k < obstacles.size(); ++k)
        {
          const ObstacleParameters &o = obstacles[k];
          const std::string name = "Contact/Obstacle " + std::to_string(k + 1);
          ShapeSizes        sizes(name);
          for (const auto &[entry, values] : o.sizes)
            sizes.set(entry, values);
          const std::shared_ptr<const Shape<dim>> shape =
            ShapeRegistry::create<dim>(o.shape, sizes);
          const auto motion = make_motion<dim>(
            o.centre, o.angle, o.axis, axis_rotation(o.shape_axis, dim), name);
          result.emplace_back(shape, o.body_inside, motion);
        }
      return result;
    }



    template <int dim>
    std::vector<SurfaceObstacle<dim>>
    ContactParameters::make_surface_obstacles() const
    {
      std::vector<SurfaceObstacle<dim>> result;
      for (unsigned int k = 0; k < surface_obstacles.size(); ++k)
        {
          const SurfaceObstacleParameters &o = surface_obstacles[k];
          SurfaceObstacle<dim>             s;
          s.name     = "Contact/Surface obstacle " + std::to_string(k + 1);
          s.file     = o.file;
          s.motion   = make_motion<dim>(o.centre,
                                      o.angle,
                                      o.axis,
                                      unit_symmetric_tensor<3>(),
                                      s.name,
                                      &s.moving);
          s.friction = o.friction;
          read_surface_mesh<dim>(o.file,
                                 s.name + "/Surface file",
                                 s.points,
                                 s.faces);
          result.push_back(std::move(s));
        }
      return result;
    }



    template std::vector<SurfaceObstacle<2>>
    ContactParameters::make_surface_obstacles<2>() const;
    template std::vector<SurfaceObstacle<3>>
    ContactParameters::make_surface_obstacles<3>() const;
    template std::vector<Obstacle<2>>
    ContactParameters::make_obstacles<2>() const;
    template std::vector<Obstacle<3>>
    ContactParameters::make_obstacles<3>() const;
  } // namespace Contact
} // namespace InvertibleElasticity
