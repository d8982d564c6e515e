#pragma once
/// Noisy points (3.3.2.2): method `thesis` (Eqs. 3.30–3.31, spikes above both neighbours), method
/// `mixed` (the default: Eq. 3.30, Eq. 3.31 where the row does not support the point, and mixed
/// pixels — points floating between an object and what lies behind it, Fig. 3.29, found by the
/// veiling angle along both grid directions and the amplitude drop), or `off`. Noise is the channel
/// `noisy`; nothing is deleted.

#include <cstdint>
#include <span>
#include <string>

#include "core/grid.hpp"
#include "core/params.hpp"
#include "process/resolution.hpp"

namespace helix::process {

struct NoiseOptions {
  std::string method = "mixed";  ///< thesis | mixed | off
  // Mixed-pixel test (method `mixed`); docs/processing.md "Noisy points" justifies the defaults.
  double min_angle_deg = 10.0;  ///< veiling angle along a row: beam vs. segment to a neighbour
  double min_angle_vertical_deg = 5.0;  ///< the same between rows
  double min_jump_m = 0.01;             ///< a jump is also at least this long
  double noise_sigmas = 5.0;    ///< ... and this many σ of the range noise at its amplitude
  int max_run_cells = 16;       ///< along a row, runs this short between two jumps can be mixed
  double amplitude_drop = 5.0;  ///< amplitude below the nearer side's by this much confirms a mix

  static const ParamTable<NoiseOptions>& params();
};

struct NoiseResult {
  std::string method;
  std::uint64_t noisy_points = 0;
};

/// Fills channel::kNoisy (uint8, 1 = noisy) for every cell; invalid cells are never noisy and
/// `valid` is never touched. `res` is tour_resolutions(grid) (one entry per row; threshold(i) of
/// Eqs. 3.30–3.31 is res[i].vertical_m). Throws Error::usage on bad options, a missing channel or
/// `res` of the wrong size.
NoiseResult mark_noise(Grid& grid, std::span<const TourResolution> res, const NoiseOptions& o);

}  // namespace helix::process
