#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "device/sim/scene/truth.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace helix {
namespace {

using test::CliRun;
using test::helixscan;
using test::slurp;

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "simulate-" + name;
}

TEST(Simulate, RecordsAScanWithTruthAndSummary) {
  const std::string hxs = temp("flat.hxs"), truth = temp("flat.truth");
  const CliRun r = helixscan("simulate --scene flat-board --sampling-time 1 -o " + hxs +
                             " --truth " + truth + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"received", "written", "dropped", "gaps", "jumps", "tours",
                          "actual_sample_rate_hz", "output"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("received"), 10000);
  EXPECT_EQ(j.at("written"), 10000);
  EXPECT_EQ(j.at("dropped"), 0);
  EXPECT_EQ(j.at("gaps"), 0);
  EXPECT_EQ(j.at("jumps"), 0);  // 10000 samples/s at 460 °/s: no jumps (Table 2.6)
  EXPECT_EQ(j.at("output"), hxs);
  const io::RecordingContents rec = io::read_recording(hxs);
  EXPECT_EQ(rec.samples.size(), 10000u);
  EXPECT_TRUE(rec.recovery.intact());
  EXPECT_EQ(rec.header.device.name, "sim:flat-board");
  EXPECT_EQ(rec.header.device.properties.at("seed"), "1");
  EXPECT_DOUBLE_EQ(rec.header.acquisition.sampling_time_s, 1.0);
  const sim::TruthFile t = sim::read_truth(truth);
  EXPECT_EQ(t.samples.size(), rec.samples.size());
  EXPECT_EQ(t.scene_name, "flat-board");
}

TEST(Simulate, SameSeedSameFile) {
  const std::string a = temp("a.hxs"), b = temp("b.hxs"), c = temp("c.hxs");
  const std::string common = "simulate --scene cylinder --sampling-time 0.5 --sample-rate 20000";
  ASSERT_EQ(helixscan(common + " --seed 5 -o " + a).exit_code, 0);
  ASSERT_EQ(helixscan(common + " --seed 5 -o " + b).exit_code, 0);
  ASSERT_EQ(helixscan(common + " --seed 6 -o " + c).exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_NE(slurp(a), slurp(c));
}

TEST(Simulate, ThesisTextByExtension) {
  const std::string txt = temp("board.txt");
  const CliRun r = helixscan("simulate --scene flat-board --sampling-time 0.2 -o " + txt);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(txt);
  std::string line;
  std::getline(in, line);
  EXPECT_NE(line.find("RawE1"), std::string::npos);  // the header line
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 2000);
}

TEST(Simulate, SamplingTimeFollowsFromTheVerticalRange) {
  // 30° of beam at 90 °/min: the mirror turns 15° → 10 s (2.4.10).
  const CliRun r =
      helixscan("simulate --scene flat-board --vertical-range 30 --sample-rate 1000 -o " +
                temp("vr.hxs") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("sampling_time_s").get<double>(), 10.0);
  EXPECT_EQ(j.at("received"), 10000);
}

TEST(Simulate, SlowConsumerDropsAreCountedAndRecordedAsGaps) {
  const std::string hxs = temp("slow.hxs");
  const CliRun r = helixscan(
      "simulate --scene flat-board --sampling-time 2 --sample-rate 20000 --buffer-size 5000 "
      "--consumer-rate 8000 -o " +
      hxs + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto received = j.at("received").get<std::uint64_t>(),
             dropped = j.at("dropped").get<std::uint64_t>();
  EXPECT_GT(dropped, 0u);
  EXPECT_GT(j.at("gaps").get<std::uint64_t>(), 0u);
  EXPECT_EQ(received + dropped, 40000u);
  const io::RecordingContents rec = io::read_recording(hxs);
  EXPECT_EQ(rec.samples.size(), received);
  EXPECT_EQ(rec.lost_samples(), dropped);
}

TEST(Simulate, RunsThroughTheAcquisitionEngine) {
  // The engine's statistics are in the summary: one loop for simulate, demo and acquire.
  const std::string hxs = temp("engine.hxs");
  const CliRun r =
      helixscan("simulate --scene two-objects --sampling-time 1 -o " + hxs + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("stop_reason"), "completed");
  EXPECT_TRUE(j.at("ok").get<bool>());
  EXPECT_TRUE(j.at("clean_close").get<bool>());
  EXPECT_TRUE(j.at("accounted").get<bool>());
  EXPECT_EQ(j.at("received"), j.at("written"));
  EXPECT_EQ(j.at("stream_received"), j.at("written"));
  EXPECT_EQ(j.at("written"), 10000);
  EXPECT_EQ(j.at("dropped"), 0);
  EXPECT_EQ(j.at("engine_dropped"), 0);  // as fast as possible the engine waits, never drops
  EXPECT_EQ(j.at("device_lost"), 0);
  EXPECT_EQ(j.at("unwritten"), 0);
  EXPECT_EQ(j.at("bytes").get<std::uint64_t>(), slurp(hxs).size());
  // No start time in the header: the same seed gives the same file.
  EXPECT_EQ(io::read_recording(hxs).header.start_time_utc, "");
}

TEST(Simulate, SlowConsumerLossesAreTheDevicesInTheEngineStatistics) {
  const CliRun r = helixscan(
      "simulate --scene flat-board --sampling-time 2 --sample-rate 20000 --buffer-size 5000 "
      "--consumer-rate 8000 -o " +
      temp("slow-engine.hxs") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j.at("device_lost").get<std::uint64_t>(), 0u);
  EXPECT_EQ(j.at("device_lost"), j.at("dropped"));
  EXPECT_EQ(j.at("engine_dropped"), 0);
  EXPECT_EQ(j.at("stream_received").get<std::uint64_t>(), 40000u);
  EXPECT_TRUE(j.at("accounted").get<bool>());
}

TEST(Simulate, InvalidParametersExitTwoNamingTheFlag) {
  CliRun r = helixscan("simulate --scene flat-board --sample-rate 60000 -o " + temp("x.hxs"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sample-rate"), std::string::npos) << r.err;
  r = helixscan("simulate --scene flat-board --buffer-size 6000 --callback-threshold 7000 -o " +
                temp("x.hxs"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--callback-threshold"), std::string::npos) << r.err;
  r = helixscan("simulate --scene flat-board -o " + temp("x.ply"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  r = helixscan("simulate --scene flat-board --mirror-speed 0 -o " + temp("x.hxs"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mirror-speed"), std::string::npos) << r.err;
  r = helixscan("simulate --scene no-such-scene -o " + temp("x.hxs"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no-such-scene"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace helix
