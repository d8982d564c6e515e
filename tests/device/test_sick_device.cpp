// The sick: driver against the emulator built from the shared TiM781S conversation: the whole
// stream as samples, and each failure a scanner or network can produce.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "device/sick/sick_device.hpp"
#include "device/sick_fixture.hpp"

namespace helix::sick {
namespace {

using namespace std::chrono_literals;
using testing::kBeams;
using testing::kTelegrams;

struct Fixture {
  testing::RecordedConversation conversation;
  std::vector<testing::CsvScan> scans;
};

AcquisitionParams params_for_all(const std::vector<testing::CsvScan>& scans) {
  AcquisitionParams p;
  p.sampling_time_s = testing::sampling_time_for_all_s(scans);
  p.mirror_speed_deg_min = 360.0;  // the turntable: 6 °/s
  p.filter_enabled = false;
  return p;
}

struct Drained {
  std::vector<Sample> samples;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> gaps;  // stream index, count
  std::uint64_t next_index = 0;
  std::string error;  // what read() threw, if it did
};

/// Reads the device until it finishes or throws; checks the stream indices run on.
Drained drain(SickDevice& dev) {
  Drained d;
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  try {
    while (std::chrono::steady_clock::now() < deadline) {
      SampleBlock b;
      if (!dev.read(b, 100ms)) {
        if (dev.status().finished) break;
        continue;
      }
      EXPECT_EQ(b.first_index, d.next_index + b.lost_before);
      if (b.lost_before > 0) d.gaps.emplace_back(d.next_index, b.lost_before);
      d.samples.insert(d.samples.end(), b.samples.begin(), b.samples.end());
      d.next_index = b.first_index + b.samples.size();
    }
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    d.error = e.what();
  }
  return d;
}

class SickDeviceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string json = io::testing::shared_data(testing::kConversation);
    const std::string csv = io::testing::shared_data(testing::kScansCsv);
    if (json.empty() || csv.empty()) GTEST_SKIP() << "the shared TiM781S capture is absent";
    conversation_ = testing::load_conversation(json);
    scans_ = testing::read_scans_csv(csv);
  }
  std::unique_ptr<SickDevice> device(const testing::SickEmulator& emu,
                                     const std::string& options = "") {
    return std::make_unique<SickDevice>(parse_sick_spec(
        emu.spec(options).substr(5), resolve_rig_profile("sick-turntable")));
  }
  testing::RecordedConversation conversation_;
  std::vector<testing::CsvScan> scans_;
};

TEST_F(SickDeviceTest, EveryBeamOfEveryTelegramBecomesASample) {
  testing::SickEmulator emu(conversation_);
  auto dev = device(emu);
  dev->open();
  const ScannerInfo& info = dev->info();
  EXPECT_TRUE(info.logged_in);
  EXPECT_EQ(info.firmware_version, "V3.13");
  ASSERT_TRUE(info.has_output_range);
  EXPECT_NEAR(info.output_step_deg, 0.3333, 1e-9);
  EXPECT_NEAR(info.output_start_deg, -45.0, 1e-9);
  EXPECT_NEAR(info.output_stop_deg, 225.0, 1e-9);
  // The recording has no DeviceIdent: the emulator refuses it, as an older scanner would.
  EXPECT_TRUE(info.device_ident.empty());
  ASSERT_EQ(info.refused.size(), 1u);
  EXPECT_NE(info.refused[0].find("DeviceIdent"), std::string::npos);

  dev->configure(params_for_all(scans_));
  dev->start();
  const Drained d = drain(*dev);
  EXPECT_EQ(d.error, "");
  EXPECT_TRUE(d.gaps.empty());
  ASSERT_EQ(d.samples.size(), kTelegrams * kBeams);
  EXPECT_EQ(dev->counters().telegrams, kTelegrams);
  EXPECT_EQ(dev->status().lost_samples, 0u);
  for (std::size_t k = 0; k < kTelegrams; ++k) {
    const double t0_s = static_cast<double>(scans_[k].device_time_us - scans_[0].device_time_us) * 1e-6;
    for (std::size_t i = 0; i < kBeams; ++i) {
      const Sample& s = d.samples[k * kBeams + i];
      const unsigned mm = scans_[k].ranges_mm[i];
      ASSERT_DOUBLE_EQ(s.range_m, mm * 1e-3) << k << " " << i;
      ASSERT_EQ((s.status & sample_status::kWeakSignal) != 0, mm == 0);
      // Beam i of every scan is count i + 1: the profile's index is the first beam.
      ASSERT_EQ(s.raw_e1, i + 1);
      ASSERT_EQ(s.amplitude, std::min(255L, std::lround(scans_[k].intensities[i] / 256.0)));
      // Beams 1/3° apart, the mirror at 15 turns/s: 61.7 µs apart.
      const double t_s = t0_s + static_cast<double>(i) * (0.3333 / 360.0 / 15.0);
      ASSERT_NEAR(static_cast<double>(s.time_ns) * 1e-9, t_s, 1e-9);
      // The turntable at 6 °/s.
      ASSERT_NEAR(s.e2_deg, 6.0 * t_s, 1e-9);
    }
  }
  dev->stop();
  dev->close();
  // The driver asked for the stream and stopped it again.
  const auto req = emu.requests();
  EXPECT_EQ(std::count(req.begin(), req.end(), "sEN LMDscandata"), 2);
  EXPECT_EQ(req.front(), "sMN SetAccessMode");
}

TEST_F(SickDeviceTest, RefusedQueriesAreNotFatal) {
  testing::EmulatorScript script;
  script.refuse = {"SetAccessMode", "FirmwareVersion", "LMPoutputRange"};
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  EXPECT_FALSE(dev->info().logged_in);
  EXPECT_FALSE(dev->info().has_output_range);
  EXPECT_EQ(dev->info().refused.size(), 4u);  // and DeviceIdent
  for (const auto& r : dev->info().refused) EXPECT_NE(r.find("sFA"), std::string::npos) << r;
  dev->configure(params_for_all(scans_));
  dev->start();
  EXPECT_EQ(drain(*dev).samples.size(), kTelegrams * kBeams);
}

TEST_F(SickDeviceTest, RefusedScanDataIsFatalAtStart) {
  testing::EmulatorScript script;
  script.refuse = {"LMDscandata"};
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  try {
    dev->start();
    FAIL() << "started without scan data";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    EXPECT_NE(std::string(e.what()).find("sEN LMDscandata"), std::string::npos) << e.what();
  }
}

TEST_F(SickDeviceTest, AnUnknownAnswerIsNotFatal) {
  testing::EmulatorScript script;
  const std::string other("sRA SCdevicestate \x00\x1f", 20);
  script.replace_answer["FirmwareVersion"] = {other.begin(), other.end()};
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  EXPECT_TRUE(dev->info().firmware_version.empty());
  bool named = false;
  for (const auto& r : dev->info().refused)
    named = named || (r.find("FirmwareVersion") != std::string::npos &&
                      r.find("SCdevicestate") != std::string::npos);
  EXPECT_TRUE(named);
  EXPECT_TRUE(dev->info().has_output_range);  // the conversation goes on after it
}

TEST_F(SickDeviceTest, AnOutputRangeThatDoesNotFitTheRigIsRefused) {
  testing::SickEmulator emu(conversation_);
  RigProfile rig = resolve_rig_profile("sick-turntable");
  rig.azimuth_span_deg = 0.25 * rig.azimuth_counts_per_rev;  // 0.25° beams
  SickDevice dev(parse_sick_spec(emu.spec().substr(5), rig));
  try {
    dev.open();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    EXPECT_NE(std::string(e.what()).find("0.333300°"), std::string::npos) << e.what();
  }
}

TEST_F(SickDeviceTest, AFanWiderThanTheRigEndsTheStream) {
  // A profile of 600 beams: the scanner's 811 do not fit; refused at the first telegram (the
  // scanner's own output range is refused, so open cannot tell).
  testing::EmulatorScript script;
  script.refuse = {"LMPoutputRange"};
  testing::SickEmulator emu(conversation_, script);
  RigProfile rig = resolve_rig_profile("sick-turntable");
  rig.azimuth_counts_per_rev = 600;
  rig.azimuth_span_deg = 200.0;
  SickDevice dev(parse_sick_spec(emu.spec().substr(5), rig));
  dev.open();
  dev.configure(params_for_all(scans_));
  dev.start();
  const Drained d = drain(dev);
  EXPECT_NE(d.error.find("811 beams"), std::string::npos) << d.error;
  EXPECT_TRUE(d.samples.empty());
}

TEST_F(SickDeviceTest, ChecksumErrorLosesThatTelegramAsAGap) {
  testing::EmulatorScript script;
  script.corrupt_checksum_at = 10;
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  dev->start();
  const Drained d = drain(*dev);
  EXPECT_EQ(d.error, "");
  EXPECT_EQ(dev->counters().checksum_errors, 1u);
  ASSERT_EQ(d.gaps.size(), 1u);
  EXPECT_EQ(d.gaps[0], std::make_pair(std::uint64_t{10 * kBeams}, std::uint64_t{kBeams}));
  EXPECT_EQ(d.samples.size(), (kTelegrams - 1) * kBeams);
  // The telegram after the gap is the recorded 12th.
  EXPECT_DOUBLE_EQ(d.samples[10 * kBeams].range_m, scans_[11].ranges_mm[0] * 1e-3);
}

TEST_F(SickDeviceTest, AMissingTelegramCounterIsAGapOfItsBeams) {
  testing::EmulatorScript script;
  script.leave_out_at = 20;
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  dev->start();
  const Drained d = drain(*dev);
  EXPECT_EQ(d.error, "");
  EXPECT_EQ(dev->counters().lost_telegrams, 1u);
  ASSERT_EQ(d.gaps.size(), 1u);
  EXPECT_EQ(d.gaps[0], std::make_pair(std::uint64_t{20 * kBeams}, std::uint64_t{kBeams}));
  EXPECT_EQ(dev->status().lost_samples, kBeams);
  EXPECT_EQ(d.next_index, kTelegrams * kBeams);
}

TEST_F(SickDeviceTest, ATruncatedFrameEndsTheStreamWithAnError) {
  testing::EmulatorScript script;
  script.truncate_at = 30;
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  dev->start();
  const Drained d = drain(*dev);
  EXPECT_NE(d.error.find("inside a frame"), std::string::npos) << d.error;
  EXPECT_EQ(d.samples.size(), 30 * kBeams);  // everything before it is handed over
}

TEST_F(SickDeviceTest, ADroppedConnectionEndsTheStreamWithAnError) {
  testing::EmulatorScript script;
  script.close_after = 50;
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  dev->start();
  const Drained d = drain(*dev);
  EXPECT_NE(d.error.find("connection ended"), std::string::npos) << d.error;
  EXPECT_EQ(d.samples.size(), 50 * kBeams);
}

TEST_F(SickDeviceTest, AStalledStreamTimesOut) {
  testing::EmulatorScript script;
  script.stall_after = 5;
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu, "timeout_ms=300");
  dev->open();
  dev->configure(params_for_all(scans_));
  const auto t0 = std::chrono::steady_clock::now();
  dev->start();
  const Drained d = drain(*dev);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(d.error.find("no scan telegram for 300 ms"), std::string::npos) << d.error;
  EXPECT_EQ(d.samples.size(), 5 * kBeams);
  EXPECT_LT(waited_s, 5.0);
}

TEST_F(SickDeviceTest, StopEndsTheStreamEarlyAndKeepsWhatCame) {
  testing::EmulatorScript script;
  script.stall_after = 3;  // as if the scanner were slow: nothing more comes before the stop
  testing::SickEmulator emu(conversation_, script);
  auto dev = device(emu);
  dev->open();
  dev->configure(params_for_all(scans_));
  dev->start();
  while (emu.telegrams_sent() < 3) std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(100ms);
  dev->stop();
  const Drained d = drain(*dev);
  EXPECT_EQ(d.error, "");
  EXPECT_EQ(d.samples.size(), 3 * kBeams);
  EXPECT_TRUE(dev->status().finished);
}

TEST(SickDeviceNoScanner, ConnectionRefusedIsADeviceError) {
  // A port nobody listens on: bind one, learn its number, close it.
  testing::RecordedConversation none;
  int port = 0;
  {
    testing::SickEmulator emu(none);
    port = emu.port();
  }
  SickDevice dev(parse_sick_spec("127.0.0.1:" + std::to_string(port), RigProfile{}));
  try {
    dev.open();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    EXPECT_NE(std::string(e.what()).find("cannot connect"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace helix::sick
