#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "device/drivers/catalog.hpp"
#include "acquire/measure.hpp"
#include "core/error.hpp"
#include "device/sim/sim_device.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::acquire {
namespace {

using drivers::DeviceRequest;
using drivers::make_device;

std::unique_ptr<Device> sim(const std::string& scene = "flat-board", sim::SimOptions o = {}) {
  DeviceRequest r;
  r.spec = "sim:" + scene;
  r.as_fast_as_possible = true;
  r.sim = o;
  return make_device(r);
}

MeasureOptions options(double scanner_deg_s, double mirror_deg_min, double window_s = 2.0) {
  MeasureOptions o;
  o.params.scanner_speed_deg_s = scanner_deg_s;
  o.params.mirror_speed_deg_min = mirror_deg_min;
  o.params.sample_rate_hz = 15000;
  o.window_s = window_s;
  return o;
}

// The virtual rig's motors run at the configured mean speeds with a ripple (±17 % once a head
// turn, 1 % on the mirror) and a ±1 % slow drift of the head: measured over whole head turns the
// ripple averages out and only the drift remains, so the head is within 1.2 % and the mirror
// (no drift, its ripple ~0.12 s long) within 0.2 %.
TEST(Measure, ScannerSpeedOnTheVirtualRigWithinTheDrift) {
  for (double speed : {360.0, 460.0, 610.0}) {
    for (std::int64_t seed : {1, 2}) {
      sim::SimOptions so;
      so.seed = seed;
      auto dev = sim("flat-board", so);
      const SpeedMeasurement m = measure_scanner_speed(*dev, options(speed, 90));
      EXPECT_TRUE(m.whole_revolutions);
      EXPECT_NEAR(m.speed, speed, 0.012 * speed) << "seed " << seed;
      EXPECT_GE(m.turned_deg, 360.0 * std::floor(speed * 2 / 360 * 0.98));  // whole turns in 2 s
      EXPECT_LE(m.window_s, 2.0 + 1e-3);
    }
  }
}

TEST(Measure, ScannerSpeedOverLessThanATurnSaysSo) {
  auto dev = sim();
  const SpeedMeasurement m = measure_scanner_speed(*dev, options(460, 90, 0.5));
  EXPECT_FALSE(m.whole_revolutions);
  EXPECT_NEAR(m.speed, 460, 0.25 * 460);  // the ripple is not averaged out
}

TEST(Measure, MirrorSpeedOnTheVirtualRig) {
  for (double speed : {90.0, 100.0}) {
    auto dev = sim();
    const SpeedMeasurement m = measure_mirror_speed(*dev, options(460, speed));
    EXPECT_NEAR(m.speed, speed, 0.002 * speed);
    EXPECT_NEAR(m.turned_deg, speed / 60 * m.window_s, 0.01);
    EXPECT_GT(m.samples, 29000u);
  }
  auto dev = sim();
  EXPECT_NEAR(measure_mirror_speed_deg_min(*dev), 90.0, 0.2);  // the defaults: 90 °/min
}

TEST(Measure, TemperatureWarmAndCold) {
  auto warm = sim();
  EXPECT_NEAR(measure_temperature_c(*warm), 33.5, 1e-6);  // powered 30 min: at the set point
  sim::SimOptions cold;
  cold.powered_s = 0;
  cold.room_temperature_c = 20;
  auto dev = sim("flat-board", cold);
  EXPECT_NEAR(measure_temperature_c(*dev), 20.0, 1e-6);
}

TEST(Measure, WaitUntilWarmFollowsTheWarmUpModel) {
  sim::SimOptions cold;
  cold.powered_s = 0;
  cold.room_temperature_c = 20;
  auto dev = sim("flat-board", cold);
  std::vector<double> temps;
  WarmupOptions w;
  w.params.sample_rate_hz = 100;  // little optics work: the wait is in device time
  const WarmupResult r = wait_until_warm(*dev, w, [&](double t, double) { temps.push_back(t); });
  EXPECT_TRUE(r.reached);
  EXPECT_GE(r.temperature_c, 33.4);
  // docs/virtual-rig.md: a 20 °C room takes 12.8 min to 33.5 °C (33.4: a little sooner).
  EXPECT_GT(r.waited_s, 10.5 * 60);
  EXPECT_LT(r.waited_s, 13.0 * 60);
  ASSERT_GT(temps.size(), 10u);
  EXPECT_NEAR(temps.front(), 20.0, 1e-6);
  EXPECT_TRUE(std::is_sorted(temps.begin(), temps.end()));

  WarmupOptions short_wait = w;
  short_wait.timeout_s = 60;
  auto again = sim("flat-board", cold);
  const WarmupResult not_yet = wait_until_warm(*again, short_wait);
  EXPECT_FALSE(not_yet.reached);
  EXPECT_LT(not_yet.temperature_c, 33.0);
}

TEST(Measure, MaxRangeOnTheVirtualRigMatchesItsTruth) {
  sim::SimOptions so;
  so.keep_truth = true;
  DeviceRequest req;
  req.spec = "sim:big-board-7.5m";
  req.as_fast_as_possible = true;
  req.sim = so;
  auto dev = make_device(req);
  const MaxRangeResult r = measure_max_range(*dev, options(460, 90));
  const auto& truth = dynamic_cast<sim::SimDevice&>(*dev).truth();
  std::vector<double> ranges;
  for (const auto& t : truth)
    if (t.true_range_m > 0 && !t.mixed) ranges.push_back(t.true_range_m);
  ASSERT_GT(ranges.size(), 1000u);
  std::sort(ranges.begin(), ranges.end());
  const double top = ranges.back();
  const double p99 = ranges[ranges.size() * 99 / 100];
  EXPECT_LE(r.max_range_m, top + 0.05);
  EXPECT_GE(r.max_range_m, p99);
  EXPECT_GT(r.suggested_max_range_m, r.max_range_m);
  EXPECT_LE(r.suggested_max_range_m, std::min(15.0, r.max_range_m * 1.05 + 0.1));
}

std::string write_text(const std::string& name, const std::vector<Sample>& samples,
                       bool with_temperature) {
  const std::string path = ::testing::TempDir() + name;
  io::write_thesis_text(path, samples, with_temperature);
  return path;
}

std::unique_ptr<Device> replay(const std::string& path) {
  DeviceRequest r;
  r.spec = "replay:" + path;
  r.as_fast_as_possible = true;
  return make_device(r);
}

TEST(Measure, MaxRangeRejectsIsolatedAndWeakReadings) {
  // A wall at ~4 m, a far surface at 6 m for eleven samples, an isolated 14 m spike with a good
  // amplitude (its neighbours read 4 m) and a 12 m reading with a zero amplitude.
  std::vector<Sample> s(2000);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].range_m = 4.0 + 0.001 * static_cast<double>(i % 7);
    s[i].raw_e1 = static_cast<std::uint32_t>(1 + i % 6152);
    s[i].e2_deg = 0.001 * static_cast<double>(i);
    s[i].amplitude = 60;
  }
  for (std::size_t i = 300; i <= 310; ++i) s[i].range_m = 6.0 + 0.002 * static_cast<double>(i % 3);
  s[100].range_m = 14.0;
  s[200].range_m = 12.0;
  s[200].amplitude = 0;
  auto dev = replay(write_text("max-range.txt", s, false));
  MeasureOptions o;
  o.window_s = 1.0;
  const MaxRangeResult r = measure_max_range(*dev, o);
  EXPECT_NEAR(r.max_range_m, 6.004, 1e-9);
  EXPECT_EQ(r.rejected_as_noise, 2u);
  EXPECT_NEAR(r.highest_range_m, 14.0, 1e-9);
  EXPECT_NEAR(r.suggested_max_range_m, 6.4, 1e-9);  // 6.004 × 1.05 = 6.30 → up to 0.1 m: 6.4
  EXPECT_EQ(r.samples, 2000u);                      // 0.2 s at 10000 samples/s, all of it
}

TEST(Measure, ErrorsNameWhatIsWrong) {
  std::vector<Sample> s(100);
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].range_m = 1.0;
    s[i].raw_e1 = static_cast<std::uint32_t>(1 + i);
  }
  auto dev = replay(write_text("no-temperature.txt", s, false));
  try {
    measure_temperature_c(*dev);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    EXPECT_NE(std::string(e.what()).find("no sensor temperature"), std::string::npos);
  }
  MeasureOptions o;
  o.window_s = 0;
  try {
    measure_mirror_speed(*dev, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("--window"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("(0, 3600] s"), std::string::npos);
  }
  // Nothing but zero ranges: no real return to measure.
  for (auto& x : s) x.range_m = 0;
  auto empty = replay(write_text("no-returns.txt", s, false));
  o.window_s = 1;
  EXPECT_THROW(measure_max_range(*empty, o), Error);
}

}  // namespace
}  // namespace helix::acquire
