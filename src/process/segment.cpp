#include "process/segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "process/breakpoints.hpp"
#include "process/segment_cells.hpp"
#include "process/union_find.hpp"

namespace helix::process {

using detail::Cells;
using detail::kLinkDown;
using detail::kLinkRight;

namespace {

constexpr double kSqrt12 = 3.4641016151377544;  // extent of a uniform spread = √12 σ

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
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!c.usable[k]) continue;
    const std::size_t row = k / g.cols();
    const std::size_t rk = g.right(k), dk = g.down(k);
    if (rk != Grid::npos && c.usable[rk] && !h_test[row].split(c.r[k], c.r[rk], distance(k, rk)))
      c.links[k] |= kLinkRight;
    if (dk != Grid::npos && c.usable[dk] && !v_test[row].split(c.r[k], c.r[dk], distance(k, dk)))
      c.links[k] |= kLinkDown;
  }
  // Segments: runs along the rows, counted at their first point.
  std::size_t segments = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!c.usable[k]) continue;
    const std::size_t lk = g.left(k);
    segments += lk == Grid::npos || !(c.links[lk] & kLinkRight);
  }
  return segments;
}

struct ObjectStats {
  PlaneAccumulator acc;
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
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
  for (std::size_t k = 0; k < grid.size(); ++k)
    c.usable[k] = valid[k] && (noisy.empty() || !noisy[k]) && c.r[k] > 0.0 &&
                  std::isfinite(c.x[k]) && std::isfinite(c.y[k]) && std::isfinite(c.z[k]);

  SegmentResult result;
  result.method = o.method;
  result.segments = link_neighbours(c, o);

  std::vector<std::int32_t> env;
  const std::vector<detail::EnvPlane> planes = detail::find_environment(c, o, env);

  // Objects: connected components of the remaining cells over the links (no neighbour search).
  UnionFind uf(grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!c.usable[k] || env[k] >= 0) continue;
    const std::size_t rk = grid.right(k), dk = grid.down(k);
    const auto a = static_cast<std::uint32_t>(k);
    if ((c.links[k] & kLinkRight) && env[rk] < 0) uf.unite(a, static_cast<std::uint32_t>(rk));
    if ((c.links[k] & kLinkDown) && env[dk] < 0) uf.unite(a, static_cast<std::uint32_t>(dk));
  }
  std::vector<std::uint32_t> roots;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const auto a = static_cast<std::uint32_t>(k);
    if (c.usable[k] && env[k] < 0 && uf.find(a) == a &&
        uf.size_of_root(a) >= static_cast<std::uint32_t>(o.min_object_points))
      roots.push_back(a);
  }
  // Largest first; a root is its component's first-reached cell, so ties stay deterministic.
  std::stable_sort(roots.begin(), roots.end(), [&](std::uint32_t a, std::uint32_t b) {
    return uf.size_of_root(a) > uf.size_of_root(b);
  });
  std::vector<std::int32_t> root_id(grid.size(), -1);
  const auto n_env = static_cast<std::int32_t>(planes.size());
  for (std::size_t i = 0; i < roots.size(); ++i)
    root_id[roots[i]] = n_env + static_cast<std::int32_t>(i);

  auto seg = grid.add<std::int32_t>(channel::kSegment, -1);
  std::vector<ObjectStats> stats(planes.size() + roots.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!c.usable[k]) continue;
    const std::int32_t id = env[k] >= 0 ? env[k] : root_id[uf.find(static_cast<std::uint32_t>(k))];
    seg[k] = id;
    if (id >= 0) stats[static_cast<std::size_t>(id)].add(c.point(k));
  }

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

}  // namespace helix::process
