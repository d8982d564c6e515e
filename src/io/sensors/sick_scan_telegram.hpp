#pragma once
/// The `sSN LMDscandata` telegram of SICK's 2D scanners (TiM, LMS) in CoLa-B: device and scan
/// counters, times, and per channel (DIST1, RSSI1, ...) the scale factor and offset, the start
/// angle in 1/10000°, the angular step in 1/10000° and the values. Decoding returns plainly
/// (false and a reason) — it runs once per telegram on the acquisition's hot path.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace helix::sick {

struct ScanChannel {
  std::string name;           ///< "DIST1", "RSSI1", ...
  int bits = 16;              ///< 16 or 8: the width of each value
  float scale = 1.0f;         ///< value × scale + offset = mm (DIST) or intensity (RSSI)
  float offset = 0.0f;
  std::int32_t start_angle_1e4_deg = 0;  ///< angle of the first value, SICK's 1/10000°
  std::uint16_t step_1e4_deg = 0;        ///< angle between values, 1/10000°
  std::vector<std::uint16_t> values;

  // Divided, not multiplied by 1e-4: the nearest double to the decimal SICK states (0.3333).
  double start_angle_deg() const { return start_angle_1e4_deg / 1e4; }
  double step_deg() const { return step_1e4_deg / 1e4; }
};

struct ScanTelegram {
  std::uint16_t version = 0;
  std::uint16_t device_number = 0;
  std::uint32_t serial_number = 0;
  std::uint16_t device_status = 0;
  std::uint16_t telegram_counter = 0;  ///< +1 for each telegram sent (wraps at 2^16)
  std::uint16_t scan_counter = 0;      ///< +1 for each scan measured (wraps at 2^16)
  std::uint32_t time_since_startup_us = 0;    ///< start of the scan (wraps at 2^32)
  std::uint32_t time_of_transmission_us = 0;
  std::uint32_t scan_frequency_1e2_hz = 0;    ///< 1500 = 15 Hz
  std::uint32_t measurement_frequency_1e2_hz = 0;  ///< SICK's unit: 100 Hz
  std::vector<ScanChannel> channels16;
  std::vector<ScanChannel> channels8;

  double scan_frequency_hz() const { return scan_frequency_1e2_hz / 100.0; }
  /// The channel of that name (16- or 8-bit), or nullptr.
  const ScanChannel* channel(const std::string& name) const;
};

/// True when the payload starts with the telegram's command ("sSN LMDscandata ").
bool is_scan_telegram(std::span<const std::uint8_t> payload);

/// Decodes one frame payload. False (with `why`) on a telegram cut short or inconsistent; `out`
/// keeps its buffers across calls so a stream decodes without allocating.
bool decode_scan_telegram(std::span<const std::uint8_t> payload, ScanTelegram& out,
                          std::string& why);

}  // namespace helix::sick
