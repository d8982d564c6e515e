#include <gtest/gtest.h>

#include "app/report.hpp"

namespace helix::app {
using namespace helix::process;  // NOLINT: the stages these tests run

namespace {

TEST(Report, HasTheSchemaKeysOfSpec41WithTheirTypes) {
  std::vector<Sample> s(4);
  const std::uint32_t counts[] = {1, 2, 5, 6};  // one jump of 3 counts
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i].raw_e1 = counts[i];
    s[i].range_m = 1.5;
  }
  const auto pre = preprocess(s, default_rig_profile());
  const auto j = make_report({"scan.txt", "thesis-text", 4, 0, 0, std::nullopt},
                             default_rig_profile(), pre, {{"read", 1.5}, {"preprocess", 0.25}});
  EXPECT_EQ(j["schema"], "helixscan.report/1");
  EXPECT_EQ(j["input"]["path"], "scan.txt");
  EXPECT_EQ(j["input"]["format"], "thesis-text");
  EXPECT_EQ(j["input"]["samples"], 4);
  EXPECT_EQ(j["rig"]["profile"], "ar4000-helical");
  EXPECT_EQ(j["rig"]["azimuth_counts_per_rev"], 6152);
  EXPECT_EQ(j["rig"]["elevation_per_mirror_deg"], 2.0);
  const auto& p = j["preprocess"];
  EXPECT_EQ(p["jumps"], 1);
  EXPECT_EQ(p["max_jump_counts"], 3);
  ASSERT_TRUE(p["jump_positions"].is_array());
  EXPECT_EQ(p["jump_positions"][0], 2);
  EXPECT_EQ(p["averaged_from_samples"], 4);
  EXPECT_EQ(p["tours"], 1);
  EXPECT_EQ(p["points"], 4);
  EXPECT_DOUBLE_EQ(j["timing_ms"]["read"].get<double>(), 1.5);
  // Sections of stages that did not run are absent rather than faked.
  EXPECT_FALSE(j.contains("mesh"));
  EXPECT_FALSE(j.contains("noise"));
}

}  // namespace
}  // namespace helix::app
