// `helixscan register` as a user runs it (issue 19): two virtual-rig scans of one room from known
// poses (`simulate --pose`) recovered within 5 mm and 0.1°, the outputs' schemas, the initial
// guesses (3DTK .pose, KITTI text) and the usage errors.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli/cli_run.hpp"
#include "shared_data.hpp"

namespace helix::test {
namespace {

namespace fs = std::filesystem;

Eigen::Isometry3d pose_of(const nlohmann::json& scan) {
  Eigen::Matrix4d m;
  const auto& a = scan.at("T_world_scan");
  EXPECT_EQ(a.size(), 16u);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = a.at(static_cast<std::size_t>(4 * r + c)).get<double>();
  return Eigen::Isometry3d(m);
}

// The rig's pose as `--pose x,y,z,yaw,pitch,roll` means it: yaw turns x towards z about y.
Eigen::Isometry3d rig_pose(double x, double y, double z, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(-yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY())
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

void expect_poses_schema(const nlohmann::json& j, std::size_t scans) {
  EXPECT_EQ(j.at("schema"), "helixscan.poses/1");
  EXPECT_EQ(j.at("frame"), "first scan");
  ASSERT_EQ(j.at("scans").size(), scans);
  for (const auto& s : j.at("scans")) {
    EXPECT_EQ(s.size(), 5u);
    EXPECT_TRUE(s.at("input").is_string());
    EXPECT_TRUE(s.at("fitness").is_number());
    EXPECT_TRUE(s.at("rmse_mm").is_number());
    EXPECT_TRUE(s.at("iterations").is_number_integer());
  }
  EXPECT_TRUE(pose_of(j.at("scans").at(0)).matrix().isIdentity(1e-12));
}

TEST(RegisterCli, TwoVirtualRigScansFromKnownPosesAreRecovered) {
  const std::string dir = test_dir();
  // Two scans of the two-objects room, 1.5 m and 20° apart.
  const std::string sim = "simulate --scene two-objects --sample-rate 20000 --seed 7 ";
  const CliRun a = helixscan(sim + "--pose 0,0,0,0,0,0 -o " + dir + "/a.hxs");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliRun b = helixscan(sim + "--pose -0.9,0,1.2,20,0,0 -o " + dir + "/b.hxs");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  // 1.2 m across the room is beyond the default first level's 0.5 m correspondences: a wider
  // first level pulls it in (docs/registration.md).
  const CliRun r = helixscan("register " + dir + "/a.hxs " + dir + "/b.hxs --icp-coarse-distance 1.5 -o " +
                             dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const nlohmann::json poses = nlohmann::json::parse(slurp(dir + "/out/poses.json"));
  expect_poses_schema(poses, 2);
  const Eigen::Isometry3d truth = rig_pose(-0.9, 0, 1.2, 20);
  const Eigen::Isometry3d got = pose_of(poses.at("scans").at(1));
  const Eigen::Isometry3d d = truth.inverse() * got;
  EXPECT_LT((got.translation() - truth.translation()).norm(), 0.005);
  EXPECT_LT(Eigen::AngleAxisd(d.rotation()).angle() * 180 / std::numbers::pi, 0.1);
  EXPECT_GT(poses.at("scans").at(1).at("fitness").get<double>(), 0.5);

  const nlohmann::json report = nlohmann::json::parse(slurp(dir + "/out/report.json"));
  EXPECT_EQ(report.at("schema"), "helixscan.registration/1");
  ASSERT_EQ(report.at("pairs").size(), 1u);
  EXPECT_EQ(report.at("pairs").at(0).at("kind"), "sequential");
  EXPECT_TRUE(report.at("pose_graph").is_null());  // two scans: nothing to refine

  const std::string ply = slurp(dir + "/out/map.ply");
  EXPECT_NE(ply.find("property float nx"), std::string::npos);
  EXPECT_NE(ply.find("property int scan"), std::string::npos);
  const std::size_t points = report.at("map").at("points");
  EXPECT_NE(ply.find("element vertex " + std::to_string(points) + "\n"), std::string::npos);
  EXPECT_GT(points, 1000u);
  // Averaged, not doubled: fewer map points than the two scans' points with normals.
  EXPECT_LT(points, report.at("inputs").at(0).at("points_with_normals").get<std::size_t>() +
                        report.at("inputs").at(1).at("points_with_normals").get<std::size_t>());

  std::ifstream kitti(dir + "/out/poses.kitti.txt");
  std::string line;
  int lines = 0;
  while (std::getline(kitti, line)) ++lines;
  EXPECT_EQ(lines, 2);
  EXPECT_TRUE(fs::exists(dir + "/out/3dtk/scan001.pose"));
  EXPECT_TRUE(fs::exists(dir + "/out/3dtk/scan001.frames"));
}

TEST(RegisterCli, Kurt3dFromItsOdometryAndAgainFromTheKittiPoses) {
  HELIX_REQUIRE_SHARED(s0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(s1, "3dtk-kurt3d/scan001.3d");
  const std::string dir = test_dir();
  const CliRun r = helixscan("register " + s0 + " " + s1 + " --uos-poses -o " + dir + "/odo");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json odo = nlohmann::json::parse(slurp(dir + "/odo/poses.json"));
  expect_poses_schema(odo, 2);
  const Eigen::Isometry3d T = pose_of(odo.at("scans").at(1));
  EXPECT_NEAR(T.translation().norm(), 1.57, 0.1);
  // The result as the next run's initial guess: it stays put (Release only: ASan's 5× on a
  // second registration of the pair adds nothing the first run does not check).
  if (HELIX_TEST_SANITIZED) return;
  const CliRun again = helixscan("register " + s0 + " " + s1 + " --init-poses " + dir +
                                 "/odo/poses.kitti.txt -o " + dir + "/again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const Eigen::Isometry3d T2 =
      pose_of(nlohmann::json::parse(slurp(dir + "/again/poses.json")).at("scans").at(1));
  EXPECT_LT((T2.translation() - T.translation()).norm(), 0.005);
}

TEST(RegisterCli, UsageErrorsExitTwo) {
  const std::string dir = test_dir();
  const CliRun one = helixscan("register " + dir + " -o " + dir + "/out");
  EXPECT_EQ(one.exit_code, 2);
  const CliRun pose = helixscan("simulate --scene flat-board --pose 1,2,3 -o " + dir + "/x.hxs");
  EXPECT_EQ(pose.exit_code, 2);
  EXPECT_NE(pose.err.find("--pose"), std::string::npos) << pose.err;
}

}  // namespace
}  // namespace helix::test
