// LAS 1.4 export end to end: `process --format las` and `convert … -o x.las`, each file read back
// by an independent reader (loaders.gl) and compared with the points, intensities and classes of
// the same run's PLY and report; Ouster options --frame and the profile check from the CLI.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "cli/cli_run.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/cloud/point_cloud.hpp"
#include "las_readback.hpp"
#include "shared_data.hpp"

namespace helix {
namespace {

using test::CliRun;
using test::helixscan;

const std::string kOuster = io::testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");

// The LAS read back holds the PLY's points in order (LAS axes x, −z, y), intensity amplitude ×
// 257 and the classes `expected_class` gives each vertex.
template <class ClassOf>
void expect_same_points(const nlohmann::json& las, const io::PointCloud& ply, ClassOf class_of) {
  ASSERT_EQ(las.value("count", 0u), ply.size());
  EXPECT_EQ(las.at("format"), 6);
  EXPECT_EQ(las.at("version"), "1.4");
  const auto& pos = las.at("position");
  const auto& in = las.at("intensity");
  const auto& cls = las.at("classification");
  std::size_t bad = 0;
  for (std::size_t i = 0; i < ply.size(); ++i) {
    const auto& p = ply.positions_m[i];
    // 0.5 mm of rounding to the LAS scale, and the PLY's float32.
    const double tol = 0.0005 + 2e-7 * (std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]));
    const bool same = std::abs(pos[3 * i].get<double>() - p[0]) <= tol &&
                      std::abs(pos[3 * i + 1].get<double>() + p[2]) <= tol &&
                      std::abs(pos[3 * i + 2].get<double>() - p[1]) <= tol &&
                      in[i].get<int>() == ply.amplitude[i] * 257 &&
                      cls[i].get<int>() == class_of(i);
    if (!same && ++bad <= 5)
      ADD_FAILURE() << "point " << i << ": las " << pos[3 * i] << " " << pos[3 * i + 1] << " "
                    << pos[3 * i + 2] << " i " << in[i] << " c " << cls[i] << ", ply " << p[0]
                    << " " << p[1] << " " << p[2] << " a " << int{ply.amplitude[i]} << " c "
                    << class_of(i);
  }
  EXPECT_EQ(bad, 0u);
}

TEST(LasCli, ProcessedRoomHasGroundBuildingNoiseAndObjects) {
  HELIX_REQUIRE_SHARED(scan, "3dtk-kurt3d/scan000.3d");
  const std::string dir = test::test_dir();
  const CliRun ply = helixscan("process " + scan + " -o " + dir + "/ply");
  ASSERT_EQ(ply.exit_code, 0) << ply.err;
  const CliRun las = helixscan("process " + scan + " --format las -o " + dir + "/las");
  ASSERT_EQ(las.exit_code, 0) << las.err;
  const auto report = nlohmann::json::parse(std::ifstream(dir + "/las/report.json"));
  EXPECT_EQ(report.at("outputs").at("points"), dir + "/las/points.las");

  // The floor from the report: the lowest environment plane whose normal is within 10° of up.
  std::set<int> environment;
  int floor = -1;
  double floor_y = 0.0;
  for (const auto& o : report.at("objects")) {
    if (!o.at("environment").get<bool>()) continue;
    environment.insert(o.at("id").get<int>());
    const double ny = o.at("plane").at("normal")[1].get<double>();
    const double y = o.at("plane").at("offset_mm").get<double>() / ny;
    if (ny >= std::cos(10.0 * std::numbers::pi / 180.0) && y < floor_y) {
      floor = o.at("id").get<int>();
      floor_y = y;
    }
  }
  ASSERT_GE(floor, 0) << "the room's floor is an environment plane";
  const io::PointCloud cloud = io::cloud_from_ply(io::read_ply(dir + "/ply/points.ply"));
  std::map<int, std::size_t> counts;
  auto class_of = [&](std::size_t i) {
    if (cloud.noisy[i]) return 7;
    if (cloud.segment[i] == floor) return 2;
    if (environment.count(cloud.segment[i])) return 6;
    return 1;
  };
  for (std::size_t i = 0; i < cloud.size(); ++i) ++counts[class_of(i)];
  EXPECT_GT(counts[2], 1000u);
  EXPECT_GT(counts[6], 1000u);
  EXPECT_GT(counts[7], 0u);
  EXPECT_GT(counts[1], 0u);
  expect_same_points(test::read_las_independently(dir + "/las/points.las"), cloud, class_of);
}

TEST(LasCli, ConvertedOusterFrameReadsBackAsItsPly) {
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("convert " + kOuster + " -o " + dir + "/f.ply").exit_code, 0);
  const CliRun r = helixscan("convert " + kOuster + " -o " + dir + "/f.las");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("27310 points"), std::string::npos) << r.out;
  const io::PointCloud cloud = io::cloud_from_ply(io::read_ply(dir + "/f.ply"));
  // Not processed: nothing is classified beyond "unclassified".
  expect_same_points(test::read_las_independently(dir + "/f.las"), cloud,
                     [](std::size_t) { return 1; });
  // A PLY has no scan behind it to export.
  EXPECT_EQ(helixscan("convert " + dir + "/f.ply -o " + dir + "/g.las").exit_code, 2);
}

TEST(LasCli, FrameAndProfileOfAnOusterCapture) {
  const std::string dir = test::test_dir();
  const CliRun first = helixscan("inspect --frame 0 " + kOuster);
  EXPECT_EQ(first.exit_code, 0) << first.err;
  const CliRun past = helixscan("convert --frame 1 " + kOuster + " -o " + dir + "/x.ply");
  EXPECT_EQ(past.exit_code, 3);
  EXPECT_NE(past.err.find("frame 1"), std::string::npos) << past.err;
  EXPECT_EQ(helixscan("process --frame 1 " + kOuster + " -o " + dir + "/p").exit_code, 3);
  EXPECT_EQ(helixscan("inspect --frame -1 " + kOuster).exit_code, 2);
  // The same capture whose metadata names a profile helixscan does not know.
  std::filesystem::copy_file(kOuster, dir + "/u.pcap");
  auto meta = nlohmann::json::parse(std::ifstream(kOuster.substr(0, kOuster.size() - 5) + ".json"));
  meta["data_format"]["udp_profile_lidar"] = "RNG42_FUTURE";
  std::ofstream(dir + "/u.json") << meta.dump();
  const CliRun unknown = helixscan("inspect " + dir + "/u.pcap");
  EXPECT_EQ(unknown.exit_code, 3);
  EXPECT_NE(unknown.err.find("RNG42_FUTURE"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace helix
