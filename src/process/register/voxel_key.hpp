#pragma once
/// The integer voxel of a point, hashable: what voxel downsampling and map integration group by.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace helix::process {

struct VoxelKey {
  std::int64_t x = 0, y = 0, z = 0;
  friend bool operator==(const VoxelKey&, const VoxelKey&) = default;
};

inline VoxelKey voxel_key(const Eigen::Vector3d& p, double voxel_m) {
  return {static_cast<std::int64_t>(std::floor(p.x() / voxel_m)),
          static_cast<std::int64_t>(std::floor(p.y() / voxel_m)),
          static_cast<std::int64_t>(std::floor(p.z() / voxel_m))};
}

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const {
    // Large odd multipliers spread neighbouring voxels over the table (Teschner et al. 2003).
    return static_cast<std::size_t>(k.x * 73856093LL) ^ static_cast<std::size_t>(k.y * 19349663LL) ^
           static_cast<std::size_t>(k.z * 83492791LL);
  }
};

}  // namespace helix::process
