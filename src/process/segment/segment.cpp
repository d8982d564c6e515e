#include "process/segment/segment.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

#include "process/fixed_blocks.hpp"
#include "process/segment/breakpoints.hpp"
#include "process/segment/segment_cells.hpp"
#include "process/segment/union_find.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

using detail::Cells;
using detail::kLinkDown;
using detail::kLinkRight;

namespace {

constexpr double kSqrt12 = 3.4641016151377544;        // extent of a uniform spread = √12 σ
constexpr std::size_t kBlock = std::size_t{1} << 15;  // cells per parallel block

// Links between neighbours that no breakpoint separates (3.2.2), along the rows (the helix's
// tours run on across the seam) and between rows (k + cols), each with its own Δα.
std::size_t link_neighbours(Cells& c, const SegmentOptions& o) {
  const Grid& g = c.grid;
  const std::vector<double> h = neighbour_angles_rad(g, c.usable, /*vertical=*/false);
  const std::vector<double> v = neighbour_angles_rad(g, c.usable, /*vertical=*/true);
  std::vector<BreakpointTest> h_test, v_test;
  h_test.reserve(g.rows());
  v_test.reserve(g.rows());
  for (std::size_t row = 0; row < g.rows(); ++row) {
    h_test.emplace_back(o, h[row]);
    v_test.emplace_back(o, v[row], /*between_rows=*/true);
  }
  c.links.assign(g.size(), 0);
  auto distance = [&](std::size_t a, std::size_t b) {
    const double dx = c.x[a] - c.x[b], dy = c.y[a] - c.y[b], dz = c.z[a] - c.z[b];
    return std::sqrt(dx * dx + dy * dy + dz * dz);  // Eq. 3.1 for beams from one origin
  };
  // Each cell sets only its own links: parallel over blocks of rows.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, g.rows()), [&](const auto& rows) {
    for (std::size_t row = rows.begin(); row < rows.end(); ++row) {
      const BreakpointTest& h_row = h_test[row];
      const BreakpointTest& v_row = v_test[row];
      for (std::size_t k = row * g.cols(), end = k + g.cols(); k < end; ++k) {
        if (!c.usable[k]) continue;
        const std::size_t rk = g.right(k), dk = g.down(k);
        if (rk != Grid::npos && c.usable[rk] && !h_row.split(c.r[k], c.r[rk], distance(k, rk)))
          c.links[k] |= kLinkRight;
        if (dk != Grid::npos && c.usable[dk] && !v_row.split(c.r[k], c.r[dk], distance(k, dk)))
          c.links[k] |= kLinkDown;
      }
    }
  });
  // Segments: runs along the rows, counted at their first point (its left link may belong to
  // the previous row, across the seam, so after all links are set; an integer sum, the same for
  // any split).
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, g.size()), std::size_t{0},
      [&](const tbb::blocked_range<std::size_t>& cells, std::size_t segments) {
        for (std::size_t k = cells.begin(); k < cells.end(); ++k) {
          if (!c.usable[k]) continue;
          const std::size_t lk = g.left(k);
          segments += lk == Grid::npos || !(c.links[lk] & kLinkRight);
        }
        return segments;
      },
      std::plus<>());
}

struct ObjectStats {
  PlaneAccumulator acc;
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  void merge(const ObjectStats& other) {
    acc.merge(other.acc);
    for (std::size_t i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], other.lo[i]);
      hi[i] = std::max(hi[i], other.hi[i]);
    }
  }
  void add(const Eigen::Vector3d& p) {
    acc.add(p);
    for (int i = 0; i < 3; ++i) {
      lo[static_cast<std::size_t>(i)] = std::min(lo[static_cast<std::size_t>(i)], p[i]);
      hi[static_cast<std::size_t>(i)] = std::max(hi[static_cast<std::size_t>(i)], p[i]);
    }
  }
};

}  // namespace

SegmentResult segment(Grid& grid, const SegmentOptions& o) {
  SegmentOptions::params().validate(o);
  if (grid.size() >= std::numeric_limits<std::uint32_t>::max())
    throw Error::usage("segment", "grid too large (" + std::to_string(grid.size()) + " cells)");
  Cells c{grid,
          grid.get<double>(channel::kXM),
          grid.get<double>(channel::kYM),
          grid.get<double>(channel::kZM),
          grid.get<double>(channel::kRangeM),
          {},
          {}};
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto noisy = grid.find<std::uint8_t>(channel::kNoisy);
  c.usable.assign(grid.size(), 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, grid.size()), [&](const auto& cells) {
    for (std::size_t k = cells.begin(); k < cells.end(); ++k)
      c.usable[k] = valid[k] && (noisy.empty() || !noisy[k]) && c.r[k] > 0.0 &&
                    std::isfinite(c.x[k]) && std::isfinite(c.y[k]) && std::isfinite(c.z[k]);
  });

  SegmentResult result;
  result.method = o.method;
  result.segments = link_neighbours(c, o);

  std::vector<std::int32_t> env;
  const std::vector<detail::EnvPlane> planes = detail::find_environment(c, o, env);

  // Objects: connected components of the remaining cells over the links (no neighbour search).
  // Unions inside a fixed block of cells touch only its own sets, so the blocks unite in
  // parallel; the links leaving a block are united afterwards, in order.
  const FixedBlocks blocks{grid.size(), kBlock};
  auto object_cell = [&](std::size_t k) { return c.usable[k] && env[k] < 0; };
  UnionFind uf(grid.size());
  std::vector<std::vector<std::array<std::uint32_t, 2>>> leaving(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (!object_cell(k)) continue;
      const auto a = static_cast<std::uint32_t>(k);
      for (const std::size_t j : {(c.links[k] & kLinkRight) ? grid.right(k) : Grid::npos,
                                  (c.links[k] & kLinkDown) ? grid.down(k) : Grid::npos}) {
        if (j == Grid::npos || env[j] >= 0) continue;
        if (j < end)
          uf.unite(a, static_cast<std::uint32_t>(j));
        else
          leaving[b].push_back({a, static_cast<std::uint32_t>(j)});
      }
    }
  });
  for (const auto& links : leaving)
    for (const auto& [a, j] : links) uf.unite(a, j);
  std::vector<std::vector<std::uint32_t>> block_roots(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const auto a = static_cast<std::uint32_t>(k);
      if (object_cell(k) && uf.root(a) == a &&
          uf.size_of_root(a) >= static_cast<std::uint32_t>(o.min_object_points))
        block_roots[b].push_back(a);
    }
  });
  std::vector<std::uint32_t> roots;
  for (const auto& r : block_roots) roots.insert(roots.end(), r.begin(), r.end());
  // Largest first; ties in grid order of their roots, so the ids stay deterministic.
  std::stable_sort(roots.begin(), roots.end(), [&](std::uint32_t a, std::uint32_t b) {
    return uf.size_of_root(a) > uf.size_of_root(b);
  });
  std::vector<std::int32_t> root_id(grid.size(), -1);
  const auto n_env = static_cast<std::int32_t>(planes.size());
  for (std::size_t i = 0; i < roots.size(); ++i)
    root_id[roots[i]] = n_env + static_cast<std::int32_t>(i);

  auto seg = grid.add<std::int32_t>(channel::kSegment, -1);
  std::vector<SumsById<ObjectStats>> block_stats(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (!c.usable[k]) continue;
      const std::int32_t id =
          env[k] >= 0 ? env[k] : root_id[uf.root(static_cast<std::uint32_t>(k))];
      seg[k] = id;
      if (id >= 0) block_stats[b].at(id).add(c.point(k));
    }
  });
  std::vector<ObjectStats> stats(planes.size() + roots.size());
  for (const auto& block : block_stats)
    for (const auto& [id, s] : block.sums()) stats[static_cast<std::size_t>(id)].merge(s);

  result.objects.reserve(stats.size());
  for (std::size_t i = 0; i < stats.size(); ++i) {
    const ObjectStats& s = stats[i];
    ObjectInfo info;
    info.id = static_cast<int>(i);
    info.environment = i < planes.size();
    info.points = s.acc.count();
    info.bbox_min_m = s.lo;
    info.bbox_max_m = s.hi;
    info.plane = s.acc.fit();
    info.extent_m = kSqrt12 * s.acc.in_plane_sigma_m();
    if (info.environment) info.extent_m = planes[i].extent_m;
    const double width = info.extent_m[1];
    info.shape = info.plane.points >= 3 && info.plane.rms_m <= o.plane_rms_fraction * width
                     ? "plane"
                     : "unknown";
    result.objects.push_back(std::move(info));
  }
  return result;
}

namespace {

void run_segment(StageRun& s) {
  s.result.segmentation = segment(s.grid, s.options.segment);
}

void segment_sections(nlohmann::ordered_json& report, const PipelineOptions&,
                      const PipelineResult& r) {
  nlohmann::ordered_json sections = segment_report(*r.segmentation);
  for (auto& [key, section] : sections.items()) report[key] = std::move(section);
}

}  // namespace

const StageDef& segment_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::segment;
    d.name = "segment";
    d.help_group = "Segmentation (3.2.2)";
    d.params = options_at(&PipelineOptions::segment);
    d.run = run_segment;
    d.report = segment_sections;
    return d;
  }();
  return def;
}

}  // namespace helix::process
