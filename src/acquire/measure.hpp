#pragma once
/// The measurements before sampling (SPEC §2.2, thesis 2.4.2–2.4.5): sensor temperature (and the
/// wait for its set point), mirror speed, scanner speed and the approximate maximum range. Each
/// runs over the Device interface only, so the CLI, the web UI and any driver share them.

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>

#include "core/acquisition_params.hpp"
#include "core/params.hpp"
#include "device/device.hpp"

namespace helix::acquire {

/// The short sampling session a measurement runs. `params` are what the device is configured
/// with: a virtual rig also takes its motor speeds from them; a real rig measures its own.
struct MeasureOptions {
  AcquisitionParams params;  ///< its own table (AcquisitionParams::params())
  double window_s = 2.0;

  /// window_s (--window); help, unit and range written there.
  static const ParamTable<MeasureOptions>& table();
};

/// Current sensor temperature (2.4.2). Error::device when the device reports none.
double measure_temperature_c(Device& device);

struct WarmupOptions {
  AcquisitionParams params;  ///< the session that lets time pass (a virtual rig warms up in it)
  double tolerance_c = 0.1;
  double timeout_s = 1800.0;
  WarmupOptions() {
    params.sample_rate_hz = 1000.0;  // one interface chunk a second: progress, little work
    params.buffer_size_samples = 5000;
  }

  /// tolerance_c (--tolerance), timeout_s (--timeout).
  static const ParamTable<WarmupOptions>& table();
};

struct WarmupResult {
  double temperature_c = 0.0;
  double set_point_c = 0.0;
  double waited_s = 0.0;  ///< device time (sample times) spent waiting
  bool reached = false;
};

/// Samples until the sensor reaches the rig's set point, calling `progress(temperature_c,
/// waited_s)` after each block; returns at once when it is already warm. Not reaching it before
/// the timeout or the end of the device's samples is a result (reached = false), not an error.
WarmupResult wait_until_warm(Device& device, const WarmupOptions& options,
                             const std::function<void(double, double)>& progress = {});

struct SpeedMeasurement {
  double speed = 0.0;              ///< deg/min (mirror) or deg/s (scanner)
  double window_s = 0.0;           ///< time the speed was averaged over
  double turned_deg = 0.0;         ///< angle turned in it
  std::uint64_t samples = 0;       ///< samples used
  bool whole_revolutions = false;  ///< scanner: averaged over whole head turns (ripple-free)
};

/// Mirror speed in deg/min from the E2 angle (2.4.3), unwrapped across its 360° → 0° wrap.
SpeedMeasurement measure_mirror_speed(Device& device, const MeasureOptions& options);
/// Scanner speed in deg/s from the unwrapped RawE1 (2.4.4), over the whole head revolutions in
/// the window, so the once- and twice-per-revolution ripple averages out.
SpeedMeasurement measure_scanner_speed(Device& device, const MeasureOptions& options);
double measure_mirror_speed_deg_min(Device& device, double window_s = 2.0);
double measure_scanner_speed_deg_s(Device& device, double window_s = 2.0);

struct MaxRangeOptions {
  int neighbours = 2;
  double tolerance_m = 0.05;
  double tolerance_fraction = 0.02;
  int min_amplitude = 1;
  double margin_fraction = 0.05;

  /// Every field, with its help, unit and range.
  static const ParamTable<MaxRangeOptions>& params();
};

struct MaxRangeResult {
  double max_range_m = 0.0;             ///< highest range that is not noise
  int amplitude = 0;                    ///< its amplitude
  double highest_range_m = 0.0;         ///< highest range read at all (possibly noise)
  std::uint64_t rejected_as_noise = 0;  ///< higher readings rejected
  double suggested_max_range_m = 0.0;   ///< max-range filter: slightly above, ≤ the sensor's
  std::uint64_t samples = 0;
  double window_s = 0.0;
};

/// Approximate maximum range (2.4.5): the highest range whose amplitude is a real return and
/// whose neighbouring samples agree with it. The session runs without the range filter.
/// Error::device when no sample in the window is a real return.
MaxRangeResult measure_max_range(Device& device, const MeasureOptions& options,
                                 const MaxRangeOptions& max_range = {});

nlohmann::json to_json(const WarmupResult& r);
nlohmann::json to_json(const SpeedMeasurement& m, const char* unit_key);
nlohmann::json to_json(const MaxRangeResult& r);

}  // namespace helix::acquire
