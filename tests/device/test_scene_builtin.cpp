// The chapter-4 scenes: each loads, matches its shipped file, is a closed room with the floor
// 575 mm below the mirror axis, and its designed beams hit their boards at the designed range.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/scene/scene_file.hpp"
#include "shared_data.hpp"

namespace helix::sim {
namespace {

OpticsOptions ideal() {
  OpticsOptions o;
  o.range_noise = false;
  o.calibration_residual = 0.0;
  return o;
}

// Directions spread evenly over the whole sphere (Fibonacci lattice).
std::vector<Eigen::Vector3d> sphere_directions(int n) {
  std::vector<Eigen::Vector3d> out;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1.0 - y * y);
    out.emplace_back(r * std::cos(golden * i), y, r * std::sin(golden * i));
  }
  return out;
}

TEST(BuiltinScenes, TheChapterFourSetIsComplete) {
  const std::vector<std::string> expected = {"flat-board",
                                             "board-tilted-back-45",
                                             "board-tilted-front-45",
                                             "board-tilted-right-45",
                                             "cylinder",
                                             "boards-45",
                                             "boards-60",
                                             "boards-90",
                                             "two-objects",
                                             "corridor",
                                             "big-board-5m",
                                             "big-board-7.5m",
                                             "big-board-8m",
                                             "big-board-8.5m",
                                             "big-board-9m",
                                             "big-board-10m"};
  EXPECT_EQ(builtin_scene_names(), expected);
  for (const auto& info : builtin_scenes()) EXPECT_FALSE(info.description.empty()) << info.name;
}

class EachBuiltin : public ::testing::TestWithParam<std::string> {};

TEST_P(EachBuiltin, LoadsAndMatchesItsShippedFile) {
  const Scene s = load_builtin_scene(GetParam());
  EXPECT_EQ(s.name, GetParam());
  EXPECT_FALSE(s.reference_beams.empty());
  const Scene file = load_scene_file(
      io::testing::source_path(std::filesystem::path("scenes") / (GetParam() + ".json")));
  ASSERT_EQ(file.surfaces.size(), s.surfaces.size());
  for (std::size_t i = 0; i < s.surfaces.size(); ++i)
    EXPECT_EQ(file.surfaces[i].name, s.surfaces[i].name);
}

TEST_P(EachBuiltin, FloorIsAtTheMirrorAxisHeightAndABeamDownHitsIt) {
  const RigProfile rig = default_rig_profile();
  const Optics optics(load_builtin_scene(GetParam()), rig, ideal());
  std::mt19937_64 rng(7);
  const BeamReturn r = optics.measure(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitY(),
                                      rig.temperature_set_point_c, rng);
  ASSERT_GE(r.surface_id, 0);
  const Surface& floor = optics.scene().surfaces[static_cast<std::size_t>(r.surface_id)];
  EXPECT_TRUE(floor.name.ends_with("/floor")) << floor.name;
  EXPECT_NEAR(r.true_range_m, rig.mirror_axis_height_m, 1e-9);
  EXPECT_NEAR(r.range_m, rig.mirror_axis_height_m, 1e-3);
  EXPECT_FALSE(r.weak);
}

TEST_P(EachBuiltin, DesignedBeamsHitTheirBoardAtTheDesignedRange) {
  const RigProfile rig = default_rig_profile();
  const Optics optics(load_builtin_scene(GetParam()), rig, ideal());
  std::mt19937_64 rng(11);
  for (const ReferenceBeam& b : optics.scene().reference_beams) {
    const BeamReturn r =
        optics.measure(Eigen::Vector3d::Zero(), b.direction, rig.temperature_set_point_c, rng);
    ASSERT_GE(r.surface_id, 0) << b.surface;
    EXPECT_EQ(optics.scene().surfaces[static_cast<std::size_t>(r.surface_id)].name, b.surface);
    EXPECT_NEAR(r.true_range_m, b.range_m, 1e-5) << b.surface;
    // Glossy doors (corridor) return a multipath mix off normal incidence; every other designed
    // target is diffuse and must read its range within 1 mm.
    if (optics.scene().find_surface(b.surface)->material.specular == 0.0) {
      EXPECT_NEAR(r.range_m, b.range_m, 1e-3) << b.surface;
    }
    EXPECT_FALSE(r.mixed) << b.surface;
  }
}

TEST_P(EachBuiltin, IsClosedEveryDirectionHitsSomethingWithinMaxRange) {
  const RigProfile rig = default_rig_profile();
  const Optics optics(load_builtin_scene(GetParam()), rig);
  std::mt19937_64 rng(3);
  int returned = 0;
  const auto dirs = sphere_directions(4000);
  for (const auto& d : dirs) {
    const BeamReturn r =
        optics.measure(Eigen::Vector3d::Zero(), d, rig.temperature_set_point_c, rng);
    ASSERT_GE(r.surface_id, 0) << d.transpose();
    ASSERT_GT(r.true_range_m, 0.0);
    ASSERT_LT(r.true_range_m, rig.sensor_max_range_m);
    returned += r.range_m > 0;
  }
  // Only grazing hits far down the corridors may fall below the detector floor.
  EXPECT_GT(returned, static_cast<int>(dirs.size() * 95 / 100));
}

INSTANTIATE_TEST_SUITE_P(Scenes, EachBuiltin, ::testing::ValuesIn(builtin_scene_names()),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (c == '-' || c == '.') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace helix::sim
