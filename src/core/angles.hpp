#pragma once
/// Degree/radian conversion factors, written once for every layer.

#include <numbers>

namespace helix {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace helix
