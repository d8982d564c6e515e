// Registration of the shared Kurt3D pair (scan000 ← scan001, 1.57 m along a corridor), as
// `helixscan register` runs it: the points with grid normals, downsampled into the ICP levels,
// then point-to-plane ICP from identity. Skipped when the shared data folder is absent.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "io/sensors/organized_scan.hpp"
#include "process/register/icp.hpp"
#include "process/register/oriented_points.hpp"

namespace {

using namespace helix;

struct Kurt3dPair {
  process::OrientedPoints target, source;
  bool ok = false;
};

const Kurt3dPair& pair() {
  static const Kurt3dPair p = [] {
    Kurt3dPair out;
    const std::string dir = HELIX_SHARED_DATA_DIR "/3dtk-kurt3d/";
    if (!std::filesystem::exists(dir + "scan000.3d")) return out;
    out.target = process::oriented_points_from_grid(io::read_organized_scan(dir + "scan000.3d"));
    out.source = process::oriented_points_from_grid(io::read_organized_scan(dir + "scan001.3d"));
    out.ok = true;
    return out;
  }();
  return p;
}

// ICP alone on the prepared levels (the figure beside Open3D's registration_icp).
void BM_Kurt3dIcp(benchmark::State& state) {
  const Kurt3dPair& p = pair();
  if (!p.ok) {
    state.SkipWithError("the shared Kurt3D scans are absent");
    return;
  }
  const process::IcpOptions options;
  const process::ScanPyramid target(p.target, options), source(p.source, options);
  double fitness = 0;
  for (auto _ : state) {
    const process::IcpResult r = process::icp(source, target, Eigen::Isometry3d::Identity(), options);
    fitness = r.fit.fitness;
    benchmark::DoNotOptimize(r.T_target_source);
  }
  state.counters["fitness"] = fitness;
}
BENCHMARK(BM_Kurt3dIcp)->Unit(benchmark::kMillisecond);

// The levels (voxel downsampling and kd-trees) and ICP: what a pair costs from its points.
void BM_Kurt3dPyramidsAndIcp(benchmark::State& state) {
  const Kurt3dPair& p = pair();
  if (!p.ok) {
    state.SkipWithError("the shared Kurt3D scans are absent");
    return;
  }
  const process::IcpOptions options;
  for (auto _ : state) {
    const process::ScanPyramid target(p.target, options), source(p.source, options);
    benchmark::DoNotOptimize(
        process::icp(source, target, Eigen::Isometry3d::Identity(), options).T_target_source);
  }
}
BENCHMARK(BM_Kurt3dPyramidsAndIcp)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
