/// `helixscan measure temperature|mirror-speed|scanner-speed|max-range --device sim:SCENE|
/// replay:FILE [--wait-warm] [--window S] [--json]`: the measurements before sampling (SPEC §2.2,
/// thesis 2.4.2–2.4.5), over the Device interface.

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "acquire/measure.hpp"
#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "cli/verbs.hpp"
#include "core/error.hpp"
#include "device/drivers/catalog.hpp"

namespace helix::cli {

namespace {

struct MeasureArgs {
  std::string what;
  drivers::DeviceRequest device;
  acquire::MeasureOptions options;
  acquire::MaxRangeOptions max_range;
  acquire::WarmupOptions warmup;
  bool wait_warm = false;
  bool json = false;
};

nlohmann::json temperature(Device& dev, const MeasureArgs& a, std::string& text) {
  if (!a.wait_warm) {
    const double t = acquire::measure_temperature_c(dev);
    text = fmt::format("sensor temperature {:.2f} degC (set point {:.2f} degC)", t,
                       dev.rig().temperature_set_point_c);
    return {{"temperature_c", t}, {"set_point_c", dev.rig().temperature_set_point_c}};
  }
  acquire::WarmupOptions w = a.warmup;
  w.params.scanner_speed_deg_s = a.options.params.scanner_speed_deg_s;
  w.params.mirror_speed_deg_min = a.options.params.mirror_speed_deg_min;
  const double start = acquire::measure_temperature_c(dev);
  const double span = std::max(0.01, dev.rig().temperature_set_point_c - start);
  ProgressBar bar("warming up", 1000);
  const acquire::WarmupResult r =
      acquire::wait_until_warm(dev, w, [&](double temperature_c, double) {
        bar.update(static_cast<std::uint64_t>(std::clamp((temperature_c - start) / span, 0.0, 1.0) *
                                              1000.0));
      });
  bar.finish();
  text =
      fmt::format("sensor temperature {:.2f} degC after {:.0f} s: {}", r.temperature_c, r.waited_s,
                  r.reached ? "at its set point" : "set point NOT reached (timeout)");
  return acquire::to_json(r);
}

int run(const MeasureArgs& a) {
  if (a.wait_warm && a.what != "temperature")
    throw Error::usage("--wait-warm",
                       "applies to 'measure temperature' only, not '" + a.what + "'");
  sim::SimOptions::params().validate(a.device.sim);
  auto dev = drivers::make_device(a.device);
  // Every flag is checked whatever is measured (temperature uses only some of them), with the
  // rules every verb shares (min below max range, the rig's limits).
  validate(a.options.params, dev->rig());
  std::string text;
  nlohmann::json j;
  if (a.what == "temperature") {
    j = temperature(*dev, a, text);
  } else if (a.what == "mirror-speed") {
    const auto m = acquire::measure_mirror_speed(*dev, a.options);
    text = fmt::format("mirror speed {:.2f} deg/min (E2 turned {:.3f} deg in {:.2f} s)", m.speed,
                       m.turned_deg, m.window_s);
    j = acquire::to_json(m, "mirror_speed_deg_min");
  } else if (a.what == "scanner-speed") {
    const auto m = acquire::measure_scanner_speed(*dev, a.options);
    text = fmt::format("scanner speed {:.1f} deg/s ({:.2f} head turns in {:.2f} s{})", m.speed,
                       m.turned_deg / 360.0, m.window_s,
                       m.whole_revolutions ? "" : "; less than one turn: ripple not averaged");
    j = acquire::to_json(m, "scanner_speed_deg_s");
  } else {
    const auto r = acquire::measure_max_range(*dev, a.options, a.max_range);
    text = fmt::format(
        "approximate maximum range {:.3f} m (amplitude {}); {} higher readings were noise\n"
        "suggested max-range filter: --max-range {:.1f}",
        r.max_range_m, r.amplitude, r.rejected_as_noise, r.suggested_max_range_m);
    j = acquire::to_json(r);
  }
  dev->close();
  j["device"] = dev->name();
  j["measure"] = a.what;
  if (a.json)
    print_json(j);
  else
    fmt::print("{}\n", text);
  return 0;
}

}  // namespace

void add_measure_verb(CLI::App& app, VerbResult& result) {
  auto a = result.keep(std::make_shared<MeasureArgs>());
  CLI::App* cmd = app.add_subcommand(
      "measure",
      "Measure before sampling (2.4.2-2.4.5): sensor temperature (--wait-warm: until its set "
      "point), mirror speed, scanner speed or the approximate maximum range");
  cmd->add_option("what", a->what, "temperature | mirror-speed | scanner-speed | max-range")
      ->required()
      ->check(CLI::IsMember({"temperature", "mirror-speed", "scanner-speed", "max-range"}));
  std::string known_drivers;
  for (const auto& d : drivers::driver_help()) known_drivers += "; " + d;
  cmd->add_option("--device", a->device.spec, "the device" + known_drivers)->required();
  cmd->add_option("--rig", a->device.rig,
                  "rig profile: ar4000-helical, sick-turntable or a JSON file (default: the device's own)");
  cmd->add_flag("--as-fast-as-possible", a->device.as_fast_as_possible,
                "sim/replay: no pacing (the measurement runs in device time, not wall time)");
  add_param_flags(*cmd, a->options, acquire::MeasureOptions::table());
  cmd->add_flag("--wait-warm", a->wait_warm,
                "temperature: sample until the sensor reaches its set point, with progress");
  add_param_flags(*cmd, a->warmup, acquire::WarmupOptions::table());
  cmd->add_flag("--json", a->json, "print the result as JSON");
  add_param_flags(*cmd, a->max_range, acquire::MaxRangeOptions::params(), "Maximum range");
  add_param_flags(*cmd, a->options.params, AcquisitionParams::params(),
                  "Acquisition (a virtual rig's motors follow the speeds)");
  add_param_flags(*cmd, a->device.sim, sim::SimOptions::params(), "Simulator");
  cmd->callback([&result, a] { result.exit_code = run_verb("measure", [&] { return run(*a); }); });
}

}  // namespace helix::cli
