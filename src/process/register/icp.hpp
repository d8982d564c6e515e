#pragma once
/// Point-to-plane ICP over voxel levels, coarse to fine (Chen & Medioni 1992; the multi-scale
/// schedule of Open3D's tutorial): each level downsamples both scans, pairs every source point
/// with the nearest target point within the level's correspondence distance (kd-tree), weighs the
/// point-to-plane residuals with a robust kernel and solves the 6 × 6 normal equations of a
/// small rigid motion. Parallel over fixed blocks: the same result for any thread count.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/params.hpp"
#include "process/register/oriented_points.hpp"
#include "process/register/point_tree.hpp"

namespace helix::process {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

struct IcpOptions {
  double coarse_voxel_m = 0.10;         ///< voxel of the first level; each next level halves it
  int levels = 3;                       ///< 3: 10 → 5 → 2.5 cm
  double coarse_distance_m = 0.5;       ///< correspondence distance at the first level
  double fine_distance_m = 0.1;         ///< at the last (geometric steps between)
  int max_iterations = 30;              ///< per level
  std::string kernel = "tukey";         ///< robust kernel on the point-to-plane residual
  double kernel_scale = 1.0;            ///< its width as a fraction of the level's distance
  double converged_rotation_rad = 1e-5; ///< a level stops once a step turns less than this
  double converged_translation_m = 1e-5;  ///< and moves less than this

  static const ParamTable<IcpOptions>& params();

  /// Voxel and correspondence distance of level l (0 = coarsest).
  double voxel_m(int level) const;
  double distance_m(int level) const;
};

/// A scan prepared for ICP: its points downsampled at every level, with a kd-tree per level.
class ScanPyramid {
 public:
  struct Level {
    OrientedPoints points;
    std::unique_ptr<PointTree> tree;
  };
  ScanPyramid(const OrientedPoints& points, const IcpOptions& options);

  const Level& level(int l) const { return *levels_[static_cast<std::size_t>(l)]; }
  int level_count() const { return static_cast<int>(levels_.size()); }

 private:
  std::vector<std::unique_ptr<Level>> levels_;
};

/// How well the source lies on the target under a pose, at one correspondence distance.
struct PairFit {
  double fitness = 0.0;        ///< fraction of source points with a target point within distance
  double rmse_m = 0.0;         ///< RMS point-to-point distance of those pairs
  double plane_rmse_m = 0.0;   ///< RMS point-to-plane residual of those pairs
  std::size_t pairs = 0;
  /// Σ JᵀJ / σ² of the pairs (J = ∂residual/∂(ω, v) of a motion in the target's frame), σ the
  /// plane RMS: the information of the pose for the pose graph.
  Matrix6d information = Matrix6d::Zero();
};

struct IcpResult {
  Eigen::Isometry3d T_target_source = Eigen::Isometry3d::Identity();
  PairFit fit;          ///< at the finest level and its distance
  int iterations = 0;   ///< over all levels
  bool converged = false;  ///< the last level stopped by the convergence limits
};

/// Registers `source` onto `target` from `T_init` (p_target = T · p_source). Throws
/// Error::usage for invalid options or pyramids built with other levels.
IcpResult icp(const ScanPyramid& source, const ScanPyramid& target,
              const Eigen::Isometry3d& T_init, const IcpOptions& options);

/// The fit of `source` (one level's points) on `target`'s level under T.
PairFit evaluate_fit(const OrientedPoints& source, const ScanPyramid::Level& target,
                     const Eigen::Isometry3d& T_target_source, double distance_m);

/// Rotation by the vector ω (axis × angle, rad) and translation v, composed on the left.
Eigen::Isometry3d exp_motion(const Vector6d& omega_v);

}  // namespace helix::process
