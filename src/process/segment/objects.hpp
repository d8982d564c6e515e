#pragma once
/// Objects of a segmented grid: what the report lists per object (SPEC §4.1 "objects").

#include <array>
#include <cstddef>
#include <string>

#include "process/segment/plane_fit.hpp"

namespace helix::process {

struct ObjectInfo {
  int id = -1;
  bool environment = false;  ///< a floor, wall or ceiling plane rather than an object
  std::size_t points = 0;
  std::array<double, 3> bbox_min_m{};
  std::array<double, 3> bbox_max_m{};
  PlaneFit plane;  ///< TLS plane of the object's points
  /// "plane" when plane.rms_m ≤ plane_rms_fraction × the object's width (the smaller in-plane
  /// extent), else "unknown": only what was measured is claimed.
  std::string shape;
  Eigen::Vector2d extent_m = Eigen::Vector2d::Zero();  ///< robust in-plane extents, longer first
};

}  // namespace helix::process
