#include "app/scan_outputs.hpp"

#include <tbb/parallel_for_each.h>

#include <cmath>
#include <numbers>

#include "core/angles.hpp"
#include "io/cloud/cloud_view.hpp"
#include "io/cloud/cloud_writer.hpp"
#include "io/cloud/las_writer.hpp"
#include "io/cloud/ply_writer.hpp"

namespace helix::app {

namespace {

// A plane this close to horizontal (its normal within 10° of up) can be the floor.
const double kFloorCos = std::cos(10.0 * kDegToRad);

// LAS classes from the segmentation: every environment plane is "building" but the floor, the
// lowest horizontal one below the sensor (its normal points up, towards the sensor; y is up).
io::LasClasses las_classes(const std::optional<process::SegmentResult>& segmentation) {
  io::LasClasses classes;
  if (!segmentation) return classes;
  double lowest_m = 0.0;
  for (const process::ObjectInfo& o : segmentation->objects) {
    if (!o.environment) continue;
    classes.environment.push_back(o.id);
    const Eigen::Vector3d& n = o.plane.normal;
    if (n.y() < kFloorCos) continue;
    const double height_m = o.plane.offset_m / n.y();  // y of the plane under the sensor
    if (height_m < lowest_m) {
      lowest_m = height_m;
      classes.ground = o.id;
    }
  }
  return classes;
}

}  // namespace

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
  if (points_format == "las")
    file("points", "points.las", [&](const std::string& path) {
      io::write_las(path, grid, {0.001, las_classes(scan.result.segmentation)});
    });
  else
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

}  // namespace helix::app
