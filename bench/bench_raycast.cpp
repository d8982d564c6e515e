// Ray casting and the full sensor model, rays or beams per second. Baseline in the same process:
// a brute-force loop over every triangle of the same scene (what Embree's BVH saves).

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <random>
#include <vector>

#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/intersect.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/scene/raycaster.hpp"

namespace helix::sim {
namespace {

// The flat-board room with a tessellated ball (a UV sphere of ~2000 triangles) beside the board:
// a triangle-only scene both Embree and the brute-force loop can cast against.
Scene mesh_scene() {
  Scene s = load_builtin_scene("flat-board");
  TriangleMesh ball;
  const int rings = 24, segments = 48;
  const Eigen::Vector3d c(1.2, 0.3, -0.8);
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segments;
      ball.vertices_m.push_back(c + 0.3 * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::cos(th),
                                                          std::sin(th) * std::sin(ph)));
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = static_cast<std::uint32_t>(i * segments + j);
      const auto b = static_cast<std::uint32_t>(i * segments + (j + 1) % segments);
      ball.triangles.push_back({a, b, a + segments});
      ball.triangles.push_back({b, b + segments, a + segments});
    }
  // Flat surfaces as their two triangles, so the brute-force loop sees exactly Embree's input.
  Scene out;
  out.name = "flat-board+ball";
  for (const Surface& surf : s.surfaces) {
    const auto& p = std::get<PlaneRect>(surf.geometry);
    const Eigen::Vector3d u = p.up * (p.height_m / 2), r = p.right() * (p.width_m / 2);
    TriangleMesh quad;
    quad.vertices_m = {p.center_m - u - r, p.center_m - u + r, p.center_m + u + r,
                       p.center_m + u - r};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    out.surfaces.push_back(Surface{static_cast<std::int32_t>(out.surfaces.size()), surf.name,
                                   surf.object, quad, surf.material});
  }
  out.surfaces.push_back(
      Surface{static_cast<std::int32_t>(out.surfaces.size()), "ball", "ball", ball, Material{}});
  return out;
}

std::vector<Ray> directions(std::size_t n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::vector<Ray> rays(n);
  for (auto& r : rays) r.direction = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  return rays;
}

void BM_BruteForceTriangles(benchmark::State& state) {
  const Scene scene = mesh_scene();
  const auto rays = directions(4096);
  std::size_t i = 0, tris = 0;
  for (const auto& s : scene.surfaces) tris += std::get<TriangleMesh>(s.geometry).triangles.size();
  for (auto _ : state) {
    const Ray& ray = rays[i++ & 4095];
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : scene.surfaces) {
      const auto& m = std::get<TriangleMesh>(s.geometry);
      for (const auto& t : m.triangles) {
        double range = 0;
        if (intersect_triangle(m.vertices_m[t[0]], m.vertices_m[t[1]], m.vertices_m[t[2]],
                               ray.origin_m, ray.direction, 0, best, range))
          best = range;
      }
    }
    benchmark::DoNotOptimize(best);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(tris);
}
BENCHMARK(BM_BruteForceTriangles);

void BM_EmbreeTriangles(benchmark::State& state) {
  const Raycaster rc(mesh_scene());
  const auto rays = directions(4096);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(rc.cast(rays[i++ & 4095]));
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(rc.triangle_count());
}
BENCHMARK(BM_EmbreeTriangles);

// Packets of 8 nearly parallel rays, as a beam's footprint sends them.
void BM_EmbreePacketsOf8(benchmark::State& state) {
  const Raycaster rc(mesh_scene());
  const auto dirs = directions(4096);
  std::array<Ray, 8> packet;
  std::array<RayHit, 8> hits;
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d d = dirs[i++ & 4095].direction;
    for (std::size_t k = 0; k < 8; ++k)
      packet[k] = {Eigen::Vector3d(0.001 * static_cast<double>(k), 0, 0),
                   (d + Eigen::Vector3d(0, 2e-4 * static_cast<double>(k), 0)).normalized()};
    rc.cast(packet, hits);
    benchmark::DoNotOptimize(hits);
  }
  state.SetItemsProcessed(8 * state.iterations());
}
BENCHMARK(BM_EmbreePacketsOf8);

// The whole sensor model per beam (8 sub-rays, multipath where glossy), on a built-in scene,
// with the helix's directions: azimuth sweeping, elevation 0–60°.
void BM_OpticsMeasure(benchmark::State& state, const char* scene) {
  static const RigProfile rig = default_rig_profile();
  static std::map<std::string, std::unique_ptr<Optics>> cache;
  static std::mutex mu;
  const Optics* optics;
  {
    std::lock_guard lock(mu);
    auto& slot = cache[scene];
    if (!slot) slot = std::make_unique<Optics>(load_builtin_scene(scene), rig);
    optics = slot.get();
  }
  std::mt19937_64 rng(static_cast<std::uint64_t>(state.thread_index()) + 1);
  std::uint64_t k = static_cast<std::uint64_t>(state.thread_index()) * 7919;
  for (auto _ : state) {
    const double q1 = 2 * std::numbers::pi * static_cast<double>(k % 6152) / 6152;
    const double q2 = (std::numbers::pi / 3) * static_cast<double>(k % 1000003) / 1000003.0;
    ++k;
    const Eigen::Vector3d d(std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1));
    benchmark::DoNotOptimize(optics->measure(Eigen::Vector3d::Zero(), d, 33.5, rng));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_OpticsMeasure, flat_board, "flat-board");
BENCHMARK_CAPTURE(BM_OpticsMeasure, two_objects, "two-objects");
BENCHMARK_CAPTURE(BM_OpticsMeasure, corridor, "corridor");
// The same beams measured in blocks of 256 (BeamSensor::measure_beams, as the rig does): two
// footprints per 16-ray Embree packet where the CPU has AVX-512.
void BM_OpticsBlock(benchmark::State& state, const char* scene) {
  const Optics optics(load_builtin_scene(scene), default_rig_profile());
  std::vector<Beam> beams(256);
  std::vector<BeamReturn> out(beams.size());
  std::mt19937_64 rng(1);
  std::uint64_t k = 0;
  for (auto _ : state) {
    for (Beam& b : beams) {
      const double q1 = 2 * std::numbers::pi * static_cast<double>(k % 6152) / 6152;
      const double q2 = (std::numbers::pi / 3) * static_cast<double>(k % 1000003) / 1000003.0;
      ++k;
      b = {Eigen::Vector3d::Zero(),
           Eigen::Vector3d(std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1)),
           33.5, rng()};
    }
    optics.measure_beams(beams, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(beams.size()));
}
BENCHMARK_CAPTURE(BM_OpticsBlock, flat_board, "flat-board");
BENCHMARK_CAPTURE(BM_OpticsBlock, two_objects, "two-objects");
BENCHMARK_CAPTURE(BM_OpticsBlock, corridor, "corridor");
// All cores (wall time, items summed over threads): the "as fast as the machine allows" rate.
BENCHMARK_CAPTURE(BM_OpticsMeasure, corridor, "corridor")->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_OpticsMeasure, corridor, "corridor")->Threads(2)->UseRealTime();

}  // namespace
}  // namespace helix::sim

BENCHMARK_MAIN();
