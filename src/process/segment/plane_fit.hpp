#pragma once
/// Total-least-squares plane fits (the smallest eigenvector of the points' covariance): the plane
/// per object that SPEC §4 asks for "beyond the thesis", orthogonal so any orientation works.

#include <Eigen/Core>
#include <array>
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

/// Σ v vᵀ over 3-vectors, kept as its lower triangle (all a symmetric eigensolver reads) in plain
/// doubles. Summed on an Eigen Matrix3d the nine sums went through memory on every point, 6–7×
/// slower; these are the same additions in the same order, so the same bits.
struct LowerOuterSums {
  std::array<double, 6> v{};  // entries (0,0) (1,0) (2,0) (1,1) (2,1) (2,2)

  void add(double x, double y, double z) {
    v[0] += x * x;
    v[1] += y * x;
    v[2] += z * x;
    v[3] += y * y;
    v[4] += z * y;
    v[5] += z * z;
  }
  /// Where entry (i, j), i ≥ j, is kept.
  static constexpr std::size_t index(std::size_t i, std::size_t j) {
    return j == 0 ? i : j == 1 ? 2 + i : 5;
  }
  /// The whole matrix, the upper triangle mirrored from the lower.
  Eigen::Matrix3d matrix() const;
};

/// Sums for a TLS plane fit, added to point by point (no copy of the points). Shifted by the first
/// point so the covariance keeps its precision far from the origin.
class PlaneAccumulator {
 public:
  // Inline, on plain doubles: segmentation adds every inlier of every RANSAC plane, millions per
  // scan.
  void add(const Eigen::Vector3d& p) {
    if (n_ == 0) shift_ = {p.x(), p.y(), p.z()};
    const double x = p.x() - shift_[0], y = p.y() - shift_[1], z = p.z() - shift_[2];
    ++n_;
    sum_[0] += x;
    sum_[1] += y;
    sum_[2] += z;
    sq_.add(x, y, z);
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
  Eigen::Vector3d shift() const { return {shift_[0], shift_[1], shift_[2]}; }
  Eigen::Vector3d sum() const { return {sum_[0], sum_[1], sum_[2]}; }

  std::size_t n_ = 0;
  std::array<double, 3> shift_{};
  std::array<double, 3> sum_{};
  LowerOuterSums sq_;  // Σ q qᵀ, q = p − shift
};

}  // namespace helix::process
