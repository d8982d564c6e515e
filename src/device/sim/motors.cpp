#include "device/sim/motors.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace helix::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegToRad = kPi / 180.0;
// Fine grid for G (trapezoid rule, spectrally accurate for a periodic integrand) and the inverse
// table; linear interpolation in the inverse errs < 1e-7 rad of ripple phase for ripples ≤ 0.5.
constexpr int kFine = 1 << 16;
constexpr int kInverseBits = 13;
constexpr std::int64_t kInverse = std::int64_t{1} << kInverseBits;
}  // namespace

RippleMotor::RippleMotor(double mean_speed_deg_s, double cycles_per_rev,
                         std::vector<Harmonic> harmonics, double drift, double drift_period_s,
                         double drift_phase_rad, double start_angle_deg)
    : mean_speed_deg_s_(mean_speed_deg_s),
      cycles_per_rev_(cycles_per_rev),
      harmonics_(std::move(harmonics)),
      drift_(drift),
      drift_period_s_(drift_period_s),
      drift_phase_rad_(drift_phase_rad),
      cos_drift_phase_(std::cos(drift_phase_rad)) {
  // Cumulative G on the fine grid of ψ over one ripple period.
  std::vector<double> g(kFine + 1, 0.0);
  double prev = 1.0 / (1.0 + ripple(0.0));
  for (int i = 1; i <= kFine; ++i) {
    const double f = 1.0 / (1.0 + ripple(kTwoPi * i / kFine));
    g[static_cast<std::size_t>(i)] =
        g[static_cast<std::size_t>(i - 1)] + 0.5 * (prev + f) * kTwoPi / kFine;
    prev = f;
  }
  g_period_ = g[kFine];
  steps_per_g_ = static_cast<double>(kInverse) / g_period_;
  norm_ = g_period_ / kTwoPi;  // mean of 1/(1+r)
  // Invert: ψ at uniform steps of G (G is strictly increasing: 1 + r > 0).
  inverse_.resize(static_cast<std::size_t>(kInverse) + 1);
  int j = 0;
  for (std::int64_t i = 0; i <= kInverse; ++i) {
    const double target = g_period_ * static_cast<double>(i) / static_cast<double>(kInverse);
    while (j < kFine - 1 && g[static_cast<std::size_t>(j + 1)] < target) ++j;
    const double g0 = g[static_cast<std::size_t>(j)], g1 = g[static_cast<std::size_t>(j + 1)];
    const double frac = g1 > g0 ? (target - g0) / (g1 - g0) : 0.0;
    inverse_[static_cast<std::size_t>(i)] = kTwoPi * (j + std::clamp(frac, 0.0, 1.0)) / kFine;
  }
  inverse_.back() = kTwoPi;
  g_rate_ = cycles_per_rev_ * mean_speed_deg_s_ * kDegToRad * norm_;
  deg_per_psi_ = 1.0 / (cycles_per_rev_ * kDegToRad);
  // G at the start angle: whole periods plus the partial one (forward table, interpolated).
  const double psi0 = cycles_per_rev_ * start_angle_deg * kDegToRad;
  const double periods = std::floor(psi0 / kTwoPi);
  const double rest = (psi0 - periods * kTwoPi) / kTwoPi * kFine;
  const auto k = std::min(static_cast<std::size_t>(rest), static_cast<std::size_t>(kFine - 1));
  const double partial = g[k] + (g[k + 1] - g[k]) * (rest - static_cast<double>(k));
  g_start_ = periods * g_period_ + partial;
}

RippleMotor RippleMotor::azimuth(const RigProfile& rig, double mean_speed_deg_s,
                                 double start_angle_deg, double drift_phase_rad) {
  // Must match core's azimuth_ripple(): r(θ) = r1·sin θ + r2·sin(2θ + φ2).
  return RippleMotor(mean_speed_deg_s, 1.0,
                     {{rig.azimuth_ripple_1x, 1, 0.0},
                      {rig.azimuth_ripple_2x, 2, rig.azimuth_ripple_2x_phase_deg * kDegToRad}},
                     rig.azimuth_drift, rig.azimuth_drift_period_s, drift_phase_rad,
                     start_angle_deg);
}

RippleMotor RippleMotor::mirror(const RigProfile& rig, double mean_speed_deg_min,
                                double start_angle_deg, double ripple_phase_rad) {
  return RippleMotor(mean_speed_deg_min / 60.0, rig.mirror_ripple_cycles_per_rev,
                     {{rig.mirror_ripple, 1, ripple_phase_rad}}, 0.0, 1.0, 0.0, start_angle_deg);
}

double RippleMotor::ripple(double psi_rad) const {
  double r = 0.0;
  for (const auto& h : harmonics_) r += h.amplitude * std::sin(h.multiple * psi_rad + h.phase_rad);
  return r;
}

double RippleMotor::drift_integral(double t_s) const {
  if (drift_ == 0.0) return t_s;
  const double w = kTwoPi / drift_period_s_;
  return t_s + drift_ / w * (cos_drift_phase_ - std::cos(w * t_s + drift_phase_rad_));
}

double RippleMotor::inverse_g(double g) const {
  // In table steps: the whole part splits into periods (high bits) and the entry (low bits).
  const double pos = g * steps_per_g_;
  const double whole = std::floor(pos);
  const auto step = static_cast<std::int64_t>(whole);
  const auto i = static_cast<std::size_t>(step & (kInverse - 1));
  const double periods = static_cast<double>(step >> kInverseBits);
  return periods * kTwoPi + inverse_[i] + (inverse_[i + 1] - inverse_[i]) * (pos - whole);
}

double RippleMotor::angle_deg(double t_s) const {
  return inverse_g(g_start_ + g_rate_ * drift_integral(t_s)) * deg_per_psi_;
}

void RippleMotor::angles_deg(std::uint64_t k0, double interval_s, std::size_t n,
                             double* out) const {
  if (drift_ == 0.0) {
    for (std::size_t i = 0; i < n; ++i)
      out[i] = angle_deg(static_cast<double>(k0 + i) * interval_s);
    return;
  }
  const double w = kTwoPi / drift_period_s_;
  const double t0 = static_cast<double>(k0) * interval_s;
  double c = std::cos(w * t0 + drift_phase_rad_), s = std::sin(w * t0 + drift_phase_rad_);
  const double cd = std::cos(w * interval_s), sd = std::sin(w * interval_s);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(k0 + i) * interval_s;
    out[i] =
        inverse_g(g_start_ + g_rate_ * (t + drift_ / w * (cos_drift_phase_ - c))) * deg_per_psi_;
    const double c_next = c * cd - s * sd;
    s = s * cd + c * sd;
    c = c_next;
  }
}

double RippleMotor::speed_deg_s(double t_s) const {
  const double psi = cycles_per_rev_ * angle_deg(t_s) * kDegToRad;
  const double d =
      drift_ == 0.0 ? 0.0 : drift_ * std::sin(kTwoPi * t_s / drift_period_s_ + drift_phase_rad_);
  return mean_speed_deg_s_ * norm_ * (1.0 + d) * (1.0 + ripple(psi));
}

}  // namespace helix::sim
