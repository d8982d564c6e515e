#include "process/preprocess/resolution.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "process/stage_params.hpp"

namespace helix::process {

namespace {

struct Xyz {
  std::span<const double> x, y, z;
  double distance(std::size_t a, std::size_t b) const {
    const double dx = x[a] - x[b], dy = y[a] - y[b], dz = z[a] - z[b];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
};

/// Mean 3D distance between cell (row, j) and cell (other, j) over the columns where both are
/// valid.
double mean_row_distance(const Grid& g, const Xyz& p, std::span<const std::uint8_t> valid,
                         std::size_t row, std::size_t other) {
  double sum = 0.0;
  std::size_t n = 0;
  const std::size_t a0 = g.index(row, 0), b0 = g.index(other, 0);
  for (std::size_t j = 0; j < g.cols(); ++j) {
    if (valid[a0 + j] && valid[b0 + j]) {
      sum += p.distance(a0 + j, b0 + j);
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

/// Mean 3D distance from each valid cell of `row` to its valid horizontal neighbour `step` on
/// (across the seam on a helix), for grids without a known column step.
double measured_horizontal(const Grid& g, const Xyz& p, std::span<const std::uint8_t> valid,
                           std::size_t row, std::size_t step) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = g.index(row, 0), end = k + g.cols(); k < end; ++k) {
    const std::size_t q = g.right(k, step);
    if (q != Grid::npos && valid[k] && valid[q]) {
      sum += p.distance(k, q);
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace

std::vector<TourResolution> tour_resolutions(const Grid& grid, int stepsize) {
  if (stepsize < 1)
    throw Error::usage("resolution",
                       "stepsize is " + std::to_string(stepsize) + ", expected an integer >= 1");
  const auto range = grid.get<double>(channel::kRangeM);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const Xyz p{grid.get<double>(channel::kXM), grid.get<double>(channel::kYM),
              grid.get<double>(channel::kZM)};
  const auto step = static_cast<std::size_t>(stepsize);
  const double alpha = static_cast<double>(stepsize) * grid.col_step_rad();  // Eq. 3.26 × s

  std::vector<TourResolution> out(grid.rows());
  // Each tour on its own: the rows in parallel.
  tbb::parallel_for(std::size_t{0}, grid.rows(), [&](std::size_t i) {
    TourResolution& t = out[i];
    t.tour = static_cast<int>(i);
    // Eq. 3.25, divided by the valid count rather than 6152 so that holes do not shrink it.
    double sum = 0.0;
    for (std::size_t k = grid.index(i, 0), end = k + grid.cols(); k < end; ++k) {
      if (valid[k]) {
        sum += range[k];
        ++t.valid_points;
      }
    }
    t.average_range_m = t.valid_points ? sum / static_cast<double>(t.valid_points) : 0.0;
    // Eq. 3.27: √(2r̄² − 2r̄² cos α), written as 2 r̄ sin(α/2) (the same, without cancellation).
    t.horizontal_m = alpha > 0 ? 2.0 * t.average_range_m * std::sin(alpha / 2.0)
                               : measured_horizontal(grid, p, valid, i, step);
    // Eq. 3.28 over valid pairs; the last row looks back (it has no next row).
    if (grid.rows() > 1)
      t.vertical_m = mean_row_distance(grid, p, valid, i, i + 1 < grid.rows() ? i + 1 : i - 1);
    t.diagonal_m = std::hypot(t.horizontal_m, t.vertical_m);  // Eq. 3.29
  });
  return out;
}

namespace {

void run_resolution(StageRun& s) {
  const int stepsize = s.options.triangulate.stepsize;
  s.result.resolution = tour_resolutions(s.grid, stepsize);
  // Noise compares each point with its immediate neighbours, so it gets the resolutions of
  // stepsize 1 whatever the mesh's stepsize (the vertical one, its thesis threshold, is the same).
  if (stepsize != 1 && s.options.runs(Stage::noise))
    s.resolution_step1 = tour_resolutions(s.grid, 1);
}

void resolution_section(nlohmann::ordered_json& report, const PipelineOptions&,
                        const PipelineResult& r) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& t : r.resolution)
    list.push_back({{"tour", t.tour},
                    {"average_range_mm", t.average_range_m * kMmPerM},
                    {"horizontal_mm", t.horizontal_m * kMmPerM},
                    {"vertical_mm", t.vertical_m * kMmPerM},
                    {"diagonal_mm", t.diagonal_m * kMmPerM},
                    {"valid_points", t.valid_points}});
  report["resolution"] = std::move(list);
}

}  // namespace

const StageDef& resolution_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::resolution;
    d.name = "resolution";
    d.why_no_options = "its angle step follows the triangulate stage's stepsize";
    d.run = run_resolution;
    d.report = resolution_section;
    return d;
  }();
  return def;
}

}  // namespace helix::process
