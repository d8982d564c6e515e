#include "core/rig_profile.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/json_read.hpp"
#include "core/params_json.hpp"

namespace helix {

const ParamTable<RigProfile>& RigProfile::params() {
  static const ParamTable<RigProfile> table = [] {
    using R = RigProfile;
    ParamTable<R> t("rig profile");
    t.text("name", "name", &R::name, "profile name");
    t.text("geometry", "geometry", &R::geometry,
           "helical (the thesis' rig: fast azimuth head, slow mirror) or turntable (a 2D "
           "scanner's vertical fan of beams turned by a turntable)");
    t.integer("azimuth_counts_per_rev", "azimuth-counts-per-rev", "counts", &R::azimuth_counts_per_rev,
              16, 1 << 24, "azimuth encoder counts per head revolution (RawE1 = 1..N)");
    t.real("azimuth_span_deg", "azimuth-span", "deg", &R::azimuth_span_deg, 1, 360,
           "angle the azimuth counts 1..N span (360 for a full head turn; a 2D scanner's fan: "
           "N × its angular step)");
    t.real("azimuth_offset_deg", "azimuth-offset", "deg", &R::azimuth_offset_deg, -360, 360,
           "added to the azimuth Q1");
    t.integer("elevation_counts_per_rev", "elevation-counts-per-rev", "counts",
              &R::elevation_counts_per_rev, 16, 1 << 30, "elevation encoder counts per mirror revolution");
    t.real("elevation_per_mirror_deg", "elevation-per-mirror", "deg/deg", &R::elevation_per_mirror_deg,
           0.01, 10, "beam elevation per degree of mirror turn (2 for a flat mirror, 1 = thesis 3.23)");
    t.real("elevation_offset_deg", "elevation-offset", "deg", &R::elevation_offset_deg, -360, 360,
           "added to the beam elevation Q2");
    t.real("sensor_min_range_m", "sensor-min-range", "m", &R::sensor_min_range_m, 0, 1000,
           "shortest range the sensor measures");
    t.real("sensor_max_range_m", "sensor-max-range", "m", &R::sensor_max_range_m, 0.01, 1000,
           "longest range the sensor measures");
    t.real("range_offset_m", "range-offset", "m", &R::range_offset_m, -10, 10,
           "range offset the library adds to every calibrated range");
    t.real("range_accuracy_m", "range-accuracy", "m", &R::range_accuracy_m, 0, 1, "sensor accuracy");
    t.real("range_repeatability_m", "range-repeatability", "m", &R::range_repeatability_m, 0, 1,
           "sensor repeatability (1 σ)");
    t.integer("range_bits", "range-bits", "bits", &R::range_bits, 8, 32, "bits of the raw range word");
    t.real("temperature_set_point_c", "temperature-set-point", "°C", &R::temperature_set_point_c, -40,
           100, "sensor warm-up target temperature");
    t.real("sample_rate_min_hz", "sample-rate-min", "Hz", &R::sample_rate_min_hz, 1, 1e7,
           "slowest sample rate the interface accepts");
    t.real("sample_rate_max_hz", "sample-rate-max", "Hz", &R::sample_rate_max_hz, 1, 1e7,
           "fastest sample rate the interface accepts");
    t.integer("fifo_bytes", "fifo-bytes", "bytes", &R::fifo_bytes, 16, 1 << 30,
              "interface onboard FIFO size");
    t.integer("sample_bytes", "sample-bytes", "bytes", &R::sample_bytes, 1, 64,
              "bytes per interface sample");
    t.integer("encoder_counter_bits", "encoder-counter-bits", "bits", &R::encoder_counter_bits, 2, 32,
              "width of the interface's wrapping encoder counters");
    t.integer("buffer_min_samples", "buffer-min", "samples", &R::buffer_min_samples, 1, 1 << 30,
              "smallest library buffer");
    t.integer("callback_threshold_default", "callback-threshold-default", "samples",
              &R::callback_threshold_default, 1, 1 << 30, "default callback threshold");
    t.real("mirror_axis_height_m", "mirror-axis-height", "m", &R::mirror_axis_height_m, 0, 100,
           "height of the mirror axis above the floor");
    // Motor model (sim/motors.cpp integrates it; the planner takes its margin from it).
    t.real("azimuth_ripple_1x", "azimuth-ripple-1x", "", &R::azimuth_ripple_1x, 0, 0.5,
           "azimuth speed ripple once per head revolution, as a fraction of the mean speed");
    t.real("azimuth_ripple_2x", "azimuth-ripple-2x", "", &R::azimuth_ripple_2x, 0, 0.5,
           "azimuth speed ripple twice per head revolution, as a fraction of the mean speed");
    t.real("azimuth_ripple_2x_phase_deg", "azimuth-ripple-2x-phase", "deg",
           &R::azimuth_ripple_2x_phase_deg, -360, 360, "phase of the twice-per-revolution ripple");
    t.real("azimuth_drift", "azimuth-drift", "", &R::azimuth_drift, 0, 0.5,
           "slow drift of the azimuth speed, as a fraction of the mean speed");
    t.real("azimuth_drift_period_s", "azimuth-drift-period", "s", &R::azimuth_drift_period_s, 0.1,
           1e6, "period of the slow azimuth speed drift");
    t.real("mirror_ripple", "mirror-ripple", "", &R::mirror_ripple, 0, 0.5,
           "mirror speed ripple, as a fraction of the mean speed");
    t.real("mirror_ripple_cycles_per_rev", "mirror-ripple-cycles", "1/rev",
           &R::mirror_ripple_cycles_per_rev, 1, 1e7,
           "mirror speed ripple cycles per mirror turn (2050: once per motor turn of the gearhead)");
    return t;
  }();
  return table;
}

RigProfile default_rig_profile() { return RigProfile{}; }

RigProfile sick_turntable_rig_profile() {
  RigProfile r;
  r.name = "sick-turntable";
  r.geometry = "turntable";
  // TiM781S: 811 beams 1/3° apart, RawE1 = 1 its first, −135° from straight ahead (SICK's −45°),
  // 811 its last (+135°): one scan is one tour, the wrap 811 → 1 the next scan.
  r.azimuth_counts_per_rev = 811;
  r.azimuth_span_deg = 811.0 / 3.0;
  r.azimuth_offset_deg = -135.0 - 1.0 / 3.0;
  // The turntable has no encoder of its own here: its angle is speed × time, in 0.001° counts.
  r.elevation_counts_per_rev = 360000;
  r.elevation_per_mirror_deg = 1.0;
  r.elevation_offset_deg = 0.0;
  // TiM781S data sheet: 0.05–25 m, systematic error ±60 mm, statistical error 20 mm, 16-bit DIST1.
  r.sensor_min_range_m = 0.05;
  r.sensor_max_range_m = 25.0;
  r.range_accuracy_m = 0.06;
  r.range_repeatability_m = 0.02;
  r.range_bits = 16;
  r.temperature_set_point_c = 25.0;
  // 811 beams × 15 scans/s = 12 165 samples per second.
  r.sample_rate_min_hz = 1.0;
  r.sample_rate_max_hz = 50000.0;
  // A servoed turntable and the scanner's own mirror motor: no ripple, no drift.
  r.azimuth_ripple_1x = 0.0;
  r.azimuth_ripple_2x = 0.0;
  r.azimuth_drift = 0.0;
  r.mirror_ripple = 0.0;
  r.mirror_axis_height_m = 0.3;
  return r;
}

void validate(const RigProfile& rig, const std::string& where, ErrorKind kind) {
  if (rig.name.empty()) throw Error(kind, where, "parameter 'name' must not be empty");
  if (rig.geometry != "helical" && rig.geometry != "turntable")
    throw Error(kind, where,
                "parameter 'geometry' must be helical or turntable, got '" + rig.geometry + "'");
  RigProfile::params().validate(rig, kind);
  auto fail = [&](const std::string& what) { throw Error(kind, where, what); };
  if (rig.sensor_min_range_m >= rig.sensor_max_range_m)
    fail("parameter 'sensor_min_range_m' must be below 'sensor_max_range_m'");
  if (rig.sample_rate_min_hz > rig.sample_rate_max_hz)
    fail("parameter 'sample_rate_min_hz' must not exceed 'sample_rate_max_hz'");
  if (rig.fifo_bytes % (2 * rig.sample_bytes) != 0)
    fail("parameter 'fifo_bytes' must hold a whole number of samples in each half");
  if (rig.callback_threshold_default > rig.buffer_min_samples)
    fail("parameter 'callback_threshold_default' must not exceed 'buffer_min_samples'");
  // The motor must never stop or turn back: keeps every count rate positive.
  if (rig.azimuth_ripple_1x + rig.azimuth_ripple_2x >= 0.9)
    fail("parameters 'azimuth_ripple_1x' + 'azimuth_ripple_2x' must stay below 0.9");
}

double azimuth_ripple(const RigProfile& rig, double head_angle_rad) {
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  return rig.azimuth_ripple_1x * std::sin(head_angle_rad) +
         rig.azimuth_ripple_2x *
             std::sin(2.0 * head_angle_rad + rig.azimuth_ripple_2x_phase_deg * kDegToRad);
}

namespace {
// Dense enough that the sampled maximum of a two-harmonic ripple is within 1e-7 of the true one.
constexpr int kRippleSamples = 1 << 14;
constexpr double kTwoPi = 6.28318530717958647692;
}  // namespace

double azimuth_ripple_norm(const RigProfile& rig) {
  // Mean of a smooth periodic function: the rectangle rule is spectrally accurate.
  double sum = 0.0;
  for (int i = 0; i < kRippleSamples; ++i)
    sum += 1.0 / (1.0 + azimuth_ripple(rig, kTwoPi * i / kRippleSamples));
  return sum / kRippleSamples;
}

double azimuth_peak_speed_factor(const RigProfile& rig) {
  double peak = -1.0;
  for (int i = 0; i < kRippleSamples; ++i)
    peak = std::max(peak, azimuth_ripple(rig, kTwoPi * i / kRippleSamples));
  return azimuth_ripple_norm(rig) * (1.0 + peak) * (1.0 + rig.azimuth_drift);
}

double azimuth_peak_count_rate_hz(double mean_speed_deg_s, const RigProfile& rig) {
  return mean_speed_deg_s * rig.azimuth_counts_per_rev / 360.0 * azimuth_peak_speed_factor(rig);
}

RigProfile rig_profile_from_json(const nlohmann::json& j, const std::string& source) {
  RigProfile rig;
  RigProfile::params().apply_json(rig, j, source, ErrorKind::input);
  validate(rig, source, ErrorKind::input);
  return rig;
}

nlohmann::json to_json(const RigProfile& rig) { return RigProfile::params().to_json(rig); }

RigProfile load_rig_profile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::input(path, "cannot open rig profile");
  std::stringstream text;
  text << in.rdbuf();
  return rig_profile_from_json(parse_json(text.str(), path, "rig profile is "), path);
}

RigProfile resolve_rig_profile(const std::string& name_or_path) {
  if (name_or_path == RigProfile{}.name) return default_rig_profile();
  if (name_or_path == "sick-turntable") return sick_turntable_rig_profile();
  return load_rig_profile(name_or_path);
}

}  // namespace helix
