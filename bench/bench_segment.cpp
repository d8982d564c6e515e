// segment() on a 1 M-cell helix grid (163 tours × 6152): a room (floor, four walls, ceiling) with
// a board and a pillar, 2 mm range noise. Baseline in the same run: one pass over the grid that
// measures each cell's distance to its right and lower neighbours — the least any breakpoint
// segmentation must do. Report the ratio of medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/grid.hpp"
#include "process/segment/segment.hpp"

namespace {

using helix::Grid;
namespace channel = helix::channel;

double cast(double ux, double uy, double uz) {
  double t = 1e9;
  auto plane = [&](double n_dot_u, double offset) {
    if (n_dot_u * offset > 0 && offset / n_dot_u < t) t = offset / n_dot_u;
  };
  plane(ux, 4.0);
  plane(ux, -2.5);
  plane(uz, 3.0);
  plane(uz, -3.0);
  plane(uy, -0.575);
  plane(uy, 2.4);
  // A 1 × 0.8 m board facing the sensor at 1.5 m.
  if (ux > 0) {
    const double tb = 1.5 / ux;
    if (tb < t && std::abs(tb * uz) < 0.5 && std::abs(tb * uy - 0.1) < 0.4) t = tb;
  }
  // A pillar of radius 0.2 m at (2, ·, 1.5).
  const double a = ux * ux + uz * uz, b = -2 * (ux * 2.0 + uz * 1.5), c = 4.0 + 2.25 - 0.04;
  const double disc = b * b - 4 * a * c;
  if (disc > 0) {
    const double tp = (-b - std::sqrt(disc)) / (2 * a);
    if (tp > 0 && tp < t) t = tp;
  }
  return t;
}

Grid room_grid() {
  const std::size_t rows = 163, cols = 6152;
  Grid g(rows, cols, /*helix=*/true);
  g.set_col_step_rad(2 * std::numbers::pi / static_cast<double>(cols));
  auto r = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM), y = g.add<double>(channel::kYM),
       z = g.add<double>(channel::kZM);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.002);
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double az = static_cast<double>(k % cols) * g.col_step_rad();
    // The elevation climbs along the helix: −30° … +30° over the tours.
    const double el = (-30.0 + 60.0 * static_cast<double>(k) / static_cast<double>(g.size())) *
                      std::numbers::pi / 180.0;
    const double ux = std::cos(el) * std::cos(az), uy = std::sin(el),
                 uz = std::cos(el) * std::sin(az);
    const double t = cast(ux, uy, uz) + noise(rng);
    r[k] = t;
    x[k] = t * ux;
    y[k] = t * uy;
    z[k] = t * uz;
    valid[k] = 1;
  }
  return g;
}

const Grid& grid() {
  static const Grid g = room_grid();
  return g;
}

void BM_BaselineNeighbourDistances(benchmark::State& state) {
  const Grid& g = grid();
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  for (auto _ : state) {
    std::size_t close = 0;
    for (std::size_t k = 0; k + g.cols() < g.size(); ++k) {
      const std::size_t a = k + 1, b = k + g.cols();
      const double d1 = std::hypot(x[k] - x[a], y[k] - y[a], z[k] - z[a]);
      const double d2 = std::hypot(x[k] - x[b], y[k] - y[b], z[k] - z[b]);
      close += static_cast<std::size_t>(d1 < 0.05) + static_cast<std::size_t>(d2 < 0.05);
    }
    benchmark::DoNotOptimize(close);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_BaselineNeighbourDistances)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Segment(benchmark::State& state, const char* method, int env_planes) {
  helix::process::SegmentOptions o;
  o.method = method;
  o.env_max_planes = env_planes;
  std::size_t objects = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Grid g = grid();
    state.ResumeTiming();
    objects = helix::process::segment(g, o).objects.size();
    benchmark::DoNotOptimize(objects);
  }
  state.counters["objects"] = static_cast<double>(objects);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid().size()));
}
BENCHMARK_CAPTURE(BM_Segment, constant, "constant", 8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Segment, constant_no_env, "constant", 0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Segment, dietmayer, "dietmayer", 8)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
