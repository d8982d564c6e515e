// sick_scan_xd's .pcapng.json export of a CoLa-B conversation read as an organized scan: the shared
// TiM781S capture gives exactly the grid of its decoded CSV; damaged exports are errors naming
// the segment.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/format_detect.hpp"
#include "io/io_test_util.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/sensors/sick_cola_frame.hpp"
#include "io/sensors/sick_pcapng_json_reader.hpp"
#include "io/sensors/sick_csv_reader.hpp"
#include "shared_data.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

constexpr const char* kCapture = "sick-tim781s/20210125-tim781s-scandata.pcapng.json";
constexpr const char* kCsv = "sick-tim781s/tim781s_scans.csv";

/// An sSN LMDscandata payload: one DIST1 (and RSSI1) channel of `values`, start −45°, 1/3°.
std::vector<std::uint8_t> telegram(std::uint16_t counter, const std::vector<std::uint16_t>& values,
                                   std::int32_t start_1e4_deg = -450000) {
  std::vector<std::uint8_t> p;
  const auto put = [&p](std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) p.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const std::string head = "sSN LMDscandata ";
  p.assign(head.begin(), head.end());
  put(1, 2), put(1, 2), put(0x0119fd06, 4), put(0, 2);          // version, device, serial, status
  put(counter, 2), put(counter + 20u, 2), put(1000u * counter, 4), put(1000u * counter + 7, 4);
  put(0, 2), put(0, 2), put(0, 2), put(1500, 4), put(162, 4), put(0, 2);  // …, no encoders
  put(2, 2);  // two 16-bit channels
  for (const char* name : {"DIST1", "RSSI1"}) {
    p.insert(p.end(), name, name + 5);
    put(0x3f800000, 4), put(0, 4);  // scale 1.0f, offset 0.0f
    put(static_cast<std::uint32_t>(start_1e4_deg), 4), put(3333, 2), put(values.size(), 2);
    for (const std::uint16_t v : values) put(std::string(name) == "DIST1" ? v : v * 10u, 2);
  }
  put(0, 2), put(0, 2), put(0, 2), put(0, 2), put(0, 2), put(0, 2);  // no 8-bit, pos, name, …
  return p;
}

std::string hex(const std::vector<std::uint8_t>& bytes) {
  std::string s;
  char b[4];
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::snprintf(b, sizeof b, i == 0 ? "%02x" : ":%02x", bytes[i]);
    s += b;
  }
  return s;
}

/// An export of these frames, one segment each.
std::string export_of(const std::vector<std::vector<std::uint8_t>>& frames) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& f : frames)
    list.push_back({{"_source", {{"layers", {{"tcp", {{"tcp.payload", hex(f)}}}}}}}});
  return list.dump(1);
}

std::vector<std::uint8_t> frame(const std::vector<std::uint8_t>& payload) {
  return sick::encode_frame(payload);
}

TEST(SickPcapngJson, TheSharedCaptureIsTheGridOfItsDecodedCsv) {
  HELIX_REQUIRE_SHARED(capture, kCapture);
  HELIX_REQUIRE_SHARED(csv, kCsv);
  EXPECT_EQ(detect_organized_format(capture), OrganizedFormat::sick_pcapng_json);
  EXPECT_EQ(detect_format(capture), FileFormat::organized);
  const Grid a = read_organized_scan(capture);
  const Grid b = read_sick_csv(csv);
  ASSERT_EQ(a.rows(), 140u);
  ASSERT_EQ(a.cols(), 811u);
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  EXPECT_EQ(a.col_step_rad(), b.col_step_rad());
  EXPECT_EQ(a.channel_names(), b.channel_names());
  for (const std::string_view c :
       {channel::kRangeM, channel::kQ1Rad, channel::kXM, channel::kYM, channel::kZM}) {
    const auto x = a.get<double>(c), y = b.get<double>(c);
    ASSERT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << c;
  }
  const auto aa = a.get<float>(channel::kAmplitude), ba = b.get<float>(channel::kAmplitude);
  EXPECT_TRUE(std::equal(aa.begin(), aa.end(), ba.begin(), ba.end()));
  const auto av = a.get<std::uint8_t>(channel::kValid), bv = b.get<std::uint8_t>(channel::kValid);
  EXPECT_TRUE(std::equal(av.begin(), av.end(), bv.begin(), bv.end()));
}

TEST(SickPcapngJson, RequestsAndAnswersArePassedOver) {
  const std::string request = "sRN LMPoutputRange";
  const std::string text = export_of({frame({request.begin(), request.end()}),
                                      frame(telegram(1, {1000, 0, 2000})),
                                      frame(telegram(2, {1100, 1200, 1300}))});
  EXPECT_TRUE(looks_like_sick_pcapng_json(text));
  const Grid g = read_sick_pcapng_json_bytes(text, "x.pcapng.json");
  ASSERT_EQ(g.rows(), 2u);
  ASSERT_EQ(g.cols(), 3u);
  const auto r = g.get<double>(channel::kRangeM);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_EQ(r[1], 0.0);  // no echo
  EXPECT_DOUBLE_EQ(r[5], 1.3);
  EXPECT_EQ(g.get<std::uint8_t>(channel::kValid)[1], 0);
}

TEST(SickPcapngJson, OtherJsonIsNotTakenForIt) {
  EXPECT_FALSE(looks_like_sick_pcapng_json("{\"_source\": {}}"));
  EXPECT_FALSE(looks_like_sick_pcapng_json("[{\"name\": \"tcp.payload\"}]"));
  EXPECT_FALSE(looks_like_sick_pcapng_json("ply\n"));
}

TEST(SickPcapngJson, DamageIsAnErrorNamingTheSegment) {
  auto bad_sum = frame(telegram(1, {1000, 1000}));
  bad_sum.back() ^= 1;
  expect_error([&] { read_sick_pcapng_json_bytes(export_of({frame(telegram(0, {5, 5})), bad_sum}), "c"); },
               ErrorKind::input, {"c: segment 1", "checksum"});
  auto cut = frame(telegram(1, {1000, 1000}));
  cut.resize(cut.size() - 4);
  expect_error([&] { read_sick_pcapng_json_bytes(export_of({cut}), "c"); }, ErrorKind::input,
               {"ends inside a CoLa-B frame"});
  auto short_telegram = telegram(1, {1000, 1000});
  short_telegram.resize(60);
  expect_error([&] { read_sick_pcapng_json_bytes(export_of({frame(short_telegram)}), "c"); },
               ErrorKind::input, {"c: segment 0", "telegram ends"});
  expect_error([&] {
    read_sick_pcapng_json_bytes(
        export_of({frame(telegram(1, {1, 2})), frame(telegram(2, {1, 2}, -400000))}), "c");
  }, ErrorKind::input, {"c: segment 1", "geometry"});
  const std::string request = "sRN FirmwareVersion";
  expect_error([&] { read_sick_pcapng_json_bytes(export_of({frame({request.begin(), request.end()})}), "c"); },
               ErrorKind::input, {"no sSN LMDscandata"});
  expect_error([&] {
    read_sick_pcapng_json_bytes(R"([{"_source": {"layers": {"tcp": {"tcp.payload": "02:0x"}}}}])", "c");
  }, ErrorKind::input, {"c: segment 0", "hex"});
  expect_error([&] { read_sick_pcapng_json_bytes("[{\"_source\": 1}]", "c"); }, ErrorKind::input,
               {"c: segment 0", "tcp.payload"});
  expect_error([&] { read_sick_pcapng_json_bytes("[{", "c"); }, ErrorKind::input,
               {"c:byte", "JSON"});
}

}  // namespace
}  // namespace helix::io
