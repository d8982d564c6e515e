#include "process/triangulate.hpp"

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace helix::process {

const ParamTable<TriangulateOptions>& TriangulateOptions::params() {
  static const ParamTable<TriangulateOptions> table = [] {
    ParamTable<TriangulateOptions> t("triangulate");
    t.integer("stepsize", "stepsize", "", &TriangulateOptions::stepsize, 1, 1e6,
              "use every s-th point of a tour as a vertex (3.3.2.4; the thesis used 50 and 100)");
    t.real("horconst", "horconst", "", &TriangulateOptions::horconst, 0, 1e6,
           "horizontal threshold constant (Eq. 3.32)");
    t.real("verconst", "verconst", "", &TriangulateOptions::verconst, 0, 1e6,
           "vertical threshold constant (Eq. 3.33)");
    t.real("diaconst", "diaconst", "", &TriangulateOptions::diaconst, 0, 1e6,
           "diagonal threshold constant (Eq. 3.34)");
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

/// Triangles of the cells of rows [row_begin, row_end), as grid indices.
class RowMesher {
 public:
  RowMesher(const Grid& g, const Inputs& in, const std::vector<RowFactors>& f, std::size_t s)
      : g_(g), in_(in), f_(f), s_(s), cols_(g.cols()), size_(g.size()) {}

  void run(std::size_t row_begin, std::size_t row_end, std::vector<Triangle>& out) const {
    for (std::size_t i = row_begin; i < row_end; ++i) {
      const std::size_t base = i * cols_;
      for (std::size_t j = 0; j < cols_; j += s_) cell(i, base + j, j, out);
    }
  }

 private:
  bool usable(std::size_t k) const { return in_.valid[k] && (in_.noisy.empty() || !in_.noisy[k]); }

  // Eqs. 3.32–3.34: the threshold grows with the range of the edge's first point.
  bool edge(std::size_t a, std::size_t b, double factor) const {
    const double dx = in_.x[a] - in_.x[b], dy = in_.y[a] - in_.y[b], dz = in_.z[a] - in_.z[b];
    const double t = factor * in_.range[a];
    return dx * dx + dy * dy + dz * dz < t * t;
  }

  void emit(std::size_t a, std::size_t b, std::size_t c, std::vector<Triangle>& out) const {
    // Counter-clockwise seen from the sensor: the normal points back at the origin.
    const double ux = in_.x[b] - in_.x[a], uy = in_.y[b] - in_.y[a], uz = in_.z[b] - in_.z[a];
    const double vx = in_.x[c] - in_.x[a], vy = in_.y[c] - in_.y[a], vz = in_.z[c] - in_.z[a];
    const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const double facing = nx * (in_.x[a] + in_.x[b] + in_.x[c]) +
                          ny * (in_.y[a] + in_.y[b] + in_.y[c]) +
                          nz * (in_.z[a] + in_.z[b] + in_.z[c]);
    if (facing > 0) std::swap(b, c);
    out.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b),
                   static_cast<std::uint32_t>(c)});
  }

  void cell(std::size_t i, std::size_t k, std::size_t j, std::vector<Triangle>& out) const {
    if (!usable(k)) return;
    // Horizontal neighbour: within the tour, or across the helix seam to the next tour's first
    // sampled cell (k+s when s divides the columns).
    std::size_t kr = npos, row_r = i;
    if (j + s_ < cols_) {
      kr = k + s_;
    } else if (g_.is_helix() && k + cols_ - j < size_) {
      kr = k + cols_ - j;
      row_r = i + 1;
    }
    const std::size_t kd = k + cols_;  // the caller keeps i + 1 < rows
    const std::size_t kdr = kr != npos && kr + cols_ < size_ ? kr + cols_ : npos;
    if (kdr == npos || !usable(kdr) || !edge(k, kdr, f_[i].d)) return;  // shared diagonal
    if (usable(kr) && edge(k, kr, f_[i].h) && edge(kr, kdr, f_[row_r].v)) emit(k, kr, kdr, out);
    if (usable(kd) && edge(k, kd, f_[i].v) && edge(kd, kdr, f_[i + 1].h)) emit(k, kdr, kd, out);
  }

  const Grid& g_;
  const Inputs& in_;
  const std::vector<RowFactors>& f_;
  const std::size_t s_, cols_, size_;
};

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

  // Rows in fixed blocks meshed in parallel, joined in block order: the same mesh for any
  // number of threads.
  const RowMesher mesher(grid, in, factors, static_cast<std::size_t>(options.stepsize));
  const std::size_t rows = grid.rows() - 1;
  const std::size_t block_rows =
      std::max<std::size_t>(1, (1u << 16) / std::max<std::size_t>(1, grid.cols()));
  const std::size_t blocks = (rows + block_rows - 1) / block_rows;
  std::vector<std::vector<Triangle>> parts(blocks);
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    mesher.run(b * block_rows, std::min(rows, (b + 1) * block_rows), parts[b]);
  });
  std::size_t total = 0;
  for (const auto& p : parts) total += p.size();
  mesh.triangles.reserve(total);
  for (const auto& p : parts) mesh.triangles.insert(mesh.triangles.end(), p.begin(), p.end());

  // Vertices: only the cells a triangle uses, in grid order.
  std::vector<std::uint32_t> vertex_of(grid.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (const std::uint32_t k : t) vertex_of[k] = 1;
  std::uint32_t n = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!vertex_of[k]) continue;
    vertex_of[k] = n++;
    mesh.vertex_cell.push_back(static_cast<std::uint32_t>(k));
    mesh.vertices_m.push_back(
        {static_cast<float>(in.x[k]), static_cast<float>(in.y[k]), static_cast<float>(in.z[k])});
  }
  for (Triangle& t : mesh.triangles)
    for (std::uint32_t& k : t) k = vertex_of[k];
  return mesh;
}

}  // namespace helix::process
