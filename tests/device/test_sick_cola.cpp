// CoLa-B framing and the LMDscandata decoder, against every telegram of the shared TiM781S
// conversation and its decoded twin tim781s_scans.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/sensors/sick_cola_frame.hpp"
#include "io/sensors/sick_scan_telegram.hpp"
#include "device/sick/sick_spec.hpp"
#include "device/sick_fixture.hpp"
#include "core/error.hpp"

namespace helix::sick {
namespace {

using testing::kBeams;
using testing::kTelegrams;

std::vector<std::uint8_t> bytes(std::string_view s) { return {s.begin(), s.end()}; }

TEST(SickCola, FrameIsStxLengthPayloadXor) {
  const auto f = encode_frame("sRN LMPoutputRange");
  ASSERT_EQ(f.size(), 8u + 18u + 1u);
  EXPECT_EQ((std::vector<std::uint8_t>(f.begin(), f.begin() + 8)),
            (std::vector<std::uint8_t>{2, 2, 2, 2, 0, 0, 0, 18}));
  // The recorded request's checksum byte: 0x5e ('^').
  EXPECT_EQ(f.back(), 0x5e);
}

TEST(SickCola, DecoderCutsFramesFedByteByByte) {
  std::vector<std::uint8_t> stream = encode_frame("sRN A");
  const auto second = encode_frame("sRA A \x01");
  stream.insert(stream.end(), second.begin(), second.end());
  FrameDecoder d;
  std::vector<std::string> got;
  for (const std::uint8_t b : stream) {
    d.feed(std::span<const std::uint8_t>(&b, 1));
    for (FrameResult r = d.next(); r != FrameResult::need_more; r = d.next()) {
      ASSERT_EQ(r, FrameResult::frame);
      got.emplace_back(d.payload().begin(), d.payload().end());
    }
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], "sRN A");
  EXPECT_EQ(got[1], "sRA A \x01");
  EXPECT_EQ(d.pending_bytes(), 0u);
}

TEST(SickCola, ChecksumErrorSkipsOnlyThatFrame) {
  auto bad = encode_frame("sSN LMDscandata x");
  bad.back() ^= 1;
  const auto good = encode_frame("sRA B");
  FrameDecoder d;
  d.feed(bad);
  d.feed(good);
  EXPECT_EQ(d.next(), FrameResult::bad_checksum);
  ASSERT_EQ(d.next(), FrameResult::frame);
  EXPECT_EQ(std::string(d.payload().begin(), d.payload().end()), "sRA B");
  EXPECT_EQ(d.next(), FrameResult::need_more);
}

TEST(SickCola, GarbageBeforeStxIsSkippedAndTruncatedFrameWaits) {
  std::vector<std::uint8_t> s = bytes("noise");
  const auto f = encode_frame("sAN Run \x01");
  s.insert(s.end(), f.begin(), f.end() - 3);  // the last 3 bytes are still to come
  FrameDecoder d;
  d.feed(s);
  EXPECT_EQ(d.next(), FrameResult::bad_start);
  EXPECT_EQ(d.next(), FrameResult::need_more);
  EXPECT_EQ(d.pending_bytes(), f.size() - 3);
  d.feed(std::span<const std::uint8_t>(f.data() + f.size() - 3, 3));
  EXPECT_EQ(d.next(), FrameResult::frame);
}

TEST(SickCola, AbsurdLengthIsRefused) {
  FrameDecoder d(4096);
  d.feed(std::vector<std::uint8_t>{2, 2, 2, 2, 0x7f, 0, 0, 0});
  EXPECT_EQ(d.next(), FrameResult::too_long);
}

TEST(SickTelegram, EveryRecordedTelegramMatchesTheDecodedCsv) {
  HELIX_REQUIRE_SHARED(json, testing::kConversation);
  HELIX_REQUIRE_SHARED(csv, testing::kScansCsv);
  const auto conversation = testing::load_conversation(json);
  const auto scans = testing::read_scans_csv(csv);
  ASSERT_EQ(conversation.telegrams.size(), kTelegrams);
  ASSERT_EQ(scans.size(), kTelegrams);  // the same capture: one csv line per telegram
  ScanTelegram t;
  std::string why;
  for (std::size_t k = 0; k < kTelegrams; ++k) {
    SCOPED_TRACE("telegram " + std::to_string(k));
    ASSERT_TRUE(decode_scan_telegram(conversation.telegrams[k], t, why)) << why;
    const auto& c = scans[k];
    EXPECT_EQ(t.scan_counter, c.scan_counter);
    EXPECT_EQ(t.time_since_startup_us, c.device_time_us);
    EXPECT_EQ(t.scan_frequency_hz(), 15.0);
    // The telegram counter runs 20 behind the scan counter in this capture, one per telegram.
    EXPECT_EQ(static_cast<std::uint16_t>(t.scan_counter - t.telegram_counter), 20);
    const ScanChannel* dist = t.channel("DIST1");
    const ScanChannel* rssi = t.channel("RSSI1");
    ASSERT_NE(dist, nullptr);
    ASSERT_NE(rssi, nullptr);
    EXPECT_EQ(dist->bits, 16);
    EXPECT_EQ(dist->scale, 1.0f);
    EXPECT_EQ(dist->offset, 0.0f);
    EXPECT_EQ(dist->start_angle_1e4_deg, -450000);
    EXPECT_EQ(dist->step_1e4_deg, 3333);
    EXPECT_NEAR(dist->start_angle_deg(), c.start_deg, 1e-9);
    EXPECT_NEAR(dist->step_deg(), c.step_deg, 1e-9);
    ASSERT_EQ(dist->values.size(), kBeams);
    ASSERT_EQ(rssi->values.size(), kBeams);
    for (std::size_t i = 0; i < kBeams; ++i) {
      ASSERT_EQ(dist->values[i], c.ranges_mm[i]) << "beam " << i;
      ASSERT_EQ(rssi->values[i], c.intensities[i]) << "beam " << i;
    }
  }
  // Consecutive telegrams: counters +1, 1/15 s apart (within the scanner's clock jitter).
  ScanTelegram prev;
  ASSERT_TRUE(decode_scan_telegram(conversation.telegrams[0], prev, why));
  for (std::size_t k = 1; k < kTelegrams; ++k) {
    ASSERT_TRUE(decode_scan_telegram(conversation.telegrams[k], t, why));
    EXPECT_EQ(static_cast<std::uint16_t>(t.telegram_counter - prev.telegram_counter), 1);
    EXPECT_NEAR(static_cast<double>(t.time_since_startup_us - prev.time_since_startup_us),
                1e6 / 15.0, 500.0);
    prev = t;
  }
}

TEST(SickTelegram, EveryTruncationIsRefusedWithAReason) {
  HELIX_REQUIRE_SHARED(json, testing::kConversation);
  const auto conversation = testing::load_conversation(json);
  const auto& full = conversation.telegrams.front();
  ScanTelegram t;
  std::string why;
  // Cut anywhere before the end of the last channel's values: never decoded, never read past.
  const std::size_t channels_end = full.size() - 21;  // position, name, comment, time, event
  for (std::size_t n = 0; n < channels_end; n += 7) {
    why.clear();
    EXPECT_FALSE(decode_scan_telegram(std::span(full.data(), n), t, why)) << n;
    EXPECT_FALSE(why.empty());
  }
  EXPECT_TRUE(decode_scan_telegram(full, t, why));
}

TEST(SickTelegram, OtherCommandsAreNoScanTelegram) {
  ScanTelegram t;
  std::string why;
  const auto p = bytes("sSN LFErec \x01");
  EXPECT_FALSE(is_scan_telegram(p));
  EXPECT_FALSE(decode_scan_telegram(p, t, why));
  EXPECT_NE(why.find("LMDscandata"), std::string::npos);
}

TEST(SickSpec, HostPortAndOptions) {
  const SickSpec a = parse_sick_spec("192.168.0.1", RigProfile{});
  EXPECT_EQ(a.host, "192.168.0.1");
  EXPECT_EQ(a.port, 2112);
  const SickSpec b = parse_sick_spec("scanner:2111?timeout_ms=300&level=4&password=F4724744",
                                     RigProfile{});
  EXPECT_EQ(b.host, "scanner");
  EXPECT_EQ(b.port, 2111);
  EXPECT_EQ(b.timeout.count(), 300);
  EXPECT_EQ(b.access_level, 4);
  EXPECT_EQ(b.password_hash, 0xF4724744u);
  for (const char* bad : {"", ":2112", "h:0", "h:70000", "h:x", "h?timeout_ms=1", "h?colour=red",
                          "h?password=12"}) {
    try {
      parse_sick_spec(bad, RigProfile{});
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2) << bad;
    }
  }
}

}  // namespace
}  // namespace helix::sick
