/// The body of `helixscan process` and of the demo's second step (SPEC §3, §4, §4.1, §8).

#include "cli/process_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>

#include "cli/common.hpp"
#include "cli/progress.hpp"
#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/thesis/preprocessed_text.hpp"
#include "process/report.hpp"
#include "process/scan_outputs.hpp"
#include "process/scan_run.hpp"

namespace helix::cli {

namespace {

using process::PipelineOptions;
using process::Stage;

// Every stage's table with its options member in each of `o...` (the one list the flags, the
// "given" record and the overlay walk, so a stage added here is added everywhere).
template <class F, class... O>
void each_table(F&& f, O&... o) {
  f("Preprocessing (3.3.1)", process::PreprocessOptions::params(), o.preprocess...);
  f("Noisy points (3.30-3.31)", process::NoiseOptions::params(), o.noise...);
  f("Segmentation (3.2.2)", process::SegmentOptions::params(), o.segment...);
  f("Triangulation (3.32-3.34)", process::TriangulateOptions::params(), o.triangulate...);
  f("Sharp edges and corners", process::SharpFeatureOptions::params(), o.sharp_features...);
  f("Line fitting (3.35-3.41)", process::LineFitOptions::params(), o.line_fit...);
}

// The segment table's method flag is --segment itself, which here also takes the method's
// parameters (METHOD:k=v): not a table flag.
const std::set<std::string> kOwnFlags = {"segment"};

std::string given_key(const std::string& owner, const std::string& key) {
  return owner + "." + key;
}

// Copies from `flags` into `into` the members whose flags the command line set.
template <class Opts>
void overlay(const ParamTable<Opts>& table, Opts& into, const Opts& flags,
             const std::set<std::string>& given) {
  for (const auto& e : table.entries())
    if (given.count(given_key(table.owner(), e.spec.key)))
      std::visit([&](auto m) { into.*m = flags.*m; }, e.member);
}

std::string create_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error::device(dir, "cannot create the output folder: " + ec.message());
  return dir;
}

}  // namespace

void add_processing_flags(CLI::App& cmd, ProcessRequest& r, bool with_rig) {
  if (with_rig)
    cmd.add_option("--rig", r.rig,
                   "rig profile of a raw helix scan: ar4000-helical or a JSON file (default: the "
                   "recording's, or ar4000-helical for text)");
  cmd.add_option("--format", r.points_format, "point cloud format of points.<format>")
      ->check(CLI::IsMember({"ply", "obj", "pcd", "xyz", "csv"}))
      ->capture_default_str();
  cmd.add_flag("--ascii", r.ascii, "write PLY/PCD as text instead of binary");
  cmd.add_flag_callback(
      "--no-preprocessed", [&r] { r.write_preprocessed = false; },
      "do not write preprocessed.txt (the thesis' text of the points; slow to write for big "
      "scans)");
  cmd.add_option("--pipeline", r.pipeline_file,
                 "the stages and their options as data: a JSON list of {\"stage\": NAME, KEY: "
                 "VALUE...} (docs/processing.md); flags given as well override its values")
      ->check(CLI::ExistingFile);
  cmd.add_option("--segment", r.segment_spec,
                 "segmentation METHOD[:key=value,...], METHOD one of constant, dietmayer, santos, "
                 "lee, abd (e.g. dietmayer:c0_m=0.05)")
      ->group("Segmentation (3.2.2)");
  cmd.add_flag("--line-fit", r.line_fit,
               "fit a line per object and tour, project the points on it and re-mesh "
               "(mesh-linefit.ply)")
      ->group("Line fitting (3.35-3.41)");
  each_table([&](const char* group, const auto& table,
                 auto& opts) { add_param_flags(cmd, opts, table, group, kOwnFlags); },
             r.pipeline);
}

void note_given_flags(const CLI::App& cmd, ProcessRequest& r) {
  r.given_flags.clear();
  each_table(
      [&](const char*, const auto& table, const auto&) {
        for (const auto& e : table.entries()) {
          if (kOwnFlags.count(e.spec.flag)) continue;  // set through segment_spec instead
          std::size_t n = 0;
          for (const std::string& name : {"--" + e.spec.flag, "--no-" + e.spec.flag})
            if (const CLI::Option* opt = cmd.get_option_no_throw(name)) n += opt->count();
          if (n > 0) r.given_flags.insert(given_key(table.owner(), e.spec.key));
        }
      },
      r.pipeline);
}

PipelineOptions resolve_pipeline(const ProcessRequest& r) {
  // The file (or the defaults), then every flag the command line set; --segment replaces the
  // segmentation options, with the segment flags given beside it on top.
  PipelineOptions o =
      r.pipeline_file.empty() ? r.pipeline : process::read_pipeline_file(r.pipeline_file);
  auto overlay_all = [&] {
    each_table([&](const char*, const auto& table, auto& into,
                   const auto& flags) { overlay(table, into, flags, r.given_flags); },
               o, r.pipeline);
  };
  overlay_all();
  if (!r.segment_spec.empty()) {
    o.segment = process::parse_segment_spec(r.segment_spec);
    overlay_all();
  }
  if (r.line_fit && !o.runs(Stage::line_fit)) o.stages.push_back(Stage::line_fit);
  process::validate(o, r.pipeline_file.empty() ? "process" : r.pipeline_file);
  return o;
}

nlohmann::ordered_json run_processing(const ProcessRequest& args) {
  const PipelineOptions options = resolve_pipeline(args);
  ProgressBar progress("process", process::processing_steps(options) + 1);  // + writing
  const process::ProcessedScan scan = process::process_scan(
      {args.input, args.rig}, options, [&](std::uint64_t done) { progress.update(done); });

  const std::filesystem::path dir(create_output_dir(args.output_dir));
  nlohmann::ordered_json outputs;
  const std::string report_path = (dir / "report.json").string();
  outputs["report"] = report_path;

  const auto t = std::chrono::steady_clock::now();
  const auto in_dir = [&](const std::string& name) { return (dir / name).string(); };
  for (const process::WrittenFile& f :
       process::write_geometry_files(scan, in_dir, args.points_format, args.ascii))
    outputs[f.key] = f.path;
  if (scan.pre && args.write_preprocessed) {
    const std::string path = in_dir("preprocessed.txt");
    io::write_preprocessed_text(path, scan.grid());
    outputs["preprocessed"] = path;
  }
  const double write_ms = process::ms_since(t);
  progress.finish();

  nlohmann::ordered_json report = process::processing_report(scan);
  process::add_timing(report, {{"write", write_ms}});
  report["outputs"] = std::move(outputs);
  io::write_file_atomically(report_path, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  return report;
}

std::string describe_processing(const nlohmann::ordered_json& report) {
  const auto& in = report.at("input");
  std::string s =
      fmt::format("{} ({}, {} samples)", in.at("path").get<std::string>(),
                  in.at("format").get<std::string>(), in.at("samples").get<std::uint64_t>());
  if (report.contains("preprocess")) {
    const auto& pre = report.at("preprocess");
    s += fmt::format(": {} tours, {} points, {} jumps (largest {} counts)",
                     pre.at("tours").get<std::uint64_t>(), pre.at("points").get<std::uint64_t>(),
                     pre.at("jumps").get<std::uint64_t>(),
                     pre.at("max_jump_counts").get<std::uint32_t>());
  } else if (report.contains("grid")) {
    const auto& g = report.at("grid");
    s += fmt::format(": {} × {} grid, {} points", g.at("rows").get<std::uint64_t>(),
                     g.at("cols").get<std::uint64_t>(), g.at("points").get<std::uint64_t>());
  }
  if (report.contains("noise"))
    s += fmt::format("; {} noisy ({})", report["noise"].at("noisy_points").get<std::uint64_t>(),
                     report["noise"].at("method").get<std::string>());
  if (report.contains("objects")) {
    std::size_t environment = 0;
    for (const auto& o : report.at("objects")) environment += o.at("environment").get<bool>();
    s += fmt::format("; {} segments ({}), {} objects + {} environment",
                     report["segmentation"].at("segments").get<std::uint64_t>(),
                     report["segmentation"].at("method").get<std::string>(),
                     report["objects"].size() - environment, environment);
  }
  if (report.contains("mesh"))
    s += fmt::format("; mesh {} triangles", report["mesh"].at("triangles").get<std::uint64_t>());
  for (const auto& [name, path] : report.at("outputs").items())
    s += "\n  " + path.get<std::string>();
  return s;
}

}  // namespace helix::cli
