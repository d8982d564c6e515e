#pragma once
/// A neutral point cloud (or mesh) that every writer (PLY, OBJ, PCD, XYZ/CSV) takes, built from
/// the helix grid with or without a triangulated mesh.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/mesh.hpp"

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

/// Throws Error::usage (naming `where`) when the attribute vectors differ in length from
/// positions_m or a face, edge or corner index is out of range.
void validate(const PointCloud& cloud, const std::string& where);

/// Without a mesh: one vertex per valid cell, in grid order, noisy from channel `noisy` (else 0),
/// segment from `segment` (else -1), tour = row, count = col + 1, amplitude rounded from the float
/// channel (else 0: scanners without intensity). With a mesh: its vertices_m and triangles,
/// attributes from the cell in vertex_cell (kNoCell → amplitude 0, noisy 0, segment -1, tour -1,
/// count 0), and the mesh's sharp_edges and corners as edges and corners. Needs channels x_m, y_m,
/// z_m, valid; throws Error::usage for a missing channel or a vertex_cell outside the grid.
PointCloud cloud_from_grid(const Grid& grid, const Mesh* mesh = nullptr);

}  // namespace helix::io
