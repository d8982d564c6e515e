#pragma once
/// DIR/map.ply of a registration: binary little-endian PLY, per vertex x y z and nx ny nz
/// (float, metres, world = the first scan's frame), `scan` (int: the scan with most points in the
/// voxel) and `scans` (uchar: how many scans the averaged point merges).

#include <string>

#include "process/register/map_integration.hpp"

namespace helix::app {

/// The header exactly as written (ends with "end_header\n").
std::string map_ply_header(std::size_t vertices);

/// Throws Error::device naming the file when writing fails.
void write_map_ply(const std::string& path, const process::MergedMap& map);

}  // namespace helix::app
