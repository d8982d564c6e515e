#pragma once
/// Hand-made organized grids for the mesh tests: beams on a regular (or helical) angle lattice,
/// each ranged against a known surface, and a reference implementation of the per-tour
/// resolutions (Eqs. 3.25–3.29) so the triangulation can be checked without the noise stage.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "core/grid.hpp"
#include "core/mesh.hpp"
#include "process/preprocess/resolution.hpp"

namespace helix::test {

/// Range along unit direction d from the origin, or a value ≤ 0 for no hit.
using RangeFn = std::function<double(const Eigen::Vector3d& d)>;

struct Lattice {
  std::size_t rows = 10, cols = 100;
  bool helix = false;
  double col_step_rad = 0.01;
  double q1_start_rad = -0.5;
  double q2_start_rad = -0.05;
  double row_step_rad = 0.01;  ///< elevation per row (a helix climbs it over the row)
  double noise_m = 0;          ///< Gaussian range noise
  unsigned seed = 1;
};

inline Eigen::Vector3d beam(double q1, double q2) {
  return {std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1)};
}

inline Grid make_grid(const Lattice& l, const RangeFn& range) {
  Grid g(l.rows, l.cols, l.helix);
  g.set_col_step_rad(l.col_step_rad);
  auto r = g.add<double>(channel::kRangeM, 0.0);
  auto q1c = g.add<double>(channel::kQ1Rad, 0.0);
  auto q2c = g.add<double>(channel::kQ2Rad, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0), y = g.add<double>(channel::kYM, 0.0),
       z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::mt19937 rng(l.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t i = 0; i < l.rows; ++i)
    for (std::size_t j = 0; j < l.cols; ++j) {
      const std::size_t k = g.index(i, j);
      const double q1 = l.q1_start_rad + static_cast<double>(j) * l.col_step_rad;
      const double climb = l.helix ? static_cast<double>(j) / static_cast<double>(l.cols) : 0.0;
      const double q2 = l.q2_start_rad + (static_cast<double>(i) + climb) * l.row_step_rad;
      const Eigen::Vector3d d = beam(q1, q2);
      double rk = range(d);
      q1c[k] = q1;
      q2c[k] = q2;
      if (!(rk > 0)) continue;
      if (l.noise_m > 0) rk += l.noise_m * noise(rng);
      r[k] = rk;
      x[k] = rk * d.x();
      y[k] = rk * d.y();
      z[k] = rk * d.z();
      valid[k] = 1;
    }
  return g;
}

/// Ray against the plane n·p = offset.
inline RangeFn plane(const Eigen::Vector3d& n, double offset_m) {
  return [n, offset_m](const Eigen::Vector3d& d) {
    const double c = n.dot(d);
    return std::abs(c) < 1e-12 ? -1.0 : offset_m / c;
  };
}

/// Ray from inside a vertical cylinder (axis y through the origin) of radius r.
inline RangeFn surrounding_cylinder(double radius_m) {
  return [radius_m](const Eigen::Vector3d& d) { return radius_m / std::hypot(d.x(), d.z()); };
}

/// Ray against the outside of a vertical cylinder of radius r around (cx, ·, cz).
inline RangeFn cylinder(double cx, double cz, double radius_m) {
  return [=](const Eigen::Vector3d& d) {
    const double a = d.x() * d.x() + d.z() * d.z(), b = -2 * (d.x() * cx + d.z() * cz),
                 c = cx * cx + cz * cz - radius_m * radius_m, disc = b * b - 4 * a * c;
    return disc < 0 ? -1.0 : (-b - std::sqrt(disc)) / (2 * a);
  };
}

/// Eqs. 3.25–3.29, written out plainly as the test's oracle.
inline std::vector<process::TourResolution> reference_resolutions(const Grid& g, int stepsize) {
  const auto r = g.get<double>(channel::kRangeM);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::vector<process::TourResolution> out;
  for (std::size_t i = 0; i < g.rows(); ++i) {
    process::TourResolution t;
    t.tour = static_cast<int>(i);
    double sum = 0, vsum = 0;
    std::size_t pairs = 0;
    const std::size_t other = i + 1 < g.rows() ? i + 1 : i - 1;
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(i, j), o = g.index(other, j);
      if (!valid[k]) continue;
      ++t.valid_points;
      sum += r[k];
      if (!valid[o]) continue;
      vsum += std::sqrt((x[k] - x[o]) * (x[k] - x[o]) + (y[k] - y[o]) * (y[k] - y[o]) +
                        (z[k] - z[o]) * (z[k] - z[o]));
      ++pairs;
    }
    if (t.valid_points == 0) {
      out.push_back(t);
      continue;
    }
    t.average_range_m = sum / static_cast<double>(t.valid_points);
    const double alpha = stepsize * g.col_step_rad();
    t.horizontal_m = std::sqrt(2 * t.average_range_m * t.average_range_m * (1 - std::cos(alpha)));
    t.vertical_m = pairs ? vsum / static_cast<double>(pairs) : 0.0;
    t.diagonal_m = std::hypot(t.horizontal_m, t.vertical_m);
    out.push_back(t);
  }
  return out;
}

inline Eigen::Vector3d vertex(const Mesh& m, std::uint32_t v) {
  return {m.vertices_m[v][0], m.vertices_m[v][1], m.vertices_m[v][2]};
}

}  // namespace helix::test
