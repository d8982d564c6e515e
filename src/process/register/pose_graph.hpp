#pragma once
/// Global refinement of many scans' poses: a pose graph whose edges are pairwise registrations,
/// solved by Gauss-Newton on SE(3) with Eigen's sparse Cholesky, the first pose held fixed. A
/// loop's disagreement is spread over its edges instead of landing on the last one.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "core/params.hpp"
#include "process/register/icp.hpp"

namespace helix::process {

/// A measured relative pose: p_i = T_i_j · p_j, with its 6 × 6 information (ω, v of a motion
/// on the left of T_i_j, i.e. in scan i's frame).
struct PoseEdge {
  std::size_t i = 0, j = 0;
  Eigen::Isometry3d T_i_j = Eigen::Isometry3d::Identity();
  Matrix6d information = Matrix6d::Identity();
};

struct PoseGraphOptions {
  int max_iterations = 20;
  double converged_step = 1e-9;  ///< stop when the largest step component is below (rad or m)

  static const ParamTable<PoseGraphOptions>& params();
};

struct PoseGraphResult {
  std::vector<Eigen::Isometry3d> T_world_scan;  ///< scan 0 stays where it was given
  double initial_error = 0.0;  ///< Σ eᵀ Ω e over the edges at the start
  double final_error = 0.0;    ///< and at the end
  int iterations = 0;
};

/// The 6-vector e of an edge under poses Ti, Tj: T_i⁻¹ T_j = exp(e) · T_i_j (rotation vector,
/// then translation).
Vector6d edge_error(const PoseEdge& edge, const Eigen::Isometry3d& Ti, const Eigen::Isometry3d& Tj);

/// Minimises Σ eᵀ Ω e over `edges` from `initial` (T_world_scan of each scan). Throws
/// Error::usage for an edge naming a scan that does not exist.
PoseGraphResult optimize_pose_graph(const std::vector<Eigen::Isometry3d>& initial,
                                    const std::vector<PoseEdge>& edges,
                                    const PoseGraphOptions& options = {});

}  // namespace helix::process
