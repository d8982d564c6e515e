#pragma once
/// Several scans into one frame: each scan registered onto the one before it by ICP, then, with
/// three or more, every other pair that overlaps registered too and all the pairs refined together
/// in a pose graph (so a loop closes). The frame is the first scan's. No file I/O here.

#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "core/params.hpp"
#include "process/register/icp.hpp"
#include "process/register/oriented_points.hpp"
#include "process/register/pose_graph.hpp"

namespace helix::process {

struct RegistrationOptions {
  /// A non-consecutive pair gets an edge when it fits at least this well under the sequential
  /// poses and after its own ICP.
  double min_overlap = 0.3;
  NormalOptions normals;
  IcpOptions icp;
  PoseGraphOptions graph;

  static const ParamTable<RegistrationOptions>& params();  ///< min_overlap (the rest: their own)
  /// Every table's check (throws Error::usage naming the parameter).
  void validate() const;
};

/// How far apart two poses are: the angle of R_a⁻¹R_b and the distance of the translations.
struct PoseDifference {
  double rotation_deg = 0.0;
  double translation_m = 0.0;
};
PoseDifference pose_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

/// One registered pair: `source` onto `target` (target < source).
struct PairRegistration {
  std::size_t target = 0, source = 0;
  bool sequential = true;  ///< source = target + 1; otherwise an edge found by overlap
  IcpResult icp;           ///< its own ICP, from the estimate of the time
  PairFit final_fit;       ///< the fit under the final poses (after the pose graph)
  /// The edge's disagreement with the poses before the pose graph (the sequential chain's) and
  /// after it.
  PoseDifference chain_disagreement, final_disagreement;
};

struct RegistrationResult {
  std::vector<Eigen::Isometry3d> T_world_scan;  ///< world = scan 0's frame
  std::vector<PairRegistration> pairs;          ///< sequential pairs first, in scan order
  bool graph_ran = false;
  PoseGraphResult graph;  ///< when graph_ran (its poses are T_world_scan)
};

/// Registers `scans` (points in each scan's own frame). `T_init_world_scan` is empty (identity
/// for every scan) or one initial pose per scan; only the relative poses of the initial guess
/// matter. Throws Error::usage for fewer than two scans, a wrong number of initial poses, a scan
/// without points or invalid options.
RegistrationResult register_scans(const std::vector<OrientedPoints>& scans,
                                  const std::vector<Eigen::Isometry3d>& T_init_world_scan,
                                  const RegistrationOptions& options);

}  // namespace helix::process
