#include "process/mesh/line_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "process/mesh/triangulate.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

const ParamTable<LineFitOptions>& LineFitOptions::params() {
  static const ParamTable<LineFitOptions> table = [] {
    ParamTable<LineFitOptions> t("line_fit");
    t.choice("method", "line-fit-method", &LineFitOptions::method, {"orthogonal", "thesis"},
             "orthogonal (total least squares, any orientation) or the thesis' z = a0 + a1·x");
    t.integer("min_points", "line-min-points", "", &LineFitOptions::min_points, 2, 1e9,
              "fewest points of an object in a tour for a line");
    t.real("max_rms_m", "line-max-rms", "m", &LineFitOptions::max_rms_m, 0, 1e3,
           "a line fitting worse than this moves no point");
    t.real("max_shift_m", "line-max-shift", "m", &LineFitOptions::max_shift_m, 0, 1e3,
           "a point is not moved farther than this along its beam");
    return t;
  }();
  return table;
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Channels {
  std::span<double> x, y, z, range;
};

/// Fits the cells `cells` (one object in one tour) and moves them in `out`.
TourLine fit_one(std::span<const std::size_t> cells, std::span<const double> x,
                 std::span<const double> z, const LineFitOptions& o, Channels out) {
  TourLine line;
  line.points = cells.size();
  const double n = static_cast<double>(cells.size());
  Eigen::Vector2d mean(0, 0);
  for (const std::size_t k : cells) mean += Eigen::Vector2d(x[k], z[k]);
  mean /= n;
  double sxx = 0, sxz = 0, szz = 0;  // centred sums (scatter matrix)
  for (const std::size_t k : cells) {
    const double dx = x[k] - mean.x(), dz = z[k] - mean.y();
    sxx += dx * dx;
    sxz += dx * dz;
    szz += dz * dz;
  }
  line.point = mean;
  // Eqs. 3.36–3.37 in centred form: a1 = (nΣxz − ΣxΣz)/(nΣx² − (Σx)²) = sxz / sxx.
  const bool defined = sxx > 1e-12 * (sxx + szz) && sxx > 0;
  line.a1 = defined ? sxz / sxx : kNaN;
  line.a0 = defined ? mean.y() - line.a1 * mean.x() : kNaN;
  if (o.method == "thesis" && defined) {
    line.direction = Eigen::Vector2d(1, line.a1).normalized();
  } else {
    // Total least squares: the scatter matrix's principal axis, any orientation.
    const double theta = 0.5 * std::atan2(2 * sxz, sxx - szz);
    line.direction = Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  const Eigen::Vector2d normal(-line.direction.y(), line.direction.x());
  const double ss = normal.x() * normal.x() * sxx + 2 * normal.x() * normal.y() * sxz +
                    normal.y() * normal.y() * szz;
  line.rms_m = std::sqrt(std::max(0.0, ss) / n);
  line.projected = (o.method != "thesis" || defined) && line.rms_m <= o.max_rms_m;
  if (!line.projected) return line;

  // Eqs. 3.39–3.41: the vertical plane through the sensor and the point cuts the line at t·(x1,
  // z1); solved as a cross product so it holds for every line, z-parallel ones included.
  const double c_p = cross(line.point, line.direction);
  for (const std::size_t k : cells) {
    const Eigen::Vector2d q(x[k], z[k]);
    const double c_q = cross(q, line.direction);
    if (!(std::abs(c_q) > 1e-12 * q.norm())) continue;  // beam along the line (or straight up)
    const double t = c_p / c_q;
    if (!(t > 0) || std::abs(t - 1) * out.range[k] > o.max_shift_m) continue;
    out.x[k] *= t;
    out.y[k] *= t;  // y2 = y1·x2/x1: the point stays on its beam
    out.z[k] *= t;
    out.range[k] *= t;
    ++line.moved;
  }
  return line;
}

}  // namespace

LineFitResult fit_lines(const Grid& grid, const LineFitOptions& options) {
  LineFitOptions::params().validate(options);
  const auto x = grid.get<double>(channel::kXM), z = grid.get<double>(channel::kZM);
  (void)grid.get<double>(channel::kYM);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto segment = grid.get<std::int32_t>(channel::kSegment);
  const auto noisy = grid.find<std::uint8_t>(channel::kNoisy);

  LineFitResult result;
  result.method = options.method;
  result.projected = grid;
  Grid& p = result.projected;
  if (!p.has(channel::kRangeM)) {
    auto r = p.add<double>(channel::kRangeM, 0.0);
    const auto y = grid.get<double>(channel::kYM);
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (valid[k]) r[k] = std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]);
  }
  const Channels out{p.get<double>(channel::kXM), p.get<double>(channel::kYM),
                     p.get<double>(channel::kZM), p.get<double>(channel::kRangeM)};

  std::vector<std::pair<std::int32_t, std::size_t>> row;  // (object, cell) of one tour
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < grid.rows(); ++i) {
    row.clear();
    for (std::size_t k = i * grid.cols(); k < (i + 1) * grid.cols(); ++k)
      if (valid[k] && segment[k] >= 0 && (noisy.empty() || !noisy[k]))
        row.emplace_back(segment[k], k);
    std::sort(row.begin(), row.end());
    for (std::size_t a = 0; a < row.size();) {
      std::size_t b = a;
      cells.clear();
      while (b < row.size() && row[b].first == row[a].first) cells.push_back(row[b++].second);
      if (cells.size() >= static_cast<std::size_t>(options.min_points)) {
        TourLine line = fit_one(cells, x, z, options, out);
        line.object = row[a].first;
        line.tour = static_cast<int>(i);
        result.moved_points += line.moved;
        result.lines.push_back(line);
      }
      a = b;
    }
  }
  return result;
}

namespace {

void run_line_fit(StageRun& s) {
  LineFitResult fit = fit_lines(s.grid, s.options.line_fit);
  // The projected points get their own resolutions: they moved along their beams.
  const auto projected_res = tour_resolutions(fit.projected, s.options.triangulate.stepsize);
  s.result.mesh_linefit = triangulate(fit.projected, projected_res, s.options.triangulate);
  s.result.lines = std::move(fit.lines);
}

void line_fit_section(nlohmann::ordered_json& report, const PipelineOptions& o,
                      const PipelineResult& r) {
  nlohmann::ordered_json lines = nlohmann::ordered_json::array();
  for (const auto& l : *r.lines)
    lines.push_back({{"object", l.object},
                     {"tour", l.tour},
                     {"a0_mm", l.a0 * kMmPerM},  // z = a0 + a1·x (3.35), null where undefined
                     {"a1", l.a1},
                     {"point_mm", {l.point.x() * kMmPerM, l.point.y() * kMmPerM}},
                     {"direction", {l.direction.x(), l.direction.y()}},
                     {"rms_mm", l.rms_m * kMmPerM},
                     {"points", l.points}});
  report["line_fit"] = {{"lines", std::move(lines)},
                        {"mesh",
                         {{"stepsize", o.triangulate.stepsize},
                          {"vertices", r.mesh_linefit ? r.mesh_linefit->vertex_count() : 0},
                          {"triangles", r.mesh_linefit ? r.mesh_linefit->triangle_count() : 0}}}};
}

}  // namespace

const StageDef& line_fit_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::line_fit;
    d.name = "line_fit";
    d.help_group = "Line fitting (3.35-3.41)";
    d.needs = Stage::segment;
    d.on_by_default = false;
    d.params = options_at(&PipelineOptions::line_fit);
    d.run = run_line_fit;
    d.report = line_fit_section;
    return d;
  }();
  return def;
}

}  // namespace helix::process
