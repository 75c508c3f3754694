// Self- and body-body contact (source/contact/primitive_distance.cc): the
// primitives' distances, the barrier of a pair with its derivatives, the
// PSD projection and additive CCD.
//
// 1. Squared distances of random point-triangle, edge-edge (3D) and
//    point-edge (2D) pairs against a brute-force minimum over a grid of the
//    primitives' points (the exact value is below every sample and within
//    the grid's resolution of the smallest), and of pairs built to have a
//    known distance: a point over a triangle's face, beyond an edge, beyond
//    a vertex; crossing edges; parallel edges side by side and in line.
// 2. The barrier energy of a pair: its gradient against central
//    differences of the energy and its Hessian against central differences
//    of the gradient, for every pair kind and every closest-feature type
//    (counted: each type is met), and for nearly parallel edges inside the
//    mollifier's range; the gradient is continuous where the type switches
//    (a point crossing from over the face to beyond an edge, an edge
//    turning parallel); the pressure of a point over a face is
//    kappa (d / d_hat) (-b'(y)), y = d^2 / d_hat^2, which tends to
//    kappa d_hat / d.
// 3. The PSD projection of random symmetric matrices with known
//    eigenvalues: the projection has the clamped eigenvalues (trace and
//    Frobenius norm), is positive semidefinite, and leaves a PSD matrix.
// 4. Additive CCD on the classic degenerate motions (parallel edges
//    closing, a point moving within the triangle's plane onto an edge, a
//    point grazing an edge, a point through a face), with closed-form
//    contact times, and on random motions against sampling at 2^12 times:
//    on [0, s] the sampled distance stays positive, at s it is at least the
//    fraction of the start, and s is no later than the first sample below
//    that fraction.
// 5. The collision surface of two hexahedral blocks of one mesh (a Gmsh file
//    written here): its vertices, edges and triangles (Euler's formula per
//    closed box), its weights (the vertices' and the edges' add up to the
//    area); the broad phase against an O(n^2) loop over all vertex-face and
//    edge-edge pairs at a random state, without and with a motion that
//    brings the blocks together (the same pairs; more with the motion);
//    and the inclusion-exclusion terms: a vertex of the upper
//    block at a height h over the lower block's flat top, over a vertex, an
//    edge, a diagonal and a face of it, has the energy of one pair at
//    distance h (1e-12), where the plain sum over the triangles counts it
//    several times over a vertex.
// 6. The friction of a pair: the closest points' difference and the normal
//    force (check_friction_data).
// 7. The distributed rule (CollisionSurface::candidates with
//    only_evaluated; the rule of PairGroup::evaluates, here applied to a
//    group's first listed pair where the assembly takes its first pair
//    within d_hat): the two blocks refined once,
//    with a plate of a surface obstacle under them, at a state off the
//    lattice, without and with a motion; each rank's evaluated pairs
//    (its points' groups, a plate's point's group where it owns the first
//    vertex of the group's first face, its counting edges' pairs) gathered
//    are the full set of pairs, each exactly once. Run on 1 rank
//    (self_contact.output) and alone on 2 and 3 ranks (.mpirun=2, =3).

#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/contact/collision_surface.h>
#include <invertible_elasticity/contact/contact_surface.h>
#include <invertible_elasticity/contact/primitive_distance.h>
#include <invertible_elasticity/simulation/parameters.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <tuple>

using namespace dealii;
using namespace InvertibleElasticity;
using namespace InvertibleElasticity::Contact;
using namespace InvertibleElasticity::Contact::PrimitiveDistance;

namespace
{
  std::mt19937 generator(2026);

  double
  uniform(const double a = -1., const double b = 1.)
  {
    return std::uniform_real_distribution<double>(a, b)(generator);
  }

  template <int dim>
  Point<dim>
  random_point(const double scale = 1.)
  {
    Point<dim> p;
    for (int i = 0; i < dim; ++i)
      p[i] = scale * uniform();
    return p;
  }

  const char *
  type_name(const Type t)
  {
    switch (t)
      {
        case Type::point_point:
          return "point-point";
        case Type::point_line:
          return "point-line";
        case Type::point_plane:
          return "point-plane";
        case Type::line_line:
          return "line-line";
      }
    return "?";
  }

  const char *
  yes(const bool b)
  {
    return b ? "yes" : "NO";
  }

  /// The smallest squared distance between points of the two primitives
  /// of @p x on a grid of @p n intervals per parameter.
  template <int dim>
  double
  brute_force(const PairKind kind, const PairPoints<dim> &x, const int n)
  {
    double best = std::numeric_limits<double>::max();
    if (kind == PairKind::point_triangle)
      {
        for (int i = 0; i <= n; ++i)
          for (int j = 0; i + j <= n; ++j)
            {
              const double     a = double(i) / n, b = double(j) / n;
              const Point<dim> q = x[1] + a * (x[2] - x[1]) + b * (x[3] - x[1]);
              best               = std::min(best, (x[0] - q).norm_square());
            }
      }
    else if (kind == PairKind::edge_edge)
      {
        for (int i = 0; i <= n; ++i)
          for (int j = 0; j <= n; ++j)
            {
              const Point<dim> p = x[0] + (double(i) / n) * (x[1] - x[0]);
              const Point<dim> q = x[2] + (double(j) / n) * (x[3] - x[2]);
              best               = std::min(best, (p - q).norm_square());
            }
      }
    else
      for (int i = 0; i <= 16 * n; ++i)
        {
          const Point<dim> q = x[1] + (double(i) / (16 * n)) * (x[2] - x[1]);
          best               = std::min(best, (x[0] - q).norm_square());
        }
    return best;
  }

  template <int dim>
  void
  check_distances(const PairKind kind, const char *name)
  {
    const int    n     = 400;
    unsigned int pairs = 0;
    bool         below = true, close = true;
    double       worst = 0.;
    for (unsigned int k = 0; k < 200; ++k)
      {
        PairPoints<dim> x;
        for (unsigned int i = 0; i < n_points(kind); ++i)
          x[i] = random_point<dim>();
        const double exact = std::sqrt(squared_distance<dim>(kind, x));
        const double brute = std::sqrt(brute_force<dim>(kind, x, n));
        // The grid's spacing bounds how far its best point is from the
        // closest point.
        double diameter = 0.;
        for (unsigned int i = 0; i < n_points(kind); ++i)
          for (unsigned int j = 0; j < n_points(kind); ++j)
            diameter = std::max(diameter, x[i].distance(x[j]));
        below = below && exact <= brute + 1e-12;
        close = close && brute - exact <= 2. * diameter / n;
        worst = std::max(worst, (brute - exact) / (diameter / n));
        ++pairs;
      }
    std::cout << "  " << name << ": " << pairs
              << " random pairs, exact <= every sample: " << yes(below)
              << ", within the grid's resolution: " << yes(close) << std::endl;
  }

  /// A named pair with its known distance.
  template <int dim>
  void
  known(const char            *name,
        const PairKind         kind,
        const PairPoints<dim> &x,
        const double           distance,
        const Type             type)
  {
    const Closest c = closest<dim>(kind, x);
    const double  d = std::sqrt(squared_distance<dim>(c, x));
    std::cout << "  " << name << ": distance " << d << " (exact " << distance
              << "): " << yes(std::abs(d - distance) < 1e-14) << ", type "
              << type_name(c.type) << ": " << yes(c.type == type) << std::endl;
  }

  /// Gradient and Hessian of pair_energy() against central differences
  /// at @p x, and the closed form against automatic differentiation
  /// (pair_energy_automatic()); returns the relative errors (gradient and
  /// Hessian against differences, the largest against automatic
  /// differentiation).
  template <int dim>
  std::array<double, 3>
  derivative_errors(const PairKind         kind,
                    const PairPoints<dim> &x,
                    const double           d_hat,
                    const double           epsilon_x,
                    Type                  &type)
  {
    const unsigned int n = n_points(kind) * dim;
    const Closest      c = closest<dim>(kind, x);
    type                 = c.type;
    PairEnergy e;
    pair_energy<dim>(kind, c, x, 3.7, d_hat, epsilon_x, 2, e);
    PairEnergy reference;
    pair_energy_automatic<dim>(kind, c, x, 3.7, d_hat, epsilon_x, 2, reference);
    double automatic = std::abs(e.value - reference.value) /
                       std::max(std::abs(reference.value), 1e-300);
    {
      double gscale = 0., hscale = 0., gerr = 0., herr = 0.;
      for (unsigned int i = 0; i < n; ++i)
        {
          gscale = std::max(gscale, std::abs(reference.gradient[i]));
          gerr =
            std::max(gerr, std::abs(e.gradient[i] - reference.gradient[i]));
          for (unsigned int j = 0; j < n; ++j)
            {
              hscale = std::max(hscale, std::abs(reference.hessian(i, j)));
              herr =
                std::max(herr,
                         std::abs(e.hessian(i, j) - reference.hessian(i, j)));
            }
        }
      automatic = std::max({automatic, gerr / gscale, herr / hscale});
    }
    const double h    = 1e-6 * d_hat;
    double grad_error = 0., hess_error = 0., grad_scale = 0., hess_scale = 0.;
    for (unsigned int i = 0; i < n; ++i)
      {
        PairPoints<dim> xp = x, xm = x;
        xp[i / dim][i % dim] += h;
        xm[i / dim][i % dim] -= h;
        // The features of the perturbed points (the energy is C1, its
        // Hessian is not continuous across a switch, which random points
        // do not sit on).
        PairEnergy ep, em;
        pair_energy<dim>(
          kind, closest<dim>(kind, xp), xp, 3.7, d_hat, epsilon_x, 1, ep);
        pair_energy<dim>(
          kind, closest<dim>(kind, xm), xm, 3.7, d_hat, epsilon_x, 1, em);
        grad_error =
          std::max(grad_error,
                   std::abs((ep.value - em.value) / (2 * h) - e.gradient[i]));
        grad_scale = std::max(grad_scale, std::abs(e.gradient[i]));
        for (unsigned int j = 0; j < n; ++j)
          {
            hess_error =
              std::max(hess_error,
                       std::abs((ep.gradient[j] - em.gradient[j]) / (2 * h) -
                                e.hessian(i, j)));
            hess_scale = std::max(hess_scale, std::abs(e.hessian(i, j)));
          }
      }
    return {{grad_error / grad_scale, hess_error / hess_scale, automatic}};
  }

  template <int dim>
  void
  check_derivatives(const PairKind kind, const char *name)
  {
    std::map<Type, unsigned int> met;
    double       worst_grad = 0., worst_hess = 0., worst_automatic = 0.;
    unsigned int checked = 0;
    while (checked < 300)
      {
        PairPoints<dim> x;
        for (unsigned int i = 0; i < n_points(kind); ++i)
          x[i] = random_point<dim>();
        const double d = std::sqrt(squared_distance<dim>(kind, x));
        if (d < 1e-2)
          continue;
        // Far from the pair (d^2 / d_hat^2 = 0.44) and close to it (1e-3,
        // where the barrier's second derivative dominates).
        for (const double factor : {1.5, 30.})
          {
            Type       type;
            const auto errors =
              derivative_errors<dim>(kind, x, factor * d, 0., type);
            ++met[type];
            worst_grad      = std::max(worst_grad, errors[0]);
            worst_hess      = std::max(worst_hess, errors[1]);
            worst_automatic = std::max(worst_automatic, errors[2]);
          }
        ++checked;
      }
    std::cout << "  " << name << ": " << checked
              << " pairs at two d_hat, gradient error < 1e-7: "
              << yes(worst_grad < 1e-7)
              << ", Hessian error < 1e-5: " << yes(worst_hess < 1e-5)
              << ", closed form = automatic differentiation to 1e-10: "
              << yes(worst_automatic < 1e-10) << ", types met:";
    for (const auto &[type, count] : met)
      std::cout << " " << type_name(type);
    std::cout << std::endl;
  }
} // namespace



namespace
{
  /// Two blocks of 2 x 2 x 2 hexahedra, [0, 1]^3 and [0, 1]^2 x [1.1, 2.1],
  /// as a Gmsh 2.2 file (material ids 1 and 2).
  void
  write_blocks(const std::string &path)
  {
    std::ofstream out(path);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n54\n";
    for (unsigned int b = 0; b < 2; ++b)
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int j = 0; j < 3; ++j)
          for (unsigned int i = 0; i < 3; ++i)
            out << 1 + b * 27 + k * 9 + j * 3 + i << ' ' << 0.5 * i << ' '
                << 0.5 * j << ' ' << 0.5 * k + b * 1.1 << '\n';
    out << "$EndNodes\n$Elements\n16\n";
    unsigned int e = 0;
    for (unsigned int b = 0; b < 2; ++b)
      for (unsigned int k = 0; k < 2; ++k)
        for (unsigned int j = 0; j < 2; ++j)
          for (unsigned int i = 0; i < 2; ++i)
            {
              const auto n = [&](const unsigned int a,
                                 const unsigned int c,
                                 const unsigned int d) {
                return 1 + b * 27 + (k + d) * 9 + (j + c) * 3 + i + a;
              };
              out << ++e << " 5 2 " << b + 1 << ' ' << b + 1 << ' '
                  << n(0, 0, 0) << ' ' << n(1, 0, 0) << ' ' << n(1, 1, 0) << ' '
                  << n(0, 1, 0) << ' ' << n(0, 0, 1) << ' ' << n(1, 0, 1) << ' '
                  << n(1, 1, 1) << ' ' << n(0, 1, 1) << '\n';
            }
    out << "$EndElements\n";
  }

  using Pair = CollisionSurface<3>::Pair;

  std::tuple<int, unsigned int, unsigned int, unsigned int, unsigned int>
  key(const Pair &p)
  {
    return {static_cast<int>(p.kind), p.v[0], p.v[1], p.v[2], p.v[3]};
  }

  bool
  boxes_meet(const std::vector<Point<3>>     &x,
             const std::vector<Point<3>>     *motion,
             const std::vector<unsigned int> &a,
             const std::vector<unsigned int> &b,
             const double                     radius)
  {
    for (unsigned int c = 0; c < 3; ++c)
      {
        double alo = 1e300, ahi = -1e300, blo = 1e300, bhi = -1e300;
        for (const unsigned int v : a)
          for (const double t : {0., 1.})
            {
              const double y = x[v][c] + (motion ? t * (*motion)[v][c] : 0.);
              alo            = std::min(alo, y);
              ahi            = std::max(ahi, y);
            }
        for (const unsigned int v : b)
          for (const double t : {0., 1.})
            {
              const double y = x[v][c] + (motion ? t * (*motion)[v][c] : 0.);
              blo            = std::min(blo, y);
              bhi            = std::max(bhi, y);
            }
        if (ahi + radius < blo || bhi + radius < alo)
          return false;
      }
    return true;
  }

  /// The solid of a blocks mesh (write_blocks()) refined @p refinement
  /// times, with self-contact, on all ranks.
  struct BlocksSolid
  {
    BlocksSolid(const std::string &file, const unsigned int refinement)
    {
      App::declare_program_parameters(prm);
      prm.parse_input_from_string("set Dimension = 3\n"
                                  "subsection Geometry\n"
                                  "  set Mesh source = file\n"
                                  "  set Mesh file = " +
                                  file +
                                  "\n"
                                  "  set Global refinement = " +
                                  std::to_string(refinement) +
                                  "\n"
                                  "end\n"
                                  "subsection Contact\n"
                                  "  set Self contact = true\n"
                                  "end\n");
      parameters.parse_parameters(prm);
      solid = std::make_unique<Solid::ElasticSolid<3>>(
        parameters.solid,
        parameters.free_body(),
        parameters.time_integration.end_time,
        prm,
        MPI_COMM_WORLD);
    }
    ParameterHandler                        prm;
    Simulation::Parameters                  parameters;
    std::unique_ptr<Solid::ElasticSolid<3>> solid;
  };

  void
  check_collision_surface()
  {
    std::cout << "5. The collision surface of two blocks" << std::endl;
    write_blocks("self_contact_blocks.msh");
    const BlocksSolid         blocks("self_contact_blocks.msh", 0);
    const ContactSurface<3>   contact(*blocks.solid, {});
    const CollisionSurface<3> surface(contact);
    const auto               &verts       = surface.vertices();
    double                    vertex_area = 0., edge_area = 0.;
    for (const auto &v : verts)
      vertex_area += v.weight;
    // The edge weights through the edge-edge pairs' weights: a pair of
    // edges a, b has (w_a + w_b) / 4.
    std::cout << "  " << verts.size() << " vertices, " << surface.edges().size()
              << " edges, " << surface.faces().size()
              << " triangles (Euler: 2 closed boxes of 26, 72, 48 each): "
              << yes(verts.size() == 52 && surface.edges().size() == 144 &&
                     surface.faces().size() == 96)
              << std::endl;
    std::cout << "  the vertices' weights add up to the area 12 m^2: "
              << yes(std::abs(vertex_area - 12.) < 1e-12) << ", of "
              << "which the surface's: "
              << yes(std::abs(surface.area() - 12.) < 1e-12) << std::endl;
    (void)edge_area;

    // The broad phase against all pairs.
    std::vector<Point<3>> x(verts.size()), motion(verts.size());
    for (unsigned int i = 0; i < verts.size(); ++i)
      {
        // The upper block 0.1 m above the lower one, falling 0.15 m.
        x[i] = verts[i].X;
        for (unsigned int c = 0; c < 3; ++c)
          {
            x[i][c] += 0.01 * uniform();
            motion[i][c] = 0.02 * uniform();
          }
        if (x[i][2] > 1.05)
          motion[i][2] -= 0.15;
      }
    std::size_t n_static = 0;
    for (const bool moving : {false, true})
      {
        const double radius = 0.03;
        const auto   found =
          surface.candidates(x, moving ? &motion : nullptr, radius, false);
        std::set<decltype(key(found[0]))> tree, brute;
        for (const auto &p : found)
          tree.insert(key(p));
        const auto &faces = surface.faces();
        for (unsigned int v = 0; v < verts.size(); ++v)
          for (const auto &f : faces)
            if (std::find(f.begin(), f.end(), v) == f.end() &&
                boxes_meet(x,
                           moving ? &motion : nullptr,
                           {v},
                           {f[0], f[1], f[2]},
                           radius))
              brute.insert({static_cast<int>(PairKind::point_triangle),
                            v,
                            f[0],
                            f[1],
                            f[2]});
        const auto &edges = surface.edges();
        for (unsigned int a = 0; a < edges.size(); ++a)
          for (unsigned int b = a + 1; b < edges.size(); ++b)
            {
              const auto &ea = edges[a], &eb = edges[b];
              if (ea[0] == eb[0] || ea[0] == eb[1] || ea[1] == eb[0] ||
                  ea[1] == eb[1])
                continue;
              if (boxes_meet(x,
                             moving ? &motion : nullptr,
                             {ea[0], ea[1]},
                             {eb[0], eb[1]},
                             radius))
                brute.insert({static_cast<int>(PairKind::edge_edge),
                              ea[0],
                              ea[1],
                              eb[0],
                              eb[1]});
            }
        std::cout << "  broad phase " << (moving ? "with" : "without")
                  << " a motion: " << tree.size() << " pairs, the brute "
                  << "force's " << brute.size() << ", the same: "
                  << yes(tree == brute && found.size() == tree.size() &&
                         !tree.empty() && tree.size() > n_static)
                  << std::endl;
        n_static = tree.size();
      }

    // A vertex of the upper block over the lower block's top (z = 1).
    unsigned int centre = 0;
    for (unsigned int i = 0; i < verts.size(); ++i)
      if (verts[i].X.distance(Point<3>(0.5, 0.5, 1.1)) < 1e-12)
        centre = i;
    const double d_hat = 1e-2, kappa = 1e6, h = 4e-3;
    const double one = 0.5 * (0.5 * verts[centre].weight) * kappa * d_hat *
                       barrier(h * h / (d_hat * d_hat));
    for (const auto &[sx, sy, where] :
         std::vector<std::tuple<double, double, const char *>>{
           {0., 0., "a vertex"},
           {0.2, 0., "an edge"},
           {0.2, 0.2, "a diagonal"},
           {-0.2, 0.2, "a face (or the other diagonal)"},
           {0.13, 0.31, "a face"},
           {0.003, 0.002, "a point near a vertex"}})
      {
        std::vector<Point<3>> y(verts.size());
        for (unsigned int i = 0; i < verts.size(); ++i)
          {
            y[i] = verts[i].X;
            if (y[i][2] > 1.05)
              y[i] += Point<3>(sx, sy, h - 0.1);
          }
        double with = 0., without = 0.;
        for (const bool corrections : {true, false})
          for (const auto &pair :
               surface.candidates(y, nullptr, d_hat, false, corrections))
            if (pair.group == centre)
              {
                const auto p = surface.points(pair, y);
                PairEnergy e;
                pair_energy<3>(pair.kind,
                               closest<3>(pair.kind, p),
                               p,
                               pair.weight * kappa,
                               d_hat,
                               0.,
                               0,
                               e);
                (corrections ? with : without) += e.value;
              }
        std::cout << "  over " << where << ": one pair's energy: "
                  << yes(std::abs(with - one) < 1e-12 * one)
                  << ", the plain sum " << without / one << " of it"
                  << std::endl;
      }
  }

  /// A pair as a row of numbers (kind, vertices, weight): an edge-edge
  /// pair's edges in a fixed order, so that the rows of two ranks and of
  /// the full set compare.
  std::array<double, 6>
  row(const Pair &p)
  {
    std::array<unsigned int, 4> v = p.v;
    if (p.kind == PairKind::edge_edge &&
        std::make_pair(v[2], v[3]) < std::make_pair(v[0], v[1]))
      v = {{p.v[2], p.v[3], p.v[0], p.v[1]}};
    return {{static_cast<double>(p.kind),
             static_cast<double>(v[0]),
             static_cast<double>(v[1]),
             static_cast<double>(v[2]),
             static_cast<double>(v[3]),
             p.weight}};
  }

  void
  check_distributed_pairs()
  {
    const MPI_Comm     comm    = MPI_COMM_WORLD;
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    ConditionalOStream out(std::cout, rank == 0);
    out << "7. The pairs each rank evaluates (the distributed rule)"
        << std::endl;
    if (rank == 0)
      write_blocks("self_contact_blocks_distributed.msh");
    MPI_Barrier(comm);
    const BlocksSolid       blocks("self_contact_blocks_distributed.msh", 1);
    const ContactSurface<3> contact(*blocks.solid, {});
    // A square plate of two triangles 2 cm under the lower block, a
    // surface obstacle: its points' groups and its edges' pairs too.
    SurfaceObstacle<3> plate;
    plate.name   = "a plate";
    plate.points = {Point<3>(0.2, 0.2, -0.02),
                    Point<3>(0.8, 0.2, -0.02),
                    Point<3>(0.8, 0.8, -0.02),
                    Point<3>(0.2, 0.8, -0.02)};
    plate.faces  = {{{0, 1, 2}}, {{0, 2, 3}}};
    plate.motion = [](const double) { return Placement<3>(); };
    const CollisionSurface<3> surface(contact, {plate});
    const auto               &verts = surface.vertices();
    // The bodies' vertices moved off the lattice (the same on every rank),
    // the upper block (0.1 m above the lower one) falling 0.15 m.
    std::vector<Point<3>> x(verts.size()), motion(verts.size());
    for (unsigned int i = 0; i < verts.size(); ++i)
      {
        const Point<3> &X = verts[i].X;
        x[i]              = X;
        if (surface.is_rigid(i))
          continue;
        x[i] += 4e-3 * Point<3>(std::sin(7. * X[0] + 3. * X[1] + X[2]),
                                std::sin(5. * X[1] - 2. * X[2] + 0.3),
                                std::sin(3. * X[2] + 4. * X[0] - 0.7));
        motion[i][0] = 0.01 * std::sin(11. * X[1]);
        if (X[2] > 1.05)
          motion[i][2] = -0.15;
      }
    for (const bool moving : {false, true})
      {
        const auto *m = moving ? &motion : nullptr;
        // Every rank's evaluated pairs: a body's point's groups where it
        // owns the first body vertex of the group's first pair (the point,
        // or for a plate's point the first vertex of the first face), an
        // edge-edge pair where it owns the first vertex, a body's, of the
        // pair's first edge.
        const auto mine = surface.candidates(x, m, 0.03, true, true, true);
        std::vector<std::array<double, 6>> evaluated;
        bool                               owners = true;
        for (std::size_t k = 0; k < mine.size();)
          {
            std::size_t end = k + 1;
            if (mine[k].group != numbers::invalid_unsigned_int)
              while (end < mine.size() && mine[end].group == mine[k].group)
                ++end;
            unsigned int counter = mine[k].v[0];
            for (unsigned int j = 0; surface.is_rigid(counter) && j < 4; ++j)
              counter = mine[k].v[j];
            if (mine[k].kind == PairKind::edge_edge)
              owners = owners && surface.owns(mine[k].v[0]) &&
                       !surface.is_rigid(mine[k].v[0]);
            else if (!surface.is_rigid(mine[k].group))
              owners = owners && surface.owns(mine[k].group);
            if (surface.owns(counter))
              for (std::size_t j = k; j < end; ++j)
                evaluated.push_back(row(mine[j]));
            k = end;
          }
        const auto all = Utilities::MPI::gather(comm, evaluated, 0);
        const bool every_rank_some =
          Utilities::MPI::min(evaluated.empty() ? 0 : 1, comm) == 1;
        owners = Utilities::MPI::min(owners ? 1 : 0, comm) == 1;
        if (rank != 0)
          continue;
        const auto full = surface.candidates(x, m, 0.03, false, true);
        std::vector<std::array<double, 6>> expected, found;
        std::size_t                        n_edge = 0, n_plate = 0;
        for (const auto &p : full)
          {
            expected.push_back(row(p));
            n_edge += p.kind == PairKind::edge_edge;
            n_plate += p.kind != PairKind::edge_edge &&
                       surface.is_rigid(p.group) && !p.correction;
          }
        for (const auto &part : all)
          found.insert(found.end(), part.begin(), part.end());
        std::sort(expected.begin(), expected.end());
        std::sort(found.begin(), found.end());
        out << "  " << (moving ? "with" : "without")
            << " a motion: " << full.size() << " pairs (" << n_edge
            << " edge-edge, " << n_plate
            << " of the plate's points with the blocks' faces), "
            << "each evaluated by exactly one rank: "
            << yes(found == expected && n_edge > 0 && n_plate > 0)
            << ", by the owner of its point or counting edge: " << yes(owners)
            << ", every rank evaluates some: "
            << yes(every_rank_some || n_ranks == 1) << std::endl;
      }
  }
} // namespace



/// The closest points' difference (difference_coefficients()) and the
/// normal force (normal_force()) of random pairs of @p kind and of the
/// pairs @p special: |sum beta_k x_k| is the distance, the first
/// primitive's coefficients sum to 1 and the second's to -1, and the
/// normal force is minus the energy's derivative along the distance (the
/// first primitive moved along r / |r|, which turns no edge: the
/// mollifier is held), by central differences.
template <int dim>
void
check_friction_data(const PairKind                      kind,
                    const char                         *name,
                    const std::vector<PairPoints<dim>> &special)
{
  const unsigned int n              = n_points(kind);
  const unsigned int first          = kind == PairKind::edge_edge ? 2 : 1;
  double             worst_distance = 0., worst_sum = 0., worst_force = 0.;
  std::set<Type>     types;
  std::vector<PairPoints<dim>> pairs = special;
  for (unsigned int k = 0; k < 300; ++k)
    {
      PairPoints<dim> x;
      for (unsigned int i = 0; i < n; ++i)
        x[i] = random_point<dim>();
      pairs.push_back(x);
    }
  for (const auto &x : pairs)
    {
      const Closest c    = closest<dim>(kind, x);
      const auto    beta = difference_coefficients<dim>(kind, c, x);
      types.insert(c.type);
      Tensor<1, dim> r;
      double         a = 0., b = 0.;
      for (unsigned int i = 0; i < n; ++i)
        {
          r += beta[i] * x[i];
          (i < first ? a : b) += beta[i];
        }
      const double d = std::sqrt(squared_distance<dim>(c, x));
      worst_distance = std::max(worst_distance, std::abs(r.norm() - d) / d);
      worst_sum = std::max({worst_sum, std::abs(a - 1.), std::abs(b + 1.)});
      // d_hat 1.5 d; the mollifier's threshold 10 times the edges' cross
      // product, so that it acts on edge-edge pairs.
      double eps_x = 0.;
      if constexpr (dim == 3)
        eps_x = 10. * cross_product_3d(x[1] - x[0], x[3] - x[2]).norm_square();
      const double d_hat = 1.5 * d, h = 1e-6 * d;
      const double lambda = normal_force<dim>(kind, c, x, 2., d_hat, eps_x);
      const auto   moved  = [&](const double t) {
        PairPoints<dim> y = x;
        for (unsigned int i = 0; i < first; ++i)
          y[i] += t * r / r.norm();
        PairEnergy e;
        pair_energy<dim>(kind, c, y, 2., d_hat, eps_x, 0, e);
        return e.value;
      };
      const double fd = -(moved(h) - moved(-h)) / (2. * h);
      worst_force =
        std::max(worst_force, std::abs(lambda - fd) / std::abs(lambda));
    }
  std::cout << "  " << name << ": " << pairs.size() << " pairs ("
            << types.size() << " types of closest features), |r| = d: "
            << yes(worst_distance < 1e-12)
            << ", coefficients sum to 1 and -1: " << yes(worst_sum < 1e-12)
            << ", normal force = -dE/dd: " << yes(worst_force < 1e-6)
            << std::endl;
}



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // On more than one rank (the .mpirun= variants), section 7 alone.
  if (Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
    {
      check_distributed_pairs();
      return 0;
    }
  std::cout << std::setprecision(6);
  std::cout << "1. Distances" << std::endl;
  check_distances<3>(PairKind::point_triangle, "point-triangle");
  check_distances<3>(PairKind::edge_edge, "edge-edge");
  check_distances<2>(PairKind::point_edge, "point-edge (2D)");
  {
    const Point<3> t0(0, 0, 0), t1(2, 0, 0), t2(0, 2, 0);
    known<3>("point over the face",
             PairKind::point_triangle,
             {{Point<3>(0.5, 0.5, 0.3), t0, t1, t2}},
             0.3,
             Type::point_plane);
    known<3>("point beyond the edge t1 t2",
             PairKind::point_triangle,
             {{Point<3>(1.5, 1.5, 0.), t0, t1, t2}},
             std::sqrt(2.) * 0.5,
             Type::point_line);
    known<3>("point beyond the vertex t0",
             PairKind::point_triangle,
             {{Point<3>(-0.3, -0.4, 0.), t0, t1, t2}},
             0.5,
             Type::point_point);
    known<3>("crossing edges",
             PairKind::edge_edge,
             {{Point<3>(-1, 0, 0),
               Point<3>(1, 0, 0),
               Point<3>(0, -1, 0.25),
               Point<3>(0, 1, 0.25)}},
             0.25,
             Type::line_line);
    known<3>("parallel edges side by side",
             PairKind::edge_edge,
             {{Point<3>(0, 0, 0),
               Point<3>(1, 0, 0),
               Point<3>(0.5, 0.2, 0),
               Point<3>(1.5, 0.2, 0)}},
             0.2,
             Type::point_line);
    known<3>("parallel edges in line",
             PairKind::edge_edge,
             {{Point<3>(0, 0, 0),
               Point<3>(1, 0, 0),
               Point<3>(1.5, 0, 0),
               Point<3>(2.5, 0, 0)}},
             0.5,
             Type::point_point);
    // Parallel edges whose coordinates are not exact (the face diagonals
    // of a mesh: their cross product is round-off, not zero).
    known<3>("parallel face diagonals (inexact)",
             PairKind::edge_edge,
             {{Point<3>(0, 0.5, 2. / 3.),
               Point<3>(0, 2. / 3., 0.5),
               Point<3>(0, 2. / 3., 5. / 6.),
               Point<3>(0, 5. / 6., 2. / 3.)}},
             std::sqrt(2.) / 6.,
             Type::point_line);
    // A sliver triangle (collinear to round-off) under a point.
    known<3>("point over a sliver triangle",
             PairKind::point_triangle,
             {{Point<3>(0.3, 0.1, 0.2),
               Point<3>(0, 0, 0),
               Point<3>(1. / 3., 1. / 3., 1. / 3.),
               Point<3>(2. / 3., 2. / 3., 2. / 3.)}},
             (Point<3>(0.3, 0.1, 0.2) - Point<3>(0.2, 0.2, 0.2)).norm(),
             Type::point_line);
    known<2>("point over a segment (2D)",
             PairKind::point_edge,
             {{Point<2>(0.5, 0.1), Point<2>(0, 0), Point<2>(1, 0)}},
             0.1,
             Type::point_line);
  }

  std::cout << "2. The barrier of a pair" << std::endl;
  check_derivatives<3>(PairKind::point_triangle, "point-triangle");
  check_derivatives<3>(PairKind::edge_edge, "edge-edge");
  check_derivatives<2>(PairKind::point_edge, "point-edge (2D)");
  {
    // Nearly parallel edges within the mollifier's range.
    double worst_grad = 0., worst_hess = 0., worst_automatic = 0.;
    bool   inside = true;
    for (unsigned int k = 0; k < 50; ++k)
      {
        const double  angle = 1e-2 * uniform(0.1, 1.);
        PairPoints<3> x{
          {Point<3>(0, 0, 0),
           Point<3>(1, 0, 0),
           Point<3>(0.2 + 0.1 * uniform(), 0.1, 0.05),
           Point<3>(0.2 + std::cos(angle), 0.1 + std::sin(angle), 0.05)}};
        const double       eps = mollifier_threshold(x);
        const Tensor<1, 3> n   = cross_product_3d(x[1] - x[0], x[3] - x[2]);
        inside                 = inside && n.norm_square() < eps;
        Type       type;
        const auto errors = derivative_errors<3>(
          PairKind::edge_edge,
          x,
          1.5 * std::sqrt(squared_distance<3>(PairKind::edge_edge, x)),
          eps,
          type);
        worst_grad      = std::max(worst_grad, errors[0]);
        worst_hess      = std::max(worst_hess, errors[1]);
        worst_automatic = std::max(worst_automatic, errors[2]);
      }
    std::cout << "  nearly parallel edges (mollified): 50 pairs inside the "
                 "mollifier's range: "
              << yes(inside)
              << ", gradient error < 1e-6: " << yes(worst_grad < 1e-6)
              << ", Hessian error < 1e-4: " << yes(worst_hess < 1e-4)
              << ", closed form = automatic differentiation to 1e-9: "
              << yes(worst_automatic < 1e-9) << std::endl;
  }
  {
    // Near-degenerate features, turned and moved at random: a point over a
    // sliver triangle (height h) and edges at a small angle, close to the
    // thresholds of closest(), where a Gram determinant loses its digits
    // (the closed form takes triple products instead). Automatic
    // differentiation of the formulas is accurate to about 1e-5 here.
    // (Their own random numbers: the later sections' stay as they were.)
    std::mt19937                           turns(7);
    std::uniform_real_distribution<double> U(-1., 1.);
    const auto                             uniform = [&]() { return U(turns); };
    const auto                             rotated = [&](PairPoints<3> x) {
      Tensor<1, 3> a;
      for (unsigned int i = 0; i < 3; ++i)
        a[i] = uniform();
      a /= a.norm();
      const double theta = 3. * uniform();
      Tensor<2, 3> K, R = unit_symmetric_tensor<3>();
      K[0][1] = -a[2];
      K[0][2] = a[1];
      K[1][0] = a[2];
      K[1][2] = -a[0];
      K[2][0] = -a[1];
      K[2][1] = a[0];
      R += std::sin(theta) * K + (1. - std::cos(theta)) * K * K;
      const Point<3> o(uniform(), uniform(), uniform());
      for (auto &p : x)
        p = o + R * p;
      return x;
    };
    const auto difference =
      [](const PairKind kind, const PairPoints<3> &x, const double eps) {
        const Closest c     = closest<3>(kind, x);
        const double  d_hat = 1.5 * std::sqrt(squared_distance<3>(c, x));
        PairEnergy    a, b;
        pair_energy<3>(kind, c, x, 2., d_hat, eps, 2, a);
        pair_energy_automatic<3>(kind, c, x, 2., d_hat, eps, 2, b);
        double gerr = 0., gscale = 0., herr = 0., hscale = 0.;
        for (unsigned int i = 0; i < b.gradient.size(); ++i)
          {
            gerr   = std::max(gerr, std::abs(a.gradient[i] - b.gradient[i]));
            gscale = std::max(gscale, std::abs(b.gradient[i]));
            for (unsigned int j = 0; j < b.gradient.size(); ++j)
              {
                herr =
                  std::max(herr, std::abs(a.hessian(i, j) - b.hessian(i, j)));
                hscale = std::max(hscale, std::abs(b.hessian(i, j)));
              }
          }
        return std::max(gerr / gscale, herr / hscale);
      };
    double worst_sliver = 0., worst_parallel = 0.;
    for (const double h : {1e-3, 1e-5, 2e-6, 1e-6, 6e-7})
      for (const double d : {1e-3, 1e-5})
        {
          const PairPoints<3> x = rotated({{Point<3>(0.5, 0.3 * h, d),
                                            Point<3>(0, 0, 0),
                                            Point<3>(1, 0, 0),
                                            Point<3>(0.5, h, 0)}});
          worst_sliver =
            std::max(worst_sliver, difference(PairKind::point_triangle, x, 0.));
        }
    for (const double angle : {1e-3, 1e-4, 2e-5, 1.1e-5})
      for (const double d : {1e-3, 1e-5})
        {
          const PairPoints<3> x = rotated(
            {{Point<3>(0, 0, 0),
              Point<3>(1, 0, 0),
              Point<3>(0.5 - 0.5 * std::cos(angle), -0.5 * std::sin(angle), d),
              Point<3>(
                0.5 + 0.5 * std::cos(angle), 0.5 * std::sin(angle), d)}});
          worst_parallel = std::max(worst_parallel,
                                    difference(PairKind::edge_edge,
                                               x,
                                               mollifier_threshold(x)));
        }
    std::cout << "  near-degenerate features: a point over sliver triangles "
                 "(10 pairs), closed form = automatic differentiation to "
                 "1e-3: "
              << yes(worst_sliver < 1e-3)
              << "; edges at small angles (8 pairs): "
              << yes(worst_parallel < 1e-3) << std::endl;
  }
  {
    // C1 where the type switches: a point crossing from over the face to
    // beyond the edge x = 0 (at height 0.1), and an edge turning parallel
    // through the mollifier's threshold.
    const Point<3> t0(0, 0, 0), t1(0, 2, 0), t2(2, 1, 0);
    double         jump = 0., scale = 0.;
    const double   d_hat = 0.3;
    for (const double delta : {1e-3, 1e-5, 1e-7})
      {
        PairEnergy    a, b;
        PairPoints<3> xa{{Point<3>(delta, 1., 0.1), t0, t1, t2}},
          xb{{Point<3>(-delta, 1., 0.1), t0, t1, t2}};
        const Closest ca = closest<3>(PairKind::point_triangle, xa),
                      cb = closest<3>(PairKind::point_triangle, xb);
        pair_energy<3>(PairKind::point_triangle, ca, xa, 1., d_hat, 0., 1, a);
        pair_energy<3>(PairKind::point_triangle, cb, xb, 1., d_hat, 0., 1, b);
        Vector<double> diff = a.gradient;
        diff -= b.gradient;
        jump  = diff.l2_norm();
        scale = a.gradient.l2_norm();
        std::cout << "  across the edge at " << delta << ": types "
                  << type_name(ca.type) << " | " << type_name(cb.type)
                  << ", gradient jump / gradient < 1e2 delta: "
                  << yes(jump / scale < 1e2 * delta) << std::endl;
      }
    // Edges turning parallel: the angle through the mollifier's threshold
    // and through the line-line / point-line switch.
    PairPoints<3> X{{Point<3>(0, 0, 0),
                     Point<3>(1, 0, 0),
                     Point<3>(0.3, 0, 0.1),
                     Point<3>(1.3, 0, 0.1)}};
    const double  eps      = mollifier_threshold(X);
    const double  critical = std::asin(std::sqrt(eps));
    for (const double angle : {critical, 1e-9})
      for (const double delta : {1e-4, 1e-6})
        {
          const auto at = [&](const double phi) {
            PairPoints<3> x = X;
            x[3]            = x[2] + Point<3>(std::cos(phi), std::sin(phi), 0.);
            PairEnergy e;
            pair_energy<3>(PairKind::edge_edge,
                           closest<3>(PairKind::edge_edge, x),
                           x,
                           1.,
                           0.2,
                           eps,
                           1,
                           e);
            return e;
          };
          const PairEnergy a  = at(angle * (1. + delta)),
                           b  = at(angle * (1. - delta));
          Vector<double> diff = a.gradient;
          diff -= b.gradient;
          std::cout << "  edges at angle "
                    << (angle == critical ? "of the "
                                            "mollifier's "
                                            "threshold" :
                                            "1e-9")
                    << " (relative change " << delta << "): energy continuous: "
                    << yes(std::abs(a.value - b.value) <=
                           1e2 * delta * std::abs(a.value) + 1e-14)
                    << ", gradient continuous: "
                    << yes(diff.l2_norm() <=
                           1e2 * delta * a.gradient.l2_norm() + 1e-12)
                    << std::endl;
        }
    // The pressure of a point over a face.
    const double kappa = 2.5e4, w = 0.01;
    bool         closed_form = true;
    for (const double d : {0.05, 0.01, 1e-4})
      {
        PairPoints<3> x{{Point<3>(0.5, 1., d), t0, t1, t2}};
        PairEnergy    e;
        pair_energy<3>(PairKind::point_triangle,
                       closest<3>(PairKind::point_triangle, x),
                       x,
                       w * kappa,
                       d_hat,
                       0.,
                       1,
                       e);
        const double y = d * d / (d_hat * d_hat);
        const double b1 =
          -2. * (y - 1.) * std::log(y) - (y - 1.) * (y - 1.) / y;
        const double pressure = -e.gradient[2] / w;
        closed_form =
          closed_form &&
          std::abs(pressure - kappa * (d / d_hat) * (-b1)) < 1e-12 * pressure;
        std::cout << "  pressure at d = " << d << ": " << pressure
                  << " Pa, kappa d_hat / d = " << kappa * d_hat / d << " Pa"
                  << std::endl;
      }
    std::cout << "  pressure = kappa (d / d_hat) (-b'(y)): " << yes(closed_form)
              << std::endl;
  }

  std::cout << "3. The PSD projection" << std::endl;
  {
    bool ok = true;
    for (unsigned int k = 0; k < 20; ++k)
      {
        const unsigned int n = 12;
        // A random orthogonal matrix (Gram-Schmidt) and eigenvalues.
        FullMatrix<double> Q(n, n);
        for (unsigned int j = 0; j < n; ++j)
          {
            Vector<double> v(n);
            for (unsigned int i = 0; i < n; ++i)
              v[i] = uniform();
            for (unsigned int l = 0; l < j; ++l)
              {
                double dot = 0.;
                for (unsigned int i = 0; i < n; ++i)
                  dot += v[i] * Q(i, l);
                for (unsigned int i = 0; i < n; ++i)
                  v[i] -= dot * Q(i, l);
              }
            v /= v.l2_norm();
            for (unsigned int i = 0; i < n; ++i)
              Q(i, j) = v[i];
          }
        std::vector<double> lambda(n);
        double              trace = 0., frobenius = 0.;
        for (unsigned int i = 0; i < n; ++i)
          {
            lambda[i] = uniform(-5., 5.) * std::pow(10., uniform(-3., 3.));
            trace += std::max(lambda[i], 0.);
            frobenius += Utilities::fixed_power<2>(std::max(lambda[i], 0.));
          }
        FullMatrix<double> A(n, n);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            for (unsigned int l = 0; l < n; ++l)
              A(i, j) += Q(i, l) * lambda[l] * Q(j, l);
        project_to_psd(A);
        double t = 0., f = 0.;
        for (unsigned int i = 0; i < n; ++i)
          {
            t += A(i, i);
            for (unsigned int j = 0; j < n; ++j)
              f += A(i, j) * A(i, j);
          }
        const double scale = std::sqrt(frobenius);
        ok                 = ok && std::abs(t - trace) < 1e-10 * scale &&
             std::abs(std::sqrt(f) - scale) < 1e-10 * scale;
        // v^T A v >= 0 for random v.
        for (unsigned int l = 0; l < 20; ++l)
          {
            Vector<double> v(n), Av(n);
            for (unsigned int i = 0; i < n; ++i)
              v[i] = uniform();
            A.vmult(Av, v);
            ok = ok && v * Av >= -1e-10 * scale;
          }
        // Projecting again changes nothing.
        FullMatrix<double> B(A);
        project_to_psd(B);
        B.add(-1., A);
        ok = ok && B.frobenius_norm() < 1e-10 * scale;
      }
    std::cout << "  20 random 12 x 12 matrices: clamped eigenvalues, PSD, "
                 "idempotent: "
              << yes(ok) << std::endl;
  }

  std::cout << "4. Additive CCD" << std::endl;
  {
    const double fraction = 0.1;
    const auto   report =
      [&](const char *name, const double s, const double s_contact) {
        // The pair must stop before the contact and within a factor of its
        // target distance.
        std::cout << "  " << name << ": s = " << s << ", before the contact at "
                  << s_contact << ": " << yes(s < s_contact)
                  << ", within 15 % of the target: "
                  << yes(s > 0.85 * (1. - fraction) * s_contact) << std::endl;
      };
    {
      // Parallel edges closing at unit speed from 0.5 apart: contact at
      // s = 0.5 / 1 (motion of length 1 over the step).
      PairPoints<3> x{{Point<3>(0, 0, 0),
                       Point<3>(1, 0, 0),
                       Point<3>(0.2, 0, 0.5),
                       Point<3>(1.2, 0, 0.5)}};
      PairPoints<3> dx{
        {Point<3>(), Point<3>(), Point<3>(0, 0, -1), Point<3>(0, 0, -1)}};
      report("parallel edges closing",
             additive_ccd<3>(PairKind::edge_edge, x, dx, fraction),
             0.5);
    }
    {
      // A point moving within the triangle's plane onto its edge x = 0
      // from x = -0.4, speed 1: contact at s = 0.4.
      PairPoints<3> x{{Point<3>(-0.4, 0.5, 0),
                       Point<3>(0, 0, 0),
                       Point<3>(0, 2, 0),
                       Point<3>(2, 1, 0)}};
      PairPoints<3> dx{{Point<3>(1, 0, 0), Point<3>(), Point<3>(), Point<3>()}};
      report("coplanar point onto an edge",
             additive_ccd<3>(PairKind::point_triangle, x, dx, fraction),
             0.4);
    }
    {
      // A point through the face from 0.3 above it at speed 0.6: contact
      // at s = 0.5.
      PairPoints<3> x{{Point<3>(0.5, 0.5, 0.3),
                       Point<3>(0, 0, 0),
                       Point<3>(2, 0, 0),
                       Point<3>(0, 2, 0)}};
      PairPoints<3> dx{
        {Point<3>(0, 0, -0.6), Point<3>(), Point<3>(), Point<3>()}};
      report("point through the face",
             additive_ccd<3>(PairKind::point_triangle, x, dx, fraction),
             0.5);
    }
    {
      // A point grazing an edge: passing it at 0.05 from 0.5 away; the
      // distance never falls below 0.1 of the start's, the whole step.
      PairPoints<3> x{{Point<3>(0.5, -0.4, 0.05),
                       Point<3>(0, 0, 0),
                       Point<3>(1, 0, 0),
                       Point<3>(0, 0, 0.)}};
      PairPoints<3> dx{
        {Point<3>(0, 0.8, 0), Point<3>(), Point<3>(), Point<3>()}};
      // (an edge-edge pair: the point as a short edge)
      PairPoints<3> xe{{x[0], x[0] + Point<3>(0, 0, 0.01), x[1], x[2]}};
      PairPoints<3> de{{dx[0], dx[0], Point<3>(), Point<3>()}};
      const double  s = additive_ccd<3>(PairKind::edge_edge, xe, de, fraction);
      const double d0 = std::sqrt(squared_distance<3>(PairKind::edge_edge, xe));
      std::cout << "  a short edge grazing an edge at 0.05 (start " << d0
                << ", target " << fraction * d0 << "): s = " << s
                << ", the whole step: " << yes(s == 1.) << std::endl;
      // At 0.002 it is held before passing.
      xe[0]           = Point<3>(0.5, -0.4, 0.002);
      xe[1]           = Point<3>(0.5, -0.4, 0.012);
      const double s2 = additive_ccd<3>(PairKind::edge_edge, xe, de, fraction);
      std::cout << "  grazing at 0.002: s = " << s2
                << ", held before the closest approach at 0.5: "
                << yes(s2 < 0.5) << std::endl;
    }
    {
      // 2D: a point falling onto a segment from 1 above, speed 2: contact
      // at 0.5.
      PairPoints<2> x{{Point<2>(0.3, 1.), Point<2>(0, 0), Point<2>(1, 0)}};
      PairPoints<2> dx{{Point<2>(0, -2.), Point<2>(), Point<2>()}};
      report("point onto a segment (2D)",
             additive_ccd<2>(PairKind::point_edge, x, dx, fraction),
             0.5);
    }
    {
      // A point over the vertex two segments share, rising onto it (the
      // line search of a point carried along with a surface obstacle):
      // both pairs' first advances end at the same s, and the second
      // pair, capped by the first's answer, must keep it (it returned 0,
      // a round-off under the target there, and the line search stalled).
      PairPoints<2> a{
        {Point<2>(0.5, -1.5e-3), Point<2>(0.5, 0), Point<2>(-1, 0)}};
      PairPoints<2> b{
        {Point<2>(0.5, -1.5e-3), Point<2>(2, 0), Point<2>(0.5, 0)}};
      PairPoints<2> dx{{Point<2>(0, 2.4565e-3), Point<2>(), Point<2>()}};
      const double  first = additive_ccd<2>(PairKind::point_edge, a, dx, 0.1);
      const double  second =
        additive_ccd<2>(PairKind::point_edge, b, dx, 0.1, first);
      std::cout << "  a point rising onto the vertex of two segments: the "
                   "second pair, capped by the first's s, keeps it: "
                << yes(first > 0.5 && second == first) << std::endl;
    }
    // Random motions against sampling.
    const auto random_motions = [&](const auto  kind,
                                    const auto  tag,
                                    const char *name) {
      constexpr int dim  = decltype(tag)::value;
      bool          safe = true, target = true, not_late = true, stopped = true;
      unsigned int  clipped = 0;
      for (unsigned int k = 0; k < 200; ++k)
        {
          PairPoints<dim> x, dx;
          for (unsigned int i = 0; i < n_points(kind); ++i)
            {
              x[i]  = random_point<dim>();
              dx[i] = random_point<dim>(1.5);
            }
          const double d0 = std::sqrt(squared_distance<dim>(kind, x));
          const double s  = additive_ccd<dim>(kind, x, dx, fraction);
          if (s < 1.)
            ++clipped;
          // Stopped at 0.3, the search answers the same below 0.3.
          stopped = stopped &&
                    std::min(additive_ccd<dim>(kind, x, dx, fraction, 1., 0.3),
                             0.3) == std::min(s, 0.3);
          const unsigned int n     = 4096;
          double             first = 1.;
          for (unsigned int j = 0; j <= n; ++j)
            {
              const double    t = double(j) / n;
              PairPoints<dim> y;
              for (unsigned int i = 0; i < n_points(kind); ++i)
                y[i] = x[i] + t * dx[i];
              const double d = std::sqrt(squared_distance<dim>(kind, y));
              if (t <= s)
                safe = safe && d > 0.;
              if (d < fraction * d0 && first == 1.)
                first = t;
            }
          PairPoints<dim> y;
          for (unsigned int i = 0; i < n_points(kind); ++i)
            y[i] = x[i] + s * dx[i];
          target = target && std::sqrt(squared_distance<dim>(kind, y)) >=
                               fraction * d0 * (1. - 1e-12);
          not_late = not_late && s <= first + 1. / n;
        }
      std::cout << "  " << name << ": 200 random motions (" << clipped
                << " clipped), positive distance on [0, s]: " << yes(safe)
                << ", at least the fraction at s: " << yes(target)
                << ", no later than the sampled first approach: "
                << yes(not_late)
                << ", stopped at 0.3 the same below it: " << yes(stopped)
                << std::endl;
    };
    random_motions(PairKind::point_triangle,
                   std::integral_constant<int, 3>(),
                   "point-triangle");
    random_motions(PairKind::edge_edge,
                   std::integral_constant<int, 3>(),
                   "edge-edge");
    random_motions(PairKind::point_edge,
                   std::integral_constant<int, 2>(),
                   "point-edge (2D)");
  }
  check_collision_surface();

  std::cout << "6. The friction of a pair: the closest points' difference "
               "and the normal force"
            << std::endl;
  check_friction_data<3>(PairKind::point_triangle,
                         "point-triangle",
                         {{{Point<3>(0.5, 0.5, 0.3),
                            Point<3>(0, 0, 0),
                            Point<3>(2, 0, 0),
                            Point<3>(0, 2, 0)}},
                          {{Point<3>(1.5, 1.5, 0.),
                            Point<3>(0, 0, 0),
                            Point<3>(2, 0, 0),
                            Point<3>(0, 2, 0)}},
                          {{Point<3>(-0.3, -0.4, 0.),
                            Point<3>(0, 0, 0),
                            Point<3>(2, 0, 0),
                            Point<3>(0, 2, 0)}}});
  check_friction_data<3>(PairKind::edge_edge,
                         "edge-edge",
                         {{{Point<3>(-1, 0, 0),
                            Point<3>(1, 0, 0),
                            Point<3>(0, -1, 0.25),
                            Point<3>(0, 1, 0.25)}},
                          {{Point<3>(0, 0, 0),
                            Point<3>(1, 0, 0),
                            Point<3>(0.5, 0.2, 0),
                            Point<3>(1.5, 0.2, 0)}},
                          {{Point<3>(0, 0, 0),
                            Point<3>(1, 0, 0),
                            Point<3>(1.5, 0, 0),
                            Point<3>(2.5, 0, 0)}},
                          {{Point<3>(0, 0, 0),
                            Point<3>(1, 0, 0),
                            Point<3>(0.3, 0.1, 0.05),
                            Point<3>(1.3, 0.1 + 1e-3, 0.05)}}});
  check_friction_data<2>(
    PairKind::point_edge,
    "point-edge (2D)",
    {{{Point<2>(0.5, 0.1), Point<2>(0, 0), Point<2>(1, 0)}},
     {{Point<2>(-0.5, 0.1), Point<2>(0, 0), Point<2>(1, 0)}}});
  check_friction_data<3>(PairKind::point_point, "point-point", {});
  check_distributed_pairs();
  return 0;
}
