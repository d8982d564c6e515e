#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "acquire/planner.hpp"
#include "core/error.hpp"

namespace helix::acquire {
namespace {

PlanRequest request(double scanner_deg_s, double mirror_deg_min = 90.0,
                    double vertical_deg = 60.0) {
  PlanRequest r;
  r.params.scanner_speed_deg_s = scanner_deg_s;
  r.params.mirror_speed_deg_min = mirror_deg_min;
  r.params.vertical_range_deg = vertical_deg;
  return r;
}

// Table 2.6: per speed band, the sample rates that gave RawE1 jumps and the first without.
struct Band {
  double lo_deg_s, hi_deg_s;
  double jump_rates[2];
  double clean_rate;
};
const Band kTable26[] = {{350, 370, {6000, 7000}, 8000},    {400, 420, {7000, 8000}, 9000},
                         {450, 470, {8000, 9000}, 10000},   {500, 520, {9000, 10000}, 11000},
                         {550, 570, {10000, 11000}, 12000}, {600, 620, {11000, 12000}, 13000}};

TEST(Planner, AgreesWithEveryRowOfTable26AcrossEachBand) {
  const RigProfile rig = default_rig_profile();
  for (const Band& b : kTable26) {
    for (double v = b.lo_deg_s; v <= b.hi_deg_s; v += 1.0) {
      const Plan p = make_plan(request(v), rig);
      SCOPED_TRACE(v);
      // The recommendation lies above every rate that had jumps and at or below the clean one.
      for (double jr : b.jump_rates) {
        EXPECT_GT(p.recommended_sample_rate_hz, jr);
        // ... and so does the model's minimum, against the rates the interface really used.
        EXPECT_GT(p.min_sample_rate_hz, actual_sample_rate_hz(jr));
        EXPECT_GT(expected_jump_fraction(v, actual_sample_rate_hz(jr), rig), 0.0);
      }
      EXPECT_LE(p.recommended_sample_rate_hz, b.clean_rate);
      EXPECT_LE(p.min_sample_rate_hz, actual_sample_rate_hz(b.clean_rate));
      EXPECT_EQ(expected_jump_fraction(v, actual_sample_rate_hz(b.clean_rate), rig), 0.0);
      EXPECT_TRUE(p.warnings.empty()) << p.warnings.front();
    }
    // At the band's centre the thesis' clean rate is exactly the recommendation.
    EXPECT_EQ(make_plan(request((b.lo_deg_s + b.hi_deg_s) / 2), rig).recommended_sample_rate_hz,
              b.clean_rate);
  }
}

TEST(Planner, MarginComesFromTheRippleModelNotATable) {
  RigProfile rig = default_rig_profile();
  const Plan base = make_plan(request(460), rig);
  EXPECT_NEAR(base.mean_count_rate_hz, 460.0 * 6152 / 360, 1e-9);  // 7861 counts/s (SPEC §2.1)
  EXPECT_NEAR(base.min_sample_rate_hz / base.mean_count_rate_hz, base.peak_speed_factor, 1e-12);
  EXPECT_GT(base.peak_speed_factor, 1.15);
  EXPECT_LT(base.peak_speed_factor, 1.25);
  // A servoed motor (no ripple, no drift) needs only the count rate itself.
  rig.azimuth_ripple_1x = rig.azimuth_ripple_2x = rig.azimuth_drift = 0.0;
  const Plan smooth = make_plan(request(460), rig);
  EXPECT_NEAR(smooth.peak_speed_factor, 1.0, 1e-9);
  EXPECT_NEAR(smooth.min_sample_rate_hz, smooth.mean_count_rate_hz, 1e-6);
  EXPECT_EQ(smooth.recommended_sample_rate_hz, 8000.0);
}

TEST(Planner, ThesisSamplingTimeExample) {
  // 2.4.10: 60° at 90 °/min → the mirror turns 30° → 20 s.
  const Plan p = make_plan(request(460, 90, 60), default_rig_profile());
  EXPECT_DOUBLE_EQ(p.sampling_time_s, 20.0);
  EXPECT_DOUBLE_EQ(p.swept_elevation_deg, 60.0);
  EXPECT_DOUBLE_EQ(p.recommended_sample_rate_hz, 10000.0);
  EXPECT_DOUBLE_EQ(p.actual_sample_rate_hz, 10000.0);
  EXPECT_EQ(p.expected_samples, 200000);
  EXPECT_NEAR(p.expected_tours, 20.0 * 460 / 360, 1e-9);
  EXPECT_NEAR(p.points_per_tour, 10000.0 * 360 / 460, 1e-9);
  EXPECT_EQ(p.buffer_size_thesis, 200000);
  EXPECT_EQ(p.buffer_size_needed, 5000);  // the library minimum: 1000 + 1024 fit
  EXPECT_EQ(p.expected_jumps, 0.0);
  // Resolution at the default max range (15 m): head step 0.046° is finer than one count.
  EXPECT_NEAR(p.horizontal_resolution_deg, 360.0 / 6152, 1e-12);
  EXPECT_NEAR(p.vertical_resolution_deg, 1.5 * 2 * 360 / 460, 1e-12);
  EXPECT_NEAR(p.vertical_resolution_m, 15.0 * p.vertical_resolution_deg * 3.14159265358979 / 180,
              1e-9);
}

TEST(Planner, ThesisBufferRuleAndTheMicrosecondRule) {
  // 2.4.7: 15 s at 12000 samples/s → 180000 — at the whole-µs rate (83 µs) 180723 samples.
  PlanRequest r = request(460);
  r.params.sample_rate_hz = 12000;
  r.sample_rate_given = true;
  r.params.sampling_time_s = 15;
  r.sampling_time_given = true;
  const Plan p = make_plan(r, default_rig_profile());
  EXPECT_EQ(p.sample_interval_us, 83);
  EXPECT_NEAR(p.actual_sample_rate_hz, 1e6 / 83, 1e-9);
  EXPECT_EQ(p.buffer_size_thesis, 180723);
  EXPECT_EQ(p.buffer_size_needed, 5000);
  ASSERT_EQ(p.warnings.size(), 1u);  // 15 s sweeps 45°, not 60°
  EXPECT_NE(p.warnings[0].find("sweeps 45 deg"), std::string::npos) << p.warnings[0];
  // 2.4.6: 101 requested → 9900 µs → 101.01.
  r.params.sample_rate_hz = 101;
  EXPECT_NEAR(make_plan(r, default_rig_profile()).actual_sample_rate_hz, 101.0101, 1e-4);
}

TEST(Planner, WarnsOfJumpsWithAnEstimateThatFallsAsTheRateRises) {
  PlanRequest r = request(460);
  r.sample_rate_given = true;
  r.params.sample_rate_hz = 8000;
  const Plan low = make_plan(r, default_rig_profile());
  r.params.sample_rate_hz = 9000;
  const Plan mid = make_plan(r, default_rig_profile());
  ASSERT_FALSE(low.warnings.empty());
  EXPECT_NE(low.warnings[0].find("jumps"), std::string::npos) << low.warnings[0];
  EXPECT_GT(low.expected_jumps, mid.expected_jumps);
  EXPECT_GT(mid.expected_jumps, 0.0);
}

TEST(Planner, WarnsWhenNoInterfaceRateKeepsUpAndWhenTheBufferIsTight) {
  const Plan fast = make_plan(request(3000), default_rig_profile());
  EXPECT_EQ(fast.recommended_sample_rate_hz, 50000.0);
  bool above = false;
  for (const auto& w : fast.warnings)
    above = above || w.find("above the interface") != std::string::npos;
  EXPECT_TRUE(above);
  EXPECT_NEAR(fast.max_jump_free_speed_deg_s, 50000 / (6152 / 360.0 * fast.peak_speed_factor),
              1e-9);

  PlanRequest r = request(460);
  r.params.callback_threshold_samples = 4500;
  r.params.buffer_size_samples = 5000;
  r.buffer_size_given = true;
  const Plan tight = make_plan(r, default_rig_profile());
  EXPECT_EQ(tight.buffer_size_needed, 4500 + 1024);
  ASSERT_EQ(tight.warnings.size(), 1u);
  EXPECT_NE(tight.warnings[0].find("buffer of 5000"), std::string::npos) << tight.warnings[0];
}

// Every invalid parameter: Error::usage naming its flag and the valid range.
void expect_usage(const PlanRequest& r, const std::string& flag, const std::string& range) {
  try {
    make_plan(r, default_rig_profile());
    ADD_FAILURE() << "no error for " << flag;
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    const std::string msg = e.what();
    EXPECT_NE(msg.find(flag), std::string::npos) << msg;
    EXPECT_NE(msg.find(range), std::string::npos) << msg;
  }
}

TEST(Planner, EveryInvalidParameterNamesItsFlagAndRange) {
  expect_usage(request(0), "--scanner-speed", "(0, 1e+05] deg/s");
  expect_usage(request(-5), "--scanner-speed", "(0, 1e+05] deg/s");
  expect_usage(request(460, 0), "--mirror-speed", "(0, 1e+05] deg/min");
  expect_usage(request(460, 90, 0), "--vertical-range", "(0, 360] deg");
  expect_usage(request(460, 90, 400), "--vertical-range", "(0, 360] deg");
  PlanRequest r = request(460);
  r.sample_rate_given = true;
  r.params.sample_rate_hz = 31;
  expect_usage(r, "--sample-rate", "[32, 50000] Hz");
  r.params.sample_rate_hz = 50001;
  expect_usage(r, "--sample-rate", "[32, 50000] Hz");
  r = request(460);
  r.buffer_size_given = true;
  r.params.buffer_size_samples = 4999;
  expect_usage(r, "--buffer-size", "minimum of 5000");
  r.params.buffer_size_samples = 6000;
  r.params.callback_threshold_samples = 6001;
  expect_usage(r, "--callback-threshold", "exceeds the buffer size 6000");
  r = request(460);
  r.params.callback_threshold_samples = 0;
  expect_usage(r, "--callback-threshold", "[1, 1e+09] samples");
  r = request(460);
  r.params.min_range_m = 5;
  r.params.max_range_m = 4;
  expect_usage(r, "--min-range", "must be below max range 4 m");
  r = request(460);
  r.params.max_range_m = 16;
  expect_usage(r, "--max-range", "exceeds the sensor's 15 m");
  r = request(460);
  r.sampling_time_given = true;
  r.params.sampling_time_s = -1;
  expect_usage(r, "--sampling-time", "(0, 1e+06] s");
  r.params.sampling_time_s = 0;
  expect_usage(r, "--sampling-time", "(0, 1e+06] s");
  r = request(460);
  r.resolution_range_m = 20;
  expect_usage(r, "--range", "(0, 15] m");
}

TEST(Planner, JsonHasTheSpecKeys) {
  const nlohmann::json j = to_json(make_plan(request(460), default_rig_profile()));
  for (const char* key :
       {"sampling_time_s", "min_sample_rate_hz", "recommended_sample_rate_hz",
        "actual_sample_rate_hz", "buffer_size_thesis", "buffer_size_needed", "expected_tours",
        "points_per_tour", "warnings", "horizontal_resolution_m", "vertical_resolution_m"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j.at("warnings").is_array());
  EXPECT_EQ(j.at("sampling_time_s").get<double>(), 20.0);
}

}  // namespace
}  // namespace helix::acquire
