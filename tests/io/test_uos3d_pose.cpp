// A 3DTK scan with its .pose: read_uos3d_posed puts the points in the world frame (range and
// angles stay the scanner's), a scan without a .pose is left as read; read_organized_scan (what
// `process` reads) keeps the scanner's frame, where every stage's beams start at the origin.
#include <gtest/gtest.h>

#include "io/sensors/organized_scan.hpp"
#include "io/sensors/uos3d_reader.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

// Two lines of two points (cm, 3DTK's frame: x right, y up, z forward).
constexpr const char* kScan = "2 x 2\n100 0 0\n0 100 0\n0 0 200\n10 20 30\n";

TEST(Uos3dPose, PoseBesideTheScanMovesThePoints) {
  const testing::TempDir dir;
  const std::string scan = dir.file("scan007.3d");
  testing::spit(scan, kScan);
  EXPECT_EQ(uos3d_pose_path(scan), dir.file("scan007.pose"));
  bool applied = true;
  const Grid plain = read_uos3d_posed(scan, {}, &applied);
  EXPECT_FALSE(applied);
  // 90° about 3DTK's y (up) and a shift of (10, 20, 30) cm.
  testing::spit(dir.file("scan007.pose"), "10 20 30\n0 90 0\n");
  const Grid posed = read_uos3d_posed(scan, {}, &applied);
  EXPECT_TRUE(applied);
  const auto T = read_uos3d_pose(dir.file("scan007.pose")).T_world_scan();
  const auto px = plain.get<double>(channel::kXM), py = plain.get<double>(channel::kYM),
             pz = plain.get<double>(channel::kZM);
  const auto wx = posed.get<double>(channel::kXM), wy = posed.get<double>(channel::kYM),
             wz = posed.get<double>(channel::kZM);
  for (std::size_t k = 0; k < plain.size(); ++k) {
    const double p[3] = {px[k], py[k], pz[k]}, w[3] = {wx[k], wy[k], wz[k]};
    for (std::size_t r = 0; r < 3; ++r)
      EXPECT_NEAR(w[r], T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3],
                  1e-12);
    EXPECT_EQ(posed.get<double>(channel::kRangeM)[k], plain.get<double>(channel::kRangeM)[k]);
  }
  // The y (up) rotation keeps heights: the point 1 m up stays 1.2 m up after the 20 cm shift.
  EXPECT_NEAR(wy[1], 1.2, 1e-12);
  // Our frame swaps 3DTK's x and z: its (10, 20, 30) cm shift is our (0.3, 0.2, 0.1) m.
  // What process reads stays in the scanner's frame, pose or not.
  const Grid viaDetect = read_organized_scan(scan);
  EXPECT_EQ(viaDetect.get<double>(channel::kYM)[1], py[1]);
  testing::spit(dir.file("scan007.pose"), "10 20\n");
  expect_error([&] { read_uos3d_posed(scan); }, ErrorKind::input, {"scan007.pose:1"});
}

TEST(Uos3dPose, Kurt3dScansComeInTheWorldFrame) {
  HELIX_REQUIRE_SHARED(s0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(s1, "3dtk-kurt3d/scan001.3d");
  // scan000's pose is the identity: read as it is. scan001's moves it by its odometry pose.
  for (const std::string& path : {s0, s1}) {
    const Grid raw = read_uos3d(path), world = read_uos3d_posed(path);
    const auto T = read_uos3d_pose(uos3d_pose_path(path)).T_world_scan();
    const auto rx = raw.get<double>(channel::kXM), ry = raw.get<double>(channel::kYM),
               rz = raw.get<double>(channel::kZM);
    const auto wx = world.get<double>(channel::kXM), wy = world.get<double>(channel::kYM),
               wz = world.get<double>(channel::kZM);
    double moved = 0, off = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const double p[3] = {rx[k], ry[k], rz[k]}, w[3] = {wx[k], wy[k], wz[k]};
      for (std::size_t r = 0; r < 3; ++r) {
        const double want =
            T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3];
        off = std::max(off, std::abs(w[r] - want));
        moved = std::max(moved, std::abs(w[r] - p[r]));
      }
    }
    EXPECT_LT(off, 1e-9);
    EXPECT_EQ(moved > 1.5, path == s1);  // scan001: 1.57 m forward, turned by 1.4°
    EXPECT_EQ(moved == 0.0, path == s0);
  }
}

}  // namespace
}  // namespace helix::io
