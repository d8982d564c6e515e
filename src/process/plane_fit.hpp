#pragma once
/// Total-least-squares plane fits (the smallest eigenvector of the points' covariance): the plane
/// per object that SPEC §4 asks for "beyond the thesis", orthogonal so any orientation works.

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace helix::process {

/// normal·p = offset_m for points p on the plane; the normal is unit length and points towards the
/// origin (the sensor) side, so offset_m ≤ 0 unless the plane passes behind the origin. rms_m is
/// the root mean square orthogonal distance of the fitted points. An empty or degenerate set
/// (fewer than 3 points) gives a zero normal, offset 0 and rms NaN.
struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double offset_m = 0.0;
  double rms_m = 0.0;
  std::size_t points = 0;
};

/// The TLS plane of `points`.
PlaneFit fit_plane(std::span<const Eigen::Vector3d> points);

/// Sums for a TLS plane fit, added to point by point (no copy of the points). Shifted by the first
/// point so the covariance keeps its precision far from the origin.
class PlaneAccumulator {
 public:
  // Inline: segmentation adds every inlier of every RANSAC plane, millions per scan.
  void add(const Eigen::Vector3d& p) {
    if (n_ == 0) shift_ = p;
    const Eigen::Vector3d q = p - shift_;
    ++n_;
    sum_ += q;
    sum_sq_ += q * q.transpose();
  }
  void merge(const PlaneAccumulator& other);
  std::size_t count() const { return n_; }
  Eigen::Vector3d centroid() const;
  /// The fit; rms_m from the smallest eigenvalue (the mean squared orthogonal distance).
  PlaneFit fit() const;
  /// Spread along the plane: the square roots of the two larger covariance eigenvalues (m),
  /// largest first. Zero for fewer than 3 points.
  Eigen::Vector2d in_plane_sigma_m() const;

 private:
  std::size_t n_ = 0;
  Eigen::Vector3d shift_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq_ = Eigen::Matrix3d::Zero();
};

}  // namespace helix::process
