#pragma once
/// What every real-sensor reader's grid must satisfy, for the fuzzers: organized and not a helix,
/// a cell without a point has range 0, a cell with one has finite coordinates and a range ≥ 0,
/// and an amplitude channel (if any) stays in 0..255. Traps otherwise.

#include <cmath>

#include "core/grid.hpp"

namespace helix::fuzz {

inline void trap_unless_sane_organized_grid(const Grid& grid) {
  if (grid.is_helix()) __builtin_trap();
  const auto x = grid.get<double>(channel::kXM), y = grid.get<double>(channel::kYM),
             z = grid.get<double>(channel::kZM), r = grid.get<double>(channel::kRangeM);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k]) {
      if (r[k] != 0.0) __builtin_trap();
      continue;
    }
    if (!std::isfinite(x[k]) || !std::isfinite(y[k]) || !std::isfinite(z[k])) __builtin_trap();
    if (!(r[k] >= 0.0)) __builtin_trap();
  }
  if (const auto a = grid.find<float>(channel::kAmplitude); !a.empty())
    for (const float v : a)
      if (!(v >= 0.0f && v <= 255.0f)) __builtin_trap();
}

}  // namespace helix::fuzz
