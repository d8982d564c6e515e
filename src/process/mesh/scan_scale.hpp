#pragma once
/// What a scan itself shows about its own sampling, for thresholds that follow the data rather
/// than constants: the range noise (robust spread of the range's second difference along each
/// row) and the angle between neighbouring beams (median over row and column neighbours).

#include <cstdint>
#include <span>

#include "core/grid.hpp"

namespace helix::process {

struct ScanScale {
  /// σ of one range reading: 1.4826 · median |r(j−1) − 2 r(j) + r(j+1)| / √6 over consecutive
  /// usable cells of a row (a plane's own curvature is far below the noise at the scan's beam
  /// spacing; the median ignores jumps). 0 when no row has three usable cells in a row.
  double range_noise_m = 0;
  /// Median angle between the beams of usable horizontal neighbours (k, k+1) and of vertical
  /// ones (k, k+cols); 0 when there are none.
  double row_beam_step_rad = 0, column_beam_step_rad = 0;
};

/// The scale of `grid` (channels x_m/y_m/z_m, valid; `noisy` cells are skipped when the span is
/// not empty; ranges from `range_m`, or |x y z| when it is empty). At most ~2^18 samples enter each
/// median (evenly strided), so the cost and memory stay flat for any grid size; the result is
/// deterministic.
ScanScale measure_scan_scale(const Grid& grid, std::span<const double> range_m,
                             std::span<const std::uint8_t> noisy);

}  // namespace helix::process
