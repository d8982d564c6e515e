#pragma once
/// The organized grid of a SICK 2D scanner's scans, whichever file they come from (the decoded
/// CSV, the CoLa-B capture): one row per scan (the scanner over time), one column per beam.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"

namespace helix::io {

/// Scans of one geometry: `rows` × `cols` values in row-major order.
struct SickScans {
  std::size_t rows = 0;
  std::size_t cols = 0;
  double start_deg = 0.0;  ///< SICK's angle of beam 0 (90° straight ahead)
  double step_deg = 0.0;
  std::vector<std::uint32_t> ranges_mm;  ///< 0 = no echo (scaled DIST values may pass 65535)
  std::vector<std::uint16_t> rssi;       ///< 16-bit RSSI
};

/// Channels: range_m (0 where no echo), amplitude (RSSI / 257, so 0..255), q1_rad (= 90° − SICK
/// angle: SICK's 90° straight ahead becomes our Q1 = 0, its 180° (left) our −90°), x_m = r cos Q1,
/// z_m = r sin Q1 (the scan plane is our horizontal plane), y_m = 0, valid; col_step_rad = |step|.
Grid sick_scan_grid(const SickScans& scans);

}  // namespace helix::io
