#include "process/noise/mixed_pixels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/huge_pages.hpp"
#include "process/fixed_blocks.hpp"

namespace helix::process {

namespace {

struct Cells {
  std::span<const double> range, x, y, z;
  std::span<const std::uint8_t> valid;
  std::span<const float> amplitude;  // empty when the grid has none
};

/// Range noise σ per amplitude count, estimated from the scan itself: along the rows the second
/// difference d = r_k − (r_{k−1} + r_{k+1})/2 of a smooth surface is noise of σ·√1.5, and
/// E|d| = σ·√1.5·√(2/π). Differences beyond `clip_m` (edges) are left out; a sparse amplitude
/// bin borrows its neighbours' cells until it has enough. Without amplitudes: one σ for all.
class NoiseModel {
 public:
  static constexpr std::size_t kBins = 256;
  static constexpr std::size_t kCellsEnough = 250000;

  NoiseModel() = default;  ///< σ = 0 everywhere

  NoiseModel(const Grid& g, std::span<const double> range, std::span<const std::uint8_t> valid,
             std::span<const float> amplitude, double clip_m) {
    std::array<double, kBins> sum{};
    std::array<std::uint64_t, kBins> count{};
    // A few hundred thousand cells pin σ down; larger grids are sampled every few rows.
    const std::size_t cols = g.cols();
    const std::size_t row_step = std::max<std::size_t>(1, g.size() / kCellsEnough);
    for (std::size_t i = 0; i < g.rows(); i += row_step) {
      for (std::size_t k = i * cols + 1, end = (i + 1) * cols - 1; k < end; ++k) {
        if (!(valid[k - 1] & valid[k] & valid[k + 1])) continue;
        const double d = std::abs(range[k] - 0.5 * (range[k - 1] + range[k + 1]));
        if (d > clip_m) continue;
        const std::size_t b = bin(amplitude, k);
        sum[b] += d;
        ++count[b];
      }
    }
    constexpr std::uint64_t kEnough = 200;
    const double scale = std::sqrt(std::numbers::pi / 2.0) / std::sqrt(1.5);
    for (std::size_t b = 0; b < kBins; ++b) {
      double s = sum[b];
      std::uint64_t n = count[b];
      for (std::size_t w = 1; n < kEnough && w < kBins; ++w) {
        if (b >= w) s += sum[b - w], n += count[b - w];
        if (b + w < kBins) s += sum[b + w], n += count[b + w];
      }
      const double sigma = n ? scale * s / static_cast<double>(n) : 0.0;
      sigma2_[b] = sigma * sigma;
    }
  }

  static std::size_t bin(std::span<const float> amplitude, std::size_t k) {
    if (amplitude.empty()) return 0;
    const float a = amplitude[k];
    return a > 0 ? std::min<std::size_t>(static_cast<std::size_t>(a + 0.5f), kBins - 1) : 0;
  }
  double sigma2(std::span<const float> amplitude, std::size_t k) const {
    return sigma2_[bin(amplitude, k)];
  }

 private:
  std::array<double, kBins> sigma2_{};
};

/// The veiling test of laser shadow filters for the pair of measured points p, q: the segment
/// p–q makes an angle θ_p with p's beam, sin θ_p = |p × q| / (|p| |q − p|) (the sensor at the
/// origin), and θ_q with q's beam (|p × q| is shared). Below the minimum the segment runs along
/// the beam: the point lies across a depth jump from its neighbour. The segment must also be
/// longer than min_jump_m and than the range noise at both amplitudes could make it.
struct JumpTest {
  double sin2_min;
  double min_jump2_m2;
  double sigmas2;
  const NoiseModel* noise;

  /// Bit 0: a jump seen from p; bit 1: seen from q.
  unsigned both(const Cells& c, std::size_t p, std::size_t q) const {
    const double px = c.x[p], py = c.y[p], pz = c.z[p];
    const double qx = c.x[q], qy = c.y[q], qz = c.z[q];
    const double dx = qx - px, dy = qy - py, dz = qz - pz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < min_jump2_m2) return 0;
    if (d2 < sigmas2 * (noise->sigma2(c.amplitude, p) + noise->sigma2(c.amplitude, q))) return 0;
    const double cx = py * qz - pz * qy, cy = pz * qx - px * qz, cz = px * qy - py * qx;
    const double cross2 = cx * cx + cy * cy + cz * cz, limit = sin2_min * d2;
    return (cross2 < limit * (px * px + py * py + pz * pz) ? 1u : 0u) |
           (cross2 < limit * (qx * qx + qy * qy + qz * qz) ? 2u : 0u);
  }
  bool from_p(const Cells& c, std::size_t p, std::size_t q) const { return both(c, p, q) & 1u; }
};

/// Along the cell sequence [begin, end) (neighbours k, k+1): splits it at jumps into runs of
/// cells on one surface and marks every run of at most `max_run` cells that lies between a jump
/// to a nearer and a jump to a farther run — the mixed pixels of a footprint crossing an edge,
/// whose share of the far surface changes in steps from beam to beam. (A single cell is such a
/// run when it has jumps on both sides with one neighbour nearer and one farther; a run nearer
/// than both sides is a thin object, farther than both a hole in one.) Cells of runs longer than
/// one are supported by their row.
void row_runs(const Cells& c, const JumpTest& jump, std::size_t max_run, std::size_t begin,
              std::size_t end, std::span<std::uint8_t> flags) {
  bool left_jump = false;  // the previous run ended at a jump into this one
  std::size_t t = begin;
  while (t < end) {
    if (!c.valid[t]) {
      left_jump = false;
      ++t;
      continue;
    }
    std::size_t e = t;
    while (e + 1 < end && c.valid[e + 1] && !jump.from_p(c, e, e + 1)) ++e;
    const bool right_jump = e + 1 < end && c.valid[e + 1];
    std::uint8_t f = e > t ? mixed_flag::kRowSupported : 0;
    if (left_jump && right_jump && e - t + 1 <= max_run &&
        (c.range[t - 1] - c.range[t]) * (c.range[e + 1] - c.range[e]) < 0)
      f |= mixed_flag::kRowMixed;
    if (f)
      for (std::size_t k = t; k <= e; ++k) flags[k] |= f;
    left_jump = right_jump;
    t = e + 1;
  }
}

/// Between the rows: jumps to the cell above (ja) and below (jb). Both, with one nearer and one
/// farther: a mix. One, towards the farther side, while the point lies behind the nearer
/// neighbour by more than min_jump_m with an amplitude at least amplitude_drop below it: a mix
/// with a small share of the far surface (the rows lie too far apart for its short segment to
/// the near surface to look steep).
bool vertical_mix(const Cells& c, const NoiseOptions& o, std::size_t k, std::size_t a,
                  std::size_t b, bool ja, bool jb) {
  if (ja && jb) return (c.range[a] - c.range[k]) * (c.range[b] - c.range[k]) < 0;
  if (ja == jb || c.amplitude.empty()) return false;
  const std::size_t near = ja ? b : a, far = ja ? a : b;
  if (near == Grid::npos || !c.valid[near] || c.range[far] < c.range[k]) return false;
  return c.range[k] - c.range[near] > o.min_jump_m &&
         c.amplitude[near] - c.amplitude[k] >= static_cast<float>(o.amplitude_drop);
}

/// Between the rows [row_begin, row_end): each vertical pair is tested once, from both of its
/// points, in a loop without branches over the two rows' contiguous channels. The pair above
/// row_begin is tested first, so a block of rows needs nothing from its neighbours.
void vertical_flags(const Cells& c, const NoiseOptions& o, const NoiseModel& noise,
                    const JumpTest& col_jump, const Grid& grid, std::size_t row_begin,
                    std::size_t row_end, std::span<std::uint8_t> flags) {
  const std::size_t rows = grid.rows(), cols = grid.cols();
  const double sigmas2 = col_jump.sigmas2, jump2 = col_jump.min_jump2_m2;
  std::vector<std::uint8_t> up(cols, 0), down(cols, 0), next_up(cols, 0);
  std::vector<double> sig2(cols, 0.0), next_sig2(cols, 0.0);
  auto row_sigma2 = [&](std::size_t i, std::vector<double>& out) {
    for (std::size_t j = 0; j < cols; ++j) out[j] = noise.sigma2(c.amplitude, i * cols + j);
  };
  const std::size_t first = row_begin > 0 ? row_begin - 1 : 0;
  if (first < row_end) row_sigma2(first, sig2);
  const double s2v = col_jump.sin2_min;
  for (std::size_t i = first; i < row_end; ++i) {
    const std::size_t row0 = i * cols;
    if (i + 1 < rows) {
      row_sigma2(i + 1, next_sig2);
      const double *x0 = &c.x[row0], *y0 = &c.y[row0], *z0 = &c.z[row0];
      const double *x1 = x0 + cols, *y1 = y0 + cols, *z1 = z0 + cols;
      const std::uint8_t *v0 = &c.valid[row0], *v1 = v0 + cols;
      for (std::size_t j = 0; j < cols; ++j) {
        const double dx = x1[j] - x0[j], dy = y1[j] - y0[j], dz = z1[j] - z0[j];
        const double d2 = dx * dx + dy * dy + dz * dz;
        const double cx = y0[j] * z1[j] - z0[j] * y1[j], cy = z0[j] * x1[j] - x0[j] * z1[j],
                     cz = x0[j] * y1[j] - y0[j] * x1[j];
        const double cross2 = cx * cx + cy * cy + cz * cz, limit = s2v * d2;
        const double p2 = x0[j] * x0[j] + y0[j] * y0[j] + z0[j] * z0[j];
        const double q2 = x1[j] * x1[j] + y1[j] * y1[j] + z1[j] * z1[j];
        const bool long_enough =
            (v0[j] & v1[j]) && d2 >= jump2 && d2 >= sigmas2 * (sig2[j] + next_sig2[j]);
        down[j] = static_cast<std::uint8_t>(long_enough & (cross2 < limit * p2));
        next_up[j] = static_cast<std::uint8_t>(long_enough & (cross2 < limit * q2));
      }
    } else {
      std::fill(down.begin(), down.end(), std::uint8_t{0});
      std::fill(next_up.begin(), next_up.end(), std::uint8_t{0});
    }
    for (std::size_t j = 0; i >= row_begin && j < cols; ++j) {
      if (!(up[j] | down[j])) continue;
      const std::size_t k = row0 + j;
      const std::size_t a = i > 0 ? k - cols : Grid::npos, b = i + 1 < rows ? k + cols : Grid::npos;
      if (c.valid[k] && vertical_mix(c, o, k, a, b, up[j] != 0, down[j] != 0))
        flags[k] |= mixed_flag::kVerticalMixed;
    }
    std::swap(up, next_up);
    std::swap(sig2, next_sig2);
  }
}

}  // namespace

void mixed_pixel_flags(const Grid& grid, const NoiseOptions& o, std::span<std::uint8_t> flags) {
  const Cells c{grid.get<double>(channel::kRangeM),      grid.get<double>(channel::kXM),
                grid.get<double>(channel::kYM),          grid.get<double>(channel::kZM),
                grid.get<std::uint8_t>(channel::kValid), grid.find<float>(channel::kAmplitude)};
  std::fill(flags.begin(), flags.end(), std::uint8_t{0});
  // Edges are kept out of the noise estimate by a clip well above any plausible σ.
  const NoiseModel noise(grid, c.range, c.valid, c.amplitude, 5.0 * std::max(o.min_jump_m, 0.01));
  auto sin2 = [](double deg) {
    const double s = std::sin(deg * std::numbers::pi / 180.0);
    return s * s;
  };
  const double sigmas2 = o.noise_sigmas * o.noise_sigmas, jump2 = o.min_jump_m * o.min_jump_m;
  const JumpTest row_jump{sin2(o.min_angle_deg), jump2, sigmas2, &noise};
  const JumpTest col_jump{sin2(o.min_angle_vertical_deg), jump2, sigmas2, &noise};
  const std::size_t rows = grid.rows(), cols = grid.cols(), n = grid.size();

  // Along the rows; on a helix they are one sequence across the tour seams (SPEC §3.5). That
  // sequence is cut where a run restarts anyway, at an invalid cell (the first of each fixed
  // block that has one), and the pieces are tested in parallel: each flags only its own cells,
  // as one pass over the whole sequence would.
  const auto max_run = static_cast<std::size_t>(o.max_run_cells);
  if (grid.is_helix()) {
    const FixedBlocks cells{n, std::size_t{1} << 16};
    std::vector<std::size_t> first_invalid(cells.count(), Grid::npos);
    for_each_block(cells, [&](std::size_t b, std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k)
        if (!c.valid[k]) {
          first_invalid[b] = k;
          break;
        }
    });
    std::vector<std::size_t> cuts = {0};
    for (std::size_t b = 1; b < cells.count(); ++b)
      if (first_invalid[b] != Grid::npos) cuts.push_back(first_invalid[b]);
    cuts.push_back(n);
    for_each_block(FixedBlocks{cuts.size() - 1, 1},
                   [&](std::size_t piece, std::size_t, std::size_t) {
                     row_runs(c, row_jump, max_run, cuts[piece], cuts[piece + 1], flags);
                   });
  } else {
    for_each_block(FixedBlocks{rows, 1}, [&](std::size_t i, std::size_t, std::size_t) {
      row_runs(c, row_jump, max_run, i * cols, (i + 1) * cols, flags);
    });
  }

  // Between the rows, in fixed parallel blocks of rows (each flags only its own rows).
  const auto blocks = FixedBlocks::of_rows(rows, cols);
  for_each_block(blocks, [&](std::size_t, std::size_t row_begin, std::size_t row_end) {
    vertical_flags(c, o, noise, col_jump, grid, row_begin, row_end, flags);
  });
}

}  // namespace helix::process
