#pragma once
/// A PLY file described as JSON: its encoding, elements with their properties, and what was read.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "io/cloud/ply_reader.hpp"

namespace helix::io {

/// What `helixscan inspect --json` prints for a PLY file read from `path`.
nlohmann::json ply_summary(const PlyData& ply, const std::string& path);

}  // namespace helix::io
