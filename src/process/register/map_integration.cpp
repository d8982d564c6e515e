#include "process/register/map_integration.hpp"

#include <unordered_map>

#include "core/error.hpp"
#include "process/register/voxel_key.hpp"

namespace helix::process {

const ParamTable<MapOptions>& MapOptions::params() {
  static const ParamTable<MapOptions> table = [] {
    using O = MapOptions;
    ParamTable<O> t("map");
    t.real("voxel_mm", "voxel-mm", "mm", &O::voxel_mm, 0.1, 10000.0,
           "voxel of the merged map: the points of all scans in one voxel become one averaged "
           "point");
    return t;
  }();
  return table;
}

MergedMap integrate_scans(const std::vector<OrientedPoints>& scans,
                          const std::vector<Eigen::Isometry3d>& T, const MapOptions& options) {
  MapOptions::params().validate(options);
  if (T.size() != scans.size())
    throw Error::usage("map", "one pose per scan is needed");
  const double voxel_m = options.voxel_mm * 1e-3;
  struct Sum {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    std::int32_t count = 0;
    std::vector<std::int32_t> per_scan;  // points of each scan (only scans seen)
  };
  std::unordered_map<VoxelKey, std::size_t, VoxelKeyHash> slot;
  std::vector<Sum> sums;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const Eigen::Matrix3d R = T[s].linear();
    for (std::size_t i = 0; i < scans[s].size(); ++i) {
      const Eigen::Vector3d p = T[s] * scans[s].positions_m[i];
      const auto [it, fresh] = slot.try_emplace(voxel_key(p, voxel_m), sums.size());
      if (fresh) sums.emplace_back();
      Sum& v = sums[it->second];
      v.p += p;
      v.n += R * scans[s].normals[i];
      ++v.count;
      if (v.per_scan.size() <= s) v.per_scan.resize(s + 1, 0);
      ++v.per_scan[s];
    }
  }
  MergedMap map;
  map.points.positions_m.reserve(sums.size());
  map.points.normals.reserve(sums.size());
  for (const Sum& v : sums) {
    const double norm = v.n.norm();
    if (!(norm > 0)) continue;
    map.points.positions_m.push_back(v.p / v.count);
    map.points.normals.push_back(v.n / norm);
    std::int32_t best = 0, in = 0;
    for (std::size_t s = 0; s < v.per_scan.size(); ++s) {
      in += v.per_scan[s] > 0;
      if (v.per_scan[s] > v.per_scan[static_cast<std::size_t>(best)]) best = static_cast<std::int32_t>(s);
    }
    map.scan.push_back(best);
    map.scans_in.push_back(in);
  }
  return map;
}

}  // namespace helix::process
