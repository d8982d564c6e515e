/// The body of `helixscan simulate` and of the demo's first step (SPEC §5, §8).

#include "cli/simulate_run.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "core/error.hpp"
#include "core/jump_counter.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/truth.hpp"
#include "device/sim/sim_device.hpp"
#include "io/hxs/hxs_writer.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::cli {

namespace {

enum class OutputKind { hxs, thesis_text };

OutputKind output_kind(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".hxs") return OutputKind::hxs;
  if (ext == ".txt") return OutputKind::thesis_text;
  throw Error::usage(
      "-o", "output '" + path + "' must end in .hxs (helixscan recording) or .txt (thesis text)");
}

/// Where the samples go: a recording, or the thesis' text (which has no gap records).
class Output {
 public:
  Output(const std::string& path, OutputKind kind, const io::RecordingHeader& header)
      : path_(path), kind_(kind) {
    if (kind_ == OutputKind::hxs) {
      recording_.open(path, header);
    } else {
      text_.open(path, std::ios::binary | std::ios::trunc);
      if (!text_) throw Error::device(path, "cannot create the output file");
    }
  }
  void append(const SampleBlock& b) {
    if (kind_ == OutputKind::hxs) {
      recording_.append(b.first_index, b.lost_before, b.samples);
    } else {
      io::write_thesis_text(text_, b.samples, /*with_temperature=*/true, /*header=*/written_ == 0,
                            path_);
      if (!text_) throw Error::device(path_, "writing the thesis text failed");
    }
    written_ += b.samples.size();
  }
  void close() {
    if (kind_ == OutputKind::hxs) {
      recording_.close();
      return;
    }
    if (written_ == 0) io::write_thesis_text(text_, {}, true, true, path_);  // the header at least
    text_.close();
    if (!text_) throw Error::device(path_, "closing the thesis text failed");
  }
  std::uint64_t written() const { return written_; }

 private:
  std::string path_;
  OutputKind kind_;
  io::RecordingWriter recording_;
  std::ofstream text_;
  std::uint64_t written_ = 0;
};

}  // namespace

nlohmann::json run_simulation(SimulateRequest o) {
  const OutputKind kind = output_kind(o.output);
  const RigProfile rig = resolve_rig_profile(o.rig);
  AcquisitionParams& p = o.params;
  if (!o.sampling_time_given) {
    // 2.4.10: the sampling time follows from the vertical range and the mirror speed.
    if (!(p.mirror_speed_deg_min > 0))
      throw Error::usage("--mirror-speed",
                         "mirror speed must be positive to derive the sampling time from the "
                         "vertical range (or give --sampling-time)");
    p.sampling_time_s =
        sampling_time_for_vertical_range_s(p.vertical_range_deg, p.mirror_speed_deg_min, rig);
  }
  validate(p, rig);
  sim::OpticsOptions::params().validate(o.optics);
  sim::SimOptions::params().validate(o.sim);

  auto optics = std::make_shared<sim::Optics>(sim::load_scene(o.scene), rig, o.optics);
  const std::string scene_name = optics->scene().name;
  sim::SimOptions sim_options = o.sim;
  sim_options.keep_truth = !o.truth.empty();
  sim::SimDevice dev(optics, rig, sim_options, sim::Pacing::as_fast_as_possible, scene_name);
  dev.open();
  dev.configure(p);

  io::RecordingHeader header;
  header.device.name = dev.name();
  header.device.properties = {{"scene", scene_name},
                              {"scene_source", optics->scene().source},
                              {"seed", std::to_string(o.sim.seed)}};
  header.rig = rig;
  header.acquisition = p;
  Output out(o.output, kind, header);
  std::optional<sim::TruthWriter> truth;
  if (!o.truth.empty()) truth.emplace(optics->scene());

  const auto t0 = std::chrono::steady_clock::now();
  dev.start();
  JumpCounter jumps(static_cast<std::uint32_t>(rig.azimuth_counts_per_rev));
  std::uint64_t received = 0, dropped = 0, gaps = 0;
  ProgressBar bar("simulate", dev.total_samples());
  SampleBlock block;
  while (dev.read(block, std::chrono::milliseconds(0))) {
    received += block.samples.size();
    dropped += block.lost_before;
    gaps += block.lost_before > 0;
    jumps.add(block.samples);
    out.append(block);
    if (truth) {
      // The truth file lists the written samples, in the order the output holds them.
      const auto& t = dev.truth();
      for (std::size_t i = 0; i < block.samples.size(); ++i) {
        const sim::SampleTruth& st = t[block.first_index + i];
        truth->add(st.surface_id, st.true_range_m, st.mixed);
      }
    }
    bar.update(dev.produced_samples());
  }
  bar.finish();
  out.close();
  if (truth) truth->write(o.truth);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const nlohmann::json summary = {
      {"output", o.output},
      {"format", kind == OutputKind::hxs ? "hxs" : "thesis_text"},
      {"truth", o.truth.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.truth)},
      {"device", dev.name()},
      {"seed", o.sim.seed},
      {"threads", o.sim.threads},
      {"received", received},
      {"written", out.written()},
      {"dropped", dropped},
      {"gaps", gaps},
      {"jumps", jumps.jumps()},
      {"tours", jumps.tours()},
      {"requested_sample_rate_hz", p.sample_rate_hz},
      {"actual_sample_rate_hz", actual_sample_rate_hz(p.sample_rate_hz)},
      {"sampling_time_s", p.sampling_time_s},
      {"vertical_range_deg", p.vertical_range_deg},
      {"temperature_c", dev.read_temperature_c()},
      {"elapsed_s", elapsed_s},
      {"samples_per_s", elapsed_s > 0 ? static_cast<double>(received) / elapsed_s : 0.0}};
  return summary;
}

void add_simulation_flags(CLI::App& cmd, SimulateRequest& o) {
  cmd.add_option("--rig", o.rig, "rig profile: ar4000-helical (built in) or a JSON file");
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
