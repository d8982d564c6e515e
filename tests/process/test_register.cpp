// Registration (issue 19): normals from the grid, voxel levels, point-to-plane ICP against known
// poses, the pose graph closing a loop, the merged map, reproducibility over thread counts, and
// the Kurt3D pair against Open3D's figure.

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

#include "io/sensors/organized_scan.hpp"
#include "io/sensors/uos3d_reader.hpp"
#include "process/register/icp.hpp"
#include "process/register/map_integration.hpp"
#include "process/register/oriented_points.hpp"
#include "process/register/point_tree.hpp"
#include "process/register/pose_graph.hpp"
#include "process/register/register_scans.hpp"
#include "shared_data.hpp"
#include "synthetic_room.hpp"

namespace helix::process {
namespace {

using helix::testing::pose_xyz_yaw;
using helix::testing::synthetic_room_scan;

constexpr bool kSanitized = HELIX_TEST_SANITIZED;

// Fraction of `source`'s points (moved by T) within `distance_m` of a point of `target`.
double fraction_within(const std::vector<Eigen::Vector3d>& source,
                       const std::vector<Eigen::Vector3d>& target, const Eigen::Isometry3d& T,
                       double distance_m) {
  const PointTree tree(target);
  std::size_t near = 0;
  for (const auto& p : source) {
    std::uint32_t j = 0;
    double d2 = 0;
    near += tree.nearest(T * p, j, d2) && d2 <= distance_m * distance_m;
  }
  return static_cast<double>(near) / static_cast<double>(source.size());
}

std::vector<Eigen::Vector3d> valid_points(const Grid& g) {
  std::vector<Eigen::Vector3d> out;
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto v = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (v[k]) out.emplace_back(x[k], y[k], z[k]);
  return out;
}

TEST(RegisterNormals, GridNormalsOfAWallFaceTheScanner) {
  const Grid g = synthetic_room_scan(Eigen::Isometry3d::Identity(), 60, 180, 0.0);
  const OrientedPoints pts = oriented_points_from_grid(g);
  ASSERT_GT(pts.size(), g.size() / 2);
  std::size_t on_floor = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_NEAR(pts.normals[i].norm(), 1.0, 1e-9);
    EXPECT_LT(pts.normals[i].dot(pts.positions_m[i]), 0.0);  // towards the scanner
    if (std::abs(pts.positions_m[i].y() + 1.0) < 1e-9 && std::abs(pts.positions_m[i].x()) < 0.5 &&
        std::abs(pts.positions_m[i].z()) < 0.5) {
      ++on_floor;
      EXPECT_NEAR(pts.normals[i].y(), 1.0, 1e-6);  // the floor's normal points up
    }
  }
  EXPECT_GT(on_floor, 0u);
}

TEST(RegisterNormals, NoisyCellsAreLeftOut) {
  Grid g = synthetic_room_scan(Eigen::Isometry3d::Identity(), 40, 90, 0.0);
  const std::size_t all = oriented_points_from_grid(g).size();
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  for (std::size_t k = 0; k < g.size(); k += 2) noisy[k] = 1;
  EXPECT_LE(oriented_points_from_grid(g).size(), all / 2 + 1);
}

TEST(RegisterVoxels, OnePointPerVoxelAtTheMean) {
  OrientedPoints pts;
  pts.positions_m = {{0.01, 0.01, 0.01}, {0.03, 0.05, 0.07}, {0.25, 0.0, 0.0}};
  pts.normals = {{0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
  const OrientedPoints d = voxel_downsample(pts, 0.1);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_NEAR(d.positions_m[0].x(), 0.02, 1e-12);
  EXPECT_NEAR(d.positions_m[0].z(), 0.04, 1e-12);
  EXPECT_NEAR(d.normals[1].x(), 1.0, 1e-12);
}

// Two scans of the room 1.5 m and 20° apart, from identity: the relative pose within 5 mm and
// 0.1° (the virtual rig's claim, tested here without the simulator).
TEST(RegisterIcp, RecoversAPoseOneAndAHalfMetresAndTwentyDegreesAway) {
  const Eigen::Isometry3d A = pose_xyz_yaw(0, 0, 0, 0);
  const Eigen::Isometry3d B = pose_xyz_yaw(1.2, 0.0, 0.9, 20.0);
  const std::vector<OrientedPoints> scans = {
      oriented_points_from_grid(synthetic_room_scan(A, 120, 360, 0.002, 1)),
      oriented_points_from_grid(synthetic_room_scan(B, 120, 360, 0.002, 2))};
  const RegistrationResult r = register_scans(scans, {}, RegistrationOptions{});
  const PoseDifference d = pose_difference(r.T_world_scan[1], A.inverse() * B);
  EXPECT_LT(d.translation_m, 0.005);
  EXPECT_LT(d.rotation_deg, 0.1);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_GT(r.pairs[0].final_fit.fitness, 0.8);
  EXPECT_LT(r.pairs[0].final_fit.plane_rmse_m, 0.004);
  EXPECT_FALSE(r.graph_ran);
}

TEST(RegisterIcp, SameResultForOneThreadAndMany) {
  const std::vector<OrientedPoints> scans = {
      oriented_points_from_grid(synthetic_room_scan(pose_xyz_yaw(0, 0, 0, 0), 60, 180)),
      oriented_points_from_grid(synthetic_room_scan(pose_xyz_yaw(0.5, 0, 0.3, 8), 60, 180, 0.002, 3))};
  RegistrationResult one;
  {
    tbb::global_control serial(tbb::global_control::max_allowed_parallelism, 1);
    one = register_scans(scans, {}, RegistrationOptions{});
  }
  const RegistrationResult many = register_scans(scans, {}, RegistrationOptions{});
  EXPECT_EQ(one.T_world_scan[1].matrix(), many.T_world_scan[1].matrix());  // bit for bit
  EXPECT_EQ(one.pairs[0].icp.iterations, many.pairs[0].icp.iterations);
}

// A loop of four poses with drifting odometry and one exact loop edge: the pose graph brings every
// pose closer to the truth than the chain of odometry edges.
TEST(RegisterPoseGraph, ClosesADriftingLoop) {
  std::vector<Eigen::Isometry3d> truth = {pose_xyz_yaw(0, 0, 0, 0), pose_xyz_yaw(2, 0, 0, 90),
                                          pose_xyz_yaw(2, 0, 2, 180), pose_xyz_yaw(0, 0, 2, 270)};
  const Eigen::Isometry3d drift = pose_xyz_yaw(0.05, 0.0, 0.02, 1.5);
  std::vector<PoseEdge> edges;
  std::vector<Eigen::Isometry3d> chain = {truth[0]};
  for (std::size_t k = 1; k < 4; ++k) {
    const Eigen::Isometry3d measured = truth[k - 1].inverse() * truth[k] * drift;
    edges.push_back({k - 1, k, measured, Matrix6d::Identity()});
    chain.push_back(chain.back() * measured);
  }
  edges.push_back({0, 3, truth[0].inverse() * truth[3], Matrix6d::Identity() * 10});
  const PoseGraphResult g = optimize_pose_graph(chain, edges);
  EXPECT_LT(g.final_error, g.initial_error / 10);
  const PoseDifference chain_end = pose_difference(chain[3], truth[3]);
  const PoseDifference graph_end = pose_difference(g.T_world_scan[3], truth[3]);
  EXPECT_LT(graph_end.translation_m, chain_end.translation_m / 2);
  EXPECT_LT(graph_end.rotation_deg, chain_end.rotation_deg / 2);
  EXPECT_EQ(g.T_world_scan[0].matrix(), truth[0].matrix());  // scan 0 stays fixed
}

TEST(RegisterPoseGraph, RejectsAnEdgeToNoScan) {
  EXPECT_THROW(optimize_pose_graph({Eigen::Isometry3d::Identity()}, {{0, 2}}), Error);
}

// Four scans around the room: the loop's non-consecutive pairs become edges and, after the
// graph, the scans agree with them at least as well as the sequential chain did.
TEST(RegisterLoop, PoseGraphAgreesWithTheLoopBetterThanTheChain) {
  const std::vector<Eigen::Isometry3d> truth = {
      pose_xyz_yaw(0, 0, 0, 0), pose_xyz_yaw(0.6, 0, 0.1, 10), pose_xyz_yaw(0.8, 0.05, 0.7, 20),
      pose_xyz_yaw(0.1, 0, 0.8, 30)};
  std::vector<OrientedPoints> scans;
  const std::size_t rows = kSanitized ? 40 : 60, cols = kSanitized ? 120 : 180;
  for (std::size_t k = 0; k < truth.size(); ++k)
    scans.push_back(oriented_points_from_grid(
        synthetic_room_scan(truth[k], rows, cols, 0.004, static_cast<unsigned>(10 + k))));
  const RegistrationResult r = register_scans(scans, {}, RegistrationOptions{});
  ASSERT_TRUE(r.graph_ran);
  ASSERT_EQ(r.pairs.size(), 6u);  // three sequential pairs and the three overlapping ones
  double chain = 0, graph = 0;
  for (const auto& p : r.pairs) {
    chain += p.chain_disagreement.translation_m;
    graph += p.final_disagreement.translation_m;
  }
  EXPECT_LT(graph, chain);
  EXPECT_LE(r.graph.final_error, r.graph.initial_error);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    const PoseDifference d = pose_difference(r.T_world_scan[k], truth[0].inverse() * truth[k]);
    EXPECT_LT(d.translation_m, 0.01) << "scan " << k;
    EXPECT_LT(d.rotation_deg, 0.2) << "scan " << k;
  }
}

TEST(RegisterMap, OverlapsAreAveragedNotDoubled) {
  OrientedPoints a;
  a.positions_m = {{0.001, 0.001, 0.001}, {0.5, 0.5, 0.5}};
  a.normals = {{0, 1, 0}, {0, 1, 0}};
  OrientedPoints b = a;  // the same points seen by a second scan, 2 mm off
  b.positions_m[0] = {0.003, 0.001, 0.001};
  const MergedMap m = integrate_scans({a, b}, {Eigen::Isometry3d::Identity(),
                                               Eigen::Isometry3d::Identity()}, MapOptions{});
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_NEAR(m.points.positions_m[0].x(), 0.002, 1e-12);
  EXPECT_EQ(m.scans_in[0], 2);
  EXPECT_EQ(m.scan[0], 0);  // a tie goes to the lower scan
  EXPECT_THROW(integrate_scans({a}, {}, MapOptions{}), Error);
}

// Kurt3D scan000 → scan001 (corridor, 1.57 m apart): Open3D's multi-scale point-to-plane ICP
// (voxels 10 → 5 cm, correspondence 0.5 → 0.1 m, 30-neighbour normals, from identity) puts 0.694
// of scan001's points within 5 cm of scan000's. At least as many here, from identity and from the
// odometry pose (which alone fits worse than identity).
class RegisterKurt3d : public ::testing::TestWithParam<bool> {};

TEST_P(RegisterKurt3d, AtLeastOpen3dsFitFromIdentityAndOdometry) {
  HELIX_REQUIRE_SHARED(s0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(s1, "3dtk-kurt3d/scan001.3d");
  const Grid g0 = io::read_organized_scan(s0), g1 = io::read_organized_scan(s1);
  const std::vector<OrientedPoints> scans = {oriented_points_from_grid(g0),
                                             oriented_points_from_grid(g1)};
  std::vector<Eigen::Isometry3d> init;
  if (GetParam()) {
    for (const std::string& s : {s0, s1}) {
      const auto T = io::read_uos3d_pose(io::uos3d_pose_path(s)).T_world_scan();
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(r, c) = T[static_cast<std::size_t>(4 * r + c)];
      init.emplace_back(m);
    }
  }
  const RegistrationResult r = register_scans(scans, init, RegistrationOptions{});
  const double within = fraction_within(valid_points(g1), valid_points(g0), r.T_world_scan[1], 0.05);
  EXPECT_GE(within, 0.694);
  // Better than no registration at all (identity alone puts 0.73 within 5 cm: the scans overlap
  // along the corridor's walls, misplaced by the drive).
  EXPECT_GT(within, fraction_within(valid_points(g1), valid_points(g0),
                                    Eigen::Isometry3d::Identity(), 0.05));
  // The robot drove about 1.57 m along the corridor.
  EXPECT_NEAR(r.T_world_scan[1].translation().norm(), 1.57, 0.1);
}

INSTANTIATE_TEST_SUITE_P(FromIdentityAndOdometry, RegisterKurt3d, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "odometry" : "identity"; });

}  // namespace
}  // namespace helix::process
