/// `helixscan process INPUT -o DIR`: preprocess a raw scan (3.3.1) and write the report, the
/// point cloud and the preprocessed text (SPEC §3, §4.1, §8).

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <map>

#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "cli/verbs.hpp"
#include "io/cloud_writer.hpp"
#include "io/file_util.hpp"
#include "io/format_detect.hpp"
#include "io/organized_scan.hpp"
#include "io/point_cloud.hpp"
#include "io/preprocessed_text.hpp"
#include "io/raw_scan.hpp"
#include "process/preprocess.hpp"
#include "process/report.hpp"

namespace helix::cli {

namespace {

struct ProcessArgs {
  std::string input;
  std::string output_dir;
  std::string rig;
  std::string points_format = "ply";
  bool ascii = false;
  bool json = false;
  process::PreprocessOptions preprocess;
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

int run_process(const ProcessArgs& args) {
  process::PreprocessOptions::params().validate(args.preprocess);
  std::map<std::string, double> timing_ms;
  ProgressBar progress("process", 3);

  // Preprocessing (3.3.1) turns raw helix samples into points; a real-sensor scan is points
  // already, and no stage after preprocessing runs here yet, so there is nothing to do with it.
  if (io::detect_format(args.input) == io::FileFormat::organized)
    throw Error::input(args.input,
                       std::string("is a real-sensor organized scan (") +
                           io::describe(io::detect_organized_format(args.input)) +
                           ") whose points are already Cartesian; `process` preprocesses a raw "
                           "helix scan: a .hxs recording or the thesis' acquisition text. For this "
                           "scan's points use `helixscan convert " + args.input +
                           " -o points.ply`, for what it holds `helixscan inspect " + args.input +
                           "`");

  auto t = std::chrono::steady_clock::now();
  std::optional<RigProfile> rig;
  if (!args.rig.empty()) rig = resolve_rig_profile(args.rig);
  io::RawScan scan = io::load_raw_scan(args.input, rig);
  timing_ms["read"] = ms_since(t);
  progress.update(1);

  t = std::chrono::steady_clock::now();
  process::PreprocessResult pre = process::preprocess(scan.samples, scan.rig, args.preprocess);
  timing_ms["preprocess"] = ms_since(t);
  progress.update(2);

  std::error_code ec;
  std::filesystem::create_directories(args.output_dir, ec);
  if (ec) throw Error::device(args.output_dir, "cannot create the output folder: " + ec.message());
  const std::filesystem::path dir(args.output_dir);
  const std::string points_path = (dir / ("points." + args.points_format)).string();
  const std::string preprocessed_path = (dir / "preprocessed.txt").string();
  const std::string report_path = (dir / "report.json").string();

  t = std::chrono::steady_clock::now();
  io::write_cloud(points_path, io::cloud_from_grid(pre.grid), {args.ascii});
  io::write_preprocessed_text(preprocessed_path, pre.grid);
  timing_ms["write"] = ms_since(t);
  progress.finish();

  nlohmann::ordered_json report = process::make_report(
      {scan.path, io::raw_format_name(scan.format), scan.samples.size(), scan.gaps, scan.lost_samples},
      scan.rig, pre, timing_ms);
  report["outputs"] = {{"report", report_path},
                       {"points", points_path},
                       {"preprocessed", preprocessed_path}};
  io::write_file_atomically(report_path, [&](std::ostream& out) { out << report.dump(2) << '\n'; });

  if (args.json) {
    fmt::print("{}\n", report.dump(2));
  } else {
    fmt::print("{} ({}, {} samples): {} tours, {} points, {} jumps (largest {} counts)\n",
               scan.path, io::raw_format_name(scan.format), scan.samples.size(), pre.grid.rows(),
               pre.points, pre.jumps.jumps, pre.jumps.max_jump_counts);
    fmt::print("  {}\n  {}\n  {}\n", report_path, points_path, preprocessed_path);
  }
  return 0;
}

}  // namespace

void add_process_verb(CLI::App& app, VerbResult& result) {
  auto args = std::make_shared<ProcessArgs>();
  CLI::App* sub = app.add_subcommand(
      "process", "Preprocess a raw scan (.hxs or thesis text) into report.json, points.ply and "
                 "preprocessed.txt");
  sub->add_option("input", args->input, "raw scan: a .hxs recording or the thesis' text")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->output_dir, "output folder (created if missing)")->required();
  sub->add_option("--rig", args->rig,
                  "rig profile: ar4000-helical or a JSON file (default: the recording's, or "
                  "ar4000-helical for text)");
  sub->add_option("--format", args->points_format, "point cloud format of points.<format>")
      ->check(CLI::IsMember({"ply", "obj", "pcd", "xyz", "csv"}))
      ->capture_default_str();
  sub->add_flag("--ascii", args->ascii, "write PLY/PCD as text instead of binary");
  sub->add_flag("--json", args->json, "print the report as JSON on stdout");
  add_param_flags(*sub, args->preprocess, process::PreprocessOptions::params(), "Preprocessing");
  sub->callback([args, &result] {
    result.exit_code = run_verb("process", [&] { return run_process(*args); });
  });
}

}  // namespace helix::cli
