#pragma once
/// One reading as the library layer (CTI-HSIF, appendix C) delivers it to the application.

#include <cstdint>

namespace helix {

/// Status bits of a sample. The low byte mirrors what the HSIF reports; the rest is ours.
namespace sample_status {
inline constexpr std::uint16_t kWeakSignal = 1u << 0;       ///< sensor flagged a weak/no return
inline constexpr std::uint16_t kSaturated = 1u << 1;        ///< sensor flagged a saturated return
inline constexpr std::uint16_t kIndexAzimuth = 1u << 2;     ///< GP input: azimuth index pulse seen
inline constexpr std::uint16_t kIndexElevation = 1u << 3;   ///< GP input: elevation index pulse seen
inline constexpr std::uint16_t kRangeFiltered = 1u << 8;    ///< outside min/max valid range: range zeroed
inline constexpr std::uint16_t kEncoderUnknown = 1u << 9;   ///< before the first index pulse
inline constexpr std::uint16_t kSignalFiltered = 1u << 10;  ///< outside the amplitude/ambient/temperature filter: range zeroed
}  // namespace sample_status

/// A calibrated sample: range, encoders, signal and time. Plain data, 40 bytes.
struct Sample {
  double range_m = 0.0;           ///< calibrated range; 0 when filtered out
  double e2_deg = 0.0;            ///< elevation encoder (mirror) angle, 0..360° from its index
  std::int64_t time_ns = 0;       ///< time since the start of sampling
  std::uint32_t raw_e1 = 0;       ///< azimuth encoder count, 1..azimuth_counts_per_rev
  std::uint32_t raw_e2 = 0;       ///< elevation encoder count, 0..elevation_counts_per_rev-1
  float temperature_c = 0.0f;     ///< sensor internal temperature
  std::uint8_t amplitude = 0;     ///< reflected-signal amplitude 0..255 (≈ log of power)
  std::uint8_t ambient = 0;       ///< ambient light 0..255
  std::uint16_t status = 0;       ///< sample_status bits

  friend bool operator==(const Sample&, const Sample&) = default;
};

/// Largest range any sample may carry (m): far beyond every laser rangefinder, small enough that
/// extents and cell sizes derived from points stay finite.
inline constexpr double kMaxSampleRangeM = 1e4;

/// A sample no encoder or sensor can have produced: a non-finite, negative or absurd range, or a
/// non-finite E2 or one more than a turn outside [0, 360). Read from a file, it is damage:
/// preprocessing and the jump check skip it and count it (docs/errors.md), so no value read from
/// a file decides how long a loop runs.
inline bool is_damaged(const Sample& s) {
  return !(s.range_m >= 0.0 && s.range_m <= kMaxSampleRangeM) ||
         !(s.e2_deg >= -360.0 && s.e2_deg < 720.0);
}

}  // namespace helix
