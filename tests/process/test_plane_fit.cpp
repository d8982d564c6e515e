// Total-least-squares planes: exact on exact points, the noise as RMS, any orientation, far from
// the origin, and the accumulator's merge equal to one pass.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "process/segment/plane_fit.hpp"

namespace helix::process {
namespace {

std::vector<Eigen::Vector3d> plane_points(const Eigen::Vector3d& n, double d, double noise_m,
                                          std::size_t count, unsigned seed,
                                          const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const Eigen::Vector3d nn = n.normalized();
  const Eigen::Vector3d a = nn.unitOrthogonal(), b = nn.cross(a);
  std::vector<Eigen::Vector3d> pts;
  for (std::size_t i = 0; i < count; ++i)
    pts.push_back(shift + d * nn + 2.0 * u(rng) * a + 1.0 * u(rng) * b + noise_m * g(rng) * nn);
  return pts;
}

TEST(PlaneFit, ExactPointsGiveTheirPlane) {
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1),
                                   Eigen::Vector3d(0.3, -0.8, 0.5), Eigen::Vector3d(0, 1, 0)}) {
    const auto pts = plane_points(n, -2.5, 0.0, 200, 3);
    const PlaneFit f = fit_plane(pts);
    EXPECT_EQ(f.points, 200u);
    EXPECT_NEAR(std::abs(f.normal.dot(n.normalized())), 1.0, 1e-12);
    EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
    EXPECT_LT(f.rms_m, 1e-6);  // sqrt of a covariance eigenvalue at double precision
    for (const auto& p : pts) EXPECT_NEAR(f.normal.dot(p), f.offset_m, 1e-9);
    EXPECT_LE(f.offset_m, 0.0);  // the normal faces the origin
  }
}

TEST(PlaneFit, RmsIsTheNoiseEvenFarFromTheOrigin) {
  const Eigen::Vector3d n(0.2, 0.9, -0.1);
  const auto pts = plane_points(n, 1.0, 0.01, 20000, 5, Eigen::Vector3d(1e4, -3e3, 2e4));
  const PlaneFit f = fit_plane(pts);
  EXPECT_NEAR(f.rms_m, 0.01, 0.0005);
  EXPECT_LT(std::acos(std::abs(f.normal.dot(n.normalized()))), 1e-3);
}

TEST(PlaneFit, MergeEqualsOnePassAndDegenerateSetsSayNothing) {
  const auto pts = plane_points({0, 0, 1}, 3.0, 0.005, 1000, 7);
  PlaneAccumulator all, a, b;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    all.add(pts[i]);
    (i < 400 ? a : b).add(pts[i] + Eigen::Vector3d::Zero());
  }
  a.merge(b);
  EXPECT_EQ(a.count(), all.count());
  EXPECT_NEAR(a.fit().rms_m, all.fit().rms_m, 1e-12);
  EXPECT_NEAR(a.fit().offset_m, all.fit().offset_m, 1e-12);
  EXPECT_NEAR((a.centroid() - all.centroid()).norm(), 0.0, 1e-12);
  const Eigen::Vector2d s = all.in_plane_sigma_m();
  EXPECT_NEAR(s[0], 4.0 / std::sqrt(12.0), 0.1);  // uniform over 4 m × 2 m
  EXPECT_NEAR(s[1], 2.0 / std::sqrt(12.0), 0.05);
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  const PlaneFit f = fit_plane(two);
  EXPECT_EQ(f.points, 2u);
  EXPECT_TRUE(std::isnan(f.rms_m));
  EXPECT_EQ(f.normal, Eigen::Vector3d::Zero());
}

// The accumulator keeps its sums in plain doubles for speed; they must be the very sums of the
// textbook matrix form (shift by the first point, Σ q qᵀ as a Matrix3d, the other's sums moved to
// this shift on merge), so segmentation's planes did not change by a bit when it was rewritten.
TEST(PlaneFit, AccumulatorSumsAreTheMatrixSumsBitForBit) {
  const auto pts = plane_points({0.3, 0.9, -0.2}, -4.0, 0.01, 5000, 11, {3.0, -1.0, 7.0});
  struct MatrixSums {
    std::size_t n = 0;
    Eigen::Vector3d shift = Eigen::Vector3d::Zero(), sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d sq = Eigen::Matrix3d::Zero();
    void add(const Eigen::Vector3d& p) {
      if (n++ == 0) shift = p;
      const Eigen::Vector3d q = p - shift;
      sum += q;
      sq += q * q.transpose();
    }
    void merge(const MatrixSums& o) {
      const Eigen::Vector3d d = o.shift - shift;
      const double m = static_cast<double>(o.n);
      sq += o.sq + o.sum * d.transpose() + d * o.sum.transpose() + m * d * d.transpose();
      sum += o.sum + m * d;
      n += o.n;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig() const {
      const double inv = 1.0 / static_cast<double>(n);
      const Eigen::Vector3d mean = sum * inv;
      return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sq * inv - mean * mean.transpose());
    }
  };
  auto same_plane = [](const PlaneAccumulator& acc, const MatrixSums& ref) {
    const auto eig = ref.eig();
    const Eigen::Vector3d n = eig.eigenvectors().col(0);
    const Eigen::Vector3d c = ref.shift + ref.sum / static_cast<double>(ref.n);
    const double sign = n.dot(c) > 0 ? -1.0 : 1.0;  // fit() turns the normal towards the origin
    EXPECT_EQ(acc.fit().normal, sign * n);
    EXPECT_EQ(acc.fit().rms_m, std::sqrt(eig.eigenvalues()[0]));
    EXPECT_EQ(acc.in_plane_sigma_m(),
              Eigen::Vector2d(std::sqrt(eig.eigenvalues()[2]), std::sqrt(eig.eigenvalues()[1])));
    EXPECT_EQ(acc.centroid(), c);
  };
  // Merged at many places: a changed rounding shows in some of them.
  for (std::size_t split = 100; split < pts.size(); split += 400) {
    MatrixSums ref_a, ref_b;
    PlaneAccumulator a, b;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      (i < split ? ref_a : ref_b).add(pts[i]);
      (i < split ? a : b).add(pts[i]);
    }
    same_plane(a, ref_a);
    same_plane(b, ref_b);
    a.merge(b);
    ref_a.merge(ref_b);
    same_plane(a, ref_a);
  }
}

}  // namespace
}  // namespace helix::process
