#include "acquire/measure.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace helix::acquire {

namespace {

using Clock = std::chrono::steady_clock;
using Run = std::vector<Sample>;  ///< consecutive samples, no gap inside
constexpr auto kPoll = std::chrono::milliseconds(100);
constexpr double kStallS = 30.0;  ///< wall time beyond the window a device may stay silent

/// The table's range holds 0 for the form; a window must also be longer than nothing.
void require_window(double window_s) {
  if (!(window_s > 0.0 && window_s <= 3600.0))
    throw Error::usage("--window", "measuring window " + format_number(window_s) +
                                       " s is outside the valid range (0, 3600] s");
}

/// Reads what remains after stop() so the device ends its session cleanly.
void drain(Device& device) {
  SampleBlock block;
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (Clock::now() < deadline) {
    if (device.read(block, kPoll)) continue;
    if (device.status().finished) return;
  }
}

/// One short sampling session: samples until their times span `window_s` (or the device ends),
/// split into runs at every gap.
std::vector<Run> collect(Device& device, AcquisitionParams params, double window_s) {
  require_window(window_s);
  if (!device.status().open) device.open();
  // Two sample intervals more than the window, so a virtual rig ends by itself just after it.
  params.sampling_time_s = window_s + 2.0 / actual_sample_rate_hz(params.sample_rate_hz);
  device.configure(params);
  device.start();
  std::vector<Run> runs;
  const auto window_ns = static_cast<std::int64_t>(window_s * 1e9);
  std::int64_t first_ns = 0;
  auto last_data = Clock::now();
  const auto stall = std::chrono::duration<double>(window_s + kStallS);
  SampleBlock block;
  while (true) {
    if (device.read(block, kPoll)) {
      last_data = Clock::now();
      if (block.samples.empty()) continue;
      if (runs.empty()) first_ns = block.samples.front().time_ns;
      if (runs.empty() || block.lost_before > 0) runs.emplace_back();
      runs.back().insert(runs.back().end(), block.samples.begin(), block.samples.end());
      if (block.samples.back().time_ns - first_ns >= window_ns) break;
    } else if (device.status().finished) {
      break;
    } else if (Clock::now() - last_data > stall) {
      device.stop();
      throw Error::device(device.name(),
                          "delivered no samples for " + format_number(stall.count()) + " s");
    }
  }
  device.stop();
  drain(device);
  if (runs.empty()) throw Error::device(device.name(), "delivered no samples to measure");
  return runs;
}

/// Splits runs where the encoders are referenced at an index pulse: positions restart there.
std::vector<Run> split_at_reference(const std::vector<Run>& runs) {
  std::vector<Run> out;
  for (const Run& run : runs) {
    out.emplace_back();
    for (std::size_t i = 0; i < run.size(); ++i) {
      if (i > 0 && ((run[i].status ^ run[i - 1].status) & sample_status::kEncoderUnknown))
        out.emplace_back();
      out.back().push_back(run[i]);
    }
  }
  return out;
}

double seconds(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

}  // namespace

const ParamTable<MeasureOptions>& MeasureOptions::table() {
  static const ParamTable<MeasureOptions> table = [] {
    ParamTable<MeasureOptions> t("measurement");
    t.real("window_s", "window", "s", &MeasureOptions::window_s, 0, 3600,
           "seconds of samples to measure over")
        .min_exclusive();
    return t;
  }();
  return table;
}

const ParamTable<WarmupOptions>& WarmupOptions::table() {
  static const ParamTable<WarmupOptions> table = [] {
    using W = WarmupOptions;
    ParamTable<W> t("warm-up");
    t.real("tolerance_c", "tolerance", "degC", &W::tolerance_c, 0, 10,
           "--wait-warm: the sensor is warm at its set point minus this");
    t.real("timeout_s", "timeout", "s", &W::timeout_s, 0.001, 86400,
           "--wait-warm: device seconds to wait at most (2.4.2: 10-15 min are typical)");
    return t;
  }();
  return table;
}

const ParamTable<MaxRangeOptions>& MaxRangeOptions::params() {
  static const ParamTable<MaxRangeOptions> table = [] {
    using M = MaxRangeOptions;
    ParamTable<M> t("max-range measurement");
    t.integer("neighbours", "neighbours", "samples", &M::neighbours, 1, 100,
              "max-range: samples on each side that must see the same surface (2.4.5)");
    t.real("tolerance_m", "agree-within", "m", &M::tolerance_m, 0, 10,
           "max-range: a neighbour agrees within the larger of this and --agree-fraction x range");
    t.real("tolerance_fraction", "agree-fraction", "", &M::tolerance_fraction, 0, 1,
           "max-range: a neighbour's agreement as a fraction of the range");
    t.integer("min_amplitude", "min-amplitude", "", &M::min_amplitude, 0, 255,
              "max-range: weaker returns are noise (weak-flagged ones always are)");
    t.real("margin_fraction", "filter-margin", "", &M::margin_fraction, 0, 1,
           "max-range: the suggested --max-range filter lies this fraction above the range");
    return t;
  }();
  return table;
}

double measure_temperature_c(Device& device) {
  if (!device.status().open) device.open();
  const double t = device.read_temperature_c();
  if (!std::isfinite(t))
    throw Error::device(device.name(), "the device reports no sensor temperature");
  return t;
}

WarmupResult wait_until_warm(Device& device, const WarmupOptions& options,
                             const std::function<void(double, double)>& progress) {
  WarmupOptions::table().validate(options);
  WarmupResult r;
  r.set_point_c = device.rig().temperature_set_point_c;
  const double target = r.set_point_c - options.tolerance_c;
  r.temperature_c = measure_temperature_c(device);
  if (progress) progress(r.temperature_c, 0.0);
  if (r.temperature_c >= target) {
    r.reached = true;
    return r;
  }
  // Time passes for the sensor while the device samples (on a virtual rig only then).
  AcquisitionParams params = options.params;
  params.sampling_time_s = options.timeout_s;
  device.configure(params);
  device.start();
  SampleBlock block;
  auto last_data = Clock::now();
  std::int64_t first_ns = -1;
  while (true) {
    if (device.read(block, kPoll)) {
      last_data = Clock::now();
      if (block.samples.empty()) continue;
      if (first_ns < 0) first_ns = block.samples.front().time_ns;
      r.waited_s = seconds(block.samples.back().time_ns - first_ns);
      r.temperature_c = device.read_temperature_c();
      if (progress) progress(r.temperature_c, r.waited_s);
      if (r.temperature_c >= target) {
        r.reached = true;
        break;
      }
    } else if (device.status().finished) {
      break;
    } else if (Clock::now() - last_data > std::chrono::duration<double>(kStallS)) {
      device.stop();
      throw Error::device(device.name(), "delivered no samples while warming up");
    }
  }
  device.stop();
  drain(device);
  return r;
}

SpeedMeasurement measure_mirror_speed(Device& device, const MeasureOptions& options) {
  MeasureOptions::table().validate(options);
  SpeedMeasurement m;
  double time_s = 0.0;
  for (const Run& run : split_at_reference(collect(device, options.params, options.window_s))) {
    if (run.size() < 2) continue;
    double turned = 0.0;
    for (std::size_t i = 1; i < run.size(); ++i) {
      double d = run[i].e2_deg - run[i - 1].e2_deg;  // across the 360° → 0° wrap either way
      if (d < -180.0) d += 360.0;
      if (d > 180.0) d -= 360.0;
      turned += d;
    }
    m.turned_deg += turned;
    time_s += seconds(run.back().time_ns - run.front().time_ns);
    m.samples += run.size();
  }
  if (!(time_s > 0.0)) throw Error::device(device.name(), "samples carry no times to measure by");
  m.turned_deg = std::fabs(m.turned_deg);
  m.window_s = time_s;
  m.speed = m.turned_deg / time_s * 60.0;
  return m;
}

SpeedMeasurement measure_scanner_speed(Device& device, const MeasureOptions& options) {
  MeasureOptions::table().validate(options);
  const auto counts = static_cast<std::int64_t>(device.rig().azimuth_counts_per_rev);
  SpeedMeasurement m;
  m.whole_revolutions = true;
  std::int64_t total_counts = 0;
  double time_s = 0.0;
  std::vector<std::int64_t> pos;
  for (const Run& run : split_at_reference(collect(device, options.params, options.window_s))) {
    if (run.size() < 2) continue;
    // Unwrapped RawE1: a step down by more than half a turn is the wrap at the index.
    pos.assign(run.size(), 0);
    for (std::size_t i = 1; i < run.size(); ++i) {
      std::int64_t d = static_cast<std::int64_t>(run[i].raw_e1) - run[i - 1].raw_e1;
      if (d < -counts / 2) d += counts;
      if (d > counts / 2) d -= counts;
      pos[i] = pos[i - 1] + d;
    }
    const std::int64_t turns = std::llabs(pos.back()) / counts;
    std::size_t end = run.size() - 1;
    if (turns >= 1) {
      // The first sample a whole number of turns on: the ripple's average over a turn is the mean.
      end = 0;
      while (std::llabs(pos[end]) < turns * counts) ++end;
    } else {
      m.whole_revolutions = false;
    }
    total_counts += std::llabs(pos[end]);
    time_s += seconds(run[end].time_ns - run.front().time_ns);
    m.samples += end + 1;
  }
  if (!(time_s > 0.0)) throw Error::device(device.name(), "samples carry no times to measure by");
  m.turned_deg = static_cast<double>(total_counts) * 360.0 / static_cast<double>(counts);
  m.window_s = time_s;
  m.speed = m.turned_deg / time_s;
  return m;
}

double measure_mirror_speed_deg_min(Device& device, double window_s) {
  MeasureOptions o;
  o.window_s = window_s;
  return measure_mirror_speed(device, o).speed;
}

double measure_scanner_speed_deg_s(Device& device, double window_s) {
  MeasureOptions o;
  o.window_s = window_s;
  return measure_scanner_speed(device, o).speed;
}

MaxRangeResult measure_max_range(Device& device, const MeasureOptions& options,
                                 const MaxRangeOptions& mr) {
  MeasureOptions::table().validate(options);
  MaxRangeOptions::params().validate(mr);
  AcquisitionParams params = options.params;
  params.filter_enabled = false;  // the highest range must not be cut by the filter it sets
  const std::vector<Run> runs = collect(device, params, options.window_s);
  MaxRangeResult r;
  struct Candidate {
    double range_m;
    std::size_t run, index;
  };
  std::vector<Candidate> candidates;
  std::int64_t t0 = runs.front().front().time_ns, t1 = t0;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    r.samples += runs[k].size();
    t1 = runs[k].back().time_ns;
    for (std::size_t i = 0; i < runs[k].size(); ++i)
      if (runs[k][i].range_m > 0.0) candidates.push_back({runs[k][i].range_m, k, i});
  }
  r.window_s = seconds(t1 - t0);
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.range_m > b.range_m; });
  if (!candidates.empty()) r.highest_range_m = candidates.front().range_m;
  const auto k = static_cast<std::size_t>(mr.neighbours);
  for (const Candidate& c : candidates) {
    const Run& run = runs[c.run];
    const Sample& s = run[c.index];
    // 2.4.5: its amplitude must be a real return, and its neighbours must see the same surface.
    bool real = s.amplitude >= mr.min_amplitude && !(s.status & sample_status::kWeakSignal);
    if (real) {
      const double tol = std::max(mr.tolerance_m, mr.tolerance_fraction * c.range_m);
      std::size_t agree = 0, looked = 0;
      const std::size_t lo = c.index >= k ? c.index - k : 0;
      const std::size_t hi = std::min(run.size() - 1, c.index + k);
      for (std::size_t j = lo; j <= hi; ++j) {
        if (j == c.index) continue;
        ++looked;
        if (run[j].range_m > 0.0 && std::fabs(run[j].range_m - c.range_m) <= tol) ++agree;
      }
      real = looked > 0 && 2 * agree >= looked;
    }
    if (real) {
      r.max_range_m = c.range_m;
      r.amplitude = s.amplitude;
      break;
    }
    ++r.rejected_as_noise;
  }
  if (r.max_range_m <= 0.0)
    throw Error::device(device.name(), "no real return among " + std::to_string(r.samples) +
                                           " samples to take a maximum range from");
  // 2.4.9: "a value slightly more than the approximate maximum range", on a 0.1 m step.
  const double suggested = std::ceil(r.max_range_m * (1.0 + mr.margin_fraction) * 10.0) / 10.0;
  r.suggested_max_range_m = std::min(suggested, device.rig().sensor_max_range_m);
  return r;
}

nlohmann::json to_json(const WarmupResult& r) {
  return {{"temperature_c", r.temperature_c},
          {"set_point_c", r.set_point_c},
          {"waited_s", r.waited_s},
          {"reached", r.reached}};
}

nlohmann::json to_json(const SpeedMeasurement& m, const char* unit_key) {
  nlohmann::json j = {{unit_key, m.speed},
                      {"window_s", m.window_s},
                      {"turned_deg", m.turned_deg},
                      {"samples", m.samples}};
  if (std::string(unit_key) == "scanner_speed_deg_s") j["whole_revolutions"] = m.whole_revolutions;
  return j;
}

nlohmann::json to_json(const MaxRangeResult& r) {
  return {{"max_range_m", r.max_range_m},
          {"amplitude", r.amplitude},
          {"highest_range_m", r.highest_range_m},
          {"rejected_as_noise", r.rejected_as_noise},
          {"suggested_max_range_m", r.suggested_max_range_m},
          {"samples", r.samples},
          {"window_s", r.window_s}};
}

}  // namespace helix::acquire
