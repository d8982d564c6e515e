#include "io/sensors/sick_scan_grid.hpp"

#include <cmath>

#include "core/angles.hpp"

namespace helix::io {

Grid sick_scan_grid(const SickScans& s) {
  const std::size_t cols = s.cols;
  Grid g(s.rows, cols, /*helix=*/false);
  g.set_col_step_rad(std::abs(s.step_deg) * kDegToRad);
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto amplitude = g.add<float>(channel::kAmplitude, 0.0f);
  auto q1 = g.add<double>(channel::kQ1Rad, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0);
  g.add<double>(channel::kYM, 0.0);  // the scan plane is our horizontal plane y = 0
  auto z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::vector<double> cos_q1(cols), sin_q1(cols), angle(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    // SICK: 90° straight ahead, angles growing to the left (ROS angle = SICK − 90°, counter-
    // clockwise from x forward). Ours: Q1 from x (forward) towards z (right), so Q1 = 90° − SICK.
    angle[j] = (90.0 - (s.start_deg + static_cast<double>(j) * s.step_deg)) * kDegToRad;
    cos_q1[j] = std::cos(angle[j]);
    sin_q1[j] = std::sin(angle[j]);
  }
  for (std::size_t k = 0; k < g.size(); ++k) {
    const std::size_t j = k % cols;
    q1[k] = angle[j];
    if (s.ranges_mm[k] == 0) continue;  // no echo
    const double r = s.ranges_mm[k] * 1e-3;
    range[k] = r;
    amplitude[k] = static_cast<float>(s.rssi[k]) / 257.0f;  // 65535 → 255
    x[k] = r * cos_q1[j];
    z[k] = r * sin_q1[j];
    valid[k] = 1;
  }
  return g;
}

}  // namespace helix::io
