#pragma once
/// A real-sensor organized scan described as JSON: its format, rows × cols, valid points, channels
/// and extents — what `helixscan inspect --json` prints for it.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/grid.hpp"
#include "io/sensors/organized_scan.hpp"

namespace helix::io {

/// `grid` as read_organized_scan(path) returned it; extents and value ranges are over the valid
/// cells (null when there are none).
nlohmann::json organized_summary(const Grid& grid, OrganizedFormat format, const std::string& path);

}  // namespace helix::io
