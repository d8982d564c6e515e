/// `helixscan demo [--scene NAME] [-o DIR]`: the embedded default — a chapter-4 scene scanned on
/// the virtual rig, then processed, with every output in one folder (SPEC §8).

#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "cli/common.hpp"
#include "cli/process_run.hpp"
#include "cli/simulate_run.hpp"
#include "cli/verbs.hpp"
#include "core/error.hpp"

namespace helix::cli {

namespace {

struct DemoRequest {
  std::string output_dir = "helixscan-demo";
  bool json = false;
  SimulateRequest simulate;
  ProcessRequest process;
};

int run_demo(DemoRequest& d) {
  const std::filesystem::path dir(d.output_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error::device(d.output_dir, "cannot create the output folder: " + ec.message());

  d.simulate.output = (dir / "scan.hxs").string();
  d.simulate.truth = (dir / "scan.truth").string();
  const nlohmann::json simulated = run_simulation(d.simulate);

  // The recording carries the rig profile it was simulated with.
  d.process.input = d.simulate.output;
  d.process.output_dir = d.output_dir;
  const nlohmann::ordered_json report = run_processing(d.process);

  if (d.json) {
    print_json({{"scene", d.simulate.scene}, {"simulate", simulated}, {"process", report}});
    return 0;
  }
  fmt::print("{}\n{}\n", describe_simulation(simulated), describe_processing(report));
  fmt::print(
      "\nOpen {} or {} in CloudCompare, MeshLab or Open3D; {} says what was found.\n"
      "Other scenes: helixscan scenes; then helixscan demo --scene NAME -o DIR.\n",
      report.at("outputs").at("points").get<std::string>(),
      report.at("outputs").value("mesh", std::string("(no mesh)")),
      report.at("outputs").at("report").get<std::string>());
  return 0;
}

}  // namespace

void add_demo_verb(CLI::App& app, VerbResult& result) {
  auto d = result.keep(std::make_shared<DemoRequest>());
  d->simulate.scene = "two-objects";
  // The acquisition of the thesis' case studies (chapter 4): mirror 100 °/min, scanner 450 °/s,
  // 15 000 samples/s, buffer 800 000, callback threshold 1000, sampling time 10 s — which is a
  // vertical range of 33.3° (2.4.10: 2° of beam per degree of mirror).
  AcquisitionParams& p = d->simulate.params;
  p.mirror_speed_deg_min = 100;
  p.scanner_speed_deg_s = 450;
  p.sample_rate_hz = 15000;
  p.buffer_size_samples = 800000;
  p.callback_threshold_samples = 1000;
  p.vertical_range_deg = 100.0 / 3.0;
  p.sampling_time_s = 10;
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "The embedded default: scan a built-in scene on the virtual rig, process it, and write the "
      "recording, its ground truth, report.json, the point cloud, the mesh and preprocessed.txt "
      "into DIR");
  cmd->add_option("--scene", d->simulate.scene, "built-in scene (helixscan scenes) or scene file")
      ->capture_default_str();
  cmd->add_option("-o,--output", d->output_dir, "output folder (created if missing)")
      ->capture_default_str();
  cmd->add_flag("--json", d->json,
                "print {scene, simulate: the simulate summary, process: the report} as JSON");
  add_simulation_flags(*cmd, d->simulate);
  add_processing_flags(*cmd, d->process, /*with_rig=*/false);
  cmd->callback([&result, d, cmd] {
    d->simulate.sampling_time_given = cmd->count("--sampling-time") > 0;
    note_given_flags(*cmd, d->process);
    result.exit_code = run_verb("demo", [&] { return run_demo(*d); });
  });
}

}  // namespace helix::cli
