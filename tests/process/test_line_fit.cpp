/// Line fitting and projection (3.3.2.5): the thesis' a0, a1 (Eqs. 3.36–3.37), points moved
/// along their own beams onto the line (3.38–3.41), lines of every orientation, objects apart.

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh_fixtures.hpp"
#include "process/mesh/line_fit.hpp"

namespace helix::process {
namespace {

/// Beams q1 ∈ [q1_start, q1_start + cols·step) in `rows` tours, all of object 0.
Grid segmented(const test::Lattice& l, const test::RangeFn& f) {
  Grid g = test::make_grid(l, f);
  auto seg = g.add<std::int32_t>(channel::kSegment, -1);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (valid[k]) seg[k] = 0;
  return g;
}

test::Lattice board_lattice() {
  test::Lattice l;
  l.rows = 4;
  l.cols = 200;
  l.col_step_rad = 0.003;
  l.q1_start_rad = 0.6;
  l.noise_m = 0.002;
  return l;
}

// The vertical plane z = 0.5 + 0.2·x.
const test::RangeFn kSlantedBoard = test::plane(Eigen::Vector3d(-0.2, 0, 1), 0.5);

TEST(LineFit, ThesisCoefficientsAndPointsOnTheLineAlongTheirBeams) {
  const Grid g = segmented(board_lattice(), kSlantedBoard);
  const LineFitResult r = fit_lines(g);
  ASSERT_EQ(r.lines.size(), 4u);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM), range = g.get<double>(channel::kRangeM);
  const auto x2 = r.projected.get<double>(channel::kXM), y2 = r.projected.get<double>(channel::kYM),
             z2 = r.projected.get<double>(channel::kZM),
             range2 = r.projected.get<double>(channel::kRangeM);
  for (const TourLine& line : r.lines) {
    EXPECT_EQ(line.object, 0);
    EXPECT_EQ(line.points, 200u);
    EXPECT_TRUE(line.projected);
    EXPECT_EQ(line.moved, 200u);
    // Eqs. 3.36–3.37 exactly as printed, from raw sums.
    double n = 0, sx = 0, sz = 0, sxz = 0, sxx = 0;
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(static_cast<std::size_t>(line.tour), j);
      n += 1;
      sx += x[k];
      sz += z[k];
      sxz += x[k] * z[k];
      sxx += x[k] * x[k];
    }
    const double a1 = (n * sxz - sx * sz) / (n * sxx - sx * sx), a0 = sz / n - a1 * sx / n;
    EXPECT_NEAR(line.a1, a1, 1e-9);
    EXPECT_NEAR(line.a0, a0, 1e-9);
    EXPECT_NEAR(line.a1, 0.2, 0.02);
    EXPECT_NEAR(line.a0, 0.5, 0.01);
    EXPECT_LT(line.rms_m, 0.003);  // 2 mm of range noise, mostly across the line
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(static_cast<std::size_t>(line.tour), j);
      const Eigen::Vector2d q(x2[k] - line.point.x(), z2[k] - line.point.y());
      EXPECT_NEAR(q.x() * line.direction.y() - q.y() * line.direction.x(), 0.0, 1e-12);
      // On its beam: the same direction from the sensor, y scaled with x and z.
      const Eigen::Vector3d p1(x[k], y[k], z[k]), p2(x2[k], y2[k], z2[k]);
      EXPECT_NEAR(p1.normalized().cross(p2.normalized()).norm(), 0.0, 1e-12);
      EXPECT_NEAR(range2[k], p2.norm(), 1e-12);
      EXPECT_NEAR(range2[k] / range[k], x2[k] / x[k], 1e-12);
      EXPECT_LT(std::abs(range2[k] - range[k]), 0.01);
    }
  }
  EXPECT_EQ(r.moved_points, 800u);
}

TEST(LineFit, ThesisMethodProjectsAsEquations340And341) {
  const Grid g = segmented(board_lattice(), kSlantedBoard);
  LineFitOptions o;
  o.method = "thesis";
  const LineFitResult r = fit_lines(g, o);
  const auto x = g.get<double>(channel::kXM), z = g.get<double>(channel::kZM);
  const auto x2 = r.projected.get<double>(channel::kXM), z2 = r.projected.get<double>(channel::kZM);
  for (const TourLine& line : r.lines) {
    ASSERT_TRUE(line.projected);
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(static_cast<std::size_t>(line.tour), j);
      const double slope = z[k] / x[k], xe = line.a0 / (slope - line.a1);  // Eq. 3.40
      EXPECT_NEAR(x2[k], xe, 1e-9);
      EXPECT_NEAR(z2[k], slope * xe, 1e-9);  // Eq. 3.41
    }
  }
}

TEST(LineFit, ALineParallelToZHasNoThesisFormButIsFitted) {
  test::Lattice l = board_lattice();
  l.q1_start_rad = -0.3;
  const Grid g = segmented(l, test::plane({1, 0, 0}, 2.0));  // x = 2
  const LineFitResult r = fit_lines(g);
  const auto x2 = r.projected.get<double>(channel::kXM), z2 = r.projected.get<double>(channel::kZM);
  for (const TourLine& line : r.lines) {
    EXPECT_NEAR(std::abs(line.direction.y()), 1.0, 1e-3);
    EXPECT_TRUE(line.projected);
    for (std::size_t j = 0; j < g.cols(); ++j) {
      const std::size_t k = g.index(static_cast<std::size_t>(line.tour), j);
      const Eigen::Vector2d q(x2[k] - line.point.x(), z2[k] - line.point.y());
      EXPECT_NEAR(q.x() * line.direction.y() - q.y() * line.direction.x(), 0.0, 1e-12);
      EXPECT_NEAR(x2[k], 2.0, 0.002);
    }
  }
  // Exactly parallel to z without noise: the thesis' denominator is 0.
  l.noise_m = 0;
  Grid exact = test::make_grid(l, [](const Eigen::Vector3d& d) { return 2.0 / d.x(); });
  auto x = exact.get<double>(channel::kXM);
  for (auto& v : x) v = 2.0;
  exact.add<std::int32_t>(channel::kSegment, 0);
  LineFitOptions thesis;
  thesis.method = "thesis";
  const LineFitResult t = fit_lines(exact, thesis);
  for (const TourLine& line : t.lines) {
    EXPECT_TRUE(std::isnan(line.a0));
    EXPECT_TRUE(std::isnan(line.a1));
    EXPECT_FALSE(line.projected);
  }
  EXPECT_EQ(t.moved_points, 0u);
  EXPECT_TRUE(fit_lines(exact).lines.front().projected);
}

TEST(LineFit, ObjectsNoisyAndUnsegmentedCellsApart) {
  test::Lattice l = board_lattice();
  l.q1_start_rad = -0.3;
  Grid g = segmented(l, test::plane({1, 0, 0}, 2.0));
  auto seg = g.get<std::int32_t>(channel::kSegment);
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  // Object 1: the right half, pushed 0.3 m back (its own line); one noisy cell and one cell of
  // no object stay where they are.
  auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
       z = g.get<double>(channel::kZM), range = g.get<double>(channel::kRangeM);
  for (std::size_t i = 0; i < g.rows(); ++i)
    for (std::size_t j = 100; j < 200; ++j) {
      const std::size_t k = g.index(i, j);
      seg[k] = 1;
      const double t = (x[k] + 0.3) / x[k];
      x[k] *= t, y[k] *= t, z[k] *= t, range[k] *= t;
    }
  noisy[g.index(1, 50)] = 1;
  seg[g.index(2, 150)] = -1;
  const LineFitResult r = fit_lines(g);
  ASSERT_EQ(r.lines.size(), 8u);
  for (std::size_t n = 0; n < r.lines.size(); ++n) {
    EXPECT_EQ(r.lines[n].tour, static_cast<int>(n / 2));
    EXPECT_EQ(r.lines[n].object, static_cast<int>(n % 2));
    EXPECT_NEAR(r.lines[n].point.x(), n % 2 ? 2.3 : 2.0, 0.002);
  }
  EXPECT_EQ(r.lines[2].points, 99u);  // tour 1, object 0 without the noisy cell
  EXPECT_EQ(r.lines[5].points, 99u);  // tour 2, object 1 without the unsegmented cell
  const auto x2 = r.projected.get<double>(channel::kXM);
  EXPECT_EQ(x2[g.index(1, 50)], x[g.index(1, 50)]);
  EXPECT_EQ(x2[g.index(2, 150)], x[g.index(2, 150)]);
  EXPECT_NE(x2[g.index(1, 51)], x[g.index(1, 51)]);
  EXPECT_EQ(r.moved_points, 798u);
}

TEST(LineFit, ACurvedPieceIsNoLine) {
  test::Lattice l = board_lattice();
  l.q1_start_rad = -0.15;
  l.col_step_rad = 0.0015;
  l.noise_m = 0;
  const Grid g = segmented(l, test::cylinder(2.0, 0.0, 0.4));
  // The arc's sagitta is ~0.1 m: its RMS to the best chord is centimetres.
  LineFitOptions o;
  o.max_rms_m = 0.01;
  const LineFitResult strict = fit_lines(g, o);
  ASSERT_FALSE(strict.lines.empty());
  for (const TourLine& line : strict.lines) {
    EXPECT_GT(line.rms_m, 0.01);
    EXPECT_FALSE(line.projected);
  }
  EXPECT_EQ(strict.moved_points, 0u);
  LineFitOptions loose;
  loose.max_rms_m = 1;
  loose.max_shift_m = 1;
  EXPECT_GT(fit_lines(g, loose).moved_points, 0u);
}

TEST(LineFit, RejectsBadOptionsAndGridsWithoutObjects) {
  const Grid g = test::make_grid(board_lattice(), kSlantedBoard);
  EXPECT_THROW(fit_lines(g), Error);  // no segment channel
  Grid s = segmented(board_lattice(), kSlantedBoard);
  LineFitOptions o;
  o.method = "spline";
  EXPECT_THROW(fit_lines(s, o), Error);
  o = {};
  o.min_points = 1;
  EXPECT_THROW(fit_lines(s, o), Error);
  o = {};
  o.min_points = 201;  // more than any tour holds
  EXPECT_TRUE(fit_lines(s, o).lines.empty());
}

}  // namespace
}  // namespace helix::process
