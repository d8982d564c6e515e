#pragma once
/// One frame of an Ouster lidar (legacy UDP packet layout, as recorded in a libpcap file) into an
/// organized, non-helix Grid: one row per beam, one column per azimuth step, destaggered so that
/// a column is one direction; geometry from the sensor's metadata JSON as the Ouster SDK computes
/// it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid.hpp"
#include "core/params.hpp"
#include "io/sensors/pcap_reader.hpp"

namespace helix::io {

/// The parts of the sensor metadata (`*.json`, as `ouster-cli` or the sensor's HTTP API saves it)
/// that turn packets into points.
struct OusterMetadata {
  std::vector<double> beam_altitude_deg;  ///< per row
  std::vector<double> beam_azimuth_deg;   ///< per row, offset from the column's encoder angle
  std::vector<int> pixel_shift_by_row;    ///< destagger shift per row (columns)
  std::size_t columns_per_frame = 0;
  std::size_t columns_per_packet = 0;
  std::size_t pixels_per_column = 0;
  double lidar_origin_to_beam_origin_mm = 0.0;
  std::array<double, 16> lidar_to_sensor_transform{};  ///< row-major 4×4, translation in mm

  /// Bytes of one legacy lidar packet: columns_per_packet × (16 + 12·pixels + 4).
  std::size_t packet_bytes() const;
};

/// Throws Error::input naming the file and the key that is missing or out of range.
OusterMetadata parse_ouster_metadata(std::string_view json, const std::string& name);
OusterMetadata read_ouster_metadata(const std::string& path);

struct OusterReadOptions {
  int frame_index = 0;  ///< which frame of the capture, in order of appearance (0 = the first)

  static const ParamTable<OusterReadOptions>& params();
};

/// A frame and what building it met.
struct OusterFrame {
  Grid grid;
  std::uint16_t frame_id = 0;       ///< the packets' frame id
  std::size_t packets = 0;          ///< lidar packets of this frame
  std::size_t columns = 0;          ///< columns received with a valid status (of columns_per_frame)
  std::size_t other_datagrams = 0;  ///< UDP datagrams of another size (IMU, other sensors)
  PcapStats pcap;
};

/// Channels: range_m (the sensor's range, 0 where no return), x_m, y_m, z_m (Ouster's sensor
/// frame via frames::from_ouster_sensor), amplitude (calibrated reflectivity, 0..255), valid,
/// q1_rad (azimuth of the beam in our frame), q2_rad (beam altitude); col_step_rad = 2π / columns.
/// Throws Error::input naming the file and byte offset for a malformed packet, a frame index
/// past the capture's frames, or a capture without lidar packets of the metadata's size.
OusterFrame read_ouster_pcap(const std::string& pcap_path, const OusterMetadata& meta,
                             const OusterReadOptions& options = {});
OusterFrame read_ouster_pcap_bytes(std::span<const unsigned char> pcap, const std::string& name,
                                   const OusterMetadata& meta,
                                   const OusterReadOptions& options = {});

}  // namespace helix::io
