// What one Newton iteration pays for self-contact (issue 31, item 12): the
// parts of the surface barrier against the elastic assembly, on two plates
// of N x N x 1 hexahedra (1 m wide, 1/N thick; Geometry/Copies, the second
// plate a copy of the first, half a cell aside) whose faces are 0.5 d_hat
// apart, so that every vertex of the facing sides but one row of each (the
// row the half-cell shift puts past the other plate's edge) has pairs
// within d_hat: the most a contact of two surfaces costs. Their faces x = 0
// held. Cases by the surface's triangles (a quadrilateral face as two): 1e4
// (N = 35) and 1e5 (N = 111).
//
//   gather      CollisionSurface::positions(): every rank's vertices' current
//               positions, summed over the ranks (one allreduce)
//   broad       CollisionSurface::candidates() within d_hat with the
//               inclusion-exclusion terms (the R-tree built and queried)
//   energy      SelfContactTerm::add_global() for the energy alone, through
//               an assembler of that term alone (its loop over the cells is
//               empty): gather, broad phase, the pairs' distances and barrier
//   tangent     the same for residual and tangent (the pairs' gradients,
//               Hessians, the groups' PSD projection, the matrix entries)
//   couplings   SelfContactTerm::couplings() (the tangent's pattern)
//               (energy, tangent and couplings alternate between the state
//               and the plates 2.2 d_hat aside, so that each call finds its
//               pairs again, as the first Newton iteration of a step does)
//   ..._kept    the same, each call at the state of the last, where the
//               Verlet list of CollisionSurface::nearby() is kept (the
//               Newton iterations that move the surface by less than
//               d_hat / 2)
//   ccd         SelfContactTerm::feasible_step() along a direction that
//               closes the gap (the swept boxes' broad phase and additive CCD)
//   elastic     the elastic assembly of residual and tangent (ElasticTerm)
//
// and per call, on 1000 random pairs (PrimitiveDistance): the barrier's
// value, gradient and Hessian of a point-triangle and an edge-edge pair
// (Pair/KIND/closed: pair_energy(), the closed form; Pair/KIND/automatic:
// pair_energy_automatic(), nested Sacado), and the PSD projection of
// random symmetric 12 x 12 matrices with 3 negative eigenvalues
// (Projection/12: project_to_psd()).
//
// Fixed iteration counts, so that the ranks of an MPI run call the
// collectives alike; only rank 0 reports (to the console: a
// --benchmark_out file is written by every rank, give it to serial runs). Run
// (doc/benchmarks.md):
//
//   build/benchmarks/self-contact-benchmarks
//   mpirun -np 2 build/benchmarks/self-contact-benchmarks
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/contact/contact_model.h>
#include <invertible_elasticity/contact/primitive_distance.h>
#include <invertible_elasticity/contact/self_contact_term.h>
#include <invertible_elasticity/simulation/parameters.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <benchmark/benchmark.h>
#include <map>
#include <memory>
#include <random>
#include <string>

using namespace dealii;
using namespace InvertibleElasticity;

namespace
{
  // The activation distance; the plates are 1.5 d_hat apart at rest (the
  // rest check refuses less than d_hat), and the upper plate is then moved
  // d_hat down.
  constexpr double d_hat = 1e-3;

  struct Setup
  {
    ParameterHandler                                 prm;
    Simulation::Parameters                           parameters;
    std::unique_ptr<Solid::ElasticSolid<3>>          solid;
    std::unique_ptr<Contact::ContactModel<3>>        contact;
    std::shared_ptr<const Assembly::AssemblyTerm<3>> self_term;
    std::unique_ptr<Assembly::Assembler<3>>          elastic;
    std::unique_ptr<Assembly::Assembler<3>>          barrier;
    VectorType                                       u, d;
    /// u with both plates 2.2 d_hat aside (y): the same pairs, too far for
    /// the Verlet lists of u (CollisionSurface::nearby(): kept within
    /// d_hat / 2 for the assembly, d_hat for the widened pattern's
    /// 2 d_hat).
    VectorType                                 shifted;
    TrilinosWrappers::SparseMatrix             matrix;
    std::unique_ptr<Assembly::MatrixPositions> positions;
    unsigned int                               triangles  = 0;
    unsigned int                               candidates = 0;
    unsigned int                               active     = 0;
  };

  std::map<unsigned int, std::unique_ptr<Setup>> made;

  Setup &
  setup(const unsigned int n)
  {
    auto &s = made[n];
    if (s)
      return *s;
    s              = std::make_unique<Setup>();
    const double h = 1. / n;
    App::declare_program_parameters(s->prm);
    s->prm.parse_input_from_string(
      "set Dimension = 3\n"
      "subsection Geometry\n  set Upper corner = 1, 1, " +
      std::to_string(h) + "\n  set Subdivisions = " + std::to_string(n) + ", " +
      std::to_string(n) + ", 1\n  set Copies = " + std::to_string(0.5 * h) +
      ", 0, " + std::to_string(h + 1.5 * d_hat) +
      "\nend\n"
      "subsection Material\n  set Model = neo_hookean\n"
      "  set Young's modulus = 1e5\n  set Tangent projection = none\nend\n"
      "subsection Boundary conditions\n  subsection Dirichlet 1\n"
      "    set Boundary ids = 0\n  end\nend\n"
      "subsection Contact\n  set Self contact = true\n"
      "  set Activation distance = " +
      std::to_string(d_hat) + "\nend\n");
    s->parameters.parse_parameters(s->prm);
    s->solid = std::make_unique<Solid::ElasticSolid<3>>(
      s->parameters.solid, false, 1., s->prm, MPI_COMM_WORLD);
    s->contact =
      std::make_unique<Contact::ContactModel<3>>(*s->solid,
                                                 s->parameters.contact);
    for (const auto &term : s->contact->terms())
      if (term->name() == "self contact")
        s->self_term = term;
    AssertThrow(s->self_term, ExcMessage("no self-contact term"));
    s->elastic = std::make_unique<Assembly::Assembler<3>>(*s->solid);
    s->elastic->add_term(std::make_shared<Assembly::ElasticTerm<3>>(*s->solid));
    s->barrier = std::make_unique<Assembly::Assembler<3>>(*s->solid);
    s->barrier->add_term(s->self_term);
    // The upper plate d_hat down (0.5 d_hat apart), the direction another
    // d_hat down (the CCD stops it short of contact).
    s->solid->reinit_vector(s->u);
    s->solid->reinit_vector(s->d);
    const auto lowered =
      [h](const Point<3> &X, const Point<3> &, const unsigned int component) {
        return (component == 2 && X[2] > h + 0.75 * d_hat) ? -d_hat : 0.;
      };
    s->solid->set_nodal_values(lowered, nullptr, s->u);
    s->solid->set_nodal_values(lowered, nullptr, s->d);
    s->solid->reinit_vector(s->shifted);
    s->solid->set_nodal_values(
      [&](const Point<3> &X, const Point<3> &Y, const unsigned int component) {
        return lowered(X, Y, component) + (component == 1 ? 2.2 * d_hat : 0.);
      },
      nullptr,
      s->shifted);
    // The tangent's pattern with the pairs' couplings.
    Assembly::AssemblyState state;
    state.displacement = &s->u;
    std::vector<std::vector<types::global_dof_index>> groups;
    s->self_term->couplings(state, true, groups);
    TrilinosWrappers::SparsityPattern pattern;
    s->barrier->make_pattern(groups, pattern);
    s->matrix.reinit(pattern);
    s->positions        = s->barrier->matrix_positions(s->matrix);
    const auto &self    = *s->contact->self_contact();
    const auto &surface = self.collision_surface();
    s->triangles        = surface.faces().size();
    s->candidates =
      surface
        .candidates(surface.positions(s->u, 0.), nullptr, d_hat, true, true)
        .size();
    s->active = self.summary(s->u, 0.).active;
    return *s;
  }

  void
  count(benchmark::State &state, const Setup &s)
  {
    state.counters["triangles"]  = s.triangles;
    state.counters["candidates"] = s.candidates;
    state.counters["active"]     = s.active;
  }

  void
  part(benchmark::State &state, const unsigned int n, const std::string what)
  {
    Setup                  &s       = setup(n);
    const auto             &self    = *s.contact->self_contact();
    const auto             &surface = self.collision_surface();
    Assembly::AssemblyState at;
    at.displacement = &s.u;
    VectorType r;
    // energy, tangent, couplings: every other call at the shifted state,
    // so that each finds its pairs again (the first Newton iteration of a
    // step); with _kept, each at the same state as the last (the Verlet
    // list kept: CollisionSurface::nearby()).
    const bool kept =
      what.size() > 5 && what.substr(what.size() - 5) == "_kept";
    const std::string base  = kept ? what.substr(0, what.size() - 5) : what;
    unsigned int      calls = 0;
    for (auto _ : state)
      {
        if (!kept &&
            (base == "energy" || base == "tangent" || base == "couplings"))
          at.displacement = (calls++ % 2 == 0 ? &s.u : &s.shifted);
        if (base == "gather")
          benchmark::DoNotOptimize(surface.positions(s.u, 0.).data());
        else if (base == "broad")
          {
            const auto x = surface.positions(s.u, 0.);
            benchmark::DoNotOptimize(
              surface.candidates(x, nullptr, d_hat, true, true).size());
          }
        else if (base == "couplings")
          {
            std::vector<std::vector<types::global_dof_index>> groups;
            s.self_term->couplings(at, true, groups);
            benchmark::DoNotOptimize(groups.size());
          }
        else if (base == "ccd")
          benchmark::DoNotOptimize(self.feasible_step(s.u, s.d, 0.));
        else
          {
            Assembly::AssemblyRequest request;
            request.energy   = (base == "energy");
            request.residual = request.tangent =
              (base == "tangent" || base == "elastic");
            Assembly::AssemblyOutput output;
            output.residual          = &r;
            output.tangent           = &s.matrix;
            output.tangent_positions = s.positions.get();
            (base == "elastic" ? s.elastic : s.barrier)
              ->assemble(request, at, output);
            benchmark::DoNotOptimize(output.energy);
          }
      }
    count(state, s);
  }

  namespace PD = Contact::PrimitiveDistance;

  /// 1000 random pairs of @p kind with d_hat twice their distance.
  std::vector<std::pair<PD::PairPoints<3>, double>>
  random_pairs(const PD::PairKind kind)
  {
    std::mt19937                                      generator(31);
    std::uniform_real_distribution<double>            uniform(-1., 1.);
    std::vector<std::pair<PD::PairPoints<3>, double>> pairs;
    while (pairs.size() < 1000)
      {
        PD::PairPoints<3> x;
        for (auto &p : x)
          for (unsigned int i = 0; i < 3; ++i)
            p[i] = uniform(generator);
        const double d2 = PD::squared_distance<3>(kind, x);
        if (d2 > 1e-4)
          pairs.emplace_back(x, 2. * std::sqrt(d2));
      }
    return pairs;
  }

  void
  pair_kernel(benchmark::State  &state,
              const PD::PairKind kind,
              const bool         automatic)
  {
    const auto     pairs = random_pairs(kind);
    PD::PairEnergy e;
    for (auto _ : state)
      for (const auto &[x, d_hat] : pairs)
        {
          const auto c = PD::closest<3>(kind, x);
          (automatic ? PD::pair_energy_automatic<3> :
                       PD::pair_energy<3>)(kind, c, x, 1., d_hat, 0., 2, e);
          benchmark::DoNotOptimize(e.hessian(0, 0));
        }
    state.SetItemsProcessed(state.iterations() * pairs.size());
  }

  void
  projection(benchmark::State &state)
  {
    // Q diag(lambda) Q^T, Q from Gram-Schmidt of random vectors.
    std::mt19937                           generator(31);
    std::uniform_real_distribution<double> uniform(-1., 1.);
    const unsigned int                     n = 12;
    std::vector<FullMatrix<double>>        matrices;
    for (unsigned int m = 0; m < 1000; ++m)
      {
        FullMatrix<double> Q(n, n), A(n, n);
        for (unsigned int j = 0; j < n; ++j)
          {
            Vector<double> v(n);
            for (unsigned int i = 0; i < n; ++i)
              v[i] = uniform(generator);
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
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            for (unsigned int l = 0; l < n; ++l)
              A(i, j) += Q(i, l) * (l < 3 ? -1. : 1. + l) * Q(j, l);
        matrices.push_back(A);
      }
    for (auto _ : state)
      for (const auto &A : matrices)
        {
          FullMatrix<double> B(A);
          PD::project_to_psd(B);
          benchmark::DoNotOptimize(B(0, 0));
        }
    state.SetItemsProcessed(state.iterations() * matrices.size());
  }

  // Rank 0 reports; the others run the same calls silently.
  class Silent : public benchmark::BenchmarkReporter
  {
  public:
    bool
    ReportContext(const Context &) override
    {
      return true;
    }
    void
    ReportRuns(const std::vector<Run> &) override
    {}
  };
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int n : {35u, 111u})
    for (const std::string what : {"gather",
                                   "broad",
                                   "energy",
                                   "tangent",
                                   "couplings",
                                   "energy_kept",
                                   "tangent_kept",
                                   "couplings_kept",
                                   "ccd",
                                   "elastic"})
      benchmark::RegisterBenchmark(("SelfContact/" +
                                    std::string(n == 35 ? "1e4" : "1e5") +
                                    "_triangles/" + what)
                                     .c_str(),
                                   part,
                                   n,
                                   what)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(n == 35 ? 20 : 4);
  for (const auto &[name, kind] :
       {std::make_pair("point_triangle", PD::PairKind::point_triangle),
        std::make_pair("edge_edge", PD::PairKind::edge_edge)})
    for (const bool automatic : {false, true})
      benchmark::RegisterBenchmark((std::string("Pair/") + name +
                                    (automatic ? "/automatic" : "/closed"))
                                     .c_str(),
                                   pair_kernel,
                                   kind,
                                   automatic)
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(20);
  benchmark::RegisterBenchmark("Projection/12", projection)
    ->Unit(benchmark::kMicrosecond)
    ->Iterations(20);
  benchmark::Initialize(&argc, argv);
  Silent silent;
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    benchmark::RunSpecifiedBenchmarks();
  else
    benchmark::RunSpecifiedBenchmarks(&silent);
  benchmark::Shutdown();
  made.clear();
  return 0;
}
