#pragma once
/// A triangle mesh over an organized scan: vertices carry their own coordinates and, where they
/// come from the grid, the cell they came from.

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace helix {

struct Mesh {
  static constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();

  std::vector<std::array<float, 3>> vertices_m;         ///< x, y, z in metres
  std::vector<std::uint32_t> vertex_cell;               ///< grid index per vertex, or kNoCell
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into vertices_m
  /// Sharp edges (process::mark_sharp_features): vertex pairs, first < second, sorted.
  std::vector<std::array<std::uint32_t, 2>> sharp_edges;
  std::vector<std::uint32_t> corners;  ///< vertices where three or more sharp edges meet, sorted

  std::size_t vertex_count() const { return vertices_m.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
};

}  // namespace helix
