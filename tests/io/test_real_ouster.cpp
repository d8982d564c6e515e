// Ouster OS-1-32 frame (BSD-3 data copied to tests/data/real/ouster-os1-32/): packets, destagger,
// geometry, frame conversion; the libpcap layer on synthetic captures.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "io/file_util.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "io/sensors/pcap_reader.hpp"
#include "pcap_builder.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string pcap_path() {
  return testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");
}
std::string json_path() {
  return testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.json");
}

std::span<const unsigned char> as_bytes(const std::string& s) {
  return {reinterpret_cast<const unsigned char*>(s.data()), s.size()};
}

const OusterFrame& frame() {
  static const OusterFrame f = read_ouster_pcap(pcap_path(), read_ouster_metadata(json_path()));
  return f;
}

TEST(RealOuster, MetadataIsRead) {
  const OusterMetadata m = read_ouster_metadata(json_path());
  EXPECT_EQ(m.pixels_per_column, 32u);
  EXPECT_EQ(m.columns_per_frame, 1024u);
  EXPECT_EQ(m.columns_per_packet, 16u);
  EXPECT_EQ(m.packet_bytes(), 6464u);  // the README's 6464 B packets
  EXPECT_DOUBLE_EQ(m.beam_altitude_deg.front(), 12.75);
  EXPECT_DOUBLE_EQ(m.beam_azimuth_deg.back(), 4.24);
  EXPECT_EQ(m.pixel_shift_by_row[8], 24);
  EXPECT_DOUBLE_EQ(m.lidar_origin_to_beam_origin_mm, 15.806);
  EXPECT_DOUBLE_EQ(m.lidar_to_sensor_transform[11], 36.18);
}

TEST(RealOuster, OneCompleteFrame) {
  const OusterFrame& f = frame();
  const Grid& g = f.grid;
  EXPECT_EQ(g.rows(), 32u);
  EXPECT_EQ(g.cols(), 1024u);
  EXPECT_FALSE(g.is_helix());
  EXPECT_NEAR(g.col_step_rad(), 2.0 * std::numbers::pi / 1024.0, 1e-15);
  EXPECT_EQ(f.packets, 64u);
  EXPECT_EQ(f.columns, 1024u);
  EXPECT_EQ(f.frame_id, 638u);
  EXPECT_EQ(f.pcap.records, 64u);
  EXPECT_EQ(f.other_datagrams, 0u);
  // 32768 pixels, 5458 of them without a return (range 0), counted from the packets directly.
  EXPECT_EQ(testing::valid_count(g), 27310u);
  const auto range = g.get<double>(channel::kRangeM);
  const auto amplitude = g.get<float>(channel::kAmplitude);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::vector<double> r;
  float amp_max = 0.0f;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    r.push_back(range[k]);
    EXPECT_GE(amplitude[k], 0.0f);
    EXPECT_LE(amplitude[k], 255.0f);
    amp_max = std::max(amp_max, amplitude[k]);
  }
  std::sort(r.begin(), r.end());
  EXPECT_GT(r.front(), 2.0);   // nothing closer than the vehicle it sits on
  EXPECT_LT(r.back(), 210.0);  // 20-bit mm ranges
  EXPECT_GT(r[r.size() / 2], 5.0);
  EXPECT_LT(r[r.size() / 2], 30.0);
  EXPECT_EQ(amp_max, 255.0f);  // retro-reflectors saturate the calibrated reflectivity
}

TEST(RealOuster, DestaggeredColumnsPointOneWay) {
  const Grid& g = frame().grid;
  const auto q1 = g.get<double>(channel::kQ1Rad), q2 = g.get<double>(channel::kQ2Rad);
  const OusterMetadata m = read_ouster_metadata(json_path());
  double worst = 0.0;
  for (std::size_t c = 0; c < g.cols(); ++c) {
    for (std::size_t u = 0; u < g.rows(); ++u) {
      const double d = std::remainder(q1[g.index(u, c)] - q1[g.index(0, c)], 2 * std::numbers::pi);
      worst = std::max(worst, std::abs(d));
      EXPECT_NEAR(q2[g.index(u, c)], m.beam_altitude_deg[u] * kDeg, 1e-12);
    }
  }
  // Staggered, rows would be up to 8.4° (24 columns) apart; destaggered they agree to 0.06°.
  EXPECT_LT(worst, 0.25 * g.col_step_rad());
  // Column 0 looks backwards (Ouster's −x); the scan turns clockwise seen from above, which is
  // our +Q1 (from x towards z = right).
  EXPECT_NEAR(std::abs(std::remainder(q1[0], 2 * std::numbers::pi)), std::numbers::pi, 5 * kDeg);
  EXPECT_NEAR(std::remainder(q1[1] - q1[0], 2 * std::numbers::pi), g.col_step_rad(), 1e-9);
  EXPECT_NEAR(q1[512], -4.22 * kDeg, 0.1 * kDeg);  // forward, less beam 0's azimuth offset
}

TEST(RealOuster, GroundRingIsAPlaneBelowTheSensor) {
  const Grid& g = frame().grid;
  // The lowest six beams (−8.6° .. −15.3°) mostly hit the road around the vehicle.
  const auto pts = testing::points_where(g, [&](std::size_t k) { return k / g.cols() >= 26; });
  const testing::Plane ground = testing::fit_plane_ransac(pts, 0.05);
  EXPECT_GT(ground.inliers, pts.size() * 2 / 5);  // the rest: vehicles, kerbs, walls
  EXPECT_GT(std::abs(ground.normal.y()), 0.98) << ground.normal.transpose();
  const double height_m = ground.offset_m / ground.normal.y();
  EXPECT_LT(height_m, -1.5);
  EXPECT_GT(height_m, -2.0);
  // The top beam (+12.75°) sees things above the sensor.
  const auto top = testing::points_where(g, [&](std::size_t k) { return k / g.cols() == 0; });
  std::size_t above = 0;
  for (const auto& p : top) above += p.y() > 0.0;
  EXPECT_GT(above, top.size() * 9 / 10);
}

TEST(RealOuster, PointsLieAtTheirRange) {
  const Grid& g = frame().grid;
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM), r = g.get<double>(channel::kRangeM);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) {
      EXPECT_EQ(r[k], 0.0);
      continue;
    }
    // The beam origin is 15.8 mm off the axis and the lidar 36.2 mm above the sensor origin.
    EXPECT_NEAR(std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]), r[k], 0.06) << k;
  }
}

TEST(RealOuster, GridNeighboursAreSpatialNeighbours) {
  std::size_t pairs = 0;
  EXPECT_GT(testing::neighbour_close_fraction(frame().grid, 0.1, 0.05, &pairs), 0.8);
  EXPECT_GT(pairs, 40000u);
}

TEST(RealOuster, PlyRoundTrip) {
  const testing::TempDir dir;
  testing::expect_ply_round_trip(frame().grid, dir);
}

// ---- malformed metadata, packets and captures ----------------------------------------------

TEST(OusterReader, MalformedMetadataNamesTheKey) {
  const std::string good = testing::slurp(json_path());
  const OusterMetadata m = parse_ouster_metadata(good, "m.json");
  EXPECT_EQ(m.pixels_per_column, 32u);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  using E = ErrorKind;
  expect_error([] { parse_ouster_metadata("{", "a.json"); }, E::input, {"a.json", "JSON"});
  expect_error([&] { parse_ouster_metadata(with("\"data_format\"", "\"format\""), "b.json"); },
               E::input, {"b.json", "'data_format'"});
  expect_error(
      [&] {
        parse_ouster_metadata(with("\"pixels_per_column\": 32", "\"pixels_per_column\": 0"),
                              "c.json");
      },
      E::input, {"c.json", "data_format.pixels_per_column", "1..256"});
  expect_error([&] { parse_ouster_metadata(with("[12.75, ", "["), "d.json"); }, E::input,
               {"d.json", "beam_altitude_angles", "32 numbers"});
  expect_error(
      [&] { parse_ouster_metadata(with("[0, 0, 0, 0, 8,", "[0, 0, 0, 2000, 8,"), "e.json"); },
      E::input, {"e.json", "pixel_shift_by_row"});
  expect_error(
      [&] {
        parse_ouster_metadata(with("\"lidar_origin_to_beam_origin_mm\": 15.806",
                                   "\"lidar_origin_to_beam_origin_mm\": \"x\""),
                              "f.json");
      },
      E::input, {"f.json", "lidar_origin_to_beam_origin_mm", "number"});
}

TEST(OusterReader, MalformedCapturesNameTheByte) {
  const OusterMetadata m = read_ouster_metadata(json_path());
  using E = ErrorKind;
  std::string real = testing::slurp(pcap_path());
  // The first column's measurement id (pcap 24 + record 16 + Eth 14 + IP 20 + UDP 8 + 8 bytes).
  const std::size_t mid_at = 24 + 16 + 14 + 20 + 8 + 8;
  std::string bad_mid = real;
  bad_mid[mid_at] = '\xff';
  bad_mid[mid_at + 1] = '\x7f';
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(bad_mid), "mid.pcap", m); }, E::input,
               {"mid.pcap: byte " + std::to_string(mid_at), "measurement id 32767"});
  OusterReadOptions second;
  second.frame_index = 1;
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(real), "one.pcap", m, second); }, E::input,
               {"one.pcap", "1 frame(s)", "frame 1"});
  testing::PcapBuilder other;
  other.ip_packet(testing::PcapBuilder::udp(std::string(48, '\0'), 7503, 7503));  // an IMU packet
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(other.bytes()), "imu.pcap", m); }, E::input,
               {"imu.pcap", "no UDP payload of 6464 bytes"});
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(std::string("abc")), "s.pcap", m); }, E::input,
               {"s.pcap: byte 0", "24-byte header"});
  std::string magic = real;
  magic[0] = 'X';
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(magic), "g.pcap", m); }, E::input,
               {"g.pcap: byte 0", "not a libpcap capture"});
  std::string link = real;
  link[20] = '\x69';  // 105: IEEE 802.11
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(link), "l.pcap", m); }, E::input,
               {"l.pcap: byte 20", "link type 105"});
  std::string huge = real;
  huge[24 + 8 + 2] = '\x7f';  // incl_len of record 0 → 8 MiB
  expect_error([&] { read_ouster_pcap_bytes(as_bytes(huge), "h.pcap", m); }, E::input,
               {"h.pcap: byte 32", "record 0 claims"});
}

TEST(OusterReader, FrameCutShortLeavesItsMissingColumnsInvalid) {
  const OusterMetadata m = read_ouster_metadata(json_path());
  const std::string real = testing::slurp(pcap_path());
  // The first 10 packets of 64 and half of the 11th: the capture was killed mid-record.
  const std::size_t record = 16 + 6506;
  const std::string cut = real.substr(0, 24 + 10 * record + record / 2);
  const OusterFrame f = read_ouster_pcap_bytes(as_bytes(cut), "cut.pcap", m);
  EXPECT_EQ(f.packets, 10u);
  EXPECT_EQ(f.columns, 160u);
  EXPECT_EQ(f.pcap.truncated_bytes, record / 2);
  const auto valid = f.grid.get<std::uint8_t>(channel::kValid);
  // Row 0 has no shift: its cells of measurement ids ≥ 160 are all empty.
  for (std::size_t c = 160; c < 1024; ++c) EXPECT_EQ(valid[c], 0) << c;
}

TEST(PcapReader, ReassemblesFragmentsInAnyOrder) {
  std::string payload(3000, '\0');
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 7);
  const std::string udp = testing::PcapBuilder::udp(payload, 1111, 2222);
  testing::PcapBuilder b;
  b.ip_packet(udp.substr(1480), 9, 1480, false);    // last piece first
  b.ip_packet(testing::PcapBuilder::udp("x"), 10);  // an unrelated whole datagram between
  b.ip_packet(udp.substr(0, 1480), 9, 0, true);
  b.ip_packet(std::string(8, '\0'), 11, 0, false, 6);  // TCP: skipped
  std::vector<std::string> got;
  std::vector<std::uint16_t> ports;
  const PcapStats s = read_pcap_udp(as_bytes(b.bytes()), "f.pcap", [&](const UdpDatagram& d) {
    got.emplace_back(reinterpret_cast<const char*>(d.payload.data()), d.payload.size());
    ports.push_back(d.dst_port);
    return true;
  });
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], "x");
  EXPECT_EQ(got[1], payload);
  EXPECT_EQ(ports[1], 2222);
  EXPECT_EQ(s.records, 4u);
  EXPECT_EQ(s.datagrams, 2u);
  EXPECT_EQ(s.skipped, 1u);
  EXPECT_EQ(s.fragments_left, 0u);
}

TEST(PcapReader, ATimestampInNanosecondsAndAnIncompleteFragment) {
  testing::PcapBuilder b;
  b.ip_packet(testing::PcapBuilder::udp(std::string(16, 'a')).substr(0, 16), 5, 0, true);
  std::string bytes = b.bytes();
  bytes[0] = '\x4d', bytes[1] = '\x3c';  // a1b23c4d: nanosecond time stamps
  std::size_t delivered = 0;
  const PcapStats s = read_pcap_udp(as_bytes(bytes), "n.pcap", [&](const UdpDatagram&) {
    ++delivered;
    return true;
  });
  EXPECT_EQ(delivered, 0u);
  EXPECT_EQ(s.fragments_left, 1u);
  EXPECT_TRUE(looks_like_pcap(as_bytes(bytes)));
  EXPECT_FALSE(looks_like_pcap(as_bytes(std::string("VERSION 0.7"))));
}

}  // namespace
}  // namespace helix::io
