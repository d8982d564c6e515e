#pragma once
/// Writes a PointCloud in the format its file extension names: ply, obj, pcd, xyz or csv.

#include <string>
#include <string_view>

#include "io/cloud/cloud_view.hpp"

namespace helix::io {

enum class CloudFormat { ply, obj, pcd, xyz, csv };

struct CloudWriteOptions {
  bool ascii = false;  ///< PLY and PCD: text instead of binary (the others are always text)
};

/// The format for a path's extension (case-insensitive). Throws Error::usage naming the path
/// and the known extensions when it is none of them.
CloudFormat cloud_format_from_path(const std::string& path);

std::string_view to_string(CloudFormat format);

void write_cloud(const std::string& path, const CloudView& cloud,
                 const CloudWriteOptions& options = {});
void write_cloud(const std::string& path, CloudFormat format, const CloudView& cloud,
                 const CloudWriteOptions& options = {});

}  // namespace helix::io
