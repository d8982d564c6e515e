#include "io/sensors/ouster_reader.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/file_util.hpp"
#include "io/sensors/sensor_frames.hpp"

namespace helix::io {

const ParamTable<OusterReadOptions>& OusterReadOptions::params() {
  static const ParamTable<OusterReadOptions> table = [] {
    ParamTable<OusterReadOptions> t("ouster reader");
    t.integer("frame_index", "frame", "", &OusterReadOptions::frame_index, 0, 1e9,
              "which frame of the capture to read (0 = the first)");
    return t;
  }();
  return table;
}

namespace {

constexpr std::size_t kColumnHeader = 16;  // <QHHI> timestamp, measurement id, frame id, encoder
constexpr std::size_t kPixel = 12;         // <IHHH> + 2 pad: range, reflectivity, signal, near-IR
constexpr std::uint32_t kRangeMask = 0x000fffff;
constexpr std::uint32_t kColumnValid = 0xffffffff;

// Per staggered pixel (row u, measurement id m): the point is range_mm · dir + offset, already in
// helixscan's frame and in metres per mm — the SDK's XYZ lookup table (make_xyz_lut), built once
// instead of trigonometry per point.
struct Lut {
  std::vector<frames::Vec3> dir, offset;
};

Lut make_lut(const OusterMetadata& m) {
  const std::size_t w = m.columns_per_frame, h = m.pixels_per_column;
  const double n = m.lidar_origin_to_beam_origin_mm;
  const auto& T = m.lidar_to_sensor_transform;
  Lut lut;
  lut.dir.resize(w * h);
  lut.offset.resize(w * h);
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (std::size_t u = 0; u < h; ++u) {
    const double azimuth = -m.beam_azimuth_deg[u] * kDeg;   // theta_a
    const double altitude = m.beam_altitude_deg[u] * kDeg;  // phi
    for (std::size_t v = 0; v < w; ++v) {
      // theta_e: the encoder turns clockwise seen from above, so the angle falls with the column.
      const double encoder =
          2.0 * std::numbers::pi * (1.0 - static_cast<double>(v) / static_cast<double>(w));
      const double d[3] = {std::cos(encoder + azimuth) * std::cos(altitude),
                           std::sin(encoder + azimuth) * std::cos(altitude), std::sin(altitude)};
      // The beams leave the lidar n mm from its axis: offset = n·(cos θe − dx, sin θe − dy, −dz).
      const double o[3] = {n * (std::cos(encoder) - d[0]), n * (std::sin(encoder) - d[1]),
                           -n * d[2]};
      double ds[3], os[3];
      for (int r = 0; r < 3; ++r) {
        const auto row = static_cast<std::size_t>(4 * r);
        ds[r] = T[row] * d[0] + T[row + 1] * d[1] + T[row + 2] * d[2];
        os[r] = T[row] * o[0] + T[row + 1] * o[1] + T[row + 2] * o[2] + T[row + 3];
      }
      const std::size_t k = u * w + v;
      lut.dir[k] = frames::from_ouster_sensor(ds[0] * 1e-3, ds[1] * 1e-3, ds[2] * 1e-3);
      lut.offset[k] = frames::from_ouster_sensor(os[0] * 1e-3, os[1] * 1e-3, os[2] * 1e-3);
    }
  }
  return lut;
}

}  // namespace

OusterFrame read_ouster_pcap_bytes(std::span<const unsigned char> pcap, const std::string& name,
                                   const OusterMetadata& meta, const OusterReadOptions& options) {
  OusterReadOptions::params().validate(options);
  const std::size_t w = meta.columns_per_frame, h = meta.pixels_per_column;
  if (w == 0 || h == 0 || meta.columns_per_packet == 0 || meta.pixel_shift_by_row.size() != h ||
      meta.beam_altitude_deg.size() != h || meta.beam_azimuth_deg.size() != h)
    throw Error::usage("ouster reader", "metadata is incomplete (use parse_ouster_metadata)");
  const Lut lut = make_lut(meta);
  const std::size_t block_bytes = kColumnHeader + kPixel * h + 4;

  OusterFrame frame;
  frame.grid = Grid(h, w, /*helix=*/false);
  Grid& g = frame.grid;
  g.set_col_step_rad(2.0 * std::numbers::pi / static_cast<double>(w));
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0);
  auto y = g.add<double>(channel::kYM, 0.0);
  auto z = g.add<double>(channel::kZM, 0.0);
  auto amplitude = g.add<float>(channel::kAmplitude, 0.0f);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  auto q1 = g.add<double>(channel::kQ1Rad, 0.0);
  auto q2 = g.add<double>(channel::kQ2Rad, 0.0);
  // Destagger (the SDK's destagger()): pixel (u, m) goes to column (m + shift[u]) mod w, so that
  // a column holds one direction. The beam angles are known for every cell, lit or not.
  auto cell_of = [&](std::size_t u, std::size_t m) {
    const auto shifted =
        (static_cast<std::int64_t>(m) + meta.pixel_shift_by_row[u] + static_cast<std::int64_t>(w)) %
        static_cast<std::int64_t>(w);
    return u * w + static_cast<std::size_t>(shifted);
  };
  for (std::size_t u = 0; u < h; ++u) {
    for (std::size_t m = 0; m < w; ++m) {
      const frames::Vec3& d = lut.dir[u * w + m];
      const std::size_t k = cell_of(u, m);
      q1[k] = std::atan2(d[2], d[0]);
      q2[k] = std::atan2(d[1], std::hypot(d[0], d[2]));
    }
  }

  long frames_seen = -1;
  std::uint16_t current = 0;
  frame.pcap = read_pcap_udp(pcap, name, [&](const UdpDatagram& dg) {
    if (dg.payload.size() != meta.packet_bytes()) {
      ++frame.other_datagrams;
      return true;
    }
    const unsigned char* p = dg.payload.data();
    const std::uint16_t fid = le::get_u16(p + 10);
    if (frames_seen < 0 || fid != current) {
      if (frames_seen == options.frame_index) return false;  // the frame asked for is complete
      ++frames_seen;
      current = fid;
    }
    if (frames_seen != options.frame_index) return true;
    ++frame.packets;
    for (std::size_t b = 0; b < meta.columns_per_packet; ++b) {
      const unsigned char* col = p + b * block_bytes;
      const std::uint16_t mid = le::get_u16(col + 8);
      if (mid >= w)
        throw Error::input(
            name + ": byte " + std::to_string(dg.payload_offset + b * block_bytes + 8),
            "measurement id " + std::to_string(mid) + " outside 0.." + std::to_string(w - 1) +
                " (columns_per_frame of the metadata)");
      if (le::get_u16(col + 10) != current) continue;  // a column of another frame
      if (le::get_u32(col + block_bytes - 4) != kColumnValid) continue;  // column not measured
      ++frame.columns;
      for (std::size_t u = 0; u < h; ++u) {
        const unsigned char* px = col + kColumnHeader + u * kPixel;
        const std::uint32_t range_mm = le::get_u32(px) & kRangeMask;
        const std::size_t k = cell_of(u, mid);
        if (range_mm == 0) continue;  // no return
        const std::size_t s = u * w + mid;
        const double r = static_cast<double>(range_mm);
        range[k] = r * 1e-3;
        x[k] = r * lut.dir[s][0] + lut.offset[s][0];
        y[k] = r * lut.dir[s][1] + lut.offset[s][1];
        z[k] = r * lut.dir[s][2] + lut.offset[s][2];
        // FW 2.x reports calibrated reflectivity 0..255 in this 16-bit field; older firmware's
        // uncalibrated counts are clamped.
        amplitude[k] = static_cast<float>(std::min<std::uint16_t>(le::get_u16(px + 4), 255));
        valid[k] = 1;
      }
    }
    return true;
  });
  if (frames_seen < 0)
    throw Error::input(name, "no UDP payload of " + std::to_string(meta.packet_bytes()) +
                                 " bytes (the legacy lidar packet of this metadata) in " +
                                 std::to_string(frame.pcap.datagrams) + " datagrams");
  if (frames_seen < options.frame_index)
    throw Error::input(name, "the capture holds " + std::to_string(frames_seen + 1) +
                                 " frame(s); frame " + std::to_string(options.frame_index) +
                                 " was asked for");
  frame.frame_id = current;
  return frame;
}

OusterFrame read_ouster_pcap(const std::string& pcap_path, const OusterMetadata& meta,
                             const OusterReadOptions& options) {
  const std::vector<char> bytes = read_file_bytes(pcap_path);
  return read_ouster_pcap_bytes(
      std::span<const unsigned char>(reinterpret_cast<const unsigned char*>(bytes.data()),
                                     bytes.size()),
      pcap_path, meta, options);
}

}  // namespace helix::io
