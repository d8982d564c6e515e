#include "process/noise.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace helix::process {

const ParamTable<NoiseOptions>& NoiseOptions::params() {
  static const ParamTable<NoiseOptions> table = [] {
    ParamTable<NoiseOptions> t("noise");
    t.choice("method", "noise", &NoiseOptions::method, {"thesis", "mixed", "off"},
             "noisy points: thesis (Eqs. 3.30-3.31, spikes), mixed (thesis + mixed pixels), off");
    t.real("min_angle_deg", "noise-min-angle", "deg", &NoiseOptions::min_angle_deg, 0.1, 45.0,
           "mixed: a neighbour seen at less than this angle from the beam is across a jump");
    t.real("min_angle_vertical_deg", "noise-min-angle-vertical", "deg",
           &NoiseOptions::min_angle_vertical_deg, 0.1, 45.0,
           "mixed: the same between rows (a floor seen at grazing incidence must stay above it)");
    t.real("min_jump_m", "noise-min-jump", "m", &NoiseOptions::min_jump_m, 0.0, 10.0,
           "mixed: a jump is at least this long (above the range noise)");
    t.real("noise_sigmas", "noise-sigmas", "", &NoiseOptions::noise_sigmas, 0.0, 100.0,
           "mixed: a jump is also longer than this many sigma of the range noise, which is "
           "estimated from the scan itself per amplitude");
    t.integer("max_run_cells", "noise-max-run", "cells", &NoiseOptions::max_run_cells, 1, 1000,
              "mixed: a run of at most this many cells along a row, between a jump to a nearer "
              "and a jump to a farther surface, is mixed (the footprint's share changes in steps)");
    t.real("amplitude_drop", "noise-amplitude-drop", "", &NoiseOptions::amplitude_drop, 0.0, 255.0,
           "mixed: amplitude below the nearer neighbour's by this much marks a point behind it "
           "with a jump on its far side as mixed");
    return t;
  }();
  return table;
}

namespace {

constexpr std::size_t npos = Grid::npos;

struct Cells {
  std::span<const double> range, x, y, z;
  std::span<const std::uint8_t> valid;
  std::span<const float> amplitude;  // empty when the grid has none
};

/// Eqs. 3.30–3.31 for one pair of opposite neighbours: the point's range exceeds both by more
/// than the threshold (both must be measured points).
bool spike(const Cells& c, std::size_t k, std::size_t a, std::size_t b, double threshold) {
  return a != npos && b != npos && c.valid[a] && c.valid[b] &&
         c.range[k] - c.range[a] > threshold && c.range[k] - c.range[b] > threshold;
}

/// Range noise σ per amplitude count, estimated from the scan itself: along the rows the second
/// difference d = r_k − (r_{k−1} + r_{k+1})/2 of a smooth surface is noise of σ·√1.5, and
/// E|d| = σ·√1.5·√(2/π). Differences beyond `clip_m` (edges) are left out; a sparse amplitude
/// bin borrows its neighbours' cells until it has enough. Without amplitudes: one σ for all.
class NoiseModel {
 public:
  static constexpr std::size_t kBins = 256;

  NoiseModel() = default;  ///< σ = 0 everywhere

  NoiseModel(const Grid& g, std::span<const double> range, std::span<const std::uint8_t> valid,
             std::span<const float> amplitude, double clip_m) {
    std::array<double, kBins> sum{};
    std::array<std::uint64_t, kBins> count{};
    const std::size_t cols = g.cols();
    for (std::size_t i = 0; i < g.rows(); ++i) {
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

/// The veiling test of laser shadow filters: the segment from point p to neighbour q makes an
/// angle θ with p's beam, sin θ = |p × q| / (|p| |q − p|) (the sensor at the origin); below the
/// minimum the segment runs along the beam, i.e. p and q lie on different sides of a depth jump.
/// The segment must also be longer than the range noise could make it.
struct JumpTest {
  double sin2_min;
  double min_jump2_m2;
  double sigmas2;
  const NoiseModel* noise;
  bool operator()(const Cells& c, std::size_t p, std::size_t q) const {
    if (q == npos || !c.valid[q]) return false;
    const double px = c.x[p], py = c.y[p], pz = c.z[p];
    const double qx = c.x[q], qy = c.y[q], qz = c.z[q];
    const double dx = qx - px, dy = qy - py, dz = qz - pz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < min_jump2_m2) return false;
    if (d2 < sigmas2 * (noise->sigma2(c.amplitude, p) + noise->sigma2(c.amplitude, q)))
      return false;
    const double cx = py * qz - pz * qy, cy = pz * qx - px * qz, cz = px * qy - py * qx;
    const double p2 = px * px + py * py + pz * pz;
    return cx * cx + cy * cy + cz * cz < sin2_min * p2 * d2;
  }
};

/// Mixed pixel along one grid direction with neighbours a and b: a jump on both sides (the point
/// floats between two surfaces), or a jump to the farther side while it lies behind the nearer
/// neighbour by more than the noise floor with an amplitude drop (the far surface took a share of
/// the footprint's power).
bool mixed_along(const Cells& c, const JumpTest& jump, const NoiseOptions& o, std::size_t k,
                 std::size_t a, std::size_t b) {
  const bool ja = jump(c, k, a), jb = jump(c, k, b);
  // A mix of two surfaces lies between them: one neighbour nearer, one farther. (A point nearer
  // than both is a thin object seen by one beam; farther than both, a spike for Eqs. 3.30-3.31.)
  if (ja && jb) return (c.range[a] - c.range[k]) * (c.range[b] - c.range[k]) < 0;
  if (!(ja || jb) || c.amplitude.empty()) return false;
  const std::size_t near = ja ? b : a, far = ja ? a : b;
  if (near == npos || !c.valid[near] || c.range[far] < c.range[k]) return false;
  return c.range[k] - c.range[near] > o.min_jump_m &&
         c.amplitude[near] - c.amplitude[k] >= static_cast<float>(o.amplitude_drop);
}

/// Along the cell sequence [begin, end) (neighbours k, k+1): splits it at jumps into runs of
/// cells on one surface and marks every run of at most `max_run` cells that lies between a jump
/// to a nearer and a jump to a farther run — the mixed pixels of a footprint crossing an edge,
/// whose share of the far surface changes in steps from beam to beam. A single cell is such a
/// run when it has jumps on both sides with one neighbour nearer and one farther.
void mark_mixed_runs(const Cells& c, const JumpTest& jump, std::size_t max_run, std::size_t begin,
                     std::size_t end, std::span<std::uint8_t> out) {
  bool left_jump = false;  // the previous run ended at a jump into the next one
  std::size_t t = begin;
  while (t < end) {
    if (!c.valid[t]) {
      left_jump = false;
      ++t;
      continue;
    }
    std::size_t e = t;
    while (e + 1 < end && c.valid[e + 1] && !jump(c, e, e + 1)) ++e;
    const bool right_jump = e + 1 < end && c.valid[e + 1];
    if (left_jump && right_jump && e - t + 1 <= max_run &&
        (c.range[t - 1] - c.range[t]) * (c.range[e + 1] - c.range[e]) < 0) {
      for (std::size_t k = t; k <= e; ++k) out[k] = 1;
    }
    left_jump = right_jump;
    t = e + 1;
  }
}

}  // namespace

NoiseResult mark_noise(Grid& grid, std::span<const TourResolution> res, const NoiseOptions& o) {
  NoiseOptions::params().validate(o);
  if (res.size() != grid.rows())
    throw Error::usage("noise", "resolutions for " + std::to_string(res.size()) +
                                    " tours given, the grid has " + std::to_string(grid.rows()));
  NoiseResult result;
  result.method = o.method;
  auto noisy = grid.add<std::uint8_t>(channel::kNoisy, 0);
  if (o.method == "off") return result;

  const Cells c{grid.get<double>(channel::kRangeM),      grid.get<double>(channel::kXM),
                grid.get<double>(channel::kYM),          grid.get<double>(channel::kZM),
                grid.get<std::uint8_t>(channel::kValid), grid.find<float>(channel::kAmplitude)};
  const bool mixed = o.method == "mixed";
  const double sin_min = std::sin(o.min_angle_deg * std::numbers::pi / 180.0);
  // Edges are kept out of the noise estimate by a clip well above any plausible σ.
  const NoiseModel noise_model =
      mixed ? NoiseModel(grid, c.range, c.valid, c.amplitude, 5.0 * std::max(o.min_jump_m, 0.01))
            : NoiseModel();
  const double sin_min_v = std::sin(o.min_angle_vertical_deg * std::numbers::pi / 180.0);
  const JumpTest jump{sin_min * sin_min, o.min_jump_m * o.min_jump_m,
                      o.noise_sigmas * o.noise_sigmas, &noise_model};
  JumpTest jump_v = jump;
  jump_v.sin2_min = sin_min_v * sin_min_v;
  const std::size_t rows = grid.rows(), cols = grid.cols(), n = grid.size();
  const bool helix = grid.is_helix();
  // Mixed runs along the rows; on a helix the rows are one sequence across the tour seams.
  LargeVector<std::uint8_t> row_mixed(mixed ? n : 0, 0);
  if (mixed) {
    const auto max_run = static_cast<std::size_t>(o.max_run_cells);
    if (helix) {
      mark_mixed_runs(c, jump, max_run, 0, n, row_mixed);
    } else {
      for (std::size_t i = 0; i < rows; ++i)
        mark_mixed_runs(c, jump, max_run, i * cols, (i + 1) * cols, row_mixed);
    }
  }

  for (std::size_t i = 0; i < rows; ++i) {
    const double threshold = res[i].vertical_m;  // 3.3.2.2: threshold(i) = vertical resolution(i)
    for (std::size_t j = 0; j < cols; ++j) {
      const std::size_t k = i * cols + j;
      if (!c.valid[k]) continue;
      // Horizontal neighbours run across the tour seam on a helix (SPEC §3.5).
      const std::size_t left = j > 0 || (helix && k > 0) ? k - 1 : npos;
      const std::size_t right = j + 1 < cols || (helix && k + 1 < n) ? k + 1 : npos;
      const std::size_t up = i > 0 ? k - cols : npos;
      const std::size_t down = i + 1 < rows ? k + cols : npos;
      bool is_noisy = threshold > 0 && spike(c, k, left, right, threshold);  // Eq. 3.30
      if (!mixed) {
        is_noisy = is_noisy || (threshold > 0 && spike(c, k, up, down, threshold));  // Eq. 3.31
      } else if (!is_noisy) {
        // Eq. 3.31 only for a point its row does not support: rows lie far apart on a helix, and
        // a strip of wall seen between the floor and a board stands out from both rows while
        // continuing smoothly along its own.
        const bool supported = (left != npos && c.valid[left] && !jump(c, k, left)) ||
                               (right != npos && c.valid[right] && !jump(c, k, right));
        is_noisy = row_mixed[k] ||
                   (!supported && threshold > 0 && spike(c, k, up, down, threshold)) ||
                   mixed_along(c, jump_v, o, k, up, down);
      }
      if (is_noisy) {
        noisy[k] = 1;
        ++result.noisy_points;
      }
    }
  }
  return result;
}

}  // namespace helix::process
