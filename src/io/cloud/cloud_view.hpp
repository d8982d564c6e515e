#pragma once
/// What the point-cloud writers read: the vertices, triangles, sharp edges and corners of a
/// PointCloud, or the same records straight from a grid (and its mesh) without copying them.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/mesh.hpp"
#include "io/cloud/point_cloud.hpp"

namespace helix::io {

/// One vertex as the writers store it (PointCloud's per-vertex fields).
struct VertexRecord {
  std::array<float, 3> position_m{};
  std::uint8_t amplitude = 0;
  std::uint8_t noisy = 0;
  std::int32_t segment = -1;
  std::int32_t tour = -1;
  std::int32_t count = 0;
};

/// A read-only view the writers take. Over a grid it yields exactly the records cloud_from_grid
/// would copy out (see there), so a writer gives the same bytes either way; writing from the grid
/// spares the copy of every vertex and triangle (the writers' time and memory on large scans,
/// bench_process ns_write). The viewed objects must outlive the view.
class CloudView {
 public:
  /// Implicit, so every writer also takes a PointCloud as it is.
  CloudView(const PointCloud& cloud);  // NOLINT(google-explicit-constructor)
  /// Needs channels x_m, y_m, z_m, valid; throws Error::usage for a missing channel, a
  /// vertex_cell of the wrong length or a vertex_cell outside the grid (naming "mesh").
  explicit CloudView(const Grid& grid, const Mesh* mesh = nullptr);

  std::size_t size() const { return size_; }
  VertexRecord vertex(std::size_t i) const {
    if (cloud_)
      return {cloud_->positions_m[i], cloud_->amplitude[i], cloud_->noisy[i],
              cloud_->segment[i],     cloud_->tour[i],      cloud_->count[i]};
    if (!mesh_) {
      const std::uint32_t k = cells_[i];
      return cell_record({static_cast<float>(grid_.x[k]), static_cast<float>(grid_.y[k]),
                          static_cast<float>(grid_.z[k])},
                         k);
    }
    const std::uint32_t k = mesh_->vertex_cell.empty() ? Mesh::kNoCell : mesh_->vertex_cell[i];
    if (k == Mesh::kNoCell) return {mesh_->vertices_m[i], 0, 0, -1, -1, 0};
    return cell_record(mesh_->vertices_m[i], k);
  }
  std::span<const std::array<std::uint32_t, 3>> faces() const { return faces_; }
  std::span<const std::array<std::uint32_t, 2>> edges() const { return edges_; }
  std::span<const std::uint32_t> corners() const { return corners_; }

  /// Throws Error::usage naming `where` when a PointCloud's attribute vectors differ in length
  /// from its positions, there are more than 2^31−1 vertices (PLY and PCD store int32 indices),
  /// or a face, edge or corner index is out of range.
  void validate(const std::string& where) const;

 private:
  struct GridChannels {
    std::span<const double> x, y, z;
    std::span<const float> amp;
    std::span<const std::uint8_t> valid, noisy;
    std::span<const std::int32_t> segment;
    std::uint32_t cols = 1;  // the grid has fewer than 2^32 cells (checked)
  };
  static std::uint8_t round_amplitude(float a) {
    if (!(a > 0.0f)) return 0;  // also NaN
    if (a >= 255.0f) return 255;
    return static_cast<std::uint8_t>(std::lround(a));
  }
  VertexRecord cell_record(const std::array<float, 3>& p, std::uint32_t k) const {
    // Scanners without an intensity (3DTK's plain .3d) have no amplitude channel: 0.
    return {p,
            grid_.amp.empty() ? std::uint8_t{0} : round_amplitude(grid_.amp[k]),
            grid_.noisy.empty() ? std::uint8_t{0} : std::uint8_t{grid_.noisy[k] != 0},
            grid_.segment.empty() ? -1 : grid_.segment[k],
            static_cast<std::int32_t>(k / grid_.cols),
            static_cast<std::int32_t>(k % grid_.cols + 1)};  // one 32-bit division for both
  }

  const PointCloud* cloud_ = nullptr;
  const Mesh* mesh_ = nullptr;
  GridChannels grid_;
  std::vector<std::uint32_t> cells_;  // without a mesh: the valid cells, in grid order
  std::size_t size_ = 0;
  std::span<const std::array<std::uint32_t, 3>> faces_;
  std::span<const std::array<std::uint32_t, 2>> edges_;
  std::span<const std::uint32_t> corners_;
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
