#pragma once
/// Channel names of the real sensors' extra measurements, beside grid.hpp's standard ones (units
/// in the name): what a reader adds when its sensor has it and a writer uses when present.

#include <string_view>

namespace helix::channel {
inline constexpr std::string_view kTimeS = "time_s";  ///< double, sample time on the sensor's clock
// The second return of a dual-return sensor (range 0: none), in the standard channels' frame.
inline constexpr std::string_view kRange2M = "range2_m";       ///< double, metres
inline constexpr std::string_view kX2M = "x2_m";               ///< double
inline constexpr std::string_view kY2M = "y2_m";               ///< double, up
inline constexpr std::string_view kZ2M = "z2_m";               ///< double
inline constexpr std::string_view kAmplitude2 = "amplitude2";  ///< float, 0..255
}  // namespace helix::channel
