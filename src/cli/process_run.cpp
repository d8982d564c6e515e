/// The body of `helixscan process` and of the demo's second step (SPEC §3, §4.1, §8).

#include "cli/process_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>

#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "core/error.hpp"
#include "io/cloud_writer.hpp"
#include "io/file_util.hpp"
#include "io/format_detect.hpp"
#include "io/organized_scan.hpp"
#include "io/point_cloud.hpp"
#include "io/preprocessed_text.hpp"
#include "io/raw_scan.hpp"
#include "process/report.hpp"

namespace helix::cli {

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

void add_processing_flags(CLI::App& cmd, ProcessRequest& r, bool with_rig) {
  if (with_rig)
    cmd.add_option("--rig", r.rig,
                   "rig profile: ar4000-helical or a JSON file (default: the recording's, or "
                   "ar4000-helical for text)");
  cmd.add_option("--format", r.points_format, "point cloud format of points.<format>")
      ->check(CLI::IsMember({"ply", "obj", "pcd", "xyz", "csv"}))
      ->capture_default_str();
  cmd.add_flag("--ascii", r.ascii, "write PLY/PCD as text instead of binary");
  add_param_flags(cmd, r.preprocess, process::PreprocessOptions::params(), "Preprocessing");
}

nlohmann::ordered_json run_processing(const ProcessRequest& args) {
  process::PreprocessOptions::params().validate(args.preprocess);
  // Preprocessing (3.3.1) turns raw helix samples into points; a real-sensor scan is points
  // already, and no stage after preprocessing runs here yet, so there is nothing to do with it.
  if (io::detect_format(args.input) == io::FileFormat::organized)
    throw Error::input(args.input,
                       std::string("is a real-sensor organized scan (") +
                           io::describe(io::detect_organized_format(args.input)) +
                           ") whose points are already Cartesian; `process` preprocesses a raw "
                           "helix scan: a .hxs recording or the thesis' acquisition text. For this "
                           "scan's points use `helixscan convert " +
                           args.input + " -o points.ply`, for what it holds `helixscan inspect " +
                           args.input + "`");

  std::map<std::string, double> timing_ms;
  ProgressBar progress("process", 3);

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

  nlohmann::ordered_json report =
      process::make_report({scan.path, io::raw_format_name(scan.format), scan.samples.size(),
                            scan.gaps, scan.lost_samples},
                           scan.rig, pre, timing_ms);
  report["outputs"] = {
      {"report", report_path}, {"points", points_path}, {"preprocessed", preprocessed_path}};
  io::write_file_atomically(report_path, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  return report;
}

std::string describe_processing(const nlohmann::ordered_json& report) {
  const auto& in = report.at("input");
  const auto& pre = report.at("preprocess");
  const auto& out = report.at("outputs");
  return fmt::format(
      "{} ({}, {} samples): {} tours, {} points, {} jumps (largest {} counts)\n  {}\n  {}\n  {}",
      in.at("path").get<std::string>(), in.at("format").get<std::string>(),
      in.at("samples").get<std::uint64_t>(), pre.at("tours").get<std::uint64_t>(),
      pre.at("points").get<std::uint64_t>(), pre.at("jumps").get<std::uint64_t>(),
      pre.at("max_jump_counts").get<std::uint32_t>(), out.at("report").get<std::string>(),
      out.at("points").get<std::string>(), out.at("preprocessed").get<std::string>());
}

}  // namespace helix::cli
