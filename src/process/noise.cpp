#include "process/noise.hpp"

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
    t.real("min_jump_m", "noise-min-jump", "m", &NoiseOptions::min_jump_m, 0.0, 10.0,
           "mixed: a jump is at least this long (above the range noise)");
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

/// The veiling test of laser shadow filters: the segment from point p to neighbour q makes an
/// angle θ with p's beam, sin θ = |p × q| / (|p| |q − p|) (the sensor at the origin); below the
/// minimum the segment runs along the beam, i.e. p and q lie on different sides of a depth jump.
struct JumpTest {
  double sin2_min;
  double min_jump2_m2;
  bool operator()(const Cells& c, std::size_t p, std::size_t q) const {
    if (q == npos || !c.valid[q]) return false;
    const double px = c.x[p], py = c.y[p], pz = c.z[p];
    const double qx = c.x[q], qy = c.y[q], qz = c.z[q];
    const double dx = qx - px, dy = qy - py, dz = qz - pz;
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < min_jump2_m2) return false;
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
  if (ja && jb) return true;
  if (!(ja || jb) || c.amplitude.empty()) return false;
  const std::size_t near = ja ? b : a, far = ja ? a : b;
  if (near == npos || !c.valid[near] || c.range[far] < c.range[k]) return false;
  return c.range[k] - c.range[near] > o.min_jump_m &&
         c.amplitude[near] - c.amplitude[k] >= static_cast<float>(o.amplitude_drop);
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
  const JumpTest jump{sin_min * sin_min, o.min_jump_m * o.min_jump_m};
  const std::size_t rows = grid.rows(), cols = grid.cols(), n = grid.size();
  const bool helix = grid.is_helix();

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
      bool is_noisy = threshold > 0 && (spike(c, k, left, right, threshold) ||  // Eq. 3.30
                                        spike(c, k, up, down, threshold));      // Eq. 3.31
      if (mixed && !is_noisy)
        is_noisy = mixed_along(c, jump, o, k, left, right) || mixed_along(c, jump, o, k, up, down);
      if (is_noisy) {
        noisy[k] = 1;
        ++result.noisy_points;
      }
    }
  }
  return result;
}

}  // namespace helix::process
