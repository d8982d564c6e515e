#include "process/segment/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace helix::process {

Eigen::Matrix3d LowerOuterSums::matrix() const {
  Eigen::Matrix3d m;
  m << v[0], v[1], v[2],  //
      v[1], v[3], v[4],   //
      v[2], v[4], v[5];
  return m;
}

void PlaneAccumulator::merge(const PlaneAccumulator& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  // Re-express the other's sums about this shift: q' = q + (other.shift − shift).
  const Eigen::Vector3d d = other.shift() - shift();
  const Eigen::Vector3d s = other.sum();
  const double m = static_cast<double>(other.n_);
  // Entry (i, j) of Σ q' q'ᵀ = Σ q qᵀ + s dᵀ + d sᵀ + m d dᵀ, for the lower triangle.
  auto moved = [&](std::size_t i, std::size_t j) {
    const auto a = static_cast<Eigen::Index>(i), b = static_cast<Eigen::Index>(j);
    return other.sq_.v[LowerOuterSums::index(i, j)] + s[a] * d[b] + d[a] * s[b] + m * d[a] * d[b];
  };
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j <= i; ++j) sq_.v[LowerOuterSums::index(i, j)] += moved(i, j);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto a = static_cast<Eigen::Index>(i);
    sum_[i] += s[a] + m * d[a];
  }
  n_ += other.n_;
}

Eigen::Vector3d PlaneAccumulator::centroid() const {
  return n_ == 0 ? Eigen::Vector3d::Zero()
                 : Eigen::Vector3d(shift() + sum() / static_cast<double>(n_));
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
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance(n_, sum(), sq_.matrix()));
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
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance(n_, sum(), sq_.matrix()),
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
