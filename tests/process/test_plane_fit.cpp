// Total-least-squares planes: exact on exact points, the noise as RMS, any orientation, far from
// the origin, and the accumulator's merge equal to one pass.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "process/plane_fit.hpp"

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

}  // namespace
}  // namespace helix::process
