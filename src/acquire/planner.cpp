#include "acquire/planner.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace helix::acquire {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Head-angle and drift-phase grids of the jump estimate: the integrand is smooth and periodic in
// both, except where the skip probability starts (a kink), which 2048 × 32 points resolve to
// well under 1 % of the estimate.
constexpr int kAngleSteps = 2048;
constexpr int kDriftSteps = 32;

std::string num(double v) {
  return format_number(v);
}

[[noreturn]] void fail(const std::string& flag, const std::string& what) {
  throw Error::usage("--" + flag, what);
}

/// (0, max] checks for the three speeds and ranges the AcquisitionParams table allows to be 0.
void require_positive(const std::string& flag, const std::string& what, double v, double max,
                      const std::string& unit) {
  if (!(v > 0.0 && v <= max))
    fail(flag, what + " " + num(v) + " " + unit + " is outside the valid range (0, " + num(max) +
                   "] " + unit);
}

void validate_request(const PlanRequest& r, const RigProfile& rig) {
  PlanRequest::table().validate(r);
  const AcquisitionParams& p = r.params;
  require_positive("scanner-speed", "scanner speed", p.scanner_speed_deg_s, 1e5, "deg/s");
  require_positive("mirror-speed", "mirror speed", p.mirror_speed_deg_min, 1e5, "deg/min");
  require_positive("vertical-range", "vertical range", p.vertical_range_deg, 360.0, "deg");
  if (r.sampling_time_given)
    require_positive("sampling-time", "sampling time", p.sampling_time_s, 1e6, "s");
  if (!(r.resolution_range_m >= 0.0 && r.resolution_range_m <= rig.sensor_max_range_m))
    fail("range", "range " + num(r.resolution_range_m) + " m is outside the valid range (0, " +
                      num(rig.sensor_max_range_m) + "] m");
  // Sample rate, buffer, threshold, min/max range: the rules every verb shares.
  AcquisitionParams checked = p;
  if (!r.sample_rate_given) checked.sample_rate_hz = rig.sample_rate_min_hz;
  if (!r.buffer_size_given)
    checked.buffer_size_samples = std::max<std::int64_t>(
        {checked.buffer_size_samples, rig.buffer_min_samples, p.callback_threshold_samples});
  if (!r.sampling_time_given) checked.sampling_time_s = 1.0;
  validate(checked, rig);
  if (p.max_range_m <= 0.0)
    fail("max-range", "max range " + num(p.max_range_m) + " m is outside the valid range (0, " +
                          num(rig.sensor_max_range_m) + "] m");
}

}  // namespace

double min_sample_rate_hz(double mean_speed_deg_s, const RigProfile& rig) {
  // Consecutive samples can skip a count only where the head turns more than one count per
  // sample interval: the highest instantaneous count rate is the rate that never skips (2.4.4).
  return azimuth_peak_count_rate_hz(mean_speed_deg_s, rig);
}

double recommended_sample_rate_hz(double mean_speed_deg_s, const RigProfile& rig, double step_hz) {
  const double minimum = min_sample_rate_hz(mean_speed_deg_s, rig);
  double rate = std::max(step_hz, std::ceil(minimum / step_hz) * step_hz);
  // The interface rounds to whole µs, which only ever raises the rate; still check it.
  while (actual_sample_rate_hz(rate) < minimum) rate += step_hz;
  return std::clamp(rate, rig.sample_rate_min_hz, rig.sample_rate_max_hz);
}

double expected_jump_fraction(double mean_speed_deg_s, double actual_rate_hz,
                              const RigProfile& rig) {
  if (actual_rate_hz >= min_sample_rate_hz(mean_speed_deg_s, rig)) return 0.0;
  // Instantaneous count rate c(θ, φ) = mean counts/s × norm × (1 + D sin φ) × (1 + r(θ)). A
  // sample interval spans a = c / rate counts; it crosses two boundaries (a jump) with
  // probability clamp(a − 1, 0, 1). Samples fall on head angles in proportion to the time spent
  // there, 1 / (1 + r(θ)); the drift phase of a scan is unknown, so it is averaged.
  const double counts_per_s = mean_speed_deg_s * rig.azimuth_counts_per_rev / 360.0;
  const double norm = azimuth_ripple_norm(rig);
  double weighted = 0.0, weights = 0.0;
  for (int i = 0; i < kAngleSteps; ++i) {
    const double r = azimuth_ripple(rig, 2.0 * kPi * (i + 0.5) / kAngleSteps);
    const double w = 1.0 / (1.0 + r);
    for (int j = 0; j < kDriftSteps; ++j) {
      const double drift = rig.azimuth_drift * std::sin(2.0 * kPi * (j + 0.5) / kDriftSteps);
      const double a = counts_per_s * norm * (1.0 + drift) * (1.0 + r) / actual_rate_hz;
      weighted += w * std::clamp(a - 1.0, 0.0, 1.0);
      weights += w;
    }
  }
  return weighted / weights;
}

const ParamTable<PlanRequest>& PlanRequest::table() {
  static const ParamTable<PlanRequest> table = [] {
    ParamTable<PlanRequest> t("plan");
    // The rig's sensor range bounds it further (validate_request).
    t.real("resolution_range_m", "range", "m", &PlanRequest::resolution_range_m, 0, 1000,
           "range at which to state the resolution (0 = at --max-range)");
    t.real("rate_step_hz", "rate-step", "Hz", &PlanRequest::rate_step_hz, 1, 50000,
           "recommended rates are whole multiples of this (the thesis tried steps of 1000, "
           "Table 2.6)");
    return t;
  }();
  return table;
}

Plan make_plan(const PlanRequest& request, const RigProfile& rig) {
  validate_request(request, rig);
  const AcquisitionParams& p = request.params;
  Plan plan;
  plan.scanner_speed_deg_s = p.scanner_speed_deg_s;
  plan.mirror_speed_deg_min = p.mirror_speed_deg_min;
  plan.vertical_range_deg = p.vertical_range_deg;
  auto warn = [&](std::string w) { plan.warnings.push_back(std::move(w)); };

  // Sampling time (2.4.10): the mirror turns vertical / factor degrees.
  plan.sampling_time_for_range_s =
      sampling_time_for_vertical_range_s(p.vertical_range_deg, p.mirror_speed_deg_min, rig);
  plan.sampling_time_s =
      request.sampling_time_given ? p.sampling_time_s : plan.sampling_time_for_range_s;
  plan.swept_elevation_deg =
      plan.sampling_time_s * p.mirror_speed_deg_min / 60.0 * rig.elevation_per_mirror_deg;
  if (request.sampling_time_given &&
      std::fabs(plan.sampling_time_s - plan.sampling_time_for_range_s) >
          0.01 * plan.sampling_time_for_range_s)
    warn(
        fmt::format("sampling time {:.3g} s sweeps {:.3g} deg of elevation, not the vertical "
                    "range {:.3g} deg (that takes {:.3g} s)",
                    plan.sampling_time_s, plan.swept_elevation_deg, p.vertical_range_deg,
                    plan.sampling_time_for_range_s));

  // Sample rate (2.4.4, 2.4.6, Table 2.6).
  plan.mean_count_rate_hz = p.scanner_speed_deg_s * rig.azimuth_counts_per_rev / 360.0;
  plan.peak_speed_factor = azimuth_peak_speed_factor(rig);
  plan.min_sample_rate_hz = min_sample_rate_hz(p.scanner_speed_deg_s, rig);
  plan.recommended_sample_rate_hz =
      recommended_sample_rate_hz(p.scanner_speed_deg_s, rig, request.rate_step_hz);
  plan.max_jump_free_speed_deg_s =
      rig.sample_rate_max_hz / (rig.azimuth_counts_per_rev / 360.0 * plan.peak_speed_factor);
  plan.sample_rate_hz =
      request.sample_rate_given ? p.sample_rate_hz : plan.recommended_sample_rate_hz;
  plan.sample_interval_us = sample_interval_us(plan.sample_rate_hz);
  plan.actual_sample_rate_hz = actual_sample_rate_hz(plan.sample_rate_hz);
  const auto time_us = static_cast<std::int64_t>(std::llround(plan.sampling_time_s * 1e6));
  plan.expected_samples = (time_us + plan.sample_interval_us - 1) / plan.sample_interval_us;
  plan.expected_jumps =
      expected_jump_fraction(p.scanner_speed_deg_s, plan.actual_sample_rate_hz, rig) *
      static_cast<double>(plan.expected_samples);
  if (plan.min_sample_rate_hz > rig.sample_rate_max_hz)
    warn(
        fmt::format("scanner speed {:.4g} deg/s needs {:.0f} samples/s to avoid RawE1 jumps, "
                    "above the interface's {:.0f}: jumps are unavoidable; slow the head below "
                    "{:.0f} deg/s",
                    p.scanner_speed_deg_s, plan.min_sample_rate_hz, rig.sample_rate_max_hz,
                    plan.max_jump_free_speed_deg_s));
  else if (plan.actual_sample_rate_hz < plan.min_sample_rate_hz)
    warn(
        fmt::format("sample rate {:.2f} samples/s is below the {:.0f} the head's peak speed "
                    "needs: about {:.0f} RawE1 jumps expected (Eq. 3.20); use {:.0f} or more",
                    plan.actual_sample_rate_hz, plan.min_sample_rate_hz, plan.expected_jumps,
                    plan.recommended_sample_rate_hz));
  if (p.scanner_speed_deg_s < 350.0 || p.scanner_speed_deg_s > 620.0)
    warn(
        fmt::format("scanner speed {:.4g} deg/s is outside the 350-620 deg/s the ripple model "
                    "was calibrated on (Table 2.6)",
                    p.scanner_speed_deg_s));

  // Buffer and callback threshold (2.4.7, 2.4.8).
  plan.callback_threshold_samples = p.callback_threshold_samples;
  plan.buffer_size_thesis = plan.expected_samples;
  // The recorder keeps up, so the buffer only has to hold one block waiting for the consumer
  // plus the interface chunk arriving meanwhile — never less than the library's minimum.
  plan.buffer_size_needed = std::max<std::int64_t>(
      rig.buffer_min_samples, plan.callback_threshold_samples + rig.half_fifo_samples());
  plan.buffer_size_samples =
      request.buffer_size_given ? p.buffer_size_samples : plan.buffer_size_needed;
  if (plan.buffer_size_samples < plan.buffer_size_needed)
    warn(
        fmt::format("buffer of {} samples is below the {} a callback threshold of {} needs "
                    "(one block plus one {}-sample interface chunk)",
                    plan.buffer_size_samples, plan.buffer_size_needed,
                    plan.callback_threshold_samples, rig.half_fifo_samples()));
  if (plan.buffer_size_thesis < rig.buffer_min_samples)
    warn(fmt::format("the whole scan ({} samples) is below the library's minimum buffer of {}",
                     plan.buffer_size_thesis, rig.buffer_min_samples));
  plan.callback_interval_s =
      static_cast<double>(plan.callback_threshold_samples) / plan.actual_sample_rate_hz;

  // Tours and resolution (2.4.3, 2.4.4).
  const double tour_s = 360.0 / p.scanner_speed_deg_s;
  plan.expected_tours = plan.sampling_time_s / tour_s;
  plan.points_per_tour = plan.actual_sample_rate_hz * tour_s;
  plan.resolution_range_m =
      request.resolution_range_m > 0.0 ? request.resolution_range_m : p.max_range_m;
  plan.horizontal_step_deg = p.scanner_speed_deg_s / plan.actual_sample_rate_hz;
  plan.encoder_step_deg = 360.0 / rig.azimuth_counts_per_rev;
  plan.horizontal_resolution_deg = std::max(plan.horizontal_step_deg, plan.encoder_step_deg);
  plan.horizontal_resolution_m =
      plan.resolution_range_m * plan.horizontal_resolution_deg * kDegToRad;
  plan.vertical_resolution_deg =
      p.mirror_speed_deg_min / 60.0 * rig.elevation_per_mirror_deg * tour_s;
  plan.vertical_resolution_m = plan.resolution_range_m * plan.vertical_resolution_deg * kDegToRad;
  return plan;
}

nlohmann::json to_json(const Plan& plan) {
  return {
      {"scanner_speed_deg_s", plan.scanner_speed_deg_s},
      {"mirror_speed_deg_min", plan.mirror_speed_deg_min},
      {"vertical_range_deg", plan.vertical_range_deg},
      {"sampling_time_s", plan.sampling_time_s},
      {"sampling_time_for_range_s", plan.sampling_time_for_range_s},
      {"swept_elevation_deg", plan.swept_elevation_deg},
      {"mean_count_rate_hz", plan.mean_count_rate_hz},
      {"peak_speed_factor", plan.peak_speed_factor},
      {"min_sample_rate_hz", plan.min_sample_rate_hz},
      {"recommended_sample_rate_hz", plan.recommended_sample_rate_hz},
      {"max_jump_free_speed_deg_s", plan.max_jump_free_speed_deg_s},
      {"sample_rate_hz", plan.sample_rate_hz},
      {"sample_interval_us", plan.sample_interval_us},
      {"actual_sample_rate_hz", plan.actual_sample_rate_hz},
      {"expected_samples", plan.expected_samples},
      {"expected_jumps", plan.expected_jumps},
      {"buffer_size_thesis", plan.buffer_size_thesis},
      {"buffer_size_needed", plan.buffer_size_needed},
      {"buffer_size_samples", plan.buffer_size_samples},
      {"callback_threshold_samples", plan.callback_threshold_samples},
      {"callback_interval_s", plan.callback_interval_s},
      {"expected_tours", plan.expected_tours},
      {"points_per_tour", plan.points_per_tour},
      {"resolution_range_m", plan.resolution_range_m},
      {"horizontal_step_deg", plan.horizontal_step_deg},
      {"encoder_step_deg", plan.encoder_step_deg},
      {"horizontal_resolution_deg", plan.horizontal_resolution_deg},
      {"horizontal_resolution_m", plan.horizontal_resolution_m},
      {"vertical_resolution_deg", plan.vertical_resolution_deg},
      {"vertical_resolution_m", plan.vertical_resolution_m},
      {"warnings", plan.warnings},
  };
}

std::string describe(const Plan& p) {
  std::string s;
  s += fmt::format("sampling time      {:.3g} s ({:.3g} deg of elevation at {:.4g} deg/min)\n",
                   p.sampling_time_s, p.swept_elevation_deg, p.mirror_speed_deg_min);
  s += fmt::format(
      "sample rate        minimum {:.0f}, recommended {:.0f}, using {:.6g} -> {} us -> {:.2f} "
      "samples/s\n",
      p.min_sample_rate_hz, p.recommended_sample_rate_hz, p.sample_rate_hz, p.sample_interval_us,
      p.actual_sample_rate_hz);
  s += fmt::format("                   (head {:.4g} deg/s = {:.0f} counts/s mean, peak x{:.3f})\n",
                   p.scanner_speed_deg_s, p.mean_count_rate_hz, p.peak_speed_factor);
  s += fmt::format("expected           {} samples, {:.1f} tours, {:.0f} points per tour",
                   p.expected_samples, p.expected_tours, p.points_per_tour);
  s += p.expected_jumps > 0 ? fmt::format(", ~{:.0f} jumps\n", p.expected_jumps) : ", no jumps\n";
  s += fmt::format("buffer             {} samples needed (the thesis' rule: {}); using {}\n",
                   p.buffer_size_needed, p.buffer_size_thesis, p.buffer_size_samples);
  s += fmt::format("callback threshold {} samples (a block every {:.3g} s)\n",
                   p.callback_threshold_samples, p.callback_interval_s);
  s += fmt::format(
      "resolution at {:.3g} m: horizontal {:.4f} deg = {:.1f} mm, vertical {:.3f} deg = {:.1f} "
      "mm\n",
      p.resolution_range_m, p.horizontal_resolution_deg, p.horizontal_resolution_m * 1e3,
      p.vertical_resolution_deg, p.vertical_resolution_m * 1e3);
  for (const auto& w : p.warnings) s += "warning: " + w + "\n";
  return s;
}

}  // namespace helix::acquire
