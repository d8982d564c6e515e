#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"

namespace helix::test {
namespace {

TEST(PlanCli, ThesisExampleAsJson) {
  const CliRun r =
      helixscan("plan --scanner-speed 460 --mirror-speed 90 --vertical-range 60 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("sampling_time_s").get<double>(), 20.0);
  EXPECT_EQ(j.at("recommended_sample_rate_hz").get<double>(), 10000.0);
  EXPECT_EQ(j.at("actual_sample_rate_hz").get<double>(), 10000.0);
  EXPECT_EQ(j.at("buffer_size_needed").get<int>(), 5000);
  EXPECT_EQ(j.at("buffer_size_thesis").get<int>(), 200000);
  EXPECT_TRUE(j.at("warnings").empty());
}

TEST(PlanCli, TextWarnsOfJumps) {
  const CliRun r = helixscan(
      "plan --scanner-speed 610 --mirror-speed 90 --vertical-range 60 --sample-rate 12000 "
      "--range 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("recommended 13000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("warning: sample rate 12048.19"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("resolution at 5 m"), std::string::npos) << r.out;
}

TEST(PlanCli, InvalidParametersExitTwoNamingTheFlag) {
  for (const std::string& args :
       {std::string("--mirror-speed 90 --vertical-range 60"),  // --scanner-speed missing
        std::string(
            "--scanner-speed 460 --mirror-speed 90 --vertical-range 60 --sample-rate 60000"),
        std::string("--scanner-speed 0 --mirror-speed 90 --vertical-range 60"),
        std::string("--scanner-speed 460 --mirror-speed 90 --vertical-range 60 --buffer-size 100"),
        std::string("--scanner-speed 460 --mirror-speed 90 --vertical-range 60 "
                    "--buffer-size 6000 --callback-threshold 7000")}) {
    const CliRun r = helixscan("plan " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("--"), std::string::npos) << r.err;
  }
  const CliRun r =
      helixscan("plan --scanner-speed 460 --mirror-speed 90 --vertical-range 60 --sample-rate 20");
  EXPECT_NE(r.err.find("--sample-rate"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[32, 50000] Hz"), std::string::npos) << r.err;
}

TEST(MeasureCli, ScannerSpeedOnTheVirtualRig) {
  const CliRun r = helixscan(
      "measure scanner-speed --device sim:flat-board --as-fast-as-possible --scanner-speed 500 "
      "--sample-rate 12000 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j.at("scanner_speed_deg_s").get<double>(), 500, 6);
  EXPECT_EQ(j.at("device").get<std::string>(), "sim:flat-board");
}

TEST(MeasureCli, TemperatureWaitWarmOnAColdRig) {
  const CliRun r = helixscan(
      "measure temperature --device sim:flat-board --as-fast-as-possible --powered 0 "
      "--wait-warm --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("reached").get<bool>());
  EXPECT_GT(j.at("waited_s").get<double>(), 600);
}

TEST(MeasureCli, BadReplayFileExitsThree) {
  const std::string dir = test_dir();
  std::ofstream(dir + "/junk.hxs", std::ios::binary) << "\x89HXS\r\n\x1a\n garbage";
  for (const std::string& file : {dir + "/junk.hxs", dir + "/missing.hxs"}) {
    const CliRun r = helixscan("measure mirror-speed --device replay:" + file);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  }
}

TEST(MeasureCli, WaitWarmOnlyForTemperature) {
  const CliRun r = helixscan("measure mirror-speed --device sim:flat-board --wait-warm");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--wait-warm"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace helix::test
