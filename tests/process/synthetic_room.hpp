#pragma once
// An organized scan of a box room with two boxes in it, ray cast analytically from a pose: the
// registration tests' ground truth without the simulator (tests/cli/test_register_cli.cpp runs the
// virtual rig itself).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/grid.hpp"

namespace helix::testing {

struct Aabb {
  Eigen::Vector3d lo, hi;
};

// The room (seen from inside) and the boxes (from outside), y up.
inline const Aabb kRoom{{-3.0, -1.0, -2.5}, {4.0, 2.0, 3.0}};
inline const std::vector<Aabb> kBoxes{{{1.2, -1.0, -1.6}, {1.8, 0.2, -0.9}},
                                      {{-1.8, -1.0, 1.0}, {-1.1, 0.6, 1.5}},
                                      {{2.5, 0.3, 1.8}, {3.2, 1.1, 2.4}}};

// Distance along unit d from o to the first surface, +inf when none.
inline double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {  // the room's walls from inside
    if (d[a] == 0) continue;
    const double t = ((d[a] > 0 ? kRoom.hi[a] : kRoom.lo[a]) - o[a]) / d[a];
    if (t > 0) best = std::min(best, t);
  }
  for (const Aabb& b : kBoxes) {  // slab test
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const double inv = 1.0 / d[a];
      double ta = (b.lo[a] - o[a]) * inv, tb = (b.hi[a] - o[a]) * inv;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 <= t1 && t0 > 0) best = std::min(best, t0);
  }
  return best;
}

// rows × cols beams (elevation −70…+70°, azimuth all round) from the scanner at T_world_scan,
// ranges with Gaussian noise of `noise_m`; channels x_m, y_m, z_m, valid in the scan's frame.
inline Grid synthetic_room_scan(const Eigen::Isometry3d& T_world_scan, std::size_t rows = 120,
                                std::size_t cols = 360, double noise_m = 0.002,
                                unsigned seed = 1) {
  Grid g(rows, cols, false);
  auto x = g.add<double>(channel::kXM), y = g.add<double>(channel::kYM),
       z = g.add<double>(channel::kZM);
  auto valid = g.add<std::uint8_t>(channel::kValid);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  const double deg = std::numbers::pi / 180;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const double el = (-70.0 + 140.0 * static_cast<double>(r) / static_cast<double>(rows - 1)) * deg;
      const double az = 360.0 * static_cast<double>(c) / static_cast<double>(cols) * deg;
      const Eigen::Vector3d d_scan(std::cos(el) * std::cos(az), std::sin(el),
                                   std::cos(el) * std::sin(az));
      const double t =
          cast(T_world_scan.translation(), T_world_scan.linear() * d_scan);
      if (!std::isfinite(t)) continue;
      const Eigen::Vector3d p = (t + noise(rng)) * d_scan;
      const std::size_t k = g.index(r, c);
      x[k] = p.x();
      y[k] = p.y();
      z[k] = p.z();
      valid[k] = 1;
    }
  return g;
}

// T from a position and a yaw about the up axis y (degrees).
inline Eigen::Isometry3d pose_xyz_yaw(double x, double y, double z, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY())
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

}  // namespace helix::testing
