#include "process/scan_outputs.hpp"

#include "io/cloud_view.hpp"
#include "io/cloud_writer.hpp"
#include "io/ply_writer.hpp"

namespace helix::process {

std::vector<WrittenFile> write_geometry_files(
    const ProcessedScan& scan, const std::function<std::string(const std::string&)>& path_of,
    const std::string& points_format, bool ascii) {
  std::vector<WrittenFile> written;
  auto file = [&](std::string key, std::string name) -> const std::string& {
    std::string path = path_of(name);
    written.push_back({std::move(key), std::move(name), std::move(path)});
    return written.back().path;
  };
  const Grid& grid = scan.grid();
  io::write_cloud(file("points", "points." + points_format), io::CloudView(grid), {ascii});
  if (scan.result.mesh)
    io::write_ply(file("mesh", "mesh.ply"), io::CloudView(grid, &*scan.result.mesh), {ascii});
  // Its vertices are the projected points; their cells give the attributes of the originals.
  if (scan.result.mesh_linefit)
    io::write_ply(file("mesh_linefit", "mesh-linefit.ply"),
                  io::CloudView(grid, &*scan.result.mesh_linefit), {ascii});
  return written;
}

}  // namespace helix::process
