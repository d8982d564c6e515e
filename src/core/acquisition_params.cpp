#include "core/acquisition_params.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/params_json.hpp"

namespace helix {

const ParamTable<AcquisitionParams>& AcquisitionParams::params() {
  static const ParamTable<AcquisitionParams> table = [] {
    using A = AcquisitionParams;
    ParamTable<A> t("acquisition");
    // Ranges here are the absolute bounds; the rig's own limits are checked in validate().
    t.real("sample_rate_hz", "sample-rate", "Hz", &A::sample_rate_hz, 1, 1e7,
           "samples per second; the interface sets a whole number of microseconds");
    t.integer("buffer_size_samples", "buffer-size", "samples", &A::buffer_size_samples, 1, 1e9,
              "library sample buffer (at least the rig's minimum, 5000)");
    t.integer("callback_threshold_samples", "callback-threshold", "samples",
              &A::callback_threshold_samples, 1, 1e9,
              "samples handed to the application per block (at most the buffer size)");
    t.boolean("filter_enabled", "filter", &A::filter_enabled,
              "drop ranges outside [min-range, max-range] in the library (--no-filter turns it off)");
    t.real("min_range_m", "min-range", "m", &A::min_range_m, 0, 1000, "shortest valid range");
    t.real("max_range_m", "max-range", "m", &A::max_range_m, 0, 1000, "longest valid range");
    t.real("sampling_time_s", "sampling-time", "s", &A::sampling_time_s, 0, 1e6,
           "how long to sample (default: vertical range / (2 × mirror speed))");
    t.real("vertical_range_deg", "vertical-range", "deg", &A::vertical_range_deg, 0, 360,
           "beam elevation to sweep");
    t.real("scanner_speed_deg_s", "scanner-speed", "deg/s", &A::scanner_speed_deg_s, 0, 1e5,
           "azimuth head speed");
    t.real("mirror_speed_deg_min", "mirror-speed", "deg/min", &A::mirror_speed_deg_min, 0, 1e5,
           "mirror speed");
    return t;
  }();
  return table;
}

std::int64_t sample_interval_us(double requested_rate_hz) {
  // Whole microseconds, truncated: the thesis' example (2.4.6) sets 101 samples/s as 9900 µs
  // (1e6 / 101 = 9900.99), giving 101.01 samples/s. The tiny epsilon keeps exact quotients such as
  // 1e6 / 10000 from falling one µs short through rounding error.
  return static_cast<std::int64_t>(std::floor(1e6 / requested_rate_hz + 1e-9));
}

double actual_sample_rate_hz(double requested_rate_hz) {
  return 1e6 / static_cast<double>(sample_interval_us(requested_rate_hz));
}

double sampling_time_for_vertical_range_s(double vertical_range_deg, double mirror_speed_deg_min,
                                          const RigProfile& rig) {
  // Derived, the sampling time is only as good as these two: a zero one is blamed here, by its
  // own flag, not later as "sampling time must be positive".
  if (!(mirror_speed_deg_min > 0))
    throw Error::usage("--mirror-speed",
                       "mirror speed must be positive to derive the sampling time from the "
                       "vertical range (or give --sampling-time)");
  if (!(vertical_range_deg > 0))
    throw Error::usage("--vertical-range",
                       "vertical range must be positive to derive the sampling time from it (or "
                       "give --sampling-time)");
  // The mirror turns vertical/factor degrees at mirror_speed °/min.
  const double mirror_turn_deg = vertical_range_deg / rig.elevation_per_mirror_deg;
  return mirror_turn_deg / (mirror_speed_deg_min / 60.0);
}

void check_sample_rate(double hz, const RigProfile& rig) {
  if (!(hz >= rig.sample_rate_min_hz && hz <= rig.sample_rate_max_hz))
    throw Error::usage("--sample-rate", "sample rate " + format_number(hz) +
                                            " Hz is outside the interface's [" +
                                            format_number(rig.sample_rate_min_hz) + ", " +
                                            format_number(rig.sample_rate_max_hz) + "] Hz");
}

void check_sample_rate_json(const nlohmann::json& j, const RigProfile& rig) {
  if (!j.is_object()) return;
  auto it = j.find("sample_rate_hz");
  if (it != j.end() && it->is_number()) check_sample_rate(it->get<double>(), rig);
}

void apply_sampling_time_rule(AcquisitionParams& p, bool sampling_time_given,
                              const RigProfile& rig, const std::string& give_instead) {
  if (sampling_time_given) return;
  if (!(p.mirror_speed_deg_min > 0))
    throw Error::usage("--mirror-speed",
                       "mirror speed must be positive to derive the sampling time from the "
                       "vertical range (or give " + give_instead + ")");
  p.sampling_time_s =
      sampling_time_for_vertical_range_s(p.vertical_range_deg, p.mirror_speed_deg_min, rig);
}

void validate(const AcquisitionParams& p, const RigProfile& rig) {
  const auto& table = AcquisitionParams::params();
  auto fail = [](const std::string& flag, const std::string& what) {
    throw Error::usage("--" + flag, what);
  };
  auto num = [](double v) { return format_number(v); };
  // The rig's own range first: it is the one that applies (the table's [1, 1e7] Hz only bounds
  // any interface).
  check_sample_rate(p.sample_rate_hz, rig);
  table.validate(p);
  if (p.buffer_size_samples < rig.buffer_min_samples)
    fail("buffer-size", "buffer size " + std::to_string(p.buffer_size_samples) +
                            " is below the library's minimum of " +
                            std::to_string(rig.buffer_min_samples) + " samples");
  if (p.callback_threshold_samples > p.buffer_size_samples)
    fail("callback-threshold", "callback threshold " +
                                   std::to_string(p.callback_threshold_samples) +
                                   " exceeds the buffer size " +
                                   std::to_string(p.buffer_size_samples) + " samples");
  if (p.min_range_m >= p.max_range_m)
    fail("min-range", "min range " + num(p.min_range_m) + " m must be below max range " +
                          num(p.max_range_m) + " m");
  if (p.max_range_m > rig.sensor_max_range_m)
    fail("max-range", "max range " + num(p.max_range_m) + " m exceeds the sensor's " +
                          num(rig.sensor_max_range_m) + " m");
  if (!(p.sampling_time_s > 0)) fail("sampling-time", "sampling time must be positive");
}

nlohmann::json to_json(const AcquisitionParams& p) { return AcquisitionParams::params().to_json(p); }

AcquisitionParams acquisition_params_from_json(const nlohmann::json& j, const std::string& source,
                                               ErrorKind kind) {
  AcquisitionParams p;
  AcquisitionParams::params().apply_json(p, j, source, kind);
  // The one cross-key rule a stored header can break on its own (the rest depend on the rig).
  if (!(p.min_range_m < p.max_range_m))
    throw Error(kind, source,
                "min_range_m " + format_number(p.min_range_m) + " must be below max_range_m " +
                    format_number(p.max_range_m));
  return p;
}

}  // namespace helix
