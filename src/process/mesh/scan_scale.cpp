#include "process/mesh/scan_scale.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace helix::process {

namespace {

constexpr std::size_t kMaxSamples = std::size_t{1} << 18;

double median(std::vector<double>& v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

ScanScale measure_scan_scale(const Grid& grid, std::span<const double> range_m,
                             std::span<const std::uint8_t> noisy) {
  const auto x = grid.get<double>(channel::kXM), y = grid.get<double>(channel::kYM),
             z = grid.get<double>(channel::kZM);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const std::size_t rows = grid.rows(), cols = grid.cols(), n = grid.size();
  auto usable = [&](std::size_t k) { return valid[k] && (noisy.empty() || !noisy[k]); };
  // The angle between the beams through two points, from their positions (atan2 of |a×b| and
  // a·b: exact for small angles, unlike acos).
  auto beam_angle = [&](std::size_t a, std::size_t b) {
    const double cx = y[a] * z[b] - z[a] * y[b], cy = z[a] * x[b] - x[a] * z[b],
                 cz = x[a] * y[b] - y[a] * x[b];
    const double dot = x[a] * x[b] + y[a] * y[b] + z[a] * z[b];
    return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot);
  };
  auto range = [&](std::size_t k) {
    return range_m.empty() ? std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]) : range_m[k];
  };
  const std::size_t stride = std::max<std::size_t>(1, n / kMaxSamples);

  ScanScale s;
  std::vector<double> second, along, across;
  for (std::size_t k = 0; k < n; k += stride) {
    const std::size_t j = k % cols, i = k / cols;
    if (!usable(k)) continue;
    if (j + 1 < cols && usable(k + 1)) along.push_back(beam_angle(k, k + 1));
    if (i + 1 < rows && usable(k + cols)) across.push_back(beam_angle(k, k + cols));
    if (j >= 1 && j + 1 < cols && usable(k - 1) && usable(k + 1))
      second.push_back(std::abs(range(k - 1) - 2 * range(k) + range(k + 1)));
  }
  // MAD → σ for a normal distribution (1.4826); the second difference of three independent
  // readings has σ·√6.
  s.range_noise_m = 1.4826 * median(second) / std::sqrt(6.0);
  s.row_beam_step_rad = median(along);
  s.column_beam_step_rad = median(across);
  return s;
}

}  // namespace helix::process
