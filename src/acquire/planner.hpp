#pragma once
/// The acquisition planner (SPEC §2.1, thesis 2.4.3–2.4.10): sampling time, the sample rate a
/// scanner speed needs (from the rig's speed-ripple model, Table 2.6), buffer, callback threshold,
/// expected tours and resolution, and the warnings the thesis' user manual left to tables.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/params.hpp"
#include "core/rig_profile.hpp"

namespace helix::acquire {

/// What the user chose. The `*_given` flags say which optional parameters were set; the others
/// are derived (sample rate → the recommended one, buffer → the one helixscan needs, sampling
/// time → vertical range / (2 × mirror speed)).
struct PlanRequest {
  AcquisitionParams params;  ///< scanner speed, mirror speed and vertical range are required
  bool sample_rate_given = false;
  bool buffer_size_given = false;
  bool sampling_time_given = false;
  double resolution_range_m = 0.0;
  double rate_step_hz = 1000.0;

  /// resolution_range_m (--range), rate_step_hz (--rate-step); the AcquisitionParams have their
  /// own table.
  static const ParamTable<PlanRequest>& table();
};

struct Plan {
  double scanner_speed_deg_s = 0.0;
  double mirror_speed_deg_min = 0.0;
  double vertical_range_deg = 0.0;

  double sampling_time_s = 0.0;            ///< used (given, or from the vertical range)
  double sampling_time_for_range_s = 0.0;  ///< vertical range / (2 × mirror speed), 2.4.10
  double swept_elevation_deg = 0.0;        ///< beam elevation the sampling time sweeps

  double mean_count_rate_hz = 0.0;          ///< RawE1 counts/s at the mean speed (speed × N / 360)
  double peak_speed_factor = 0.0;           ///< peak / mean head speed from the ripple model
  double min_sample_rate_hz = 0.0;          ///< the peak count rate: no RawE1 jumps from here up
  double recommended_sample_rate_hz = 0.0;  ///< smallest step multiple at or above the minimum
  double max_jump_free_speed_deg_s = 0.0;   ///< fastest head the interface's top rate keeps up with

  double sample_rate_hz = 0.0;  ///< requested (or the recommended one)
  std::int64_t sample_interval_us = 0;
  double actual_sample_rate_hz = 0.0;  ///< after the whole-µs rule (2.4.6)
  double expected_jumps = 0.0;         ///< model estimate over the sampling time (Eq. 3.20)
  std::int64_t expected_samples = 0;

  std::int64_t buffer_size_thesis = 0;   ///< sampling time × rate (2.4.7): its writer fell behind
  std::int64_t buffer_size_needed = 0;   ///< what helixscan's recorder needs (it keeps up)
  std::int64_t buffer_size_samples = 0;  ///< used (given, or the needed one)
  std::int64_t callback_threshold_samples = 0;  ///< used
  double callback_interval_s = 0.0;             ///< time between callback blocks

  double expected_tours = 0.0;   ///< head revolutions in the sampling time
  double points_per_tour = 0.0;  ///< samples per head revolution

  double resolution_range_m = 0.0;
  double horizontal_step_deg = 0.0;        ///< head turn between consecutive samples
  double encoder_step_deg = 0.0;           ///< one RawE1 count
  double horizontal_resolution_deg = 0.0;  ///< the coarser of the two
  double horizontal_resolution_m = 0.0;    ///< at resolution_range_m
  double vertical_resolution_deg = 0.0;    ///< beam elevation gained per tour
  double vertical_resolution_m = 0.0;      ///< at resolution_range_m

  std::vector<std::string> warnings;
};

/// Fraction of consecutive sample pairs whose RawE1 skips a count at `actual_rate_hz` for a mean
/// head speed: the ripple model averaged over the head angle (time-weighted) and the drift phase.
/// 0 when the rate is at or above the minimum.
double expected_jump_fraction(double mean_speed_deg_s, double actual_rate_hz,
                              const RigProfile& rig);

/// Minimum sample rate for a mean head speed: the model's peak RawE1 count rate (Table 2.6).
double min_sample_rate_hz(double mean_speed_deg_s, const RigProfile& rig);
/// The smallest multiple of `step_hz` whose whole-µs actual rate is at or above the minimum,
/// within the rig's rate limits.
double recommended_sample_rate_hz(double mean_speed_deg_s, const RigProfile& rig,
                                  double step_hz = 1000.0);

/// Throws Error::usage naming the parameter (by its flag) and its valid range for any invalid
/// value or combination; otherwise computes the plan.
Plan make_plan(const PlanRequest& request, const RigProfile& rig);

/// SPEC §8 keys (sampling_time_s, min_sample_rate_hz, recommended_sample_rate_hz,
/// actual_sample_rate_hz, buffer_size_thesis, buffer_size_needed, expected_tours,
/// points_per_tour, warnings) and the rest of the plan.
nlohmann::json to_json(const Plan& plan);

/// A few lines for a terminal.
std::string describe(const Plan& plan);

}  // namespace helix::acquire
