#pragma once
/// Ouster lidar UDP packet layouts, one per `data_format.udp_profile_lidar` of the sensor metadata
/// (Ouster's sensor documentation, "Sensor Data": LEGACY and the eUDP profiles of FW 2.2+).
/// Offsets, masks and shifts of each pixel field as the Ouster SDK's packet-format tables read
/// them, so that a field decodes to the SDK's value (RANGE in mm, REFLECTIVITY, SIGNAL, NEAR_IR).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace helix::io {

/// One field of a pixel: `bytes` little-endian bytes at `offset`, ANDed with `mask` (0 = all bits),
/// then shifted right by `shift` bits (left by −shift when negative). bytes == 0: the profile has
/// no such field.
struct OusterField {
  std::uint8_t offset = 0;
  std::uint8_t bytes = 0;
  std::uint32_t mask = 0;
  int shift = 0;

  bool present() const { return bytes != 0; }
  /// The field's value in a pixel of the profile's pixel_bytes.
  std::uint32_t read(const unsigned char* pixel) const {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < bytes; ++i) v |= std::uint32_t{pixel[offset + i]} << (8 * i);
    if (mask != 0) v &= mask;
    return shift >= 0 ? v >> shift : v << -shift;
  }
};

enum class OusterProfile {
  legacy,
  rng19_rfl8_sig16_nir16,
  rng19_rfl8_sig16_nir16_dual,
  rng15_rfl8_nir8,
  five_word_pixel,
  fusa_rng15_rfl8_nir8_dual,
};

/// How one profile lays out a lidar packet: [packet header] columns × ([column header] pixels ×
/// pixel_bytes [column footer]) [packet footer].
struct OusterLayout {
  OusterProfile profile = OusterProfile::legacy;
  std::string_view name;    ///< as the metadata spells it, e.g. "RNG15_RFL8_NIR8"
  std::size_t pixel_bytes;  ///< bytes of one pixel (channel data block)
  OusterField range_mm, reflectivity, signal, near_ir;
  OusterField range2_mm, reflectivity2, signal2;  ///< the second return (dual profiles)
  std::uint16_t sdk_reflectivity_bytes;  ///< the SDK's element size of REFLECTIVITY (for digests)

  bool legacy() const { return profile == OusterProfile::legacy; }
  bool dual() const { return range2_mm.present(); }
  /// Legacy has no packet header or footer; eUDP has 32 bytes of each.
  std::size_t packet_header_bytes() const { return legacy() ? 0 : 32; }
  std::size_t packet_footer_bytes() const { return legacy() ? 0 : 32; }
  /// Legacy: timestamp u64, measurement id u16, frame id u16, encoder u32. eUDP: timestamp u64,
  /// measurement id u16, status u16.
  std::size_t column_header_bytes() const { return legacy() ? 16 : 12; }
  /// Legacy ends each column with its status word (0xffffffff = valid).
  std::size_t column_footer_bytes() const { return legacy() ? 4 : 0; }
  std::size_t column_bytes(std::size_t pixels) const {
    return column_header_bytes() + pixels * pixel_bytes + column_footer_bytes();
  }
  std::size_t packet_bytes(std::size_t pixels, std::size_t columns_per_packet) const {
    return packet_header_bytes() + columns_per_packet * column_bytes(pixels) +
           packet_footer_bytes();
  }
  /// The frame id of a packet of packet_bytes(): legacy in each column header (the first one's),
  /// eUDP a u16 at byte 2 of the packet header, FuSa a u32 at byte 4.
  std::uint32_t frame_id(const unsigned char* packet) const;
  /// The column's status: legacy the footer word, eUDP the header's u16.
  std::uint32_t column_status(const unsigned char* column, std::size_t pixels) const;
  /// Whether the status marks the column as measured.
  bool column_valid(std::uint32_t status) const {
    return legacy() ? status == 0xffffffffu : (status & 1u) != 0;
  }
};

/// The layout of a profile named by the metadata; nullptr for a name not in the table.
const OusterLayout* find_ouster_layout(std::string_view name);
const OusterLayout& ouster_layout(OusterProfile profile);
/// "LEGACY, RNG19_RFL8_SIG16_NIR16, …": every profile read, for error messages and docs.
std::string ouster_profile_names();

}  // namespace helix::io
