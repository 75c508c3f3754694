#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/expressions.h>
#include <invertible_elasticity/solid/solid_parameters.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>

namespace InvertibleElasticity
{
  namespace Solid
  {
    void
    FiniteElementParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      prm.declare_entry("Polynomial degree",
                        "1",
                        Patterns::Integer(1, 2),
                        "Degree of the Lagrange elements: FE_Q on "
                        "quadrilaterals/hexahedra, FE_SimplexP on "
                        "triangles/tetrahedra.");
      prm.declare_entry("Quadrature points",
                        "0",
                        Patterns::Integer(0, 6),
                        "Gauss points per direction (tensor-product "
                        "cells) or the QGaussSimplex order, for every "
                        "term; 0 chooses degree + 1, and one point for "
                        "the stored energy of linear simplices (constant "
                        "on a cell).");
      prm.declare_entry(
        "Cell cache (MiB)",
        "2048",
        Patterns::Double(0.),
        "Memory per rank for the cells' reference data that the assembly "
        "keeps between calls (shape-function gradients and JxW at the "
        "quadrature points, the positions of the cell matrices in the "
        "sparse matrix): about 4.3 kB per Q1 hexahedron, 1 kB per P1 "
        "tetrahedron, 43 kB per Q2 hexahedron in 3D. Above it the data are "
        "evaluated anew on every assembly (the results are the same); 0 "
        "never keeps them.");
      prm.declare_entry(
        "Threads",
        "1",
        Patterns::Integer(0, 1024),
        "Threads per MPI rank for the assembly's loop over the cells, the "
        "contact points' gaps and the feasible step; 0: the cores of the "
        "node divided among its ranks. The assembly's sums are the same "
        "bit for bit (the cells' shares are added in their order, the "
        "contact points' in theirs), but other parts of deal.II then run "
        "on threads too "
        "and change the round-off (a bar's zero reactions: 1e-13 N "
        "instead of 4e-13 N). The environment variable DEAL_II_NUM_THREADS "
        "bounds it.");
      prm.declare_entry(
        "Quadrature rule",
        "gauss",
        Patterns::Selection("gauss|gauss lobatto"),
        "gauss: QGauss (tensor-product cells) or QGaussSimplex; gauss "
        "lobatto: QGaussLobatto, tensor-product cells only, whose points "
        "include the vertices, so that the energy sees an element folded "
        "at a corner (a negative Jacobian at a vertex, which Gauss points "
        "inside the cell may miss); with degree + 1 points per direction "
        "(the default) it is the nodal rule, 2 points for degree 1.");
      prm.leave_subsection();
    }



    void
    FiniteElementParameters::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Finite element");
      degree            = prm.get_integer("Polynomial degree");
      quadrature_points = prm.get_integer("Quadrature points");
      gauss_lobatto     = (prm.get("Quadrature rule") == "gauss lobatto");
      cell_cache_mib    = prm.get_double("Cell cache (MiB)");
      threads           = prm.get_integer("Threads");
      prm.leave_subsection();
    }



    std::vector<std::string>
    FiniteElementParameters::free_on_restart()
    {
      return {"Finite element/Cell cache (MiB)", "Finite element/Threads"};
    }



    void
    BoundaryParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      {
        prm.declare_entry(
          "Rigid body constraint",
          "auto",
          Patterns::Selection("auto|on|off"),
          "on: hold the mean translation and the mean linearized rotation of "
          "the displacement at their initial values (a penalty that vanishes "
          "at the solution), so that a body with no Dirichlet boundary has a "
          "unique equilibrium; auto: on exactly when no Dirichlet boundary "
          "is given.");
        for (unsigned int k = 1; k <= max_dirichlet_boundaries; ++k)
          {
            prm.enter_subsection("Dirichlet " + std::to_string(k));
            declare_id_list(prm,
                            "Boundary ids",
                            "Boundary ids on which the displacement is "
                            "prescribed; empty (and no Vertices): the "
                            "subsection is unused.");
            prm.declare_entry(
              "Vertices",
              "",
              Patterns::Anything(),
              "Points at mesh vertices (dim coordinates in m each, points "
              "separated by ';', e.g. '0, 0, 1; 1, 0, 0') whose displacement "
              "is prescribed as well: a pulled vertex or a point support. "
              "Each point must be a vertex of the mesh (within 1e-6 of the "
              "body's size); a vertex condition replaces a boundary "
              "condition of the same component at that vertex.");
            prm.declare_entry("Components",
                              "x, y, z",
                              Patterns::MultipleSelection("x|y|z"),
                              "The prescribed components (z only in 3D).");
            prm.declare_entry("Displacement",
                              "0; 0; 0",
                              Patterns::Anything(),
                              "The displacement in m: dim muParser "
                              "expressions of the reference coordinates x, "
                              "y, (z) in m and the time t, separated by ';'. "
                              "A rotating boundary: e.g. "
                              "'0; y*(cos(t)-1)-z*sin(t); y*sin(t)+z*(cos(t)-"
                              "1)'.");
            prm.leave_subsection();
          }
        for (unsigned int k = 1; k <= max_traction_boundaries; ++k)
          {
            prm.enter_subsection("Traction " + std::to_string(k));
            declare_id_list(prm,
                            "Boundary ids",
                            "Boundary ids that carry this traction; empty: "
                            "the subsection is unused.");
            prm.declare_entry("Traction",
                              "0; 0; 0",
                              Patterns::Anything(),
                              "Nominal traction (force per reference area, "
                              "Pa, a dead load): dim expressions of x, y, "
                              "(z), t separated by ';'.");
            prm.leave_subsection();
          }
      }
      prm.leave_subsection();
    }



    void
    BoundaryParameters::parse_parameters(ParameterHandler  &prm,
                                         const unsigned int dim)
    {
      prm.enter_subsection("Boundary conditions");
      dirichlet.clear();
      traction.clear();
      {
        const std::string rigid = prm.get("Rigid body constraint");
        if (rigid != "auto" && rigid != "on" && rigid != "off")
          throw InputError("Boundary conditions/Rigid body constraint: "
                           "unknown value '" +
                           rigid + "'.");
        rigid_body_constraint =
          (rigid == "on" ? RigidBodyConstraint::on :
                           (rigid == "off" ? RigidBodyConstraint::off :
                                             RigidBodyConstraint::automatic));
      }
      for (unsigned int k = 1; k <= max_dirichlet_boundaries; ++k)
        {
          const std::string section = "Dirichlet " + std::to_string(k);
          prm.enter_subsection(section);
          const std::string prefix = "Boundary conditions/" + section + "/";
          DirichletBoundary d;
          d.section = section;
          d.boundary_ids =
            parse_id_list(prm.get("Boundary ids"), prefix + "Boundary ids");
          for (const auto &point :
               Utilities::split_string_list(prm.get("Vertices"), ';'))
            {
              const auto values = parse_point(point, dim, prefix + "Vertices");
              for (const double x : values)
                if (!std::isfinite(x))
                  throw InputError(prefix + "Vertices: '" + point +
                                   "' is not a finite point.");
              if (std::find(d.vertices.begin(), d.vertices.end(), values) !=
                  d.vertices.end())
                throw InputError(prefix + "Vertices: '" + point +
                                 "' is listed twice.");
              d.vertices.push_back(values);
            }
          if (!d.boundary_ids.empty() || !d.vertices.empty())
            {
              d.components.assign(dim, false);
              std::string components = prm.get("Components");
              // The default names z, which a 2D problem does not have.
              if (dim == 2 && components == "x, y, z")
                components = "x, y";
              for (const auto &c :
                   Utilities::split_string_list(components, ','))
                {
                  if (c != "x" && c != "y" && c != "z")
                    throw InputError(prefix + "Components: '" + c +
                                     "' is not one of x, y, z.");
                  const unsigned int i = c[0] - 'x';
                  if (i >= dim)
                    throw InputError(prefix + "Components: '" + c +
                                     "' is not a component in 2D.");
                  if (d.components[i])
                    throw InputError(prefix + "Components: '" + c +
                                     "' is listed twice.");
                  d.components[i] = true;
                }
              // One boundary id in two Dirichlet subsections would let the
              // first one win silently where their components overlap.
              for (const auto &other : dirichlet)
                for (const auto id : d.boundary_ids)
                  if (std::find(other.boundary_ids.begin(),
                                other.boundary_ids.end(),
                                id) != other.boundary_ids.end())
                    for (unsigned int i = 0; i < dim; ++i)
                      if (d.components[i] && other.components[i])
                        throw InputError(
                          prefix + "Boundary ids: id " + std::to_string(id) +
                          " with component " + std::string(1, "xyz"[i]) +
                          " is already prescribed by Boundary conditions/" +
                          other.section +
                          "; prescribe each component of a "
                          "boundary in one subsection.");
              if (std::find(d.components.begin(), d.components.end(), true) ==
                  d.components.end())
                throw InputError(prefix + "Components: none given.");
              d.displacement = get_vector_expression(prm,
                                                     "Displacement",
                                                     dim,
                                                     prefix + "Displacement");
              dirichlet.push_back(d);
            }
          else
            // An unused subsection's expression is checked too: a typo
            // would otherwise surface only when the subsection is used.
            get_vector_expression(prm,
                                  "Displacement",
                                  dim,
                                  prefix + "Displacement");
          prm.leave_subsection();
        }
      for (unsigned int k = 1; k <= max_traction_boundaries; ++k)
        {
          const std::string section = "Traction " + std::to_string(k);
          prm.enter_subsection(section);
          const std::string prefix = "Boundary conditions/" + section + "/";
          TractionBoundary  t;
          t.section = section;
          t.boundary_ids =
            parse_id_list(prm.get("Boundary ids"), prefix + "Boundary ids");
          if (!t.boundary_ids.empty())
            {
              t.traction = get_vector_expression(prm,
                                                 "Traction",
                                                 dim,
                                                 prefix + "Traction");
              traction.push_back(t);
            }
          else
            get_vector_expression(prm, "Traction", dim, prefix + "Traction");
          prm.leave_subsection();
        }
      prm.leave_subsection();
    }



    void
    LoadingParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      {
        prm.declare_entry("Gravity",
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 2, 3),
                          "The acceleration of gravity g in m/s^2 (dim "
                          "numbers, e.g. 0, 0, -9.81): the body force "
                          "density g of every material, added to Body "
                          "force, in every scheme; with Mass matrix = "
                          "lumped its load is the nodal M g (a free body "
                          "falls rigidly for every element).");
        prm.declare_entry("Body force",
                          "0; 0; 0",
                          Patterns::Anything(),
                          "Body force per reference volume in N/m^3 (a dead "
                          "load, not proportional to the density: always "
                          "the consistent load): dim expressions of x, y, "
                          "(z), t.");
      }
      prm.leave_subsection();
    }



    void
    LoadingParameters::parse_parameters(ParameterHandler  &prm,
                                        const unsigned int dim)
    {
      prm.enter_subsection("Loading");
      {
        std::string text = prm.get("Gravity");
        if (dim == 2 && text == "0, 0, 0")
          text = "0, 0";
        gravity = parse_numbers(text, "Loading/Gravity");
        if (gravity.size() != dim)
          throw InputError("Loading/Gravity: needs " + std::to_string(dim) +
                           " numbers, got '" + text + "'.");
        for (const double g : gravity)
          if (!std::isfinite(g))
            throw InputError("Loading/Gravity: not a finite number in '" +
                             text + "'.");
      }
      body_force =
        get_vector_expression(prm, "Body force", dim, "Loading/Body force");
      prm.leave_subsection();
    }



    void
    InitialStateParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Initial state");
      {
        prm.declare_entry("Type",
                          "rest",
                          Patterns::Selection(
                            "rest|displacement|collapsed|scattered"),
                          "rest: zero displacement; displacement: the "
                          "expression of entry Displacement; collapsed: every "
                          "node moved to Collapse point; scattered: every "
                          "node moved to a random point of the scatter box "
                          "(the same in serial and parallel for a seed). "
                          "Dirichlet boundaries take their prescribed values "
                          "in every case.");
        prm.declare_entry("Displacement",
                          "0; 0; 0",
                          Patterns::Anything(),
                          "Initial displacement in m: dim expressions of x, "
                          "y, (z) (t = 0).");
        prm.declare_entry("Velocity",
                          "",
                          Patterns::Anything(),
                          "Initial velocity in m/s (dynamic schemes): dim "
                          "expressions of x, y, (z) separated by ';'; empty: "
                          "at rest. Dirichlet boundaries take the rate of "
                          "their prescribed values.");
        prm.declare_entry(
          "Velocity by material ids",
          "",
          Patterns::Anything(),
          "Initial velocities of the bodies by their cells' material ids "
          "(dynamic schemes), 'id: vx, vy(, vz); ...' in m/s: the nodes of "
          "a listed id's cells start with its velocity, in place of "
          "Velocity's expression (a node shared by cells of several listed "
          "ids takes the largest id's); every listed id must be a cell's. "
          "Dirichlet boundaries take the rate of their prescribed values.");
        prm.declare_entry("Collapse point",
                          "0, 0, 0",
                          Patterns::List(Patterns::Double(), 2, 3),
                          "The point (m) every node is moved to by Type = "
                          "collapsed.");
        prm.declare_entry("Scatter lower corner",
                          "",
                          Patterns::List(Patterns::Double(), 0, 3),
                          "Lower corner (m) of the scatter box; empty: the "
                          "mesh's bounding box.");
        prm.declare_entry("Scatter upper corner",
                          "",
                          Patterns::List(Patterns::Double(), 0, 3),
                          "Upper corner (m) of the scatter box; empty: the "
                          "mesh's bounding box.");
        prm.declare_entry("Random seed",
                          "1",
                          Patterns::Integer(0),
                          "Seed of the scattered positions.");
      }
      prm.leave_subsection();
    }



    void
    InitialStateParameters::parse_parameters(ParameterHandler  &prm,
                                             const unsigned int dim)
    {
      prm.enter_subsection("Initial state");
      {
        type = parse_selection<InitialStateType>(
          prm.get("Type"),
          {{"rest", InitialStateType::rest},
           {"displacement", InitialStateType::displacement},
           {"collapsed", InitialStateType::collapsed},
           {"scattered", InitialStateType::scattered}},
          "Initial state/Type");
      }
      displacement =
        get_vector_expression(prm,
                              "Displacement",
                              dim,
                              "Initial state/Displacement",
                              type == InitialStateType::displacement);
      velocity = prm.get("Velocity");
      if (!velocity.empty())
        {
          check_vector_expression(velocity, dim, "Initial state/Velocity");
        }
      velocity_by_material.clear();
      {
        const std::string entry = "Initial state/Velocity by material ids";
        for_each_material_id_item(
          prm.get("Velocity by material ids"),
          1,
          dim,
          entry,
          std::string("'id: ") + (dim == 2 ? "vx, vy" : "vx, vy, vz") +
            "' (a material id, " + std::to_string(dim) +
            " velocity components)",
          [&](const MaterialIdItem &item) {
            for (const double c : item.values)
              if (!std::isfinite(c))
                throw InputError(entry + ": '" + item.text +
                                 "' has a velocity that is not finite.");
            if (!velocity_by_material.emplace(item.ids[0], item.values).second)
              throw InputError(entry + ": material id " +
                               std::to_string(item.ids[0]) +
                               " is given twice.");
          });
      }
      collapse_point          = parse_point(prm.get("Collapse point"),
                                   dim,
                                   "Initial state/Collapse point");
      const std::string lower = prm.get("Scatter lower corner");
      const std::string upper = prm.get("Scatter upper corner");
      if (lower.empty() != upper.empty())
        throw InputError("Initial state/Scatter upper corner: give both "
                         "corners or neither.");
      scatter_lower.clear();
      scatter_upper.clear();
      if (!lower.empty())
        {
          scatter_lower =
            parse_point(lower, dim, "Initial state/Scatter lower corner");
          scatter_upper =
            parse_point(upper, dim, "Initial state/Scatter upper corner");
          for (unsigned int i = 0; i < dim; ++i)
            if (!(scatter_upper[i] > scatter_lower[i]))
              throw InputError("Initial state/Scatter upper corner: must "
                               "exceed the lower corner in every coordinate.");
        }
      seed = prm.get_integer("Random seed");
      prm.leave_subsection();
    }



    void
    SolidParameters::declare_parameters(ParameterHandler &prm)
    {
      prm.declare_entry("Dimension",
                        "3",
                        Patterns::Integer(2, 3),
                        "Spatial dimension of the problem: 2 or 3.");
      Mesh::MeshParameters::declare_parameters(prm);
      Material::MaterialAssignment::declare_parameters(prm);
      FiniteElementParameters::declare_parameters(prm);
      BoundaryParameters::declare_parameters(prm);
      LoadingParameters::declare_parameters(prm);
      InitialStateParameters::declare_parameters(prm);
    }



    void
    SolidParameters::parse_parameters(ParameterHandler &prm)
    {
      dimension = prm.get_integer("Dimension");
      mesh.parse_parameters(prm, dimension);
      finite_element.parse_parameters(prm);
      materials.parse_parameters(prm);
      boundary.parse_parameters(prm, dimension);
      loading.parse_parameters(prm, dimension);
      initial_state.parse_parameters(prm, dimension);
    }
  } // namespace Solid
} // namespace InvertibleElasticity
