#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/motors.hpp"

namespace helix::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(SimMotors, AzimuthAveragesItsMeanSpeedOverWholeDriftCycles) {
  const RigProfile rig;
  const auto m = RippleMotor::azimuth(rig, 460.0, 12.0, 0.7);
  const double t = 10 * rig.azimuth_drift_period_s;  // whole drift periods
  EXPECT_NEAR((m.angle_deg(t) - m.angle_deg(0)) / t, 460.0, 0.05);
  EXPECT_NEAR(m.angle_deg(0), 12.0, 1e-6);  // table interpolation: ≪ one count (0.0585°)
}

TEST(SimMotors, PeakSpeedIsTheCoreFactorThatThePlannerUses) {
  // The sim integrates the same model the planner reads its margin from.
  const RigProfile rig;
  const auto m = RippleMotor::azimuth(rig, 500.0, 0.0, 0.0);
  double peak = 0, low = 1e9;
  for (double t = 0; t < rig.azimuth_drift_period_s; t += 1e-4) {
    peak = std::max(peak, m.speed_deg_s(t));
    low = std::min(low, m.speed_deg_s(t));
  }
  EXPECT_NEAR(peak / 500.0, azimuth_peak_speed_factor(rig), 2e-4);
  EXPECT_NEAR(m.norm(), azimuth_ripple_norm(rig), 1e-9);
  EXPECT_LT(low / 500.0, 0.85);  // a rough, unservoed motor
  EXPECT_NEAR(azimuth_peak_count_rate_hz(460, rig),
              460 * 6152 / 360.0 * azimuth_peak_speed_factor(rig), 1e-9);
}

TEST(SimMotors, ExactSolutionAgreesWithANumericalIntegration) {
  // RK4 on dθ/dt = ω·norm·(1 + drift)·(1 + r(θ)) with tiny steps: the table solution matches.
  RigProfile rig;
  rig.azimuth_drift_period_s = 3.0;  // fast drift, to exercise the closed-form integral
  const double w = 410.0, beta = 1.1;
  const auto m = RippleMotor::azimuth(rig, w, 30.0, beta);
  auto f = [&](double t, double th_deg) {
    const double d = rig.azimuth_drift * std::sin(2 * kPi * t / rig.azimuth_drift_period_s + beta);
    return w * m.norm() * (1 + d) * (1 + azimuth_ripple(rig, th_deg * kPi / 180));
  };
  double th = 30.0, t = 0.0;
  const double h = 2e-5;
  for (int i = 0; i < 250000; ++i) {  // 5 s, ~6 revolutions
    const double k1 = f(t, th), k2 = f(t + h / 2, th + h / 2 * k1),
                 k3 = f(t + h / 2, th + h / 2 * k2), k4 = f(t + h, th + h * k3);
    th += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
    if (i % 25000 == 0) {
      ASSERT_NEAR(m.angle_deg(t), th, 1e-5) << t;  // 1e-5° ≪ one count (0.0585°)
    }
  }
  EXPECT_NEAR(m.angle_deg(t), th, 1e-5);
}

TEST(SimMotors, BatchedAnglesAgreeWithTheExactSolution) {
  // The rig's chunks: the drift's cosine by rotation from each chunk's first sample time.
  const RigProfile rig = default_rig_profile();
  const auto m = RippleMotor::azimuth(rig, 460.0, 30.0, 1.1);
  const double interval = 20e-6;
  double worst = 0.0;
  for (std::uint64_t k0 :
       {std::uint64_t{0}, std::uint64_t{256}, std::uint64_t{1000192}, std::uint64_t{45000000}}) {
    std::vector<double> a(256);
    m.angles_deg(k0, interval, a.size(), a.data());
    for (std::size_t i = 0; i < a.size(); ++i)
      worst = std::max(worst, std::abs(a[i] - m.angle_deg(static_cast<double>(k0 + i) * interval)));
  }
  EXPECT_LT(worst, 1e-9);
  // and the sum runs over samples: a wrong step would be far off.
  std::vector<double> b(2);
  m.angles_deg(100, interval, 2, b.data());
  EXPECT_NEAR(b[1] - b[0], 460.0 * interval, 0.3 * 460.0 * interval);
}

TEST(SimMotors, MirrorTurnsAtItsSpeedWithASmallRipple) {
  const RigProfile rig;
  const auto m = RippleMotor::mirror(rig, 90.0, -15.0, 0.3);
  EXPECT_NEAR(m.angle_deg(0), -15.0, 1e-6);
  EXPECT_NEAR(m.angle_deg(20.0), -15.0 + 30.0, 1e-3);  // 90 °/min for 20 s (2.4.10)
  double peak = 0, low = 1e9;
  for (double t = 0; t < 1.0; t += 1e-4) {
    peak = std::max(peak, m.speed_deg_s(t));
    low = std::min(low, m.speed_deg_s(t));
  }
  EXPECT_NEAR(peak / 1.5, 1.0 + rig.mirror_ripple, 2e-3);
  EXPECT_GT(low / 1.5, 1.0 - 2 * rig.mirror_ripple);
}

TEST(SimMotors, DriftStaysWithinItsAmplitude) {
  RigProfile rig;
  rig.azimuth_ripple_1x = rig.azimuth_ripple_2x = 0.0;
  const auto m = RippleMotor::azimuth(rig, 600.0, 0.0, 0.0);
  double peak = 0, low = 1e9;
  for (double t = 0; t < rig.azimuth_drift_period_s; t += 0.01) {
    peak = std::max(peak, m.speed_deg_s(t));
    low = std::min(low, m.speed_deg_s(t));
  }
  EXPECT_NEAR(peak, 600 * (1 + rig.azimuth_drift), 0.01);
  EXPECT_NEAR(low, 600 * (1 - rig.azimuth_drift), 0.01);
}

// Table 2.6 as the planner sees it: for every speed in each band, the model's peak count rate
// lies above the last (actual, whole-µs) rate with jumps and below the first rate without.
TEST(SimMotors, PeakCountRateSeparatesTable26AcrossEveryBand) {
  const RigProfile rig;
  struct Row {
    double lo, hi, last_jump_rate, first_clean_rate;
  };
  const Row rows[] = {{350, 370, 7000, 8000},   {400, 420, 8000, 9000},   {450, 470, 9000, 10000},
                      {500, 520, 10000, 11000}, {550, 570, 11000, 12000}, {600, 620, 12000, 13000}};
  const double spread = (1 - rig.azimuth_drift) / (1 + rig.azimuth_drift);  // drift trough
  for (const Row& r : rows) {
    for (double v = r.lo; v <= r.hi; v += 5) {
      const double peak = azimuth_peak_count_rate_hz(v, rig);
      EXPECT_GT(peak * spread, actual_sample_rate_hz(r.last_jump_rate)) << v;
      EXPECT_LT(peak, actual_sample_rate_hz(r.first_clean_rate)) << v;
    }
  }
}

}  // namespace
}  // namespace helix::sim

namespace helix {
namespace {

TEST(RigMotorModel, ProfileFieldsAreValidatedAndRoundTrip) {
  RigProfile rig;
  rig.azimuth_ripple_1x = 0.6;
  EXPECT_THROW(validate(rig, "rig"), Error);  // outside [0, 0.5]
  rig.azimuth_ripple_1x = 0.45;
  rig.azimuth_ripple_2x = 0.45;
  EXPECT_THROW(validate(rig, "rig"), Error);  // the motor would stop
  rig = RigProfile{};
  rig.azimuth_drift = 0.02;
  const RigProfile back = rig_profile_from_json(to_json(rig), "mem");
  EXPECT_DOUBLE_EQ(back.azimuth_drift, 0.02);
  EXPECT_DOUBLE_EQ(azimuth_peak_speed_factor(back), azimuth_peak_speed_factor(rig));
  // No ripple, no drift: the peak is the mean.
  rig.azimuth_ripple_1x = rig.azimuth_ripple_2x = rig.azimuth_drift = 0;
  EXPECT_DOUBLE_EQ(azimuth_peak_speed_factor(rig), 1.0);
}

}  // namespace
}  // namespace helix
