#include "process/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace helix::process {

void PlaneAccumulator::merge(const PlaneAccumulator& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  // Re-express the other's sums about this shift: q' = q + (other.shift − shift).
  const Eigen::Vector3d d = other.shift_ - shift_;
  const double m = static_cast<double>(other.n_);
  sum_sq_ += other.sum_sq_ + other.sum_ * d.transpose() + d * other.sum_.transpose() +
             m * d * d.transpose();
  sum_ += other.sum_ + m * d;
  n_ += other.n_;
}

Eigen::Vector3d PlaneAccumulator::centroid() const {
  return n_ == 0 ? Eigen::Vector3d::Zero()
                 : Eigen::Vector3d(shift_ + sum_ / static_cast<double>(n_));
}

namespace {

Eigen::Matrix3d covariance(std::size_t n, const Eigen::Vector3d& sum, const Eigen::Matrix3d& sq) {
  const double inv = 1.0 / static_cast<double>(n);
  const Eigen::Vector3d mean = sum * inv;
  return sq * inv - mean * mean.transpose();
}

}  // namespace

PlaneFit PlaneAccumulator::fit() const {
  PlaneFit f;
  f.points = n_;
  if (n_ < 3) {
    f.rms_m = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance(n_, sum_, sum_sq_));
  Eigen::Vector3d n = eig.eigenvectors().col(0);  // eigenvalues ascending: the normal
  const Eigen::Vector3d c = centroid();
  double d = n.dot(c);
  if (d > 0) {  // towards the sensor at the origin
    n = -n;
    d = -d;
  }
  f.normal = n;
  f.offset_m = d;
  f.rms_m = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
  return f;
}

Eigen::Vector2d PlaneAccumulator::in_plane_sigma_m() const {
  if (n_ < 3) return Eigen::Vector2d::Zero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance(n_, sum_, sum_sq_),
                                                           Eigen::EigenvaluesOnly);
  return {std::sqrt(std::max(0.0, eig.eigenvalues()[2])),
          std::sqrt(std::max(0.0, eig.eigenvalues()[1]))};
}

PlaneFit fit_plane(std::span<const Eigen::Vector3d> points) {
  PlaneAccumulator acc;
  for (const auto& p : points) acc.add(p);
  return acc.fit();
}

}  // namespace helix::process
