#pragma once
/// General PLY reader (ascii, binary_little_endian, binary_big_endian; every scalar type; list
/// properties; unknown elements skipped): vertices, their named scalar properties, and faces
/// triangulated by fan. Hostile input gives Error::input with the header line or byte offset.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/cloud/ply_header.hpp"
#include "io/cloud/point_cloud.hpp"

namespace helix::io {

/// A scalar vertex property other than x, y, z, converted to double (exact for every PLY type).
struct PlyValues {
  std::string name;
  PlyType type = PlyType::float32;
  std::vector<double> values;
};

struct PlyData {
  PlyHeader header;
  std::vector<std::array<double, 3>> vertices;          ///< x, y, z as stored
  std::vector<PlyValues> vertex_properties;             ///< in header order
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< faces, polygons split by fan
  std::size_t faces = 0;                                ///< faces read (before triangulation)
  std::size_t skipped_faces = 0;   ///< faces with fewer than 3 vertices (not triangles)
  std::size_t trailing_bytes = 0;  ///< binary files: bytes after the last element (ignored)

  /// The named vertex property, or nullptr.
  const PlyValues* property(std::string_view name) const;
};

/// Reads a whole PLY file. Throws Error::input naming the file and the header line, the ASCII
/// body line or the binary byte offset, and what was expected.
PlyData read_ply(const std::string& path);
PlyData read_ply_bytes(std::string_view bytes, const std::string& name);

/// The PLY's vertices and triangles as a PointCloud: properties amplitude, noisy, segment, tour
/// and count are taken where present (rounded and clamped to the field's type), else the
/// defaults of cloud_from_grid for a vertex without a cell (0, 0, -1, -1, 0).
PointCloud cloud_from_ply(const PlyData& ply);

}  // namespace helix::io
