/// Writes data/demo/wall-and-board.txt: a short helical scan, in the thesis' acquisition text, of a
/// known geometry — a room whose front wall stands 3 m ahead, with a 0.8 m × 0.6 m board facing the
/// sensor at 1.5 m. Deterministic; rerun it to regenerate the file shipped in the repo:
///   build/release/tools/make_demo_scan data/demo/wall-and-board.txt

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/sample.hpp"
#include "io/thesis/thesis_text.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNone = std::numeric_limits<double>::infinity();

struct Box {  // axis-aligned: the room (seen from inside) or the board (seen from outside)
  std::array<double, 3> lo, hi;
};

// Room: front wall x = 3 m, back x = −2 m, side walls z = ±2 m, floor 0.575 m below the mirror
// axis (2.3.1), ceiling 1.9 m above it. Board: 12 mm thick, its face at x = 1.5 m.
constexpr Box kRoom{{-2.0, -0.575, -2.0}, {3.0, 1.9, 2.0}};
constexpr Box kBoard{{1.5, -0.3, -0.4}, {1.512, 0.3, 0.4}};

// Ray/box slab test: entry distance (outside) or exit distance (inside), kNone when missed.
double hit(const Box& b, const std::array<double, 3>& d, bool inside) {
  double t_near = -kNone, t_far = kNone;
  for (std::size_t a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-12) {
      if (0.0 < b.lo[a] || 0.0 > b.hi[a]) return kNone;
      continue;
    }
    double t0 = b.lo[a] / d[a], t1 = b.hi[a] / d[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far) return kNone;
  if (inside) return t_far;
  return t_near > 0 ? t_near : kNone;
}

double range_along(const std::array<double, 3>& d) {
  return std::min(hit(kRoom, d, true), hit(kBoard, d, false));
}

std::array<double, 3> beam(double q1, double q2) {  // SPEC frame: y up, Q1 from x towards z
  return {std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: make_demo_scan OUTPUT.txt\n");
    return 2;
  }
  constexpr double kSampleRateHz = 10000.0;   // Table 2.6: enough for 450–470 °/s
  constexpr double kScannerSpeedDegS = 460.0;
  constexpr double kMirrorSpeedDegMin = 100.0;  // chapter 4's setting
  constexpr double kE2StartDeg = 357.0;         // beam starts 6° below the horizon (Q2 = 2·E2)
  constexpr int kTours = 6;
  constexpr double kFootprintRad = 0.004;       // two sub-rays this far apart: mixed edge pixels
  constexpr int kCounts = 6152;

  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  auto gaussian = [&] {  // Box–Muller: the same numbers with every standard library
    const double u1 = std::max(uniform(rng), 1e-300), u2 = uniform(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
  };

  std::vector<helix::Sample> samples;
  const double duration_s = kTours * 360.0 / kScannerSpeedDegS;
  const auto n = static_cast<std::size_t>(duration_s * kSampleRateHz);
  samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / kSampleRateHz;
    // The unservoed head's speed ripples ±3 % once per revolution (2.4.4):
    // ω(1 + ε cos φ) integrates to ωt + ε·(180/π)·sin φ degrees.
    const double phase = 2 * kPi * kScannerSpeedDegS * t / 360.0;
    const double azimuth_deg =
        std::fmod(kScannerSpeedDegS * t + 0.03 * 180.0 / kPi * std::sin(phase), 360.0);
    const double e2_deg = std::fmod(kE2StartDeg + kMirrorSpeedDegMin / 60.0 * t, 360.0);
    const double q1 = azimuth_deg * kPi / 180.0;
    const double q2 = 2.0 * e2_deg * kPi / 180.0;

    const double r_a = range_along(beam(q1 - kFootprintRad / 2, q2));
    const double r_b = range_along(beam(q1 + kFootprintRad / 2, q2));
    const double r_true = 0.5 * (r_a + r_b);  // a spot across an edge reads between the two
    const double amplitude = std::clamp(190.0 / (1.0 + 0.35 * r_true * r_true) + 3 * gaussian(), 1.0, 255.0);
    const double sigma_m = 0.0005 * (1.0 + 60.0 / amplitude);  // noisier as the signal falls

    helix::Sample s;
    s.raw_e1 = static_cast<std::uint32_t>(azimuth_deg / 360.0 * kCounts) + 1;
    s.e2_deg = std::round(e2_deg / 360.0 * 4220000.0) * 360.0 / 4220000.0;
    s.range_m = std::round((r_true + sigma_m * gaussian()) * 1e6) / 1e6;  // µm, as printed
    s.amplitude = static_cast<std::uint8_t>(std::lround(amplitude));
    s.temperature_c = static_cast<float>(std::round((33.5 + 0.1 * std::sin(t)) * 10.0) / 10.0);
    samples.push_back(s);
  }
  try {
    helix::io::write_thesis_text(argv[1], samples, /*with_temperature=*/true);
  } catch (const helix::Error& e) {
    fmt::print(stderr, "make_demo_scan: {}\n", e.what());
    return e.exit_code();
  }
  fmt::print("{}: {} samples, {} tours\n", argv[1], samples.size(), kTours);
  return 0;
}
