#pragma once
// Hand-made organized scans for the processing tests: beams on a regular azimuth × elevation
// raster from the origin, ray-cast analytically against planes and vertical cylinders, with seeded
// Gaussian range noise. y is up; azimuth runs from x towards z.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/grid.hpp"

namespace helix::testing {

struct SynthPlane {
  Eigen::Vector3d normal;  // normal·p = offset
  double offset_m;
  // Optional bounds (inclusive) of the hit point; default unbounded.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-1e9), hi = Eigen::Vector3d::Constant(1e9);
};

struct SynthCylinder {  // vertical axis through (cx, cz)
  double cx_m, cz_m, radius_m;
  double y_lo_m = -1e9, y_hi_m = 1e9;
};

struct SynthScene {
  std::vector<SynthPlane> planes;
  std::vector<SynthCylinder> cylinders;

  /// Nearest hit along unit direction u, or +inf.
  double cast(const Eigen::Vector3d& u) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& p : planes) {
      const double den = p.normal.dot(u);
      if (std::abs(den) < 1e-12) continue;
      const double t = p.offset_m / den;
      if (t <= 0 || t >= best) continue;
      const Eigen::Vector3d q = t * u;
      if ((q.array() >= p.lo.array()).all() && (q.array() <= p.hi.array()).all()) best = t;
    }
    for (const auto& c : cylinders) {
      // |(t u_x − cx, t u_z − cz)| = R
      const double a = u.x() * u.x() + u.z() * u.z();
      const double b = -2.0 * (u.x() * c.cx_m + u.z() * c.cz_m);
      const double cc = c.cx_m * c.cx_m + c.cz_m * c.cz_m - c.radius_m * c.radius_m;
      const double disc = b * b - 4 * a * cc;
      if (a < 1e-12 || disc < 0) continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const double yy = t * u.y();
      if (t > 0 && t < best && yy >= c.y_lo_m && yy <= c.y_hi_m) best = t;
    }
    return best;
  }
};

/// rows × cols beams: azimuth az0 + col·step, elevation el0 + row·step (degrees).
inline Grid synth_grid(const SynthScene& scene, std::size_t rows, std::size_t cols, double az0_deg,
                       double el0_deg, double step_deg, double noise_m = 0.0, unsigned seed = 1) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Grid g(rows, cols, /*helix=*/false);
  g.set_col_step_rad(step_deg * kDeg);
  auto r = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0);
  auto y = g.add<double>(channel::kYM, 0.0);
  auto z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m > 0 ? noise_m : 1.0);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const double az = (az0_deg + static_cast<double>(j) * step_deg) * kDeg;
      const double el = (el0_deg + static_cast<double>(i) * step_deg) * kDeg;
      const Eigen::Vector3d u(std::cos(el) * std::cos(az), std::sin(el),
                              std::cos(el) * std::sin(az));
      double t = scene.cast(u);
      if (!std::isfinite(t)) continue;
      if (noise_m > 0) t += noise(rng);
      const std::size_t k = g.index(i, j);
      r[k] = t;
      x[k] = t * u.x();
      y[k] = t * u.y();
      z[k] = t * u.z();
      valid[k] = 1;
    }
  return g;
}

}  // namespace helix::testing
