#pragma once
/// Hand-made organized grids with known geometry for the resolution and noise tests: each cell's
/// beam has azimuth j·col_step and elevation q2(i); a scene function gives its range.

#include <cmath>
#include <functional>

#include "core/grid.hpp"

namespace helix::test {

struct BeamGrid {
  std::size_t rows = 4, cols = 100;
  bool helix = false;
  double col_step_rad = 2.0 * 3.14159265358979323846 / 6152;
  double row_step_rad = 0.04;   ///< elevation between rows
  double first_q2_rad = -0.06;  ///< elevation of row 0
};

/// Range along the beam of azimuth q1 and elevation q2 (≤ 0: no return).
using RangeFn = std::function<double(std::size_t row, std::size_t col, double q1, double q2)>;

inline Grid make_grid(const BeamGrid& b, const RangeFn& range_of, float amplitude = 100.0f) {
  Grid g(b.rows, b.cols, b.helix);
  g.set_col_step_rad(b.col_step_rad);
  auto r = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0), y = g.add<double>(channel::kYM, 0.0),
       z = g.add<double>(channel::kZM, 0.0);
  auto a = g.add<float>(channel::kAmplitude, 0.0f);
  auto v = g.add<std::uint8_t>(channel::kValid, 0);
  for (std::size_t i = 0; i < b.rows; ++i) {
    for (std::size_t j = 0; j < b.cols; ++j) {
      const double q1 = static_cast<double>(j) * b.col_step_rad;
      const double q2 = b.first_q2_rad + static_cast<double>(i) * b.row_step_rad;
      const double d = range_of(i, j, q1, q2);
      if (!(d > 0)) continue;
      const std::size_t k = g.index(i, j);
      r[k] = d;
      x[k] = d * std::cos(q2) * std::cos(q1);  // SPEC §3.4
      y[k] = d * std::sin(q2);
      z[k] = d * std::cos(q2) * std::sin(q1);
      a[k] = amplitude;
      v[k] = 1;
    }
  }
  return g;
}

/// Range to the plane x = d_m (a wall facing the sensor).
inline double wall_range(double d_m, double q1, double q2) {
  return d_m / (std::cos(q1) * std::cos(q2));
}

/// Moves cell (i, j) along its own beam to `range_m`.
inline void set_range(Grid& g, std::size_t i, std::size_t j, double range_m) {
  const std::size_t k = g.index(i, j);
  auto r = g.get<double>(channel::kRangeM);
  auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
       z = g.get<double>(channel::kZM);
  const double s = range_m / r[k];
  r[k] = range_m;
  x[k] *= s;
  y[k] *= s;
  z[k] *= s;
}

}  // namespace helix::test
