#pragma once
// Checks shared by the real-sensor reader tests (test_real_*): where the data is, a seeded RANSAC
// plane, grid-neighbour closeness, and the PLY round trip through cloud_from_grid.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/cloud/ply_writer.hpp"
#include "io/cloud/cloud_view.hpp"
#include "io/cloud/point_cloud.hpp"
#include "io_test_util.hpp"
#include "shared_data.hpp"

namespace helix::io::testing {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit
  double offset_m = 0.0;                             ///< normal · p = offset_m on the plane
  std::size_t inliers = 0;
  double rms_m = 0.0;
};

/// The points p of valid cells k where keep(k), as Eigen vectors.
inline std::vector<Eigen::Vector3d> points_where(const Grid& g,
                                                 const std::function<bool(std::size_t)>& keep) {
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (valid[k] && keep(k)) out.emplace_back(x[k], y[k], z[k]);
  return out;
}

/// The plane with the most points within tol_m (seeded RANSAC), refined by least squares on its
/// inliers. No assumption about its orientation goes in.
inline Plane fit_plane_ransac(const std::vector<Eigen::Vector3d>& pts, double tol_m,
                              int iterations = 400, std::uint32_t seed = 7) {
  Plane best;
  if (pts.size() < 3) return best;
  // The inlier count (iterations × points) is the hot loop: plain doubles in one array, not Eigen
  // expressions, which the test files' -O0 under the sanitizers leaves as nested calls (the
  // stereo table's 400 × 209280 took a minute under ASan). The same sums in the same order.
  std::vector<double> xyz(3 * pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int c = 0; c < 3; ++c) xyz[3 * i + static_cast<std::size_t>(c)] = pts[i][c];
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Vector3d a = pts[pick(rng)], b = pts[pick(rng)], c = pts[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    const double d = n.dot(a);
    const double nx = n.x(), ny = n.y(), nz = n.z();
    std::size_t count = 0;
    for (const double* p = xyz.data(); p != xyz.data() + xyz.size(); p += 3)
      count += std::abs(nx * p[0] + ny * p[1] + nz * p[2] - d) < tol_m;
    if (count > best.inliers) best = {n, d, count, 0.0};
  }
  // Least squares on the inliers: the normal is the smallest principal axis.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> in;
  for (const auto& p : pts)
    if (std::abs(best.normal.dot(p) - best.offset_m) < tol_m) in.push_back(p);
  for (const auto& p : in) mean += p;
  mean /= static_cast<double>(in.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : in) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.dot(best.normal) < 0) n = -n;
  double ss = 0;
  for (const auto& p : in) ss += std::pow(n.dot(p - mean), 2);
  return {n, n.dot(mean), in.size(), std::sqrt(ss / static_cast<double>(in.size()))};
}

/// Of the pairs (valid cell, valid right or down neighbour), the fraction whose points are within
/// rel × range + abs_m of each other.
inline double neighbour_close_fraction(const Grid& g, double rel, double abs_m,
                                       std::size_t* pairs_out = nullptr) {
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM), r = g.get<double>(channel::kRangeM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::size_t pairs = 0, close = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    for (const std::size_t n : {g.right(k), g.down(k)}) {
      if (n == Grid::npos || !valid[n]) continue;
      ++pairs;
      const double d =
          std::sqrt(std::pow(x[k] - x[n], 2) + std::pow(y[k] - y[n], 2) + std::pow(z[k] - z[n], 2));
      close += d < rel * r[k] + abs_m;
    }
  }
  if (pairs_out) *pairs_out = pairs;
  return pairs ? static_cast<double>(close) / static_cast<double>(pairs) : 0.0;
}

/// Counts the cells whose `valid` is set.
inline std::size_t valid_count(const Grid& g) {
  std::size_t n = 0;
  for (const auto v : g.get<std::uint8_t>(channel::kValid)) n += v != 0;
  return n;
}

/// Grid → cloud_from_grid → write_ply (binary) → read_ply → the same cloud, one vertex per valid
/// cell, tour = row and count = column + 1.
inline void expect_ply_round_trip(const Grid& g, const TempDir& dir) {
  const PointCloud cloud = cloud_from_grid(g);
  ASSERT_EQ(cloud.size(), valid_count(g));
  const std::string path = dir.file("scan.ply");
  write_ply(path, cloud);
  const PointCloud back = cloud_from_ply(read_ply(path));
  EXPECT_TRUE(back == cloud) << "the PLY read back differs from the cloud written";
  ASSERT_FALSE(cloud.tour.empty());
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::size_t first = 0;
  while (!valid[first]) ++first;
  EXPECT_EQ(cloud.tour.front(), static_cast<std::int32_t>(first / g.cols()));
  EXPECT_EQ(cloud.count.front(), static_cast<std::int32_t>(first % g.cols() + 1));
}

}  // namespace helix::io::testing
