#pragma once
/// PCD v0.7 writer (PCL's format), ascii or binary: FIELDS x y z amplitude noisy segment.

#include <ostream>
#include <string>

#include "io/cloud/cloud_view.hpp"

namespace helix::io {

struct PcdWriteOptions {
  bool ascii = false;  ///< DATA ascii instead of DATA binary
};

/// An unorganized cloud (WIDTH = points, HEIGHT 1); faces, tour and count are not written.
void write_pcd(const std::string& path, const CloudView& cloud,
               const PcdWriteOptions& options = {});
void write_pcd(std::ostream& out, const CloudView& cloud, const PcdWriteOptions& options = {},
               const std::string& name = "pcd");

}  // namespace helix::io
