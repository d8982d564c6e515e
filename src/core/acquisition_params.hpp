#pragma once
/// Acquisition parameters (2.4.3–2.4.10): the same names for plan, simulate, acquire and the web API.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/params.hpp"
#include "core/rig_profile.hpp"

namespace helix {

struct AcquisitionParams {
  double sample_rate_hz = 10000.0;          ///< requested; the interface rounds to whole µs
  std::int64_t buffer_size_samples = 800000;  ///< library buffer (Fig. 2.15's default)
  std::int64_t callback_threshold_samples = 1000;
  bool filter_enabled = true;               ///< min/max valid range filtering (2.4.9)
  double min_range_m = 0.0;
  double max_range_m = 15.0;
  double sampling_time_s = 20.0;            ///< 60° at 90 °/min (2.4.10)
  double vertical_range_deg = 60.0;         ///< beam elevation swept
  double scanner_speed_deg_s = 460.0;       ///< azimuth head speed
  double mirror_speed_deg_min = 90.0;       ///< mirror speed

  static const ParamTable<AcquisitionParams>& params();
};

/// Sample interval the interface uses: whole microseconds, truncated (2.4.6).
std::int64_t sample_interval_us(double requested_rate_hz);
/// 1e6 / interval: 101 requested → 9900 µs → 101.0101 samples/s (the thesis' example).
double actual_sample_rate_hz(double requested_rate_hz);
/// Sampling time = vertical range / (2 × mirror speed), with the mirror factor of the rig (2.4.10).
/// Throws Error::usage naming --mirror-speed or --vertical-range when either is not positive.
double sampling_time_for_vertical_range_s(double vertical_range_deg, double mirror_speed_deg_min,
                                          const RigProfile& rig);
/// The sampling-time rule every front end applies (2.4.10): a sampling time the user gave stands;
/// otherwise it is set from the vertical range and the mirror speed. Throws Error::usage naming
/// --mirror-speed when that speed is not positive; `give_instead` says how the user gives the
/// sampling time ("--sampling-time" on the command line, "sampling_time_s" in JSON).
void apply_sampling_time_rule(AcquisitionParams& p, bool sampling_time_given,
                              const RigProfile& rig, const std::string& give_instead);

/// Every range and cross-parameter rule of SPEC §2.1 against the rig: throws Error::usage naming
/// the parameter (by its CLI flag) and the valid range. No clamping, no zeroing.
void validate(const AcquisitionParams& p, const RigProfile& rig);

/// Throws Error::usage("--sample-rate") unless `hz` is inside the rig's interface range: the range
/// that applies, checked before the parameter table's generic [1, 1e7] Hz when reading JSON.
void check_sample_rate(double hz, const RigProfile& rig);
/// check_sample_rate of `j["sample_rate_hz"]` when `j` is an object holding a number there.
void check_sample_rate_json(const nlohmann::json& j, const RigProfile& rig);

nlohmann::json to_json(const AcquisitionParams& p);
AcquisitionParams acquisition_params_from_json(const nlohmann::json& j, const std::string& source,
                                               ErrorKind kind = ErrorKind::usage);

}  // namespace helix
