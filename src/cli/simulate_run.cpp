/// The body of `helixscan simulate` and of the demo's first step (SPEC §5, §8): the virtual rig,
/// as fast as possible, through the acquisition engine like any other device.

#include "cli/simulate_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <utility>
#include <vector>

#include "acquire/engine.hpp"
#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "device/drivers/sim_driver.hpp"
#include "device/sim/scene/truth.hpp"
#include "io/file_util.hpp"

namespace helix::cli {

namespace {

acquire::RecordingFormat output_format(const std::string& path) {
  const std::string ext = io::lower_extension(path);
  if (ext == "hxs") return acquire::RecordingFormat::hxs;
  if (ext == "txt") return acquire::RecordingFormat::thesis_text;
  throw Error::usage(
      "-o", "output '" + path + "' must end in .hxs (helixscan recording) or .txt (thesis text)");
}

/// The truth file lists the written samples, in the order the output holds them. The listener
/// runs on the engine's consumer thread while the device thread is still producing (and
/// appending to the device's truth), so it notes which stream indices were written; their truth
/// is read once the device has finished.
class TruthListener {
 public:
  void add(const SampleBlock& b) {
    if (!b.samples.empty()) written_.push_back({b.first_index, b.samples.size()});
  }
  void write(const sim::SimDevice& device, const sim::Scene& scene, const std::string& path) const {
    sim::TruthWriter truth(scene);
    const auto& t = device.truth();
    for (const auto& [first, count] : written_)
      for (std::uint64_t i = first; i < first + count; ++i)
        truth.add(t[i].surface_id, t[i].true_range_m, t[i].mixed);
    truth.write(path);
  }

 private:
  std::vector<std::pair<std::uint64_t, std::uint64_t>> written_;  ///< first index, samples
};

}  // namespace

nlohmann::json run_simulation(SimulateRequest o) {
  const acquire::RecordingFormat format = output_format(o.output);
  const RigProfile rig = resolve_rig_profile(o.rig);
  AcquisitionParams& p = o.params;
  apply_sampling_time_rule(p, o.sampling_time_given, rig, "--sampling-time");
  validate(p, rig);

  drivers::DeviceRequest request;
  request.rig = o.rig;
  request.as_fast_as_possible = true;
  request.sim = o.sim;
  request.sim.keep_truth = !o.truth.empty();
  request.optics = o.optics;
  drivers::SceneDevice scan = drivers::make_scene_device(o.scene, request);
  const sim::Scene& scene = scan.optics->scene();
  sim::SimDevice& dev = *scan.device;

  acquire::AcquireOptions options;
  options.output = o.output;
  options.format = format;
  options.wait_for_room = true;  // no real-time clock: the engine waits for the disk, drops none
  options.stamp_start_time = false;  // the same seed gives the same file, byte for byte
  options.device_properties = {
      {"scene", scene.name}, {"scene_source", scene.source}, {"seed", std::to_string(o.sim.seed)}};
  acquire::Acquisition acquisition(dev, p, options);
  TruthListener truth;
  if (!o.truth.empty()) acquisition.add_listener([&truth](const SampleBlock& b) { truth.add(b); });

  acquisition.start();
  ProgressBar bar("simulate", dev.total_samples());
  while (!acquisition.stats().finished) {
    bar.update(acquisition.stats().received);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  bar.finish();
  nlohmann::json summary = acquisition.wait();
  if (!summary.at("ok").get<bool>())
    throw Error::device(o.output, summary.at("error").is_string()
                                      ? summary.at("error").get<std::string>()
                                      : "the recording was not closed cleanly");
  if (!o.truth.empty()) truth.write(dev, scene, o.truth);

  // simulate's `received` has always counted the samples the rig delivered (SPEC §8), not the
  // engine's stream positions (delivered + lost in the rig's library buffer); both are reported.
  const double elapsed_s = summary.at("elapsed_s").get<double>();
  const auto received = summary.at("received").get<std::uint64_t>() -
                        summary.at("device_lost").get<std::uint64_t>();
  summary["stream_received"] = summary.at("received");
  summary["received"] = received;
  summary["truth"] = o.truth.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.truth);
  summary["seed"] = o.sim.seed;
  summary["threads"] = o.sim.threads;
  summary["vertical_range_deg"] = p.vertical_range_deg;
  summary["temperature_c"] = dev.read_temperature_c();
  summary["samples_per_s"] = elapsed_s > 0 ? static_cast<double>(received) / elapsed_s : 0.0;
  return summary;
}

void add_simulation_flags(CLI::App& cmd, SimulateRequest& o) {
  cmd.add_option("--rig", o.rig, "rig profile: ar4000-helical or sick-turntable (built in) or a JSON file");
  add_param_flags(cmd, o.params, AcquisitionParams::params(), "Acquisition");
  add_param_flags(cmd, o.sim, sim::SimOptions::params(), "Simulator");
  add_param_flags(cmd, o.optics, sim::OpticsOptions::params(), "Sensor optics");
}

std::string describe_simulation(const nlohmann::json& j) {
  std::string line = fmt::format(
      "{}: {} samples of {} ({} dropped in {} gaps), {} tours, {} RawE1 jumps; {:.2f} s",
      j.at("output").get<std::string>(), j.at("written").get<std::uint64_t>(),
      j.at("device").get<std::string>(), j.at("dropped").get<std::uint64_t>(),
      j.at("gaps").get<std::uint64_t>(), j.at("tours").get<std::uint64_t>(),
      j.at("jumps").get<std::uint64_t>(), j.at("elapsed_s").get<double>());
  if (!j.at("truth").is_null()) line += "\n" + j.at("truth").get<std::string>() + ": ground truth";
  return line;
}

}  // namespace helix::cli
