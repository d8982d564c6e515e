// Ouster's eUDP lidar profiles: the shared OS-0-128 low-data frame checked field by field against
// the Ouster SDK's own digest (MD5 of each decoded field of its LidarScan), synthetic dual-return
// and single-return captures, an unknown profile, --frame on a capture of several frames, and
// the same capture as pcapng.
#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <array>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/sensor_channels.hpp"
#include "io/file_util.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "io/sensors/pcap_reader.hpp"
#include "pcap_builder.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

std::span<const unsigned char> as_bytes(const std::string& s) {
  return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

// MD5 of bytes, as hex (what numpy's tobytes() hashed in the SDK's digest).
std::string md5_hex(const void* data, std::size_t n) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int len = 0;
  EXPECT_EQ(EVP_Digest(data, n, md.data(), &len, EVP_md5(), nullptr), 1);
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) {
    static const char* digits = "0123456789abcdef";
    hex += digits[md[i] >> 4];
    hex += digits[md[i] & 15];
  }
  return hex;
}

// The values as the SDK's numpy array of `bytes`-wide unsigned elements, little-endian.
std::string md5_as(const std::vector<std::uint32_t>& values, std::size_t bytes) {
  std::string raw;
  raw.reserve(values.size() * bytes);
  for (const std::uint32_t v : values)
    for (std::size_t i = 0; i < bytes; ++i) raw.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  return md5_hex(raw.data(), raw.size());
}
template <class T>
std::string md5_u64(const std::vector<T>& values) {
  std::vector<std::uint64_t> wide(values.begin(), values.end());
  return md5_hex(wide.data(), wide.size() * 8);
}

const OusterRawField& field(const OusterFrame& f, const std::string& name) {
  for (const OusterRawField& r : f.raw.fields)
    if (r.name == name) return r;
  throw std::runtime_error("no field " + name);
}

TEST(OusterProfiles, LowDataFrameMatchesTheSdkDigest) {
  HELIX_REQUIRE_SHARED(pcap, "ouster-os0-128-lowdata/OS-0-128-U1_v2.3.0_1024x10.pcap");
  const std::string dir = pcap.substr(0, pcap.size() - 5);
  const OusterMetadata m = read_ouster_metadata(dir + ".json");
  EXPECT_EQ(m.profile, OusterProfile::rng15_rfl8_nir8);
  EXPECT_EQ(m.packet_bytes(), 32u + 16u * (12u + 128u * 4u) + 32u);
  const OusterFrame f = read_ouster_pcap(pcap, m);
  const auto digest = nlohmann::json::parse(testing::slurp(dir + "_digest.json"));
  ASSERT_EQ(digest.at("scans").size(), 1u);
  const auto& scan = digest.at("scans")[0];
  EXPECT_EQ(std::to_string(f.frame_id), scan.at("FRAME_ID").get<std::string>());
  EXPECT_EQ(md5_u64(f.raw.timestamp_ns), scan.at("TIMESTAMP"));
  EXPECT_EQ(md5_u64(f.raw.status), scan.at("STATUS"));
  EXPECT_EQ(md5_hex(f.raw.measurement_id.data(), f.raw.measurement_id.size() * 2),
            scan.at("MEASUREMENT_ID"));
  for (const char* name : {"RANGE", "REFLECTIVITY", "NEAR_IR"}) {
    const OusterRawField& r = field(f, name);
    EXPECT_EQ(md5_as(r.values, r.sdk_bytes), scan.at(name)) << name;
  }
  // The grid: every cell's range is the decoded RANGE, destaggered.
  const Grid& g = f.grid;
  EXPECT_EQ(g.rows(), 128u);
  EXPECT_EQ(g.cols(), 1024u);
  EXPECT_EQ(f.columns, 1024u);
  const auto range = g.get<double>(channel::kRangeM);
  const auto& raw_range = field(f, "RANGE").values;
  std::size_t lit = 0;
  for (std::size_t u = 0; u < 128; ++u)
    for (std::size_t mid = 0; mid < 1024; ++mid) {
      const std::size_t col = (mid + static_cast<std::size_t>(m.pixel_shift_by_row[u])) % 1024;
      EXPECT_DOUBLE_EQ(range[u * 1024 + col], raw_range[u * 1024 + mid] * 1e-3);
      lit += raw_range[u * 1024 + mid] != 0;
    }
  EXPECT_EQ(testing::valid_count(g), lit);
  EXPECT_GT(lit, 60000u);
  EXPECT_FALSE(g.has(channel::kRange2M));  // a single-return profile
}

// The OS-1-32's metadata under another profile name, and packets of that layout built here.
std::string metadata_with_profile(const std::string& profile) {
  auto j = nlohmann::json::parse(
      testing::slurp(testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.json")));
  j["data_format"]["udp_profile_lidar"] = profile;
  return j.dump();
}

// One eUDP packet of `layout` for frame `fid`: columns first_mid.., every pixel's range
// range_mm(u, mid) (second return +1000 mm) and reflectivity u.
std::string eudp_packet(const OusterLayout& layout, std::size_t pixels, std::size_t cols,
                        std::uint16_t fid, std::size_t first_mid,
                        std::uint32_t (*range_mm)(std::size_t, std::size_t)) {
  std::string p(layout.packet_bytes(pixels, cols), '\0');
  auto put = [&](std::size_t at, std::uint64_t v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) p[at + i] = static_cast<char>((v >> (8 * i)) & 0xff);
  };
  if (layout.profile == OusterProfile::fusa_rng15_rfl8_nir8_dual) {
    put(0, 1, 1);  // packet type
    put(4, fid, 4);
  } else {
    put(0, 1, 2);
    put(2, fid, 2);
  }
  for (std::size_t c = 0; c < cols; ++c) {
    const std::size_t col = layout.packet_header_bytes() + c * layout.column_bytes(pixels);
    const std::size_t mid = first_mid + c;
    put(col, 1'000'000'000ull + mid * 97'656ull, 8);
    put(col + 8, mid, 2);
    put(col + 10, 1, 2);  // status: valid
    for (std::size_t u = 0; u < pixels; ++u) {
      const std::size_t px = col + 12 + u * layout.pixel_bytes;
      // Encode: the field's bits are (value << shift) under the mask, as the sensor sends them.
      auto encode = [&](const OusterField& f, std::uint32_t v) {
        const std::uint32_t raw = f.shift >= 0 ? v << f.shift : v >> -f.shift;
        std::uint32_t word = 0;
        for (std::size_t i = 0; i < f.bytes; ++i)
          word |= std::uint32_t{static_cast<unsigned char>(p[px + f.offset + i])} << (8 * i);
        word |= f.mask ? (raw & f.mask) : raw;
        put(px + f.offset, word, f.bytes);
      };
      encode(layout.range_mm, range_mm(u, mid));
      encode(layout.reflectivity, static_cast<std::uint32_t>(u));
      if (layout.dual()) {
        encode(layout.range2_mm, range_mm(u, mid) + 1000);
        encode(layout.reflectivity2, static_cast<std::uint32_t>(u + 1));
      }
    }
  }
  return p;
}

std::uint32_t test_range(std::size_t u, std::size_t mid) {
  return static_cast<std::uint32_t>(2000 + 8 * (u * 3 + mid % 50));  // multiples of 8 mm
}
std::uint32_t other_range(std::size_t u, std::size_t mid) {
  return static_cast<std::uint32_t>(9000 + 8 * (u + mid % 7));
}

std::string capture(const OusterLayout& layout, int frames) {
  testing::PcapBuilder b;
  for (int f = 0; f < frames; ++f)
    for (std::size_t first = 0; first < 1024; first += 16)
      b.ip_packet(
          testing::PcapBuilder::udp(eudp_packet(layout, 32, 16, static_cast<std::uint16_t>(100 + f),
                                                first, f == 0 ? test_range : other_range)),
          static_cast<std::uint16_t>(first));
  return b.bytes();
}

TEST(OusterProfiles, DualReturnKeepsTheSecondReturnAsItsOwnChannels) {
  const OusterMetadata m =
      parse_ouster_metadata(metadata_with_profile("RNG19_RFL8_SIG16_NIR16_DUAL"), "dual.json");
  const OusterLayout& layout = ouster_layout(m.profile);
  EXPECT_EQ(m.packet_bytes(), 32u + 16u * (12u + 32u * 16u) + 32u);
  const OusterFrame f = read_ouster_pcap_bytes(as_bytes(capture(layout, 1)), "dual.pcap", m);
  const Grid& g = f.grid;
  EXPECT_EQ(f.columns, 1024u);
  const auto range = g.get<double>(channel::kRangeM);
  const auto range2 = g.get<double>(channel::kRange2M);
  const auto amp = g.get<float>(channel::kAmplitude);
  const auto amp2 = g.get<float>(channel::kAmplitude2);
  const auto x = g.get<double>(channel::kXM), x2 = g.get<double>(channel::kX2M);
  const auto z = g.get<double>(channel::kZM), z2 = g.get<double>(channel::kZ2M);
  const auto time = g.get<double>(channel::kTimeS);
  for (std::size_t u : {0u, 7u, 31u})
    for (std::size_t mid : {0u, 1u, 500u, 1023u}) {
      const std::size_t k =
          u * 1024 + (mid + static_cast<std::size_t>(m.pixel_shift_by_row[u]) + 1024) % 1024;
      EXPECT_DOUBLE_EQ(range[k], test_range(u, mid) * 1e-3);
      EXPECT_DOUBLE_EQ(range2[k], (test_range(u, mid) + 1000) * 1e-3);
      EXPECT_EQ(amp[k], static_cast<float>(u));
      EXPECT_EQ(amp2[k], static_cast<float>(u + 1));
      EXPECT_NEAR(time[k], 1.0 + static_cast<double>(mid) * 97'656e-9, 1e-9);
      // Both returns lie on the same beam: the second 1 m further along it.
      const double r1 = std::hypot(x[k], z[k]), r2 = std::hypot(x2[k], z2[k]);
      EXPECT_GT(r2 - r1, 0.9);
      EXPECT_LT(r2 - r1, 1.01);
    }
  EXPECT_EQ(field(f, "RANGE2").values[5 * 1024 + 3], test_range(5, 3) + 1000);
}

TEST(OusterProfiles, EveryOtherProfileDecodesItsRanges) {
  for (const char* name : {"RNG19_RFL8_SIG16_NIR16", "RNG15_RFL8_NIR8", "FIVE_WORD_PIXEL",
                           "FUSA_RNG15_RFL8_NIR8_DUAL"}) {
    SCOPED_TRACE(name);
    const OusterMetadata m = parse_ouster_metadata(metadata_with_profile(name), "p.json");
    const OusterLayout& layout = ouster_layout(m.profile);
    EXPECT_EQ(layout.name, name);
    const OusterFrame f = read_ouster_pcap_bytes(as_bytes(capture(layout, 1)), "p.pcap", m);
    EXPECT_EQ(f.columns, 1024u);
    EXPECT_EQ(f.frame_id, 100u);
    const auto range = f.grid.get<double>(channel::kRangeM);
    const std::size_t k =
        3 * 1024 + (77 + static_cast<std::size_t>(m.pixel_shift_by_row[3])) % 1024;
    EXPECT_DOUBLE_EQ(range[k], test_range(3, 77) * 1e-3);
    EXPECT_EQ(testing::valid_count(f.grid), 32u * 1024u);
    EXPECT_EQ(f.grid.has(channel::kRange2M), layout.dual());
  }
}

TEST(OusterProfiles, AnUnknownProfileIsAnInputErrorNamingIt) {
  expect_error([] { parse_ouster_metadata(metadata_with_profile("RNG99_NEW"), "u.json"); },
               ErrorKind::input,
               {"u.json", "udp_profile_lidar 'RNG99_NEW'", "LEGACY", "RNG15_RFL8_NIR8"});
  // Metadata of firmware before 2.2 names no profile: legacy.
  auto j = nlohmann::json::parse(metadata_with_profile("LEGACY"));
  j["data_format"].erase("udp_profile_lidar");
  EXPECT_EQ(parse_ouster_metadata(j.dump(), "old.json").profile, OusterProfile::legacy);
}

TEST(OusterProfiles, FramePicksAFrameOfALongerCapture) {
  const OusterMetadata m =
      parse_ouster_metadata(metadata_with_profile("RNG19_RFL8_SIG16_NIR16"), "s.json");
  const std::string two = capture(ouster_layout(m.profile), 2);
  OusterReadOptions second;
  second.frame_index = 1;
  const OusterFrame f0 = read_ouster_pcap_bytes(as_bytes(two), "two.pcap", m);
  const OusterFrame f1 = read_ouster_pcap_bytes(as_bytes(two), "two.pcap", m, second);
  EXPECT_EQ(f0.frame_id, 100u);
  EXPECT_EQ(f1.frame_id, 101u);
  EXPECT_EQ(f1.packets, 64u);
  EXPECT_EQ(f1.raw.fields[0].values[2 * 1024 + 9], other_range(2, 9));
  EXPECT_EQ(f0.raw.fields[0].values[2 * 1024 + 9], test_range(2, 9));
  second.frame_index = 2;
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(two), "two.pcap", m, second); },
               ErrorKind::input, {"two.pcap", "2 frame(s)", "frame 2"});
}

// The pcap's records as a pcapng file: section header, one interface, enhanced packet blocks.
std::string to_pcapng(const std::string& pcap) {
  std::string out;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  auto u16 = [&](std::uint16_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>(v >> 8));
  };
  u32(0x0a0d0d0a), u32(28), u32(0x1a2b3c4d), u16(1), u16(0), u32(0xffffffff), u32(0xffffffff),
      u32(28);
  u32(1), u32(20), u16(1), u16(0), u32(0), u32(20);  // Ethernet, snap length unlimited
  std::size_t at = 24;
  while (at + 16 <= pcap.size()) {
    std::uint32_t sec = 0, incl = 0;
    std::memcpy(&sec, &pcap[at], 4);
    std::memcpy(&incl, &pcap[at + 8], 4);
    const std::size_t padded = (incl + 3) / 4 * 4;
    const auto total = static_cast<std::uint32_t>(32 + padded);
    const std::uint64_t us = std::uint64_t{sec} * 1'000'000;
    u32(6), u32(total), u32(0), u32(static_cast<std::uint32_t>(us >> 32)),
        u32(static_cast<std::uint32_t>(us)), u32(incl), u32(incl);
    out += pcap.substr(at + 16, incl);
    out.append(padded - incl, '\0');
    u32(total);
    at += 16 + incl;
  }
  return out;
}

TEST(OusterProfiles, APcapngCaptureReadsAsItsPcap) {
  const std::string pcap =
      testing::slurp(testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap"));
  const std::string ng = to_pcapng(pcap);
  EXPECT_TRUE(looks_like_pcap(as_bytes(ng)));
  const OusterMetadata m =
      read_ouster_metadata(testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.json"));
  const OusterFrame a = read_ouster_pcap_bytes(as_bytes(pcap), "a.pcap", m);
  const OusterFrame b = read_ouster_pcap_bytes(as_bytes(ng), "b.pcapng", m);
  EXPECT_EQ(b.packets, 64u);
  EXPECT_EQ(b.pcap.records, 64u);
  EXPECT_EQ(a.grid.get<double>(channel::kXM)[5000], b.grid.get<double>(channel::kXM)[5000]);
  EXPECT_EQ(testing::valid_count(a.grid), testing::valid_count(b.grid));
  // The payload offsets point at the payload's bytes in either file.
  for (const std::string* file : {&pcap, &ng}) {
    std::size_t checked = 0;
    read_pcap_udp(as_bytes(*file), "f", [&](const UdpDatagram& d) {
      EXPECT_EQ(std::memcmp(file->data() + d.payload_offset, d.payload.data(), d.payload.size()),
                0);
      return ++checked < 3;
    });
    EXPECT_EQ(checked, 3u);
  }
}

}  // namespace
}  // namespace helix::io
