// `helixscan acquire --device sick:127.0.0.1:PORT` against the emulator of the shared TiM781S
// conversation: every beam of every telegram recorded, a missing telegram as a gap record, a
// dropped connection as exit 4 with a valid recording, and the recording processed as a
// turntable scan.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_run.hpp"
#include "device/sick_fixture.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace helix {
namespace {

using nlohmann::json;
using sick::testing::kBeams;
using sick::testing::kTelegrams;
using test::CliRun;
using test::helixscan;

/// The last JSON line of the output: the summary.
json summary_of(const CliRun& r) {
  std::stringstream s(r.out);
  std::string line, last;
  while (std::getline(s, line))
    if (!line.empty() && line[0] == '{') last = line;
  return json::parse(last);
}

class SickCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string j = io::testing::shared_data(sick::testing::kConversation);
    const std::string csv = io::testing::shared_data(sick::testing::kScansCsv);
    if (j.empty() || csv.empty()) GTEST_SKIP() << "the shared TiM781S capture is absent";
    conversation_ = sick::testing::load_conversation(j);
    scans_ = sick::testing::read_scans_csv(csv);
    char t[32];
    std::snprintf(t, sizeof t, "%.4f", sick::testing::sampling_time_for_all_s(scans_));
    sampling_time_ = t;
  }
  CliRun acquire(const sick::testing::SickEmulator& emu, const std::string& out) {
    return helixscan("acquire --device " + emu.spec() + " -o " + out + " --sampling-time " +
                     sampling_time_ + " --mirror-speed 180 --json");
  }
  sick::testing::RecordedConversation conversation_;
  std::vector<sick::testing::CsvScan> scans_;
  std::string sampling_time_;
};

TEST_F(SickCli, AcquireRecordsEveryBeamOfEveryTelegram) {
  sick::testing::SickEmulator emu(conversation_);
  const std::string dir = test::test_dir();
  const CliRun r = acquire(emu, dir + "/tim.hxs");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(emu.telegrams_sent(), static_cast<int>(kTelegrams));
  const json s = summary_of(r);
  EXPECT_EQ(s.at("received"), kTelegrams * kBeams);
  EXPECT_EQ(s.at("written"), kTelegrams * kBeams);
  EXPECT_EQ(s.at("dropped"), 0);
  EXPECT_EQ(s.at("gaps"), 0);
  EXPECT_EQ(s.at("tours"), kTelegrams);  // one tour per scan of the fan

  const io::RecordingContents rec = io::read_recording(dir + "/tim.hxs");
  EXPECT_TRUE(rec.recovery.intact());
  EXPECT_EQ(rec.header.rig.name, "sick-turntable");
  EXPECT_EQ(rec.header.rig.geometry, "turntable");
  EXPECT_EQ(rec.header.device.name, emu.spec());
  ASSERT_EQ(rec.samples.size(), kTelegrams * kBeams);
  for (std::size_t k = 0; k < kTelegrams; k += 13)
    for (std::size_t i = 0; i < kBeams; i += 7)
      ASSERT_DOUBLE_EQ(rec.samples[k * kBeams + i].range_m, scans_[k].ranges_mm[i] * 1e-3);

  // The recording goes through the same preprocessing, grid and processing as the thesis' rig.
  const CliRun p = helixscan("process " + dir + "/tim.hxs -o " + dir + "/out");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  std::ifstream in(dir + "/out/report.json");
  const json report = json::parse(in);
  EXPECT_EQ(report.at("rig").at("profile"), "sick-turntable");
  EXPECT_EQ(report.at("preprocess").at("tours"), kTelegrams);
}

TEST_F(SickCli, AMissingTelegramIsAGapRecord) {
  sick::testing::EmulatorScript script;
  script.leave_out_at = 20;
  sick::testing::SickEmulator emu(conversation_, script);
  const std::string dir = test::test_dir();
  const CliRun r = acquire(emu, dir + "/gap.hxs");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = summary_of(r);
  EXPECT_EQ(s.at("received"), kTelegrams * kBeams);
  EXPECT_EQ(s.at("written"), (kTelegrams - 1) * kBeams);
  EXPECT_EQ(s.at("dropped"), kBeams);
  EXPECT_EQ(s.at("gaps"), 1);
  const io::RecordingContents rec = io::read_recording(dir + "/gap.hxs");
  ASSERT_EQ(rec.gaps.size(), 1u);
  EXPECT_EQ(rec.gaps[0], (io::Gap{20 * kBeams, kBeams}));
}

TEST_F(SickCli, ADroppedConnectionIsExit4WithAValidRecording) {
  sick::testing::EmulatorScript script;
  script.close_after = 50;
  sick::testing::SickEmulator emu(conversation_, script);
  const std::string dir = test::test_dir();
  const CliRun r = acquire(emu, dir + "/cut.hxs");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("connection ended"), std::string::npos) << r.err;
  const io::RecordingContents rec = io::read_recording(dir + "/cut.hxs");
  EXPECT_TRUE(rec.recovery.intact());
  EXPECT_EQ(rec.samples.size(), 50 * kBeams);
  const CliRun i = helixscan("inspect " + dir + "/cut.hxs --json");
  EXPECT_EQ(i.exit_code, 0) << i.err;
}

TEST_F(SickCli, MeasureTakesTheScannerToo) {
  sick::testing::SickEmulator emu(conversation_);
  const CliRun r = helixscan("measure max-range --device " + emu.spec() + " --window 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("device"), emu.spec());
  // The capture's farthest echo is 2.983 m; the measurement takes the first second of it.
  EXPECT_GT(j.at("max_range_m").get<double>(), 1.0);
  EXPECT_LE(j.at("max_range_m").get<double>(), 2.983);
  // The scanner reports no temperature: the warm-up check is refused, not guessed.
  sick::testing::SickEmulator again(conversation_);
  const CliRun t = helixscan("measure temperature --device " + again.spec());
  EXPECT_EQ(t.exit_code, 4) << t.err;
  EXPECT_NE(t.err.find("no sensor temperature"), std::string::npos) << t.err;
}

TEST_F(SickCli, NoScannerIsExit4AndNoRecording) {
  int port = 0;
  {
    sick::testing::SickEmulator emu(sick::testing::RecordedConversation{});
    port = emu.port();
  }
  const std::string dir = test::test_dir();
  const CliRun r = helixscan("acquire --device sick:127.0.0.1:" + std::to_string(port) + " -o " +
                             dir + "/none.hxs --sampling-time 1");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("cannot connect"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.hxs"));
}

}  // namespace
}  // namespace helix
