#pragma once
/// The mixed-pixel test of noise method `mixed` (3.3.2.2, Fig. 3.29): per cell, whether it floats
/// between two surfaces along its row or between its rows, and whether its row supports it.

#include <cstdint>
#include <span>

#include "core/grid.hpp"
#include "process/noise/noise_options.hpp"

namespace helix::process {

/// Bits of mixed_pixel_flags().
namespace mixed_flag {
inline constexpr std::uint8_t kRowMixed = 1;       ///< in a short run between two jumps of its row
inline constexpr std::uint8_t kRowSupported = 2;   ///< a row neighbour lies on its surface
inline constexpr std::uint8_t kVerticalMixed = 4;  ///< between the rows above and below it
}  // namespace mixed_flag

/// One flag byte per cell of `grid` (channels range_m, x_m/y_m/z_m, valid, amplitude if present)
/// with the options' angles, noise and run limits; invalid cells get 0.
void mixed_pixel_flags(const Grid& grid, const NoiseOptions& o, std::span<std::uint8_t> flags);

}  // namespace helix::process
