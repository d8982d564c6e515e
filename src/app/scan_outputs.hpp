#pragma once
/// The geometry files of a processed scan (SPEC §4): the points, and the meshes of the stages
/// that made one — what `helixscan process` and the web's PROCESS DATA both write.

#include <functional>
#include <string>
#include <vector>

#include "app/scan_run.hpp"

namespace helix::app {

/// One file written.
struct WrittenFile {
  std::string key;   ///< its key in the report's "outputs": points, mesh, mesh_linefit
  std::string name;  ///< its file name: points.<format>, mesh.ply, mesh-linefit.ply
  std::string path;  ///< where it was written
};

/// Writes points.<points_format> (points_format "las": LAS 1.4 with the segmentation's classes,
/// io/cloud/las_writer.hpp) and, where triangulation and line fitting ran, mesh.ply and
/// mesh-linefit.ply (PLY and PCD binary unless `ascii`). `path_of` turns a file name into the path
/// to write. Returns the files in the report's order. Throws helix::Error as the writers do.
std::vector<WrittenFile> write_geometry_files(
    const ProcessedScan& scan, const std::function<std::string(const std::string&)>& path_of,
    const std::string& points_format = "ply", bool ascii = false);

}  // namespace helix::app
