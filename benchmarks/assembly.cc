// The assembly per quadrature point against the constitutive kernel alone:
// energy, residual and tangent passes of the program's Assembler over a
// box in 3D (P1 tetrahedra, Q1 and Q2 hexahedra; Neo-Hookean, exact
// tangent, the left face held), at a smooth deformation, and the kernel
// evaluated at the same deformation gradients. Counters: ns per quadrature
// point. Run: build/benchmarks/assembly-benchmarks (doc/benchmarks.md).
#include <invertible_elasticity/app/program_parameters.h>
#include <invertible_elasticity/assembly/assembler.h>
#include <invertible_elasticity/assembly/terms.h>
#include <invertible_elasticity/simulation/parameters.h>
#include <invertible_elasticity/solid/elastic_solid.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/fe/fe_values.h>

#include <benchmark/benchmark.h>
#include <cmath>
#include <map>
#include <memory>
#include <string>

using namespace dealii;
using namespace InvertibleElasticity;

namespace
{
  struct Case
  {
    std::string  cell_type;
    std::string  subdivisions;
    unsigned int degree;
  };

  const std::map<std::string, Case> cases = {
    // About 30 000 quadrature points each.
    {"P1_tet", {"simplex", "12, 12, 12", 1}},        // 8 640 cells, 1 point
    {"Q1_hex", {"tensor product", "16, 16, 16", 1}}, // 4 096 cells, 8
    {"Q2_hex", {"tensor product", "10, 10, 10", 2}}, // 1 000 cells, 27
  };

  struct Setup
  {
    ParameterHandler                           prm;
    Simulation::Parameters                     parameters;
    std::unique_ptr<Solid::ElasticSolid<3>>    solid;
    std::unique_ptr<Assembly::Assembler<3>>    assembler;
    VectorType                                 u;
    TrilinosWrappers::SparseMatrix             matrix;
    std::unique_ptr<Assembly::MatrixPositions> positions;
    std::vector<Tensor<2, 3>>                  F;
    unsigned int                               n_points = 0;
  };

  // Emptied before MPI (and p4est) are finalized.
  std::map<std::string, std::unique_ptr<Setup>> made;

  Setup &
  setup(const std::string &name)
  {
    auto &s = made[name];
    if (s)
      return *s;
    s             = std::make_unique<Setup>();
    const Case &c = cases.at(name);
    App::declare_program_parameters(s->prm);
    s->prm.parse_input_from_string(
      "set Dimension = 3\n"
      "subsection Geometry\n  set Cell type = " +
      c.cell_type + "\n  set Subdivisions = " + c.subdivisions +
      "\nend\nsubsection Finite element\n  set Polynomial degree = " +
      std::to_string(c.degree) +
      "\nend\nsubsection Material\n  set Model = neo_hookean\n"
      "  set Tangent projection = none\nend\n"
      "subsection Boundary conditions\n  subsection Dirichlet 1\n"
      "    set Boundary ids = 0\n  end\nend\n");
    s->parameters.parse_parameters(s->prm);
    s->solid = std::make_unique<Solid::ElasticSolid<3>>(
      s->parameters.solid, false, 1., s->prm, MPI_COMM_WORLD);
    s->assembler = std::make_unique<Assembly::Assembler<3>>(*s->solid);
    s->assembler->add_term(
      std::make_shared<Assembly::ElasticTerm<3>>(*s->solid));
    s->solid->reinit_vector(s->u);
    s->solid->set_nodal_values(
      [](const Point<3> &X, const Point<3> &, const unsigned int comp) {
        return 0.1 * std::sin(2. * X[0] + comp) * X[1] + 0.05 * X[2];
      },
      nullptr,
      s->u);
    s->matrix.reinit(s->solid->discretization().sparsity);
    s->positions = s->assembler->matrix_positions(s->matrix);
    // The deformation gradients of the assembly, for the kernel alone.
    const auto &disc = s->solid->discretization();
    VectorType  ghosted;
    s->solid->reinit_ghosted(ghosted);
    ghosted = s->u;
    FEValues<3>               values(*disc.mapping,
                       *disc.fe,
                       disc.elastic_quadrature,
                       update_gradients);
    std::vector<Tensor<2, 3>> grad(disc.elastic_quadrature.size());
    for (const auto &cell : disc.dof_handler.active_cell_iterators())
      {
        values.reinit(cell);
        values[FEValuesExtractors::Vector(0)].get_function_gradients(ghosted,
                                                                     grad);
        for (auto G : grad)
          {
            for (unsigned int i = 0; i < 3; ++i)
              G[i][i] += 1.;
            s->F.push_back(G);
          }
      }
    s->n_points = s->F.size();
    return *s;
  }

  void
  per_point(benchmark::State &state, const unsigned int n_points)
  {
    state.counters["ns_per_point"] =
      benchmark::Counter(n_points * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate |
                           benchmark::Counter::kInvert);
  }

  void
  assembly(benchmark::State &state,
           const std::string name,
           const std::string what)
  {
    Setup                    &s = setup(name);
    Assembly::AssemblyRequest request;
    request.energy   = (what == "energy");
    request.residual = (what == "residual");
    request.tangent  = (what == "tangent");
    Assembly::AssemblyState at;
    at.displacement = &s.u;
    VectorType r;
    for (auto _ : state)
      {
        Assembly::AssemblyOutput output;
        output.residual          = &r;
        output.tangent           = &s.matrix;
        output.tangent_positions = s.positions.get();
        s.assembler->assemble(request, at, output);
        benchmark::DoNotOptimize(output.energy);
      }
    per_point(state, s.n_points);
    const auto &cache = *s.assembler->cell_cache();
    state.counters["cache_B_per_cell"] =
      (cache.memory_bytes() + s.positions->memory_bytes()) /
      static_cast<double>(cache.n_cells());
  }

  void
  kernel(benchmark::State &state, const std::string name, const bool tangent)
  {
    Setup      &s = setup(name);
    const auto &law =
      s.solid->materials().material(0, Solid::TangentVariant::exact);
    Material::MaterialPointResponse<3> response;
    for (auto _ : state)
      for (const auto &F : s.F)
        {
          law.evaluate(F, response, tangent);
          benchmark::DoNotOptimize(response);
        }
    per_point(state, s.n_points);
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const auto &c : cases)
    {
      for (const std::string what : {"energy", "residual", "tangent"})
        benchmark::RegisterBenchmark(
          ("Assembly/" + c.first + "/" + what).c_str(), assembly, c.first, what)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("Kernel/" + c.first + "/psi+P").c_str(),
                                   kernel,
                                   c.first,
                                   false)
        ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(
        ("Kernel/" + c.first + "/psi+P+dPdF").c_str(), kernel, c.first, true)
        ->Unit(benchmark::kMillisecond);
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  made.clear();
  return 0;
}
