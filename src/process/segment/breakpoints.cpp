#include "process/segment/breakpoints.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <numbers>

#include "core/error.hpp"
#include "process/segment/segment.hpp"

namespace helix::process {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

BreakpointTest::BreakpointTest(const SegmentOptions& o, double delta_alpha_rad, bool between_rows) {
  const double c1 = std::sqrt(2.0 * (1.0 - std::cos(delta_alpha_rad)));  // Eq. 3.2's C1
  if (o.method == "constant") {
    kind_ = between_rows ? Kind::dietmayer : Kind::constant;
    c0_ = o.threshold_m;
    slope_ = between_rows ? c1 : 0.0;
  } else if (o.method == "dietmayer") {  // Eq. 3.2
    kind_ = Kind::dietmayer;
    c0_ = o.c0_m;
    slope_ = c1;
  } else if (o.method == "santos") {  // Eq. 3.3
    kind_ = Kind::santos;
    c0_ = o.c0_m;
    const double half = 0.5 * delta_alpha_rad;
    const double denom =
        (std::cos(half) - std::sin(half)) / std::tan(o.beta_deg * kDegToRad);  // cot β (…)
    if (!(denom > 0.0))
      throw Error::usage("segment", "santos: cot(beta) (cos(da/2) - sin(da/2)) must be positive");
    slope_ = c1 / denom;
  } else if (o.method == "lee") {  // Eq. 3.4
    kind_ = Kind::lee;
    ratio_ = o.lee_ratio;
  } else if (o.method == "abd") {  // Eq. 3.5
    kind_ = Kind::abd;
    c0_ = o.sigma_r_m;
    const double lambda = o.lambda_deg * kDegToRad;
    if (!(lambda > delta_alpha_rad))
      throw Error::usage("segment", "abd: parameter 'lambda_deg' (" + format_number(o.lambda_deg) +
                                        " deg) must exceed the angle between neighbouring beams (" +
                                        format_number(delta_alpha_rad / kDegToRad) + " deg)");
    slope_ = std::sin(delta_alpha_rad) / std::sin(lambda - delta_alpha_rad);
  } else {
    throw Error::usage(
        "segment", "unknown method '" + o.method + "', expected constant|dietmayer|santos|lee|abd");
  }
}

std::vector<double> neighbour_angles_rad(const Grid& grid, const std::vector<std::uint8_t>& usable,
                                         bool vertical) {
  const std::size_t rows = grid.rows(), cols = grid.cols();
  std::vector<double> angles(rows, 0.0);
  if (!vertical && grid.col_step_rad() > 0.0) {
    std::fill(angles.begin(), angles.end(), grid.col_step_rad());
    return angles;
  }
  const auto r = grid.get<double>(channel::kRangeM);
  const auto x = grid.get<double>(channel::kXM), y = grid.get<double>(channel::kYM),
             z = grid.get<double>(channel::kZM);
  // The median over at most ~kPairsPerRow evenly spaced pairs of a row (a helix tour has 6152):
  // the spacing of two tours hardly changes along them, and every pair cost as much as the links.
  constexpr std::size_t kPairsPerRow = 1024;
  const std::size_t stride = std::max<std::size_t>(1, cols / kPairsPerRow);
  // Rows are independent: parallel over blocks of rows, each with its own buffer.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows), [&](const auto& range) {
    std::vector<double> sample;
    sample.reserve(cols);
    for (std::size_t row = range.begin(); row < range.end(); ++row) {
      sample.clear();
      for (std::size_t col = 0; col < cols; col += stride) {
        const std::size_t a = grid.index(row, col);
        const std::size_t b = vertical ? grid.down(a) : (col + 1 < cols ? a + 1 : Grid::npos);
        if (b == Grid::npos || !usable[a] || !usable[b]) continue;
        const double dx = x[a] - x[b], dy = y[a] - y[b], dz = z[a] - z[b];
        const double dr = r[a] - r[b];
        sample.push_back((dx * dx + dy * dy + dz * dz - dr * dr) / (4.0 * r[a] * r[b]));
      }
      if (sample.empty()) continue;
      // The median of sin²(Δα/2), then its angle: Δα is monotone in it, so this is the median
      // angle, with one asin a row instead of one a pair (a tenth of segmentation's time).
      auto mid = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2);
      std::nth_element(sample.begin(), mid, sample.end());
      angles[row] = 2.0 * std::asin(std::sqrt(std::clamp(*mid, 0.0, 1.0)));
    }
  });
  // The last row has no row below: it keeps its predecessor's angle.
  if (vertical && rows >= 2) angles[rows - 1] = angles[rows - 2];
  return angles;
}

}  // namespace helix::process
