// ns per signed distance of an obstacle's shape (source/contact/
// shapes/), value only (every contact point, every energy evaluation)
// and with derivatives (the points within d_hat), on 1024 points cycled
// through: near the surface (within 5 cm, where the barrier acts) and far
// from it (0.5 to 2 m away, the rest of a body's boundary). The gear of
// Fig. 10 (12 teeth, R 0.6 m, A 0.04 m) has no closed form: its nearest
// point is searched (doc/benchmarks.md, "Contact").
#include <invertible_elasticity/contact/shape.h>

#include <benchmark/benchmark.h>
#include <cmath>
#include <random>
#include <vector>

using namespace dealii;
using namespace InvertibleElasticity::Contact;

namespace
{
  /// The sizes every shape here takes what it uses from (the torus's tube
  /// of radius 0.6 about the circle of radius 1.2: its inner surface is
  /// the circle of radius 0.6).
  ShapeSizes
  fig10_sizes()
  {
    ShapeSizes s;
    s.set("Radius", 0.6);
    s.set("Tooth height", 0.04);
    s.set("Teeth", 12.);
    s.set("Half length", 1.5);
    s.set("Major radius", 1.2);
    return s;
  }

  /// Points at distance [lo, hi] beyond the circle of radius 0.6 about the
  /// z axis (the gear's, the torus's and the sphere's size), |z| < 1.
  std::vector<Point<3>>
  points(const double lo, const double hi)
  {
    std::mt19937                           random(11);
    std::uniform_real_distribution<double> u(0., 1.);
    std::vector<Point<3>>                  result;
    for (unsigned int i = 0; i < 1024; ++i)
      {
        const double a = 2. * M_PI * u(random);
        const double r = 0.6 + 0.04 + lo + (hi - lo) * u(random);
        result.emplace_back(r * std::cos(a),
                            r * std::sin(a),
                            2. * u(random) - 1.);
      }
    return result;
  }

  void
  distance(benchmark::State &state,
           const char       *shape,
           const bool        near,
           const bool        derivatives)
  {
    const auto   phi = ShapeRegistry::create<3>(shape, fig10_sizes());
    const auto   y   = near ? points(0., 0.05) : points(0.5, 2.);
    unsigned int n   = 0;
    for (auto _ : state)
      {
        if (derivatives)
          {
            auto v = phi->evaluate(y[n++ & 1023]);
            benchmark::DoNotOptimize(v);
          }
        else
          {
            double v = phi->value(y[n++ & 1023]);
            benchmark::DoNotOptimize(v);
          }
      }
  }
} // namespace

BENCHMARK_CAPTURE(distance, sphere_near_value, "sphere", true, false);
BENCHMARK_CAPTURE(distance, torus_near_value, "torus", true, false);
BENCHMARK_CAPTURE(distance, gear_near_value, "gear", true, false);
BENCHMARK_CAPTURE(distance, gear_far_value, "gear", false, false);
BENCHMARK_CAPTURE(distance, sphere_near_derivatives, "sphere", true, true);
BENCHMARK_CAPTURE(distance, gear_near_derivatives, "gear", true, true);
