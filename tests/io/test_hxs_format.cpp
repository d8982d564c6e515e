#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/hxs_fixture.hpp"
#include "io/hxs/hxs_format.hpp"

namespace helix::io {
namespace {

using Bytes = std::array<unsigned char, hxs::kSampleRecordBytes>;

/// Bitwise equality, so NaN payloads and -0.0 count too.
void expect_same_bits(const Sample& a, const Sample& b) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.range_m), std::bit_cast<std::uint64_t>(b.range_m));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.e2_deg), std::bit_cast<std::uint64_t>(b.e2_deg));
  EXPECT_EQ(a.time_ns, b.time_ns);
  EXPECT_EQ(a.raw_e1, b.raw_e1);
  EXPECT_EQ(a.raw_e2, b.raw_e2);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(a.temperature_c),
            std::bit_cast<std::uint32_t>(b.temperature_c));
  EXPECT_EQ(a.amplitude, b.amplitude);
  EXPECT_EQ(a.ambient, b.ambient);
  EXPECT_EQ(a.status, b.status);
}

TEST(HxsFormat, SampleRecordIsTheDocumentedLittleEndianLayout) {
  Sample s;
  s.range_m = 1.0;  // 0x3FF0000000000000
  s.e2_deg = -2.0;  // 0xC000000000000000
  s.time_ns = 0x0102030405060708;
  s.raw_e1 = 0x11223344;
  s.raw_e2 = 0x55667788;
  s.temperature_c = 1.0f;  // 0x3F800000
  s.amplitude = 0xA1;
  s.ambient = 0xB2;
  s.status = 0xBEEF;
  Bytes b{};
  hxs::encode_sample(s, b.data());
  const Bytes want = {0,    0,    0,    0,    0, 0, 0xF0, 0x3F,  // range_m f64 @0
                      0,    0,    0,    0,    0, 0, 0,    0xC0,  // e2_deg f64 @8
                      8,    7,    6,    5,    4, 3, 2,    1,     // time_ns i64 @16
                      0x44, 0x33, 0x22, 0x11,                    // raw_e1 u32 @24
                      0x88, 0x77, 0x66, 0x55,                    // raw_e2 u32 @28
                      0,    0,    0x80, 0x3F,                    // temperature_c f32 @32
                      0xA1, 0xB2,                                // amplitude, ambient @36, @37
                      0xEF, 0xBE};                               // status u16 @38
  EXPECT_EQ(b, want);
  expect_same_bits(hxs::decode_sample(b.data()), s);
}

TEST(HxsFormat, SampleRoundTripKeepsExtremeValues) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<Sample> cases(6);
  cases[0] = {};  // all zero
  cases[1] = {std::numeric_limits<double>::max(),
              -kInf,
              std::numeric_limits<std::int64_t>::max(),
              std::numeric_limits<std::uint32_t>::max(),
              std::numeric_limits<std::uint32_t>::max(),
              std::numeric_limits<float>::max(),
              255,
              255,
              0xFFFF};
  cases[2] = {-0.0,
              std::numeric_limits<double>::denorm_min(),
              std::numeric_limits<std::int64_t>::min(),
              0,
              1,
              -std::numeric_limits<float>::infinity(),
              0,
              0,
              0};
  cases[3] = {std::bit_cast<double>(0x7FF8DEADBEEF0001ull),
              kInf,
              -1,
              6152,
              4219999,
              std::bit_cast<float>(0x7FC01234u),
              1,
              254,
              0x8001};
  cases[4] = {std::numeric_limits<double>::lowest(),
              std::numeric_limits<double>::min(),
              1,
              1,
              0,
              std::numeric_limits<float>::denorm_min(),
              128,
              127,
              0x0300};
  cases[5] = test::make_samples(1, 99)[0];
  for (const Sample& s : cases) {
    Bytes b{};
    hxs::encode_sample(s, b.data());
    expect_same_bits(hxs::decode_sample(b.data()), s);
  }
}

TEST(HxsFormat, ChunkHeaderLayoutAndBothCrcs) {
  std::array<unsigned char, 8> payload{};
  le::put_u64(payload.data(), 1234);
  hxs::ChunkHeader h;
  h.kind = hxs::ChunkKind::gap;
  h.payload_bytes = 8;
  h.first_index = 0x0102030405060708;
  hxs::seal_chunk(h, payload.data());
  std::array<unsigned char, hxs::kChunkHeaderBytes> b{};
  hxs::encode_chunk_header(h, b.data());
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "HXCK");
  EXPECT_EQ(le::get_u16(b.data() + 4), 2);
  EXPECT_EQ(le::get_u16(b.data() + 6), 0);
  EXPECT_EQ(le::get_u32(b.data() + 8), 8u);
  EXPECT_EQ(le::get_u32(b.data() + 12), 0u);
  EXPECT_EQ(b[16], 0x08);
  EXPECT_EQ(b[23], 0x01);
  // The chunk CRC is plain zlib CRC-32 over header bytes 0..23 then the payload.
  uLong want = ::crc32(0, b.data(), 24);
  want = ::crc32(want, payload.data(), 8);
  EXPECT_EQ(le::get_u32(b.data() + 24), static_cast<std::uint32_t>(want));
  EXPECT_EQ(le::get_u32(b.data() + 28), static_cast<std::uint32_t>(::crc32(0, b.data(), 28)));

  hxs::ChunkHeader back;
  ASSERT_EQ(hxs::decode_chunk_header(b.data(), back), hxs::HeaderCheck::ok);
  EXPECT_EQ(back.kind, h.kind);
  EXPECT_EQ(back.first_index, h.first_index);
  EXPECT_TRUE(hxs::chunk_crc_matches(b.data(), payload.data(), 8, back.chunk_crc));
  payload[3] ^= 0x10;
  EXPECT_FALSE(hxs::chunk_crc_matches(b.data(), payload.data(), 8, back.chunk_crc));

  auto flipped = b;
  flipped[9] ^= 0x01;
  EXPECT_EQ(hxs::decode_chunk_header(flipped.data(), back), hxs::HeaderCheck::bad_crc);
  flipped = b;
  flipped[1] = 'Y';
  EXPECT_EQ(hxs::decode_chunk_header(flipped.data(), back), hxs::HeaderCheck::bad_sync);
}

TEST(HxsFormat, CrcIsTheStandardCrc32) {
  const std::string check = "123456789";  // the catalogue check value of CRC-32 (docs/formats.md)
  EXPECT_EQ(hxs::crc32(0, reinterpret_cast<const unsigned char*>(check.data()), check.size()),
            0xCBF43926u);
  // Continuing a CRC over a split input gives the same value.
  const auto* p = reinterpret_cast<const unsigned char*>(check.data());
  EXPECT_EQ(hxs::crc32(hxs::crc32(0, p, 4), p + 4, 5), 0xCBF43926u);
}

TEST(HxsFormat, PayloadSizesPerKind) {
  std::uint32_t bytes = 0;
  EXPECT_TRUE(hxs::expected_payload_bytes(hxs::ChunkKind::samples, 1000, bytes));
  EXPECT_EQ(bytes, 40000u);
  EXPECT_TRUE(hxs::expected_payload_bytes(hxs::ChunkKind::samples, hxs::kMaxChunkSamples, bytes));
  EXPECT_FALSE(
      hxs::expected_payload_bytes(hxs::ChunkKind::samples, hxs::kMaxChunkSamples + 1, bytes));
  EXPECT_FALSE(hxs::expected_payload_bytes(hxs::ChunkKind::samples, 0, bytes));
  EXPECT_TRUE(hxs::expected_payload_bytes(hxs::ChunkKind::gap, 0, bytes));
  EXPECT_EQ(bytes, 8u);
  EXPECT_TRUE(hxs::expected_payload_bytes(hxs::ChunkKind::end, 0, bytes));
  EXPECT_EQ(bytes, 40u);
  EXPECT_FALSE(hxs::expected_payload_bytes(static_cast<hxs::ChunkKind>(9), 0, bytes));
}

TEST(HxsFormat, FileHeaderLayout) {
  const RecordingHeader h = test::make_header();
  const std::vector<unsigned char> b = hxs::encode_file_header(h);
  ASSERT_GE(b.size(), 20u);
  EXPECT_TRUE(std::equal(hxs::kMagic.begin(), hxs::kMagic.end(), b.begin()));
  EXPECT_EQ(b[0], 0x89);
  EXPECT_EQ(std::string(b.begin() + 1, b.begin() + 4), "HXS");
  EXPECT_EQ(le::get_u32(b.data() + 8), 1u);
  const std::uint32_t n = le::get_u32(b.data() + 12);
  ASSERT_EQ(b.size(), 16u + n + 4u);
  EXPECT_EQ(le::get_u32(b.data() + 16 + n),
            static_cast<std::uint32_t>(::crc32(0, b.data(), 16 + n)));
  const auto j = nlohmann::json::parse(b.begin() + 16, b.begin() + 16 + n);
  EXPECT_EQ(j.at("format"), "helixscan.recording");
  EXPECT_EQ(j.at("device").at("name"), "sim:flat-board");
  EXPECT_EQ(j.at("rig_profile").at("azimuth_counts_per_rev"), 6141);
  EXPECT_EQ(j.at("acquisition").at("sample_rate_hz"), 20000.0);
}

TEST(HxsFormat, HeaderJsonRoundTrip) {
  const RecordingHeader h = test::make_header();
  const RecordingHeader back = hxs::header_from_json(hxs::header_to_json(h), "mem");
  EXPECT_EQ(back.software, h.software);
  EXPECT_EQ(back.start_time_utc, h.start_time_utc);
  EXPECT_EQ(back.device, h.device);
  EXPECT_EQ(to_json(back.rig), to_json(h.rig));
  EXPECT_EQ(to_json(back.acquisition), to_json(h.acquisition));
}

TEST(HxsFormat, HeaderJsonErrorsNameThePlace) {
  auto expect_input_error = [](const nlohmann::json& j, const std::string& needle) {
    try {
      hxs::header_from_json(j, "rec.hxs:byte 16");
      ADD_FAILURE() << "no error for " << j.dump();
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::input);
      EXPECT_NE(std::string(e.what()).find("rec.hxs:byte 16"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  nlohmann::json good = hxs::header_to_json(test::make_header());
  expect_input_error(nlohmann::json::array(), "object");
  nlohmann::json j = good;
  j.erase("format");
  expect_input_error(j, "format");
  j = good;
  j.erase("rig_profile");
  expect_input_error(j, "rig_profile");
  j = good;
  j["rig_profile"]["azimuth_counts_per_rev"] = -5;
  expect_input_error(j, "azimuth_counts_per_rev");
  j = good;
  j["acquisition"]["sample_rate"] = 5;
  expect_input_error(j, "sample_rate");
  j = good;
  j["device"]["properties"]["seed"] = 42;  // must be a string
  expect_input_error(j, "header JSON");
  j = good;
  j["later_addition"] = true;  // unknown top-level keys are tolerated
  EXPECT_NO_THROW(hxs::header_from_json(j, "rec.hxs"));
}

}  // namespace
}  // namespace helix::io
