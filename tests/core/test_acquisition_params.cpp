#include <gtest/gtest.h>

#include "core/acquisition_params.hpp"

namespace helix {
namespace {

std::string message_of(const AcquisitionParams& p) {
  try {
    validate(p, default_rig_profile());
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    return e.what();
  }
  return "";
}

TEST(AcquisitionParams, MicrosecondRuleOf246) {
  // The thesis' own example: 101 samples/s → 9900 µs → 101.01 samples/s.
  EXPECT_EQ(sample_interval_us(101), 9900);
  EXPECT_NEAR(actual_sample_rate_hz(101), 101.0101, 1e-4);
  EXPECT_EQ(sample_interval_us(15000), 66);
  EXPECT_NEAR(actual_sample_rate_hz(15000), 15151.515, 1e-3);
  EXPECT_EQ(sample_interval_us(10000), 100);
  EXPECT_DOUBLE_EQ(actual_sample_rate_hz(10000), 10000);
  EXPECT_EQ(sample_interval_us(50000), 20);
  EXPECT_EQ(sample_interval_us(32), 31250);
}

TEST(AcquisitionParams, SamplingTimeFromVerticalRange) {
  // 60° of beam at 90 °/min of mirror: the mirror turns 30° → 20 s (2.4.10).
  EXPECT_DOUBLE_EQ(sampling_time_for_vertical_range_s(60, 90, default_rig_profile()), 20.0);
  RigProfile thesis_factor;
  thesis_factor.elevation_per_mirror_deg = 1.0;
  EXPECT_DOUBLE_EQ(sampling_time_for_vertical_range_s(60, 90, thesis_factor), 40.0);
}

TEST(AcquisitionParams, SamplingTimeRuleDerivesOnlyWhatWasNotGiven) {
  AcquisitionParams p;
  p.vertical_range_deg = 60;
  p.mirror_speed_deg_min = 90;
  p.sampling_time_s = 7;
  apply_sampling_time_rule(p, /*sampling_time_given=*/true, default_rig_profile(), "--x");
  EXPECT_DOUBLE_EQ(p.sampling_time_s, 7.0);  // given: stands, even if it sweeps another range
  apply_sampling_time_rule(p, false, default_rig_profile(), "--x");
  EXPECT_DOUBLE_EQ(p.sampling_time_s, 20.0);  // 60° of beam at 90 °/min (2.4.10)
  RigProfile thesis_factor;
  thesis_factor.elevation_per_mirror_deg = 1.0;
  apply_sampling_time_rule(p, false, thesis_factor, "--x");
  EXPECT_DOUBLE_EQ(p.sampling_time_s, 40.0);

  p.mirror_speed_deg_min = 0;
  try {
    apply_sampling_time_rule(p, false, default_rig_profile(), "sampling_time_s");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    const std::string m = e.what();
    EXPECT_NE(m.find("--mirror-speed"), std::string::npos) << m;
    EXPECT_NE(m.find("(or give sampling_time_s)"), std::string::npos) << m;
  }
  EXPECT_DOUBLE_EQ(p.sampling_time_s, 40.0);  // unchanged by the failed rule
  apply_sampling_time_rule(p, true, default_rig_profile(), "--x");  // given: no speed needed
}

TEST(AcquisitionParams, DefaultsAreValid) { EXPECT_EQ(message_of(AcquisitionParams{}), ""); }

TEST(AcquisitionParams, InvalidCombinationsNameTheParameter) {
  AcquisitionParams p;
  p.sample_rate_hz = 60000;
  EXPECT_NE(message_of(p).find("--sample-rate"), std::string::npos);
  p = {};
  p.sample_rate_hz = 20;
  EXPECT_NE(message_of(p).find("[32, 50000]"), std::string::npos);
  p = {};
  p.buffer_size_samples = 4999;
  EXPECT_NE(message_of(p).find("--buffer-size"), std::string::npos);
  p = {};
  p.buffer_size_samples = 5000;
  p.callback_threshold_samples = 5001;
  EXPECT_NE(message_of(p).find("--callback-threshold"), std::string::npos);
  p = {};
  p.min_range_m = 3;
  p.max_range_m = 3;
  EXPECT_NE(message_of(p).find("--min-range"), std::string::npos);
  p = {};
  p.sampling_time_s = -1;
  EXPECT_NE(message_of(p).find("sampling"), std::string::npos);
  p = {};
  p.max_range_m = 16;
  EXPECT_NE(message_of(p).find("--max-range"), std::string::npos);
}

TEST(AcquisitionParams, JsonUsesUnitCarryingKeys) {
  const auto j = to_json(AcquisitionParams{});
  for (const char* key : {"sample_rate_hz", "buffer_size_samples", "callback_threshold_samples",
                          "min_range_m", "max_range_m", "sampling_time_s", "vertical_range_deg",
                          "scanner_speed_deg_s", "mirror_speed_deg_min", "filter_enabled"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto p = acquisition_params_from_json(j, "mem");
  EXPECT_DOUBLE_EQ(p.sample_rate_hz, 10000);
}

}  // namespace
}  // namespace helix
