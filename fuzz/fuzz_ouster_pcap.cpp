// libFuzzer: any bytes as a libpcap capture of an Ouster sensor give a frame or an Error::input —
// no crash, no unbounded allocation — and the frame's cells are consistent.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "organized_grid_checks.hpp"

namespace {

// A small sensor (8 beams, 64 columns, 4 columns a packet of 464 bytes) with the OS-1's stagger
// pattern (0, 8, 16, 24 columns): the lookup table is rebuilt per input, so a small one keeps the
// fuzzer fast; the packet layout code is the same for every size.
constexpr std::size_t kBeams = 8, kColumns = 64, kPerPacket = 4;

helix::io::OusterMetadata metadata() {
  helix::io::OusterMetadata m;
  m.pixels_per_column = kBeams;
  m.columns_per_frame = kColumns;
  m.columns_per_packet = kPerPacket;
  for (std::size_t u = 0; u < kBeams; ++u) {
    m.beam_altitude_deg.push_back(16.0 - 4.0 * static_cast<double>(u));
    m.beam_azimuth_deg.push_back(static_cast<double>(u % 4) * 2.8 - 4.2);
    m.pixel_shift_by_row.push_back(static_cast<int>(u % 4) * 8);
  }
  m.lidar_origin_to_beam_origin_mm = 15.806;
  m.lidar_to_sensor_transform = {-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 36.18, 0, 0, 0, 1};
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const helix::io::OusterMetadata meta = metadata();
  helix::io::OusterFrame frame;
  try {
    frame = helix::io::read_ouster_pcap_bytes(std::span<const unsigned char>(data, size),
                                              "fuzz.pcap", meta);
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  const helix::Grid& g = frame.grid;
  if (g.rows() != kBeams || g.cols() != kColumns || frame.columns > frame.packets * kPerPacket)
    __builtin_trap();
  helix::fuzz::trap_unless_sane_organized_grid(g);
  const auto r = g.get<double>(helix::channel::kRangeM);
  const auto valid = g.get<std::uint8_t>(helix::channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (valid[k] && !(r[k] > 0.0 && r[k] < 1048.576)) __builtin_trap();  // 20-bit mm range
  return 0;
}
