#pragma once
/// PLY writer: binary little-endian by default, ASCII on request; vertices x y z (float, m),
/// amplitude, noisy (uchar), segment, tour, count (int), faces as `list uchar int`, sharp edges
/// (`edge`: int vertex1, vertex2) and corners (`corner`: int vertex_index).

#include <ostream>
#include <string>

#include "io/cloud/cloud_view.hpp"

namespace helix::io {

struct PlyWriteOptions {
  bool ascii = false;  ///< `format ascii 1.0` instead of binary_little_endian
};

/// The header exactly as written (ends with "end_header\n"); the face, edge (sharp edges) and
/// corner elements are present only when the cloud has them.
std::string ply_header(const CloudView& cloud, const PlyWriteOptions& options = {});

/// Throws Error::usage for an inconsistent cloud (see CloudView::validate), Error::device when writing fails.
void write_ply(const std::string& path, const CloudView& cloud,
               const PlyWriteOptions& options = {});
void write_ply(std::ostream& out, const CloudView& cloud, const PlyWriteOptions& options = {},
               const std::string& name = "ply");

}  // namespace helix::io
