#pragma once
/// Resolutions per tour (3.3.2.1, Eqs. 3.25–3.29): the average range and the horizontal, vertical
/// and diagonal point spacing of each row, which set the noise and triangulation thresholds.

#include <cstddef>
#include <vector>

#include "core/grid.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct TourResolution {
  int tour = 0;                  ///< row index
  std::size_t valid_points = 0;  ///< cells of the row with a measured point
  double average_range_m = 0.0;  ///< Eq. 3.25 over the valid points (0 when none)
  double horizontal_m = 0.0;     ///< Eq. 3.27 with α = stepsize × col_step_rad
  double vertical_m = 0.0;       ///< Eq. 3.28 over valid pairs (0 when no pair)
  double diagonal_m = 0.0;       ///< Eq. 3.29
};

/// One entry per row of `grid` (channels range_m, valid, x_m/y_m/z_m). The vertical spacing of
/// row i is the mean 3D distance from (i, j) to (i+1, j) over the columns where both are valid;
/// the last row uses the previous row. When the grid does not know its column step
/// (col_step_rad() == 0, some imported scans) the horizontal spacing is measured instead: the
/// mean 3D distance from (i, j) to (i, j+stepsize) over valid pairs. Throws Error::usage when
/// stepsize < 1 or a channel is missing.
std::vector<TourResolution> tour_resolutions(const Grid& grid, int stepsize = 1);

/// The pipeline's "resolution" stage (Eqs. 3.25-3.29): the report's "resolution" section.
const StageDef& resolution_stage();

}  // namespace helix::process
