#include "process/preprocess/range_filter.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace helix::process {

std::uint64_t filter_range(Grid& grid, double min_range_m, double max_range_m) {
  if (!(min_range_m >= 0))
    throw Error::usage("--min-range",
                       "min range " + std::to_string(min_range_m) + " m is negative");
  if (max_range_m > 0 && !(max_range_m > min_range_m))
    throw Error::usage("--max-range", "max range " + std::to_string(max_range_m) +
                                          " m is not above the min range " +
                                          std::to_string(min_range_m) + " m");
  const auto x = grid.get<double>(channel::kXM), y = grid.get<double>(channel::kYM),
             z = grid.get<double>(channel::kZM);
  const auto range = grid.find<double>(channel::kRangeM);
  auto valid = grid.get<std::uint8_t>(channel::kValid);
  const double far_m = max_range_m > 0 ? max_range_m : INFINITY;
  std::uint64_t cleared = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k]) continue;
    const double r = range.empty() ? std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]) : range[k];
    if (r >= min_range_m && r <= far_m) continue;
    valid[k] = 0;
    ++cleared;
  }
  return cleared;
}

}  // namespace helix::process
