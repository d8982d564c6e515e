#include "process/scan_outputs.hpp"

#include <tbb/parallel_for_each.h>

#include "io/cloud/cloud_view.hpp"
#include "io/cloud/cloud_writer.hpp"
#include "io/cloud/ply_writer.hpp"

namespace helix::process {

std::vector<WrittenFile> write_geometry_files(
    const ProcessedScan& scan, const std::function<std::string(const std::string&)>& path_of,
    const std::string& points_format, bool ascii) {
  const Grid& grid = scan.grid();
  std::vector<WrittenFile> written;
  std::vector<std::function<void()>> writes;
  auto file = [&](std::string key, std::string name, std::function<void(const std::string&)> w) {
    std::string path = path_of(name);
    writes.push_back([w = std::move(w), path] { w(path); });
    written.push_back({std::move(key), std::move(name), std::move(path)});
  };
  file("points", "points." + points_format,
       [&](const std::string& path) { io::write_cloud(path, io::CloudView(grid), {ascii}); });
  if (scan.result.mesh)
    file("mesh", "mesh.ply", [&](const std::string& path) {
      io::write_ply(path, io::CloudView(grid, &*scan.result.mesh), {ascii});
    });
  // Its vertices are the projected points; their cells give the attributes of the originals.
  if (scan.result.mesh_linefit)
    file("mesh_linefit", "mesh-linefit.ply", [&](const std::string& path) {
      io::write_ply(path, io::CloudView(grid, &*scan.result.mesh_linefit), {ascii});
    });
  // The files side by side: most of a write is the kernel copying the bytes into the page cache,
  // one file's on each core. A writer's error reaches the caller (TBB rethrows the first).
  tbb::parallel_for_each(writes.begin(), writes.end(), [](const std::function<void()>& w) { w(); });
  return written;
}

}  // namespace helix::process
