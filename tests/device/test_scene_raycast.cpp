// Ray casting: analytic ranges to spheres, cylinders and planes match closed forms to 1e-6 m;
// Embree agrees with a brute-force loop over a mesh; packets agree with single rays; concurrent
// use is safe.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <thread>

#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/intersect.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/scene/raycaster.hpp"
#include "scene_test_util.hpp"

namespace helix::sim {
namespace {

using test::scene_from_text;

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Vector3d v(g(rng), g(rng), g(rng));
  return v.normalized();
}

TEST(Raycast, SphereRangesMatchTheClosedForm) {
  const Raycaster rc(scene_from_text(R"({"objects": [
      {"name": "ball", "type": "sphere", "radius_m": 0.5, "pose": {"position_m": [3, 0, 0]}}]})"));
  EXPECT_NEAR(rc.cast({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}).range_m, 2.5, 1e-9);
  // Offset by 0.3 m: t = 3 − sqrt(0.5² − 0.3²) = 2.6.
  const RayHit h = rc.cast({Eigen::Vector3d(0, 0.3, 0), Eigen::Vector3d::UnitX()});
  EXPECT_NEAR(h.range_m, 2.6, 1e-9);
  EXPECT_TRUE(h.normal.isApprox(Eigen::Vector3d(-0.8, 0.6, 0), 1e-9));
  EXPECT_FALSE(rc.cast({Eigen::Vector3d(0, 0.51, 0), Eigen::Vector3d::UnitX()}).hit());
  // Random rays from the origin towards the sphere: law of cosines, t = d cos a − sqrt(r² − d² sin²
  // a).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ang(0, std::asin(0.5 / 3.0) * 0.999);
  std::uniform_real_distribution<double> roll(0, 2 * std::numbers::pi);
  for (int i = 0; i < 2000; ++i) {
    const double a = ang(rng), b = roll(rng);
    const Eigen::Vector3d d(std::cos(a), std::sin(a) * std::cos(b), std::sin(a) * std::sin(b));
    const double expect = 3 * std::cos(a) - std::sqrt(0.25 - 9 * std::sin(a) * std::sin(a));
    const RayHit r = rc.cast({Eigen::Vector3d::Zero(), d});
    ASSERT_TRUE(r.hit());
    ASSERT_NEAR(r.range_m, expect, 1e-6) << i;
  }
}

TEST(Raycast, CylinderRangesMatchTheClosedForm) {
  const Raycaster rc(scene_from_text(R"({"objects": [
      {"name": "drum", "type": "cylinder", "radius_m": 0.4, "height_m": 2, "pose": {"position_m": [2, 0, 0]}},
      {"name": "pipe", "type": "cylinder", "radius_m": 0.25, "height_m": 3, "caps": false,
       "pose": {"position_m": [0, 0, -2], "ypr_deg": [0, 0, 90]}}]})"));
  // Upright drum: in the horizontal plane the side is a circle of radius 0.4 about (2, 0).
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> ang(-std::asin(0.4 / 2) * 0.999,
                                             std::asin(0.4 / 2) * 0.999);
  std::uniform_real_distribution<double> elev(-0.3, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const double a = ang(rng), e = elev(rng);
    const Eigen::Vector3d d(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a));
    const double horizontal = 2 * std::cos(a) - std::sqrt(0.16 - 4 * std::sin(a) * std::sin(a));
    const RayHit r = rc.cast({Eigen::Vector3d::Zero(), d});
    ASSERT_TRUE(r.hit());
    ASSERT_NEAR(r.range_m, horizontal / std::cos(e), 1e-6) << i;
    ASSERT_EQ(rc.scene().surfaces[static_cast<std::size_t>(r.surface_id)].name, "drum/side");
  }
  // Straight down onto the cap from above: the top disc at y = 1.
  const RayHit cap = rc.cast({Eigen::Vector3d(2, 3, 0.1), -Eigen::Vector3d::UnitY()});
  EXPECT_EQ(rc.scene().surfaces[static_cast<std::size_t>(cap.surface_id)].name, "drum/top");
  EXPECT_NEAR(cap.range_m, 2.0, 1e-9);
  // The rolled pipe lies along z... roll 90° turns +y to +z: axis along z through (0, 0, −2).
  const RayHit pipe = rc.cast({Eigen::Vector3d(0, 1, -2.5), -Eigen::Vector3d::UnitY()});
  EXPECT_EQ(rc.scene().surfaces[static_cast<std::size_t>(pipe.surface_id)].name, "pipe/side");
  EXPECT_NEAR(pipe.range_m, 0.75, 1e-9);
}

TEST(Raycast, TiltedPlaneRangesMatchTheClosedForm) {
  const Raycaster rc(scene_from_text(R"({"objects": [
      {"name": "p", "type": "plane", "center_m": [2, 0.5, 0.3], "normal": [-1, 0.7, 0.2], "up": [0, 1, 0],
       "size_m": [3, 3]}]})"));
  const Eigen::Vector3d n = Eigen::Vector3d(-1, 0.7, 0.2).normalized(), c(2, 0.5, 0.3);
  std::mt19937_64 rng(8);
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector3d d = random_unit(rng);
    const RayHit r = rc.cast({Eigen::Vector3d::Zero(), d});
    if (!r.hit()) continue;
    ++hits;
    ASSERT_NEAR(r.range_m, n.dot(c) / n.dot(d), 1e-6);
    ASSERT_LE(r.normal.dot(d), 0.0);  // normals face the ray
  }
  EXPECT_GT(hits, 100);
}

TEST(Raycast, EmbreeAgreesWithABruteForceLoopOverAMesh) {
  // A random triangle soup as an OBJ mesh.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-2, 2);
  std::string obj;
  const int tris = 300;
  for (int i = 0; i < 3 * tris; ++i)
    obj += "v " + std::to_string(u(rng) + 4) + " " + std::to_string(u(rng)) + " " +
           std::to_string(u(rng)) + "\n";
  for (int i = 0; i < tris; ++i)
    obj += "f " + std::to_string(3 * i + 1) + " " + std::to_string(3 * i + 2) + " " +
           std::to_string(3 * i + 3) + "\n";
  test::TempDir dir;
  dir.write("soup.obj", obj);
  const std::string scene_path =
      dir.write("s.json", R"({"objects": [{"name": "soup", "type": "mesh", "file": "soup.obj"}]})");
  const Raycaster rc(load_scene_file(scene_path));
  const auto& mesh = std::get<TriangleMesh>(rc.scene().surfaces[0].geometry);
  EXPECT_EQ(rc.triangle_count(), static_cast<std::size_t>(tris));
  int agree = 0, hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d d =
        (Eigen::Vector3d(4, 0, 0) + Eigen::Vector3d(u(rng), u(rng), u(rng))).normalized();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles) {
      double range = 0;
      if (intersect_triangle(mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]],
                             Eigen::Vector3d::Zero(), d, 0, best, range))
        best = range;
    }
    const RayHit r = rc.cast({Eigen::Vector3d::Zero(), d});
    hits += std::isfinite(best);
    // Rays within float rounding of a triangle edge may differ; everything else must agree.
    agree += std::isfinite(best) == r.hit() && (!r.hit() || std::abs(r.range_m - best) < 1e-6);
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GE(agree, 2995);
}

TEST(Raycast, PacketsAgreeWithSingleRays) {
  const Raycaster rc(load_builtin_scene("two-objects"));
  std::mt19937_64 rng(10);
  std::vector<Ray> rays;
  for (int i = 0; i < 37; ++i) rays.push_back({Eigen::Vector3d(0, 0.01 * i, 0), random_unit(rng)});
  std::vector<RayHit> hits(rays.size());
  rc.cast(rays, hits);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayHit one = rc.cast(rays[i]);
    EXPECT_EQ(one.surface_id, hits[i].surface_id);
    EXPECT_DOUBLE_EQ(one.range_m, hits[i].range_m);
  }
}

TEST(Raycast, ConcurrentMeasureCallsGiveTheSerialResults) {
  const RigProfile rig = default_rig_profile();
  const Optics optics(load_builtin_scene("corridor"), rig);
  // 5000 beams a thread under ASan + UBSan (HELIX_TEST_SANITIZED), 20 000 in Release.
  const int beams = HELIX_TEST_SANITIZED ? 5000 : 20000;
  auto run = [&](std::uint64_t seed, std::vector<BeamReturn>& out) {
    std::mt19937_64 rng(seed), dirs(seed + 100);
    for (int i = 0; i < beams; ++i)
      out.push_back(optics.measure(Eigen::Vector3d::Zero(), random_unit(dirs), 25.0, rng));
  };
  std::vector<BeamReturn> a, b, serial_a, serial_b;
  std::thread ta([&] { run(1, a); }), tb([&] { run(2, b); });
  ta.join();
  tb.join();
  run(1, serial_a);
  run(2, serial_b);
  auto same = [](const std::vector<BeamReturn>& x, const std::vector<BeamReturn>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].range_m != y[i].range_m || x[i].amplitude != y[i].amplitude ||
          x[i].surface_id != y[i].surface_id || x[i].mixed != y[i].mixed)
        return false;
    return true;
  };
  EXPECT_TRUE(same(a, serial_a));
  EXPECT_TRUE(same(b, serial_b));
}

}  // namespace
}  // namespace helix::sim
