#pragma once
/// ASPRS LAS 1.4 (R15) point files, point data record format 6: a grid's points with scaled int32
/// coordinates, intensity, return number, classification and GPS time — the lidar world's own
/// exchange format, read by PDAL, LAStools, CloudCompare, QGIS, loaders.gl.

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "core/sensor_channels.hpp"

namespace helix::io {

/// ASPRS standard point classes (LAS 1.4 R15, Table 17) that helixscan's channels map to.
namespace las_class {
inline constexpr std::uint8_t kUnclassified = 1;  ///< objects, and points of no segment
inline constexpr std::uint8_t kGround = 2;        ///< the floor plane
inline constexpr std::uint8_t kBuilding = 6;      ///< the other environment planes (walls, ceiling)
inline constexpr std::uint8_t kLowNoise = 7;      ///< channel noisy
}  // namespace las_class

/// Which segments (channel segment) are what; from the segmentation's objects.
struct LasClasses {
  std::vector<std::int32_t> environment;  ///< ids of environment planes (floor included)
  std::int32_t ground = -1;               ///< id of the floor plane, -1 = none
};

struct LasWriteOptions {
  double scale_m = 0.001;  ///< coordinate resolution: every x, y, z is an int32 count of this
  LasClasses classes;
};

/// The point classes of one cell: noisy → low noise, the ground segment → ground, another
/// environment segment → building, anything else → unclassified.
std::uint8_t las_class_of(bool noisy, std::int32_t segment, const LasClasses& classes);

/// Writes the grid's valid cells in grid order (those of a second-return channel range2_m, if the
/// grid has one, right after their first return, as return 2 of 2). Axes: LAS x = our x, y = −z,
/// z = y (up), metres; offsets are the bounds' minimum rounded down to a metre. Intensity =
/// amplitude × 257 (0..255 to the full 16 bits), GPS time = channel time_s (the sensor's clock,
/// global encoding "GPS week time"; 0 without one). The CRS is local: an OGC WKT VLR with a
/// LOCAL_CS in metres. Needs channels x_m, y_m, z_m, valid; throws Error::usage for a missing
/// one or coordinates beyond int32 at this scale, Error::device when writing fails.
void write_las(const std::string& path, const Grid& grid, const LasWriteOptions& options = {});

}  // namespace helix::io
