#pragma once
// Internal to segment(): the grid's usable cells and the links between neighbours that no
// breakpoint separates, shared by the environment search and the object components.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "core/grid.hpp"
#include "process/segment/segment_options.hpp"

namespace helix::process::detail {

inline constexpr std::uint8_t kLinkRight = 1;  // joined with grid.right(k)
inline constexpr std::uint8_t kLinkDown = 2;   // joined with grid.down(k)

struct Cells {
  const Grid& grid;
  std::span<const double> x, y, z, r;
  std::vector<std::uint8_t> usable;  // valid, not noisy, finite point with a range
  std::vector<std::uint8_t> links;

  Eigen::Vector3d point(std::size_t k) const { return {x[k], y[k], z[k]}; }
};

/// One environment plane: its fit and how long its largest connected part is.
struct EnvPlane {
  Eigen::Vector3d normal;
  double offset_m = 0.0;
  Eigen::Vector2d extent_m = Eigen::Vector2d::Zero();
};

/// RANSAC for the large planes of the scan (floor, walls, ceiling). env[k] = plane index or −1.
std::vector<EnvPlane> find_environment(const Cells& cells, const SegmentOptions& o,
                                       std::vector<std::int32_t>& env);

/// Robust extents (1–99 % quantiles of the projections onto the two larger principal axes).
Eigen::Vector2d robust_extent_m(const std::vector<Eigen::Vector3d>& points);

}  // namespace helix::process::detail
