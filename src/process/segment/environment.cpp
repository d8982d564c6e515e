// The environment apart from the objects (SPEC §4): a floor, wall or ceiling is a plane longer than
// any object, found by RANSAC over the whole scan. Its size is measured over the connected parts
// of its inliers that are not thin strips (where the plane merely crosses another surface); once
// it is environment it claims every inlier, so an object standing on the floor loses only its
// bottom few centimetres to the floor and becomes its own component.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <tuple>
#include <utility>
#include <vector>

#include "process/fixed_blocks.hpp"
#include "process/segment/inlier_parts.hpp"
#include "process/segment/plane_fit.hpp"
#include "process/segment/segment_cells.hpp"
#include "process/segment/union_find.hpp"

namespace helix::process::detail {

namespace {

constexpr int kHypotheses = 400;  // at most, per plane
// Adaptive RANSAC stopping (Fischler & Bolles; Hartley & Zisserman, 4.7.1): stop once a plane
// with inlier fraction w has been drawn, because N = log(1 − p) / log(1 − w³) hypotheses miss a
// plane with more support only with probability 1 − p. w³ assumes three independent cells; ours
// come from one neighbourhood and are inliers together more often, so N errs on the safe side.
// Without it every plane cost the full 400 × 4000 tests however clear it was: a fixed cost that
// dominated small scans (bench_process, ns per sample at 100 k).
constexpr double kConfidence = 0.999;

int hypotheses_needed(std::size_t inliers, std::size_t sample) {
  const double w = static_cast<double>(inliers) / static_cast<double>(sample);
  const double all_inliers = w * w * w;
  if (all_inliers >= 1.0) return 1;
  if (all_inliers <= 0.0) return kHypotheses;
  const double n = std::ceil(std::log(1.0 - kConfidence) / std::log(1.0 - all_inliers));
  return n < kHypotheses ? static_cast<int>(n) : kHypotheses;
}
constexpr std::size_t kScoreSample = 4000;
constexpr int kHypothesisBatch = 16;          // hypotheses scored side by side
constexpr std::size_t kExtentSample = 20000;  // quantiles of the extent from at most this many
constexpr std::size_t kBlock = std::size_t{1} << 14;  // candidates per parallel block

struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  double d = 0.0;
  double distance(const Eigen::Vector3d& p) const { return std::abs(n.dot(p) - d); }
};

Plane from_fit(const PlaneFit& f) {
  return {f.normal, f.offset_m};
}

// Cells within this many tolerances of the sample's plane are kept as the band in which the
// refit plane's inliers are looked for (a refit moves the plane by far less on any real scan;
// where it moves more, every candidate is tested again).
constexpr double kBandTolerances = 2.0;

CellList concat(const std::vector<CellList>& lists) {
  std::size_t total = 0;
  for (const CellList& l : lists) total += l.size();
  CellList all;
  all.reserve(total);
  for (const CellList& l : lists) all.insert(all.end(), l.begin(), l.end());
  return all;
}

/// The cells of `cells` that `keep` accepts, in their order, tested in fixed parallel blocks.
template <class Keep>
CellList filter_cells(const CellList& cells, const Keep& keep) {
  const FixedBlocks blocks{cells.size(), kBlock};
  std::vector<CellList> kept(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    CellList& out = kept[b];
    out.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i)
      if (keep(cells[i])) out.push_back(cells[i]);
  });
  return concat(kept);
}

/// The usable cells in grid order, and the largest |p| among them (which bounds how far a refit
/// moves any cell's distance to a plane).
std::pair<CellList, double> usable_cells(const Cells& c) {
  const FixedBlocks blocks{c.grid.size(), kBlock};
  std::vector<CellList> kept(blocks.count());
  std::vector<double> max_norm2(blocks.count(), 0.0);
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    CellList out;
    double most = 0.0;
    for (std::size_t k = begin; k < end; ++k)
      if (c.usable[k]) {
        out.push_back(static_cast<std::uint32_t>(k));
        most = std::max(most, c.point(k).squaredNorm());
      }
    kept[b] = std::move(out);
    max_norm2[b] = most;
  });
  // √ is monotonic and correctly rounded: √(max |p|²) is exactly the largest |p|.
  return {concat(kept), std::sqrt(*std::max_element(max_norm2.begin(), max_norm2.end()))};
}

/// The cells of `cells` (in their order) within `within_m` of `plane`.
CellList cells_near(const Cells& c, const CellList& cells, const Plane& plane, double within_m) {
  return filter_cells(cells,
                      [&](std::uint32_t k) { return plane.distance(c.point(k)) < within_m; });
}

/// The TLS refit of `plane` on its inliers among every candidate, and its inliers: one pass over
/// the candidates, which also keeps the band of cells near `plane`; the refit's inliers are then
/// looked for in the band when the refit cannot have moved them out of it. The same inliers as
/// testing every candidate against the refit, in far fewer tests: a scan is tested once per
/// attempt instead of twice, and every later pass runs over the inliers only.
std::pair<Plane, CellList> refit_inliers(const Cells& c, const CellList& candidates,
                                         const Plane& plane, double tol, double max_norm_m) {
  const double band_m = kBandTolerances * tol;
  const FixedBlocks blocks{candidates.size(), kBlock};
  std::vector<PlaneAccumulator> acc(blocks.count());
  std::vector<CellList> band(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    // Local sums and list: the compiler keeps them in registers, not in the shared vectors.
    PlaneAccumulator sums;
    CellList near;
    near.reserve(end - begin);
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d q = c.point(candidates[i]);
      const double d = plane.distance(q);
      if (d < band_m) near.push_back(candidates[i]);
      if (d < tol) sums.add(q);
    }
    acc[b] = sums;
    band[b] = std::move(near);
  });
  PlaneAccumulator all;
  for (const PlaneAccumulator& a : acc) all.merge(a);
  if (all.count() < 3) return {plane, cells_near(c, concat(band), plane, tol)};
  const Plane refit = from_fit(all.fit());
  // |d_refit(q) − d(q)| ≤ |Δn|·|q| + |Δd| for every candidate q (|q| ≤ max_norm_m).
  const double moved_m =
      (refit.n - plane.n).norm() * max_norm_m + std::abs(refit.d - plane.d) + 1e-9;
  if (tol + moved_m <= band_m) return {refit, cells_near(c, concat(band), refit, tol)};
  return {refit, cells_near(c, candidates, refit, tol)};
}

}  // namespace

Eigen::Vector2d robust_extent_m(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 3) return Eigen::Vector2d::Zero();
  PlaneAccumulator acc;
  for (const auto& p : points) acc.add(p);
  const Eigen::Vector3d c = acc.centroid();
  LowerOuterSums cov;  // Σ (p − c)(p − c)ᵀ
  for (const auto& p : points) cov.add(p.x() - c.x(), p.y() - c.y(), p.z() - c.z());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov.matrix());
  Eigen::Vector2d extent;
  // The two axes side by side (each a pass and two selections over up to 20 000 points).
  auto along = [&](int axis) {
    const Eigen::Vector3d u = eig.eigenvectors().col(2 - axis);
    std::vector<double> proj(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) proj[i] = u.dot(points[i] - c);
    const auto lo = static_cast<std::ptrdiff_t>(points.size() / 100);
    const auto hi = static_cast<std::ptrdiff_t>(points.size() - 1 - points.size() / 100);
    std::nth_element(proj.begin(), proj.begin() + lo, proj.end());
    const double a = proj[static_cast<std::size_t>(lo)];
    std::nth_element(proj.begin(), proj.begin() + hi, proj.end());
    extent[axis] = proj[static_cast<std::size_t>(hi)] - a;
  };
  tbb::parallel_invoke([&] { along(0); }, [&] { along(1); });
  return extent;
}

std::vector<EnvPlane> find_environment(const Cells& c, const SegmentOptions& o,
                                       std::vector<std::int32_t>& env) {
  const Grid& g = c.grid;
  const std::size_t n = g.size(), rows = g.rows(), cols = g.cols();
  env.assign(n, -1);
  std::vector<EnvPlane> planes;
  if (o.env_max_planes <= 0) return planes;
  std::vector<std::uint8_t> tried(n, 0);
  std::mt19937_64 rng(static_cast<std::uint64_t>(o.seed));
  // Hypotheses from three cells of one neighbourhood (~1/16 of the rows, 1/32 of the columns):
  // three random cells of the whole scan rarely lie on one surface.
  const auto row_win = static_cast<long>(std::max<std::size_t>(2, rows / 16));
  const auto col_win = static_cast<long>(std::max<std::size_t>(2, cols / 32));
  const double tol = o.env_tolerance_m;
  const std::size_t min_piece = static_cast<std::size_t>(o.min_object_points);

  CellList candidates;
  double min_extent_m = o.env_min_extent_m;  // the scale of this scan's environment
  double max_norm_m = 0.0;  // of any candidate's point: bounds how far a refit moves a distance
  std::vector<std::uint8_t> inlier(n, 0);
  // Allocated once for every attempt, and reset only where an attempt's inliers touched them: a
  // fresh n-cell union-find per attempt made this stage's cost grow faster than the scan
  // (bench_process, ns per sample at 100 k / 1 M / 10 M).
  UnionFind uf(n);
  std::vector<std::int32_t> part_of(n, -1);
  const int max_attempts = 2 * o.env_max_planes + 2;
  for (int attempt = 0;
       attempt < max_attempts && static_cast<int>(planes.size()) < o.env_max_planes; ++attempt) {
    // The free cells: built once, then only thinned (in order, so the draws stay the same) — a
    // pass over the whole grid per attempt was a quarter of this stage.
    if (attempt == 0) {
      std::tie(candidates, max_norm_m) = usable_cells(c);
      // Environment is what is large for this scan: a table-top scene's floor is shorter than a
      // room's wall. The scan's own extent from an even sample of its usable cells.
      std::vector<Eigen::Vector3d> sample;
      const std::size_t stride = std::max<std::size_t>(1, candidates.size() / kExtentSample);
      for (std::size_t i = 0; i < candidates.size(); i += stride)
        sample.push_back(c.point(candidates[i]));
      min_extent_m = std::min(min_extent_m, o.env_extent_fraction * robust_extent_m(sample)[0]);
    } else {
      candidates =
          filter_cells(candidates, [&](std::uint32_t k) { return env[k] < 0 && !tried[k]; });
    }
    if (candidates.size() < std::max<std::size_t>(3, min_piece)) break;
    auto pick = [&](std::size_t m) {
      return std::uniform_int_distribution<std::size_t>(0, m - 1)(rng);
    };
    auto free_cell = [&](std::size_t k) { return c.usable[k] && env[k] < 0 && !tried[k]; };
    // The scoring sample: drawn in order, its points fetched side by side (a cache miss each).
    const std::size_t m = std::min(kScoreSample, candidates.size());
    std::vector<std::uint32_t> drawn(m);
    for (std::size_t i = 0; i < m; ++i) drawn[i] = candidates[pick(candidates.size())];
    std::vector<Eigen::Vector3d> sample(m);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m, 512),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i < r.end(); ++i)
                          sample[i] = c.point(drawn[i]);
                      });

    // A hypothesis: the plane through a random free cell and two free cells near it; none when
    // the draws find no such pair or the three are collinear.
    auto draw_hypothesis = [&]() -> std::optional<Plane> {
      const std::size_t a = candidates[pick(candidates.size())];
      const long ar = static_cast<long>(a / cols), ac = static_cast<long>(a % cols);
      std::size_t near[2] = {Grid::npos, Grid::npos};
      for (int j = 0, tries = 0; j < 2 && tries < 20; ++tries) {
        const long rr = ar + std::uniform_int_distribution<long>(-row_win, row_win)(rng);
        const long cc = ac + std::uniform_int_distribution<long>(-col_win, col_win)(rng);
        if (rr < 0 || cc < 0 || rr >= static_cast<long>(rows) || cc >= static_cast<long>(cols))
          continue;
        const std::size_t k = g.index(static_cast<std::size_t>(rr), static_cast<std::size_t>(cc));
        if (k != a && free_cell(k)) near[j++] = k;
      }
      if (near[1] == Grid::npos) return std::nullopt;
      const Eigen::Vector3d pa = c.point(a);
      Eigen::Vector3d nn = (c.point(near[0]) - pa).cross(c.point(near[1]) - pa);
      if (nn.norm() < 1e-12) return std::nullopt;
      nn.normalize();
      return Plane{nn, nn.dot(pa)};
    };
    // Scored until it can no longer beat `to_beat`: the same winner as scoring all, sooner.
    auto score_of = [&](const Plane& p, std::size_t to_beat) {
      std::size_t score = 0, left = sample.size();
      for (const auto& q : sample) {
        score += p.distance(q) < tol;
        if (score + --left <= to_beat) break;
      }
      return score;
    };
    // Hypotheses drawn in order in batches and scored side by side against the best before the
    // batch (one that cannot beat that cannot beat a better one either), then taken in order as
    // one loop takes them. Where the adaptive stop falls inside a batch, the generator is set
    // back to its state after that hypothesis: the draws are exactly one loop's.
    Plane best;
    std::size_t best_score = 0;
    std::vector<std::optional<Plane>> batch;
    std::vector<std::mt19937_64> after;
    std::vector<std::size_t> scores;
    for (int h = 0, needed = kHypotheses; h < needed;) {
      const auto size = static_cast<std::size_t>(std::min(kHypothesisBatch, needed - h));
      batch.clear();
      after.clear();
      for (std::size_t i = 0; i < size; ++i) {
        batch.push_back(draw_hypothesis());
        after.push_back(rng);
      }
      scores.assign(size, 0);
      const std::size_t to_beat = best_score;
      tbb::parallel_for(std::size_t{0}, size, [&](std::size_t i) {
        if (batch[i]) scores[i] = score_of(*batch[i], to_beat);
      });
      for (std::size_t i = 0; i < size; ++i) {
        if (batch[i] && scores[i] > best_score) {
          best_score = scores[i];
          best = *batch[i];
          needed = hypotheses_needed(best_score, sample.size());
        }
        if (++h >= needed) {
          rng = after[i];
          break;
        }
      }
    }
    if (best_score < 3) break;
    // Refine on the sample (TLS of the inliers, twice), then on every candidate.
    for (int it = 0; it < 2; ++it) {
      PlaneAccumulator acc;
      for (const auto& q : sample)
        if (best.distance(q) < tol) acc.add(q);
      if (acc.count() >= 3) best = from_fit(acc.fit());
    }
    CellList inliers;
    std::tie(best, inliers) = refit_inliers(c, candidates, best, tol, max_norm_m);
    // From here on the passes run over the inliers only, in fixed parallel blocks (the same sums
    // for any thread count, merged in block order).
    const FixedBlocks blocks{inliers.size(), kBlock};
    InlierParts parts(c, inliers, inlier, uf, part_of, min_piece, tol);
    // Its extent over every kept part: an object before a wall cuts the wall in two.
    const Eigen::Vector2d extent = robust_extent_m(parts.kept_points(kExtentSample));
    const bool environment = parts.largest_size() >= min_piece && extent[0] >= min_extent_m;
    const auto id = static_cast<std::int32_t>(planes.size());
    for_each_block(blocks, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t k = inliers[i];
        // An environment plane claims all its points: the strips only mislead the size test, and
        // a short arc of floor between two objects is floor too. An object's plane is left alone.
        if (environment)
          env[k] = id;
        else if (parts.kept_at(i))
          tried[k] = 1;  // look elsewhere next time
        inlier[k] = 0;   // as InlierParts found it
      }
    });
    parts.clear();
    if (!environment) continue;
    planes.push_back({best.n, best.d, extent});
  }
  return planes;
}

}  // namespace helix::process::detail
