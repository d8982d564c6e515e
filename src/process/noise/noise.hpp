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
#include "process/noise/noise_options.hpp"
#include "process/preprocess/resolution.hpp"
#include "process/stage.hpp"

namespace helix::process {

struct NoiseResult {
  std::string method;
  std::uint64_t noisy_points = 0;
};

/// Fills channel::kNoisy (uint8, 1 = noisy) for every cell; invalid cells are never noisy and
/// `valid` is never touched. `res` is tour_resolutions(grid) (one entry per row; threshold(i) of
/// Eqs. 3.30–3.31 is res[i].vertical_m). Throws Error::usage on bad options, a missing channel or
/// `res` of the wrong size.
NoiseResult mark_noise(Grid& grid, std::span<const TourResolution> res, const NoiseOptions& o);

/// The pipeline's "noise" stage: the report's "noise" section.
const StageDef& noise_stage();

}  // namespace helix::process
