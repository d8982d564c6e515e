/// Triangulation (3.3.2.4) of a 1 M-cell helix grid (163 tours × 6152), one core, against the
/// cost of reading the grid's coordinates once (the memory floor) and — in the peer build
/// (bench_triangulate_pcl, HELIX_BENCH_PCL) — against PCL's OrganizedFastMesh with
/// TRIANGLE_ADAPTIVE_CUT on the same cells in the same process.

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/grid.hpp"
#include "process/mesh/triangulate.hpp"

#ifdef HELIX_BENCH_PCL
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/organized_fast_mesh.h>
#endif

namespace {

using helix::Grid;
namespace channel = helix::channel;

/// A room (a cylinder of radius 4 m around the sensor) with a 0.8 × 0.6 m board 1.5 m away,
/// 1 mm of deterministic range noise, every 97th cell without a return.
Grid make_grid() {
  constexpr std::size_t rows = 163, cols = 6152;
  Grid g(rows, cols, /*helix=*/true);
  g.set_col_step_rad(2 * std::numbers::pi / cols);
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0), y = g.add<double>(channel::kYM, 0.0),
       z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::uint64_t lcg = 12345;
  for (std::size_t k = 0; k < g.size(); ++k) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    if (k % 97 == 0) continue;
    const double q1 = static_cast<double>(k % cols) * g.col_step_rad();
    const double q2 = (-20.0 + 0.2 * static_cast<double>(k) / cols) * std::numbers::pi / 180;
    const double dx = std::cos(q2) * std::cos(q1), dy = std::sin(q2),
                 dz = std::cos(q2) * std::sin(q1);
    double r = 4.0 / std::hypot(dx, dz);
    if (dx > 0) {
      const double t = 1.5 / dx;
      if (std::abs(t * dz) < 0.4 && std::abs(t * dy) < 0.3) r = t;
    }
    r += (static_cast<double>(lcg >> 40) / 16777216.0 - 0.5) * 0.002;
    range[k] = r;
    x[k] = r * dx;
    y[k] = r * dy;
    z[k] = r * dz;
    valid[k] = 1;
  }
  return g;
}

/// Eqs. 3.25–3.29 per tour (the noise helper's stage computes the same; inlined so the benchmark
/// times triangulation alone).
std::vector<helix::process::TourResolution> resolutions(const Grid& g, int stepsize) {
  const auto r = g.get<double>(channel::kRangeM);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::vector<helix::process::TourResolution> out;
  for (std::size_t i = 0; i < g.rows(); ++i) {
    helix::process::TourResolution t;
    t.tour = static_cast<int>(i);
    const std::size_t o = i + 1 < g.rows() ? i + 1 : i - 1;
    double sum = 0, vsum = 0;
    std::size_t pairs = 0;
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(i, j), m = g.index(o, j);
      if (!valid[k]) continue;
      ++t.valid_points;
      sum += r[k];
      if (!valid[m]) continue;
      vsum += std::sqrt((x[k] - x[m]) * (x[k] - x[m]) + (y[k] - y[m]) * (y[k] - y[m]) +
                        (z[k] - z[m]) * (z[k] - z[m]));
      ++pairs;
    }
    t.average_range_m = sum / static_cast<double>(t.valid_points);
    t.horizontal_m = t.average_range_m * std::sqrt(2 * (1 - std::cos(stepsize * g.col_step_rad())));
    t.vertical_m = vsum / static_cast<double>(pairs);
    t.diagonal_m = std::hypot(t.horizontal_m, t.vertical_m);
    out.push_back(t);
  }
  return out;
}

const Grid& grid() {
  static const Grid g = make_grid();
  return g;
}

void BM_Triangulate(benchmark::State& state) {
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  const Grid& g = grid();
  helix::process::TriangulateOptions o;
  o.stepsize = static_cast<int>(state.range(0));
  o.horconst = 1.5;  // the thesis' Fig. 3.36 constants: nearly every cell meshed
  o.verconst = 1.2;
  o.diaconst = 1.5;
  const auto res = resolutions(g, o.stepsize);
  std::size_t triangles = 0;
  for (auto _ : state) {
    const helix::Mesh m = helix::process::triangulate(g, res, o);
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_Triangulate)->Arg(1)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: read every cell's x, y, z and valid once — the least any triangulation must do.
void BM_BaselineReadGrid(benchmark::State& state) {
  const Grid& g = grid();
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t k = 0; k < g.size(); ++k) sum += valid[k] ? x[k] + y[k] + z[k] : 0.0;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_BaselineReadGrid)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef HELIX_BENCH_PCL
// The peer: the same cells as an organized pcl::PointCloud (NaN where no return), meshed with
// TRIANGLE_ADAPTIVE_CUT at pixel size 1 (PCL's analogue of stepsize 1; it does not wrap seams).
void BM_PclOrganizedFastMesh(benchmark::State& state) {
  const Grid& g = grid();
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->width = static_cast<std::uint32_t>(g.cols());
  cloud->height = static_cast<std::uint32_t>(g.rows());
  cloud->is_dense = false;
  cloud->points.resize(g.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 0; k < g.size(); ++k)
    cloud->points[k] = valid[k] ? pcl::PointXYZ(static_cast<float>(x[k]), static_cast<float>(y[k]),
                                                static_cast<float>(z[k]))
                                : pcl::PointXYZ(nan, nan, nan);
  pcl::OrganizedFastMesh<pcl::PointXYZ> mesher;
  mesher.setInputCloud(cloud);
  mesher.setTrianglePixelSize(1);
  mesher.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_ADAPTIVE_CUT);
  std::size_t triangles = 0;
  for (auto _ : state) {
    std::vector<pcl::Vertices> polygons;
    mesher.reconstruct(polygons);
    triangles = polygons.size();
    benchmark::DoNotOptimize(polygons.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_PclOrganizedFastMesh)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace

BENCHMARK_MAIN();
