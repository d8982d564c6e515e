// 3DTK / Kurt3D scans (GPLv3 data, read from HELIX_SHARED_DATA_DIR): organization, frame, pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <unordered_set>

#include "io/sensors/uos3d_reader.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kScan0 = "3dtk-kurt3d/scan000.3d";

TEST(RealUos3d, DimensionsValidCountAndRanges) {
  HELIX_REQUIRE_SHARED(path, kScan0);
  const Grid g = read_uos3d(path);
  EXPECT_EQ(g.rows(), 226u);  // the header says 225: 3DTK writes one short
  EXPECT_EQ(g.cols(), 360u);
  EXPECT_FALSE(g.is_helix());
  EXPECT_NEAR(g.col_step_rad(), 0.5 * kDeg, 1e-12);
  // 1481 cells hold the no-return code 3276.7 cm, printed back as 3275.9..3276.7 cm.
  EXPECT_EQ(testing::valid_count(g), 226u * 360u - 1481u);
  const auto range = g.get<double>(channel::kRangeM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::vector<double> r;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (valid[k])
      r.push_back(range[k]);
    else
      EXPECT_EQ(range[k], 0.0);
  }
  std::sort(r.begin(), r.end());
  EXPECT_GE(r.front(), 0.09);               // the robot's own body, 9.5 cm from the scanner
  EXPECT_LT(r.back(), 32.5);                // below the no-return code
  EXPECT_LT(r[r.size() * 99 / 100], 30.0);  // an indoor scene
  EXPECT_GT(r[r.size() / 2], 0.5);
  EXPECT_LT(r[r.size() / 2], 5.0);
}

TEST(RealUos3d, FloorIsAHorizontalPlaneBelowTheScanner) {
  HELIX_REQUIRE_SHARED(path, kScan0);
  const Grid g = read_uos3d(path);
  const auto q2 = g.get<double>(channel::kQ2Rad);
  // The first scan lines look down (tilt < 60° from straight down): mostly floor. The plane is
  // found without assuming its orientation; the frame conversion must make it y = const below 0.
  const auto pts = testing::points_where(g, [&](std::size_t k) { return q2[k] < 60.0 * kDeg; });
  const testing::Plane floor = testing::fit_plane_ransac(pts, 0.02);
  ASSERT_GT(floor.inliers, 3000u);
  EXPECT_GT(std::abs(floor.normal.y()), 0.99) << floor.normal.transpose();
  const double height_m = floor.offset_m / floor.normal.y();  // y of the plane
  EXPECT_LT(height_m, -0.3);
  EXPECT_GT(height_m, -0.6);
  EXPECT_LT(floor.rms_m, 0.012);
}

TEST(RealUos3d, AngleChannelsPointAlongEachPoint) {
  HELIX_REQUIRE_SHARED(path, kScan0);
  const Grid g = read_uos3d(path);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM), r = g.get<double>(channel::kRangeM),
             q1 = g.get<double>(channel::kQ1Rad), q2 = g.get<double>(channel::kQ2Rad);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::size_t n = 0, off = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    // 3DTK: (cos a, −sin a cos t, sin a sin t); ours swaps x and z.
    const Eigen::Vector3d d(std::sin(q1[k]) * std::sin(q2[k]), -std::sin(q1[k]) * std::cos(q2[k]),
                            std::cos(q1[k]));
    const Eigen::Vector3d p(x[k] / r[k], y[k] / r[k], z[k] / r[k]);
    ++n;
    off += std::acos(std::clamp(d.dot(p), -1.0, 1.0)) > 0.5 * kDeg;
  }
  EXPECT_LT(off, n / 1000) << off << " of " << n << " points are > 0.5° off their cell's angles";
}

TEST(RealUos3d, GridNeighboursAreSpatialNeighbours) {
  HELIX_REQUIRE_SHARED(path, kScan0);
  const Grid g = read_uos3d(path);
  std::size_t pairs = 0;
  EXPECT_GT(testing::neighbour_close_fraction(g, 0.1, 0.05, &pairs), 0.95);
  EXPECT_GT(pairs, 150000u);
}

TEST(RealUos3d, PlyRoundTrip) {
  HELIX_REQUIRE_SHARED(path, kScan0);
  const testing::TempDir dir;
  testing::expect_ply_round_trip(read_uos3d(path), dir);
}

// Voxels (5 cm) of a scan in world coordinates.
struct VoxelKey {
  std::size_t operator()(const std::array<long, 3>& a) const {
    return static_cast<std::size_t>(a[0] * 73856093L ^ a[1] * 19349663L ^ a[2] * 83492791L);
  }
};
using Voxels = std::unordered_set<std::array<long, 3>, VoxelKey>;

Eigen::Vector3d apply(const std::array<double, 16>& T, const Eigen::Vector3d& p) {
  Eigen::Vector3d w;
  for (std::size_t r = 0; r < 3; ++r)
    w[static_cast<Eigen::Index>(r)] =
        T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3];
  return w;
}

std::array<long, 3> voxel(const Eigen::Vector3d& p) {
  return {std::lround(std::floor(p.x() / 0.05)), std::lround(std::floor(p.y() / 0.05)),
          std::lround(std::floor(p.z() / 0.05))};
}

// Fraction of scan b's points within 6 m that land next to an occupied voxel of scan a.
double overlap(const Voxels& a, const Grid& b, const std::array<double, 16>& T) {
  const auto r = b.get<double>(channel::kRangeM);
  std::size_t n = 0, hit = 0;
  for (const auto& p : testing::points_where(b, [&](std::size_t k) { return r[k] < 6.0; })) {
    const auto c = voxel(apply(T, p));
    bool found = false;
    for (long i = -1; i <= 1 && !found; ++i)
      for (long j = -1; j <= 1 && !found; ++j)
        for (long l = -1; l <= 1 && !found; ++l)
          found = a.count({c[0] + i, c[1] + j, c[2] + l}) > 0;
    ++n;
    hit += found;
  }
  return static_cast<double>(hit) / static_cast<double>(n);
}

TEST(RealUos3d, PosesAreReadInMetresAndDegrees) {
  HELIX_REQUIRE_SHARED(path0, "3dtk-kurt3d/scan000.pose");
  HELIX_REQUIRE_SHARED(path1, "3dtk-kurt3d/scan001.pose");
  const Uos3dPose p0 = read_uos3d_pose(path0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(p0.position_m[static_cast<std::size_t>(i)], 0.0);
    EXPECT_EQ(p0.rotation_deg[static_cast<std::size_t>(i)], 0.0);
  }
  const Uos3dPose p1 = read_uos3d_pose(path1);  // "-3.10605 -7.50803 156.917" / "1.35694 ..."
  EXPECT_DOUBLE_EQ(p1.position_m[0], -0.0310605);
  EXPECT_DOUBLE_EQ(p1.position_m[1], -0.0750803);
  EXPECT_DOUBLE_EQ(p1.position_m[2], 1.56917);
  EXPECT_DOUBLE_EQ(p1.rotation_deg[0], 1.35694);
  EXPECT_DOUBLE_EQ(p1.rotation_deg[2], -0.56224);
  // In our frame 3DTK's forward z becomes x: the robot drove 1.57 m forward between the scans.
  const auto T = p1.T_world_scan();
  EXPECT_DOUBLE_EQ(T[3], 1.56917);
  EXPECT_DOUBLE_EQ(T[7], -0.0750803);
  EXPECT_DOUBLE_EQ(T[11], -0.0310605);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = T[static_cast<std::size_t>(4 * r + c)];
  EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);  // a rotation, not a reflection, in our frame
}

TEST(RealUos3d, PoseBringsTheSecondScanOntoTheFirst) {
  HELIX_REQUIRE_SHARED(path0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(path1, "3dtk-kurt3d/scan001.3d");
  HELIX_REQUIRE_SHARED(pose1, "3dtk-kurt3d/scan001.pose");
  const Grid a = read_uos3d(path0);  // its pose is the identity: its frame is the world
  const Grid b = read_uos3d(path1);
  Voxels occupied;
  for (const auto& p : testing::points_where(a, [](std::size_t) { return true; }))
    occupied.insert(voxel(p));
  const auto T = read_uos3d_pose(pose1).T_world_scan();
  const std::array<double, 16> identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::array<double, 16> transposed = T;  // the rotation the other way round
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) transposed[4 * r + c] = T[4 * c + r];
  std::array<double, 16> mirrored = T;  // translation through an un-swapped frame
  mirrored[3] = T[11];
  mirrored[11] = T[3];
  const double with_pose = overlap(occupied, b, T);
  EXPECT_GT(with_pose, 0.82);
  EXPECT_GT(with_pose, overlap(occupied, b, identity) + 0.15);
  EXPECT_GT(with_pose, overlap(occupied, b, transposed) + 0.01);
  EXPECT_GT(with_pose, overlap(occupied, b, mirrored) + 0.15);
}

// ---- synthetic files: layout rules and malformed input -------------------------------------

TEST(Uos3dReader, RowsComeFromTheDataNotTheHeader) {
  // "3 x 1" as 3DTK writes it for 2 lines of 3 points; CRLF, blanks and a blank line tolerated.
  const std::string text = "3 x 1\r\n1 0 0\n0 100 0\n0 0 3276.7\n\n 0 0 250 \n-100 0 0\t\n0 0 0\n";
  const Grid g = read_uos3d_bytes(text, "t.3d");
  ASSERT_EQ(g.rows(), 2u);
  ASSERT_EQ(g.cols(), 3u);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM), r = g.get<double>(channel::kRangeM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  const std::vector<std::uint8_t> expected_valid{1, 1, 0, 1, 1, 0};
  EXPECT_EQ(std::vector<std::uint8_t>(valid.begin(), valid.end()), expected_valid);
  // 3DTK x (right) → our z, y stays up, 3DTK z (forward) → our x; cm → m.
  EXPECT_DOUBLE_EQ(z[0], 0.01);
  EXPECT_DOUBLE_EQ(y[1], 1.0);
  EXPECT_DOUBLE_EQ(x[3], 2.5);
  EXPECT_DOUBLE_EQ(r[4], 1.0);
  EXPECT_DOUBLE_EQ(z[4], -1.0);
  EXPECT_EQ(r[2], 0.0);  // the no-return code
  EXPECT_EQ(r[5], 0.0);  // the origin: no measurement
  const auto q2 = g.get<double>(channel::kQ2Rad);
  EXPECT_NEAR(q2[3], (41.3 + 0.517) * kDeg, 1e-12);
}

TEST(Uos3dReader, MalformedInputNamesTheLine) {
  using E = ErrorKind;
  expect_error([] { read_uos3d_bytes("", "e.3d"); }, E::input, {"e.3d", "empty"});
  expect_error([] { read_uos3d_bytes("1 0 0\n", "h.3d"); }, E::input, {"h.3d:1", "COLS x ROWS"});
  expect_error([] { read_uos3d_bytes("0 x 5\n", "z.3d"); }, E::input, {"z.3d:1", "COLS 0"});
  expect_error([] { read_uos3d_bytes("2 x 1\n1 2 3\n4 5\n", "s.3d"); }, E::input,
               {"s.3d:3", "x y z", "nothing"});
  expect_error([] { read_uos3d_bytes("2 x 1\n1 2 3\n4 5 6 7\n", "l.3d"); }, E::input,
               {"l.3d:3", "'7'"});
  expect_error([] { read_uos3d_bytes("2 x 1\n1 2 nan\n", "n.3d"); }, E::input, {"n.3d:2"});
  expect_error([] { read_uos3d_bytes("2 x 1\n1 2 3\n4 5 6\n7 8 9\n", "m.3d"); }, E::input,
               {"m.3d", "3 points", "multiple of COLS = 2"});
  expect_error([] { read_uos3d_bytes("2 x 1\n", "o.3d"); }, E::input, {"o.3d", "0 points"});
  expect_error([] { read_uos3d_pose_bytes("1 2 3\n", "p.pose"); }, E::input,
               {"p.pose:2", "rotation"});
  expect_error([] { read_uos3d_pose_bytes("1 2 x\n4 5 6\n", "q.pose"); }, E::input,
               {"q.pose:1", "position", "'x'"});
  expect_error([] { read_uos3d_pose_bytes("1 2 3\n4 5 6\n7\n", "r.pose"); }, E::input,
               {"r.pose:3", "end of the file"});
  Uos3dOptions bad;
  bad.col_step_deg = 0.0;
  expect_error([&] { read_uos3d_bytes("1 x 1\n1 2 3\n", "b.3d", bad); }, E::usage,
               {"col_step_deg"});
}

}  // namespace
}  // namespace helix::io
