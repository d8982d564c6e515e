// Segmentation of real scans (GPLv3 Kurt3D data read from HELIX_SHARED_DATA_DIR, skipped where
// absent): the largest environment surfaces are planes with RMS under 3 cm, the floor horizontal
// and the walls vertical, with the scan's pose applied or not; organized PCD in all three
// encodings segments exactly like the grid it was written from.
#include <gtest/gtest.h>
#include <lzf.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/sensors/organized_scan.hpp"
#include "process/segment.hpp"
#include "shared_data.hpp"
#include "synthetic_scan.hpp"

namespace helix::process {
namespace {

void check_kurt3d(const std::string& path, const char* method) {
  Grid g = io::read_organized_scan(path);
  SegmentOptions o;
  o.method = method;
  const SegmentResult r = segment(g, o);
  std::vector<const ObjectInfo*> env;
  std::size_t env_points = 0, usable = 0;
  for (const auto& ob : r.objects)
    if (ob.environment) {
      env.push_back(&ob);
      env_points += ob.points;
    }
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k) usable += valid[k];
  ASSERT_GE(env.size(), 3u);
  std::sort(env.begin(), env.end(), [](auto* a, auto* b) { return a->points > b->points; });
  bool floor = false;
  std::size_t walls = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const ObjectInfo& e = *env[i];
    EXPECT_EQ(e.shape, "plane");
    EXPECT_LT(e.plane.rms_m, 0.03);   // the bound
    EXPECT_LT(e.plane.rms_m, 0.015);  // measured: about 1 cm, the scanner's own noise
    const double ny = std::abs(e.plane.normal.y());
    if (ny > 0.98 && e.bbox_max_m[1] < -0.2) floor = true;  // below the scanner
    walls += ny < 0.1;
    std::printf(
        "%s %s: env %zu: %zu points, normal (%.3f %.3f %.3f), rms %.1f mm, extent %.1f x "
        "%.1f m\n",
        path.c_str(), method, i, e.points, e.plane.normal.x(), e.plane.normal.y(),
        e.plane.normal.z(), 1000 * e.plane.rms_m, e.extent_m[0], e.extent_m[1]);
  }
  EXPECT_TRUE(floor);
  EXPECT_GE(walls, 1u);
  // The environment is much of an indoor scan (measured 49–76 % over the methods and scans).
  EXPECT_GT(env_points * 10, usable * 4) << env_points << " of " << usable;
  std::printf("%s %s: %zu segments, %zu objects, %zu environment planes, %zu of %zu points\n",
              path.c_str(), method, r.segments, r.objects.size(), env.size(), env_points, usable);
}

// One test per method, so ctest runs them side by side. Each method segments both scans; under
// the sanitizers (segmentation some 100 times slower) each method segments one of them, the two
// alternating over the methods, and the Release run checks all ten at full size.
constexpr const char* kMethods[] = {"constant", "dietmayer", "santos", "lee", "abd"};

class SegmentKurt3d : public ::testing::TestWithParam<std::size_t> {};

TEST_P(SegmentKurt3d, LargestEnvironmentSurfacesArePlanes) {
  HELIX_REQUIRE_SHARED(s0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(s1, "3dtk-kurt3d/scan001.3d");  // read in the scanner's frame
  const std::size_t i = GetParam();
  const char* m = kMethods[i];
  if (!HELIX_TEST_SANITIZED || i % 2 == 0) check_kurt3d(s0, m);
  if (!HELIX_TEST_SANITIZED || i % 2 == 1) check_kurt3d(s1, m);
}

INSTANTIATE_TEST_SUITE_P(Methods, SegmentKurt3d, ::testing::Range<std::size_t>(0, 5),
                         [](const auto& method) { return std::string(kMethods[method.param]); });

// An organized PCD of a grid: x y z as float32 in the given encoding.
std::string organized_pcd(const Grid& g, const std::string& data) {
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::string s = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  s += "WIDTH " + std::to_string(g.cols()) + "\nHEIGHT " + std::to_string(g.rows()) +
       "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(g.size()) + "\nDATA " + data + "\n";
  std::vector<float> xyz;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    xyz.push_back(valid[k] ? static_cast<float>(x[k]) : nan);
    xyz.push_back(valid[k] ? static_cast<float>(y[k]) : nan);
    xyz.push_back(valid[k] ? static_cast<float>(z[k]) : nan);
  }
  if (data == "ascii") {
    for (std::size_t i = 0; i < xyz.size(); i += 3) {
      char line[128];
      std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", double(xyz[i]), double(xyz[i + 1]),
                    double(xyz[i + 2]));
      s += line;
    }
  } else if (data == "binary") {
    s.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float));
  } else {  // binary_compressed: each field as its own block, LZF-compressed
    std::vector<float> soa(xyz.size());
    const std::size_t n = g.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t f = 0; f < 3; ++f) soa[f * n + i] = xyz[3 * i + f];
    const auto raw = static_cast<unsigned>(soa.size() * sizeof(float));
    std::vector<char> packed(raw + raw / 16 + 64);
    const unsigned got =
        lzf_compress(soa.data(), raw, packed.data(), static_cast<unsigned>(packed.size()));
    EXPECT_GT(got, 0u);
    const std::uint32_t sizes[2] = {got, raw};
    s.append(reinterpret_cast<const char*>(sizes), sizeof sizes);
    s.append(packed.data(), got);
  }
  return s;
}

TEST(SegmentPcd, EveryEncodingSegmentsLikeTheGrid) {
  testing::SynthScene scene;
  scene.planes = {{{1, 0, 0}, 4.0}, {{0, 1, 0}, -0.6}};
  scene.cylinders = {{2.0, 0.2, 0.25}};
  Grid g = testing::synth_grid(scene, 60, 120, -30.0, -25.0, 0.5, 0.003);
  // What the PCD will hold: float32 coordinates; its range is |p|.
  auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
       z = g.get<double>(channel::kZM), r = g.get<double>(channel::kRangeM);
  for (std::size_t k = 0; k < g.size(); ++k) {
    x[k] = static_cast<float>(x[k]);
    y[k] = static_cast<float>(y[k]);
    z[k] = static_cast<float>(z[k]);
    r[k] = std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]);
  }
  g.set_col_step_rad(0.0);  // a PCD carries no beam spacing: estimated from the points
  Grid ref = g;
  SegmentOptions o;
  o.method = "dietmayer";
  const SegmentResult want = segment(ref, o);
  ASSERT_GE(want.objects.size(), 3u);
  const auto dir =
      std::filesystem::temp_directory_path() / ("helix-seg-pcd-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* data : {"ascii", "binary", "binary_compressed"}) {
    SCOPED_TRACE(data);
    const std::string path = (dir / (std::string(data) + ".pcd")).string();
    std::ofstream(path, std::ios::binary) << organized_pcd(g, data);
    Grid got = io::read_organized_scan(path);
    ASSERT_EQ(got.rows(), g.rows());
    ASSERT_EQ(got.cols(), g.cols());
    const SegmentResult res = segment(got, o);
    ASSERT_EQ(res.objects.size(), want.objects.size());
    for (std::size_t i = 0; i < res.objects.size(); ++i) {
      EXPECT_EQ(res.objects[i].points, want.objects[i].points);
      EXPECT_EQ(res.objects[i].environment, want.objects[i].environment);
    }
    EXPECT_EQ(res.segments, want.segments);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace helix::process
