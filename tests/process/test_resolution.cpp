#include <gtest/gtest.h>

#include <cmath>

#include "grid_fixtures.hpp"
#include "process/preprocess/resolution.hpp"

namespace helix::process {
namespace {

using test::BeamGrid;
using test::make_grid;

// A sphere of radius R about the sensor: every range is R, so Eqs. 3.25–3.29 have closed forms.
Grid sphere(const BeamGrid& b, double radius_m) {
  return make_grid(b, [&](std::size_t, std::size_t, double, double) { return radius_m; });
}

TEST(Resolution, SphereGivesTheChordsOfTheBeamSpacing) {
  const BeamGrid b;
  const auto res = tour_resolutions(sphere(b, 2.0));
  ASSERT_EQ(res.size(), b.rows);
  for (std::size_t i = 0; i < b.rows; ++i) {
    const TourResolution& t = res[i];
    EXPECT_EQ(t.tour, static_cast<int>(i));
    EXPECT_EQ(t.valid_points, b.cols);
    EXPECT_DOUBLE_EQ(t.average_range_m, 2.0);  // Eq. 3.25
    // Eq. 3.27 with α = 2π/6152: √(2r̄² − 2r̄² cos α) = 2.0427 mm at 2 m.
    const double alpha = b.col_step_rad;
    EXPECT_NEAR(t.horizontal_m, std::sqrt(2 * 4.0 - 2 * 4.0 * std::cos(alpha)), 1e-12);
    EXPECT_NEAR(t.horizontal_m, 2.0427e-3, 1e-7);
    // Eq. 3.28: same azimuth, elevations 0.04 rad apart → chord 2R sin(0.02).
    EXPECT_NEAR(t.vertical_m, 2 * 2.0 * std::sin(0.02), 1e-12);
    EXPECT_NEAR(t.diagonal_m, std::hypot(t.horizontal_m, t.vertical_m), 1e-15);  // Eq. 3.29
  }
}

TEST(Resolution, StepsizeScalesTheAngle) {
  const BeamGrid b;
  const Grid g = sphere(b, 3.0);
  const auto one = tour_resolutions(g, 1), five = tour_resolutions(g, 5);
  EXPECT_NEAR(five[0].horizontal_m, 2 * 3.0 * std::sin(5 * b.col_step_rad / 2), 1e-12);
  EXPECT_NEAR(five[0].horizontal_m / one[0].horizontal_m, 5.0, 1e-4);
  EXPECT_DOUBLE_EQ(five[0].vertical_m, one[0].vertical_m);  // rows stay one apart
  EXPECT_THROW(tour_resolutions(g, 0), Error);
}

TEST(Resolution, HolesCountNeitherInTheAverageNorInTheVerticalMean) {
  BeamGrid b;
  // Row 1 is 2 m away, the others 1 m; half of row 1 and one column of row 2 have no return.
  Grid g = make_grid(b, [](std::size_t i, std::size_t j, double, double) {
    if (i == 1 && j % 2 == 0) return 0.0;
    if (i == 2 && j == 7) return 0.0;
    return i == 1 ? 2.0 : 1.0;
  });
  const auto res = tour_resolutions(g);
  EXPECT_EQ(res[1].valid_points, b.cols / 2);
  EXPECT_DOUBLE_EQ(res[1].average_range_m, 2.0);  // the thesis' /6152 would give 1.0
  EXPECT_EQ(res[2].valid_points, b.cols - 1);
  // Row 0 → row 1 pairs exist only at odd columns: distance between r = 1 and r = 2 beams.
  const double c = std::cos(b.row_step_rad);
  EXPECT_NEAR(res[0].vertical_m, std::sqrt(1 + 4 - 2 * 2 * c), 1e-12);
  // The last row has no next row: it measures to the previous one (row 2, same 1 m sphere).
  EXPECT_NEAR(res[3].vertical_m, 2 * std::sin(b.row_step_rad / 2), 1e-12);
}

TEST(Resolution, EmptyRowAndSingleRowGiveZeroesNotNaN) {
  BeamGrid b;
  b.rows = 1;
  const auto one_row = tour_resolutions(sphere(b, 1.0));
  EXPECT_EQ(one_row[0].vertical_m, 0.0);
  EXPECT_GT(one_row[0].horizontal_m, 0.0);
  b.rows = 3;
  const Grid g =
      make_grid(b, [](std::size_t i, std::size_t, double, double) { return i == 1 ? 0.0 : 1.0; });
  const auto res = tour_resolutions(g);
  EXPECT_EQ(res[1].valid_points, 0u);
  EXPECT_EQ(res[1].average_range_m, 0.0);
  EXPECT_EQ(res[1].horizontal_m, 0.0);
  EXPECT_EQ(res[0].vertical_m, 0.0);  // no valid pair with row 1
}

TEST(Resolution, UnknownColumnStepIsMeasuredOnTheGrid) {
  // An imported scan without a column step: the horizontal spacing is the mean 3D distance to
  // the cell `stepsize` columns on — on a sphere the chord 2R cos(q2) sin(sα/2) of the row's
  // circle (Eq. 3.27 leaves out the cos q2 of the elevation).
  BeamGrid b;
  Grid g = sphere(b, 2.0);
  g.set_col_step_rad(0.0);
  const auto m = tour_resolutions(g, 3);
  for (std::size_t i = 0; i < b.rows; ++i) {
    const double q2 = b.first_q2_rad + static_cast<double>(i) * b.row_step_rad;
    EXPECT_NEAR(m[i].horizontal_m, 2 * 2.0 * std::cos(q2) * std::sin(3 * b.col_step_rad / 2),
                1e-12);
  }
}

TEST(Resolution, HelixRowsAreTours) {
  // On a helix the seam joins row i's last cell to row i+1's first; the per-tour figures are
  // still per row.
  BeamGrid b;
  b.helix = true;
  const auto res = tour_resolutions(make_grid(
      b, [](std::size_t i, std::size_t, double, double) { return 1.0 + static_cast<double>(i); }));
  for (std::size_t i = 0; i < b.rows; ++i)
    EXPECT_DOUBLE_EQ(res[i].average_range_m, 1.0 + static_cast<double>(i));
}

TEST(Resolution, MissingChannelIsAUsageError) {
  Grid g(2, 3, false);
  g.add<double>(channel::kRangeM);
  EXPECT_THROW(tour_resolutions(g), Error);
}

}  // namespace
}  // namespace helix::process
