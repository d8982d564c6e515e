#include "io/cloud/cloud_writer.hpp"

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/cloud/obj_writer.hpp"
#include "io/cloud/pcd_writer.hpp"
#include "io/cloud/ply_writer.hpp"
#include "io/cloud/xyz_writer.hpp"

namespace helix::io {

CloudFormat cloud_format_from_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "ply") return CloudFormat::ply;
  if (ext == "obj") return CloudFormat::obj;
  if (ext == "pcd") return CloudFormat::pcd;
  if (ext == "xyz") return CloudFormat::xyz;
  if (ext == "csv") return CloudFormat::csv;
  throw Error::usage(path, (ext.empty() ? std::string("no file extension")
                                        : "unknown point cloud extension '." + ext + "'") +
                               ": expected .ply, .obj, .pcd, .xyz or .csv");
}

std::string_view to_string(CloudFormat format) {
  switch (format) {
    case CloudFormat::ply:
      return "ply";
    case CloudFormat::obj:
      return "obj";
    case CloudFormat::pcd:
      return "pcd";
    case CloudFormat::xyz:
      return "xyz";
    case CloudFormat::csv:
      return "csv";
  }
  return "?";
}

void write_cloud(const std::string& path, CloudFormat format, const CloudView& cloud,
                 const CloudWriteOptions& options) {
  switch (format) {
    case CloudFormat::ply:
      return write_ply(path, cloud, PlyWriteOptions{options.ascii});
    case CloudFormat::obj:
      return write_obj(path, cloud);
    case CloudFormat::pcd:
      return write_pcd(path, cloud, PcdWriteOptions{options.ascii});
    case CloudFormat::xyz:
      return write_xyz(path, cloud);
    case CloudFormat::csv:
      return write_csv(path, cloud);
  }
}

void write_cloud(const std::string& path, const CloudView& cloud,
                 const CloudWriteOptions& options) {
  write_cloud(path, cloud_format_from_path(path), cloud, options);
}

}  // namespace helix::io
