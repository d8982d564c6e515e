#include "process/mesh/triangulate.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "process/fixed_blocks.hpp"
#include "process/mesh/manifold.hpp"
#include "process/mesh/scan_scale.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

const ParamTable<TriangulateOptions>& TriangulateOptions::params() {
  static const ParamTable<TriangulateOptions> table = [] {
    ParamTable<TriangulateOptions> t("triangulate");
    t.integer("stepsize", "stepsize", "", &TriangulateOptions::stepsize, 1, 1e6,
              "use every s-th point of a tour as a vertex (3.3.2.4; the thesis used 50 and 100)");
    t.choice("thresholds", "thresholds", &TriangulateOptions::thresholds, {"scan", "thesis"},
             "edge thresholds: scan = from the scan's own beam spacing, incidence and range "
             "noise; thesis = Eqs. 3.32-3.34 with horconst/verconst/diaconst");
    t.real("max_incidence_deg", "max-incidence", "deg", &TriangulateOptions::max_incidence_deg, 1,
           89, "scan thresholds: surfaces seen up to this angle from head-on are meshed");
    t.real("noise_sigmas", "mesh-noise-sigmas", "", &TriangulateOptions::noise_sigmas, 0, 100,
           "scan thresholds: a range step within this many noise sigmas (of a difference of two "
           "readings) is a surface, not a jump");
    t.real("horconst", "horconst", "", &TriangulateOptions::horconst, 0, 1e6,
           "horizontal threshold constant (Eq. 3.32)");
    t.real("verconst", "verconst", "", &TriangulateOptions::verconst, 0, 1e6,
           "vertical threshold constant (Eq. 3.33)");
    t.real("diaconst", "diaconst", "", &TriangulateOptions::diaconst, 0, 1e6,
           "diagonal threshold constant (Eq. 3.34)");
    t.real("min_edge_angle_deg", "min-edge-angle", "deg", &TriangulateOptions::min_edge_angle_deg,
           0, 45,
           "an edge closer than this to its beam is a depth jump, never meshed (0 = the thesis' "
           "thresholds alone)");
    return t;
  }();
  return table;
}

namespace {

constexpr std::size_t npos = Grid::npos;

/// resolution(i) · const / r̄(i) per tour: times range(a) it is the threshold of an edge from a.
struct RowFactors {
  double h = 0, v = 0, d = 0;
};

std::vector<RowFactors> row_factors(const Grid& grid, std::span<const TourResolution> res,
                                    const TriangulateOptions& o) {
  std::vector<RowFactors> f(grid.rows());
  std::vector<bool> seen(grid.rows(), false);
  for (const TourResolution& r : res) {
    if (r.tour < 0 || static_cast<std::size_t>(r.tour) >= grid.rows())
      throw Error::usage("triangulate", "resolution for tour " + std::to_string(r.tour) +
                                            " outside the grid's " + std::to_string(grid.rows()) +
                                            " tours");
    const auto i = static_cast<std::size_t>(r.tour);
    if (seen[i])
      throw Error::usage("triangulate", "two resolutions for tour " + std::to_string(r.tour));
    seen[i] = true;
    // A tour without points (r̄ = 0 or NaN) keeps factor 0: no edge starts there.
    if (!(r.average_range_m > 0) || !std::isfinite(r.average_range_m)) continue;
    auto factor = [&](double resolution_m, double c) {
      const double v = resolution_m / r.average_range_m * c;
      return std::isfinite(v) && v > 0 ? v : 0.0;
    };
    f[i] = {factor(r.horizontal_m, o.horconst), factor(r.vertical_m, o.verconst),
            factor(r.diagonal_m, o.diaconst)};
  }
  return f;
}

struct Inputs {
  std::span<const double> x, y, z, range;
  std::span<const std::uint8_t> valid, noisy;
  std::vector<double> own_range;  ///< |p| when the grid has no range channel
};

Inputs inputs(const Grid& grid) {
  Inputs in;
  in.x = grid.get<double>(channel::kXM);
  in.y = grid.get<double>(channel::kYM);
  in.z = grid.get<double>(channel::kZM);
  in.valid = grid.get<std::uint8_t>(channel::kValid);
  in.noisy = grid.find<std::uint8_t>(channel::kNoisy);
  in.range = grid.find<double>(channel::kRangeM);
  if (in.range.empty()) {
    in.own_range.resize(grid.size());
    for (std::size_t k = 0; k < grid.size(); ++k)
      in.own_range[k] = std::sqrt(in.x[k] * in.x[k] + in.y[k] * in.y[k] + in.z[k] * in.z[k]);
    in.range = in.own_range;
  }
  return in;
}

using Triangle = std::array<std::uint32_t, 3>;

constexpr std::uint8_t kUpper = 1;  ///< (i,j)–(i,j+s)–(i+1,j+s) is made
constexpr std::uint8_t kLower = 2;  ///< (i,j)–(i+1,j+s)–(i+1,j) is made
constexpr std::uint8_t kUsed = 4;   ///< the cell is a vertex

// Per sampled cell, whether its edge along the row (to kr) and down the column (to kd) are
// short enough: each is a side of two quads' triangles, so it is tested once, not twice.
constexpr std::uint8_t kEdgeRight = 1;
constexpr std::uint8_t kEdgeDown = 2;
// Scan thresholds: the edge joins two cells on one beam within the noise — one point.
constexpr std::uint8_t kSameRight = 4;
constexpr std::uint8_t kSameDown = 8;

/// Scan thresholds: the noise allowance is at most this many beam spacings (r·δ).
constexpr double kNoiseSpacings = 4;

/// The edge test of thresholds "scan" (see triangulate()).
struct ScanRule {
  bool on = false;
  double tan_max_incidence = 0;
  double allowance_m = 0;    ///< noise_sigmas · √2 · σ
  double same_beam_rad = 0;  ///< beams closer than this are one
};

ScanRule scan_rule(const Grid& grid, const Inputs& in, const TriangulateOptions& o) {
  ScanRule r;
  if (o.thresholds != "scan") return r;
  const ScanScale scale = measure_scan_scale(grid, in.range, in.noisy);
  r.on = true;
  r.tan_max_incidence = std::tan(o.max_incidence_deg * std::numbers::pi / 180);
  r.allowance_m = o.noise_sigmas * std::numbers::sqrt2 * scale.range_noise_m;
  double step = std::min(scale.row_beam_step_rad, scale.column_beam_step_rad);
  if (!(step > 0)) step = std::max(scale.row_beam_step_rad, scale.column_beam_step_rad);
  r.same_beam_rad = 0.1 * step;
  return r;
}

/// The cells of one grid cell's two triangles.
struct Quad {
  std::size_t k, kr, kd, kdr;
  std::size_t row_r;  ///< tour of kr (the next one across the helix seam)
};

/// Decides and writes the triangles of the cells of whole rows.
class RowMesher {
 public:
  RowMesher(const Grid& g, const Inputs& in, const std::vector<RowFactors>& f, std::size_t s,
            double min_edge_angle_rad, const ScanRule& scan)
      : g_(g),
        in_(in),
        f_(f),
        scan_(scan),
        s_(s),
        cols_(g.cols()),
        size_(g.size()),
        sin2_min_(std::sin(min_edge_angle_rad) * std::sin(min_edge_angle_rad)) {}

  /// Pass 0: kEdgeRight/kEdgeDown of every sampled cell of rows [row_begin, row_end) (any rows,
  /// the last one too) into `short_edges`.
  void test_edges(std::size_t row_begin, std::size_t row_end, std::uint8_t* short_edges) const {
    const std::size_t rows = g_.rows();
    for (std::size_t i = row_begin; i < row_end; ++i)
      for (std::size_t j = 0; j < cols_; j += s_) {
        const Quad q = quad(i, j);
        std::uint8_t e = 0;
        if (usable(q.k)) {
          if (q.kr != npos && usable(q.kr))
            e |= edge_flags(q.k, q.kr, f_[i].h, kEdgeRight, kSameRight);
          if (i + 1 < rows && usable(q.kd))
            e |= edge_flags(q.k, q.kd, f_[i].v, kEdgeDown, kSameDown);
        }
        short_edges[q.k] = e;
      }
  }

  /// Pass 1: kUpper/kLower of every sampled cell of rows [row_begin, row_end) into `code`;
  /// returns the number of triangles.
  std::size_t decide(std::size_t row_begin, std::size_t row_end, const std::uint8_t* short_edges,
                     std::uint8_t* code) const {
    std::size_t n = 0;
    for (std::size_t i = row_begin; i < row_end; ++i)
      for (std::size_t j = 0; j < cols_; j += s_) {
        const std::uint8_t c = decide(quad(i, j), i, short_edges);
        code[i * cols_ + j] = c;
        n += (c & kUpper) + (c >> 1);
      }
    return n;
  }

  /// The horizontal neighbour of sampled cell (i, j) (npos when none).
  std::size_t right(std::size_t i, std::size_t j) const { return quad(i, j).kr; }

  /// Marks the cells the triangles of cell (i, j) use.
  void mark(std::size_t i, std::size_t j, std::uint8_t* code) const {
    const Quad q = quad(i, j);
    const std::uint8_t c = code[q.k];
    if (c & (kUpper | kLower)) code[q.k] |= kUsed, code[q.kdr] |= kUsed;
    if (c & kUpper) code[q.kr] |= kUsed;
    if (c & kLower) code[q.kd] |= kUsed;
  }

  /// Pass 2: the triangles of rows [row_begin, row_end) as vertex indices, from `out` on.
  void write(std::size_t row_begin, std::size_t row_end, const std::uint8_t* code,
             const std::uint32_t* vertex_of, Triangle* out) const {
    for (std::size_t i = row_begin; i < row_end; ++i)
      for (std::size_t j = 0; j < cols_; j += s_) {
        const std::size_t k = i * cols_ + j;
        if (!(code[k] & (kUpper | kLower))) continue;
        const Quad q = quad(i, j);
        if (code[k] & kUpper) *out++ = oriented(q.k, q.kr, q.kdr, vertex_of);
        if (code[k] & kLower) *out++ = oriented(q.k, q.kdr, q.kd, vertex_of);
      }
  }

 private:
  Quad quad(std::size_t i, std::size_t j) const {
    Quad q{i * cols_ + j, npos, 0, npos, i};
    // Horizontal neighbour: within the tour, or across the helix seam to the next tour's first
    // sampled cell (k+s when s divides the columns).
    if (j + s_ < cols_) {
      q.kr = q.k + s_;
    } else if (g_.is_helix() && q.k + cols_ - j < size_) {
      q.kr = q.k + cols_ - j;
      q.row_r = i + 1;
    }
    q.kd = q.k + cols_;  // the caller keeps i + 1 < rows
    if (q.kr != npos && q.kr + cols_ < size_) q.kdr = q.kr + cols_;
    return q;
  }

  bool usable(std::size_t k) const { return in_.valid[k] && (in_.noisy.empty() || !in_.noisy[k]); }

  std::uint8_t edge_flags(std::size_t a, std::size_t b, double factor, std::uint8_t kept,
                          std::uint8_t same) const {
    if (!scan_.on) return edge(a, b, factor) ? kept : 0;
    const int e = scan_edge(a, b);
    return e == 0 ? 0 : e == 1 ? kept : static_cast<std::uint8_t>(kept | same);
  }

  // Scan thresholds: 0 = no edge, 1 = an edge, 2 = the two cells are one point. Along the beams
  // a surface at incidence φ changes range by about r·δ·tan φ between beams δ apart; a depth
  // jump changes it by more, whatever the beam spacing.
  int scan_edge(std::size_t a, std::size_t b) const {
    const double ax = in_.x[a], ay = in_.y[a], az = in_.z[a];
    const double bx = in_.x[b], by = in_.y[b], bz = in_.z[b];
    const double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
    const double beam_rad =
        std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
    const double ra = std::sqrt(ax * ax + ay * ay + az * az);
    const double rb = std::sqrt(bx * bx + by * by + bz * bz);
    const double step_m = std::abs(ra - rb);
    if (!(beam_rad > scan_.same_beam_rad)) return step_m <= scan_.allowance_m ? 2 : 0;
    // The surface's change and the noise's are independent: they add in quadrature. The noise's
    // share is at most kNoiseSpacings beam spacings (r·δ): where the beams are far closer than
    // the noise (near a tilting scanner's axis) it would otherwise let needles along the beam
    // through — noise may steepen the accepted incidence to ~80° (atan √(3.73² + 4²)), no more.
    const double spacing_m = std::min(ra, rb) * beam_rad;
    const double surface_m = scan_.tan_max_incidence * spacing_m;
    const double noise_m = std::min(scan_.allowance_m, kNoiseSpacings * spacing_m);
    return step_m * step_m <= surface_m * surface_m + noise_m * noise_m;
  }

  // Eqs. 3.32–3.34: the threshold grows with the range of the edge's first point. Beyond the
  // thesis, an edge within min_edge_angle of the beam (through its midpoint) runs along the line of
  // sight: a depth jump, or a surface at such grazing incidence that its points are unreliable —
  // the thresholds alone let it through where a tour's mean vertical spacing is inflated by jumps.
  bool edge(std::size_t a, std::size_t b, double factor) const {
    const double dx = in_.x[a] - in_.x[b], dy = in_.y[a] - in_.y[b], dz = in_.z[a] - in_.z[b];
    const double t = factor * in_.range[a], d2 = dx * dx + dy * dy + dz * dz;
    if (!(d2 < t * t)) return false;
    if (sin2_min_ == 0) return true;
    const double mx = in_.x[a] + in_.x[b], my = in_.y[a] + in_.y[b], mz = in_.z[a] + in_.z[b];
    const double cx = dy * mz - dz * my, cy = dz * mx - dx * mz, cz = dx * my - dy * mx;
    return cx * cx + cy * cy + cz * cz >= sin2_min_ * d2 * (mx * mx + my * my + mz * mz);
  }

  // Upper: the edges k–kr (k's along the row), kr–kdr (kr's down its column: kdr = kr + cols);
  // lower: k–kd (k's down), kd–kdr (kd's along its row: across the seam too, kd's right
  // neighbour is kdr). Their factors are those of the edge's own first row, as in pass 0.
  std::uint8_t decide(const Quad& q, std::size_t i, const std::uint8_t* short_edges) const {
    if (q.kdr == npos || !usable(q.k) || !usable(q.kdr) ||
        !edge_flags(q.k, q.kdr, f_[i].d, kEdgeRight, kSameRight))
      return 0;
    std::uint8_t c = 0;  // the diagonal is shared by both triangles
    if (usable(q.kr) && (short_edges[q.k] & kEdgeRight) && (short_edges[q.kr] & kEdgeDown))
      c |= kUpper;
    if (usable(q.kd) && (short_edges[q.k] & kEdgeDown) && (short_edges[q.kd] & kEdgeRight))
      c |= kLower;
    return c;
  }

  Triangle oriented(std::size_t a, std::size_t b, std::size_t c,
                    const std::uint32_t* vertex_of) const {
    // Counter-clockwise seen from the sensor: the normal points back at the origin.
    const double ux = in_.x[b] - in_.x[a], uy = in_.y[b] - in_.y[a], uz = in_.z[b] - in_.z[a];
    const double vx = in_.x[c] - in_.x[a], vy = in_.y[c] - in_.y[a], vz = in_.z[c] - in_.z[a];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double facing = nx * (in_.x[a] + in_.x[b] + in_.x[c]) +
                          ny * (in_.y[a] + in_.y[b] + in_.y[c]) +
                          nz * (in_.z[a] + in_.z[b] + in_.z[c]);
    if (facing > 0) std::swap(b, c);
    return {vertex_of[a], vertex_of[b], vertex_of[c]};
  }

  const Grid& g_;
  const Inputs& in_;
  const std::vector<RowFactors>& f_;
  const ScanRule scan_;
  const std::size_t s_, cols_, size_;
  const double sin2_min_;  ///< sin² of the least angle between an edge and its beam
};

/// Scan thresholds: per cell, the first cell of the set of cells that are one point with it
/// (joined by kSameRight/kSameDown edges), or an empty vector when no two cells are.
std::vector<std::uint32_t> one_point_cells(const Grid& grid, const RowMesher& mesher, std::size_t s,
                                           const std::vector<std::uint8_t>& short_edges) {
  std::vector<std::uint32_t> first;
  auto root = [&](std::uint32_t a) {
    while (first[a] != a) a = first[a] = first[first[a]];
    return a;
  };
  auto join = [&](std::size_t a, std::size_t b) {
    if (first.empty()) {
      first.resize(grid.size());
      for (std::size_t k = 0; k < grid.size(); ++k) first[k] = static_cast<std::uint32_t>(k);
    }
    const std::uint32_t ra = root(static_cast<std::uint32_t>(a)),
                        rb = root(static_cast<std::uint32_t>(b));
    if (ra != rb) first[std::max(ra, rb)] = std::min(ra, rb);
  };
  const std::size_t cols = grid.cols();
  for (std::size_t i = 0; i < grid.rows(); ++i)
    for (std::size_t j = 0; j < cols; j += s) {
      const std::size_t k = i * cols + j;
      if (short_edges[k] & kSameRight) join(k, mesher.right(i, j));
      if (short_edges[k] & kSameDown) join(k, k + cols);
    }
  for (std::uint32_t k = 0; k < first.size(); ++k) first[k] = root(k);
  return first;
}

}  // namespace

Mesh triangulate(const Grid& grid, std::span<const TourResolution> res,
                 const TriangulateOptions& options) {
  TriangulateOptions::params().validate(options);
  if (grid.size() >= std::numeric_limits<std::uint32_t>::max())
    throw Error::usage("triangulate", "grid of " + std::to_string(grid.size()) +
                                          " cells: meshes index at most 2^32 − 1");
  const Inputs in = inputs(grid);
  const std::vector<RowFactors> factors = row_factors(grid, res, options);
  Mesh mesh;
  if (grid.rows() < 2) return mesh;

  // Two passes over rows in fixed blocks (parallel with TBB): decide every cell's triangles, then
  // write them at their block's offset — exact sizes, no growing or joining of vectors (fresh
  // pages dominate the cost otherwise), and the same mesh for any thread count.
  const ScanRule scan = scan_rule(grid, in, options);
  const RowMesher mesher(grid, in, factors, static_cast<std::size_t>(options.stepsize),
                         options.min_edge_angle_deg * std::numbers::pi / 180, scan);
  const std::size_t cols = grid.cols(), s = static_cast<std::size_t>(options.stepsize);
  // Rows of quads (the last grid row has none); at least 2 rows a block, for the marking below.
  FixedBlocks row_blocks = FixedBlocks::of_rows(grid.rows() - 1, cols);
  row_blocks.block = std::max<std::size_t>(2, row_blocks.block);
  std::vector<std::uint8_t> short_edges(grid.size(), 0);
  for_each_block(FixedBlocks::of_rows(grid.rows(), cols),
                 [&](std::size_t, std::size_t begin, std::size_t end) {
                   mesher.test_edges(begin, end, short_edges.data());
                 });
  std::vector<std::uint8_t> code(grid.size(), 0);
  std::vector<std::size_t> offset(row_blocks.count() + 1, 0);
  for_each_block(row_blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    offset[b + 1] = mesher.decide(begin, end, short_edges.data(), code.data());
  });
  for (std::size_t b = 0; b < row_blocks.count(); ++b) offset[b + 1] += offset[b];

  // Vertices: only the cells a triangle uses, in grid order. A block's quads mark cells of its
  // own rows and of the two after it (the seam's neighbour is the next row's first cell, and
  // the cell below that), so the even blocks mark in parallel, then the odd ones: no two blocks
  // of one round touch a row in common (setting a bit twice is the same as once).
  for (const std::size_t parity : {std::size_t{0}, std::size_t{1}})
    for_each_block(row_blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
      if (b % 2 != parity) return;
      for (std::size_t i = begin; i < end; ++i)
        for (std::size_t j = 0; j < cols; j += s) mesher.mark(i, j, code.data());
    });
  const std::vector<std::uint32_t> same =
      scan.on ? one_point_cells(grid, mesher, s, short_edges) : std::vector<std::uint32_t>{};
  if (!same.empty())
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (same[k] != k && (code[k] & kUsed)) {
        code[k] &= static_cast<std::uint8_t>(~kUsed);
        code[same[k]] |= kUsed;
      }
  // Numbered in fixed blocks of cells (parallel): each block's count, then its vertices from its
  // offset on — the same numbering as one pass in grid order.
  const FixedBlocks cell_blocks{grid.size(), std::size_t{1} << 16};
  std::vector<std::uint32_t> first(cell_blocks.count() + 1, 0);
  for_each_block(cell_blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    std::uint32_t used = 0;
    for (std::size_t k = begin; k < end; ++k) used += (code[k] & kUsed) != 0;
    first[b + 1] = used;
  });
  for (std::size_t b = 0; b < cell_blocks.count(); ++b) first[b + 1] += first[b];
  std::vector<std::uint32_t> vertex_of(grid.size());
  mesh.vertex_cell.resize(first.back());
  mesh.vertices_m.resize(first.back());
  for_each_block(cell_blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    std::uint32_t v = first[b];
    for (std::size_t k = begin; k < end; ++k) {
      if (!(code[k] & kUsed)) continue;
      vertex_of[k] = v;
      mesh.vertex_cell[v] = static_cast<std::uint32_t>(k);
      mesh.vertices_m[v] = {static_cast<float>(in.x[k]), static_cast<float>(in.y[k]),
                            static_cast<float>(in.z[k])};
      ++v;
    }
  });

  if (!same.empty())
    for (std::size_t k = 0; k < grid.size(); ++k) vertex_of[k] = vertex_of[same[k]];

  mesh.triangles.resize(offset.back());
  for_each_block(row_blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    mesher.write(begin, end, code.data(), vertex_of.data(), mesh.triangles.data() + offset[b]);
  });
  if (scan.on) make_vertex_manifold(mesh);
  return mesh;
}

namespace {

void run_triangulate(StageRun& s) {
  s.result.mesh = triangulate(s.grid, s.result.resolution, s.options.triangulate);
}

void mesh_section(nlohmann::ordered_json& report, const PipelineOptions& o,
                  const PipelineResult& r) {
  report["mesh"] = {{"stepsize", o.triangulate.stepsize},
                    {"thresholds", o.triangulate.thresholds},
                    {"vertices", r.mesh->vertex_count()},
                    {"triangles", r.mesh->triangle_count()}};
}

}  // namespace

const StageDef& triangulate_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::triangulate;
    d.name = "triangulate";
    d.help_group = "Triangulation (3.32-3.34)";
    d.needs = Stage::resolution;
    d.params = options_at(&PipelineOptions::triangulate);
    d.run = run_triangulate;
    d.report = mesh_section;
    return d;
  }();
  return def;
}

}  // namespace helix::process
