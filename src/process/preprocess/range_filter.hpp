#pragma once
/// The range filter of SPEC §2 (`--min-range` / `--max-range`) for every input, organized scans
/// too: a point nearer than the minimum or farther than the maximum is no point (valid = 0),
/// as the device's own filter makes such a sample no range.

#include <cstdint>

#include "core/grid.hpp"

namespace helix::process {

/// Clears `valid` of the cells whose range (channel range_m, or |x y z| without it) is below
/// min_range_m or, when max_range_m > 0, above max_range_m; returns how many it cleared. Throws
/// Error::usage when min_range_m < 0 or 0 < max_range_m ≤ min_range_m, or x/y/z/valid are
/// missing.
std::uint64_t filter_range(Grid& grid, double min_range_m, double max_range_m);

}  // namespace helix::process
