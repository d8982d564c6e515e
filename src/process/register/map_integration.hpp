#pragma once
/// Registered scans merged into one map: every point moved into the world frame and the points
/// of each voxel — of one scan or several — averaged into one, so an overlap is not doubled.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/params.hpp"
#include "process/register/oriented_points.hpp"

namespace helix::process {

struct MapOptions {
  double voxel_mm = 10.0;  ///< edge of the map's voxels

  static const ParamTable<MapOptions>& params();
};

struct MergedMap {
  OrientedPoints points;               ///< world frame, one per occupied voxel
  std::vector<std::int32_t> scan;      ///< the scan with most points in the voxel (lowest on a tie)
  std::vector<std::int32_t> scans_in;  ///< how many scans have points in the voxel
};

/// Merges `scans` (each in its own frame) under `T_world_scan`, voxel by voxel, in the order the
/// voxels are first met (scan by scan, point by point). Throws Error::usage for a pose count
/// other than the scan count or an invalid voxel.
MergedMap integrate_scans(const std::vector<OrientedPoints>& scans,
                          const std::vector<Eigen::Isometry3d>& T_world_scan,
                          const MapOptions& options);

}  // namespace helix::process
