#pragma once
/// A neutral point cloud (or mesh) that every writer (PLY, OBJ, PCD, XYZ/CSV) takes, built from
/// the helix grid (cloud_view.hpp's cloud_from_grid) or read from a file.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace helix::io {

/// Vertices with per-vertex attributes (all vectors the same length) and optional triangles.
struct PointCloud {
  std::vector<std::array<float, 3>> positions_m;  ///< x, y (up), z in metres
  std::vector<std::uint8_t> amplitude;            ///< 0..255
  std::vector<std::uint8_t> noisy;                ///< 1 = noise (drawn violet)
  std::vector<std::int32_t> segment;              ///< object id, -1 = none
  std::vector<std::int32_t> tour;                 ///< grid row, -1 = not from the grid
  std::vector<std::int32_t> count;  ///< RawE1 (grid column + 1), 0 = not from the grid
  std::vector<std::array<std::uint32_t, 3>> faces;  ///< triangles, indices into positions_m
  std::vector<std::array<std::uint32_t, 2>> edges;  ///< marked (sharp) edges, vertex pairs
  std::vector<std::uint32_t> corners;               ///< marked (corner) vertices

  std::size_t size() const { return positions_m.size(); }
  /// Room for n vertices in every attribute (no regrowth while filling: with 10 M points each
  /// doubling copied and first-touched the arrays again).
  void reserve(std::size_t n);
  /// Appends a vertex with its attributes.
  void push_back(const std::array<float, 3>& p, std::uint8_t amp, std::uint8_t is_noisy,
                 std::int32_t seg, std::int32_t row, std::int32_t col_count);

  friend bool operator==(const PointCloud&, const PointCloud&) = default;
};

}  // namespace helix::io
