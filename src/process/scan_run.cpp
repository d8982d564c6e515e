#include "process/scan_run.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

#include "io/format_detect.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/raw_scan.hpp"
#include "process/pipeline_report.hpp"

namespace helix::process {

namespace {

void read_organized(const ScanInput& in, ProcessedScan& scan) {
  const auto t = std::chrono::steady_clock::now();
  scan.organized = io::read_organized_scan(in.path);
  scan.input = {in.path, io::to_string(io::detect_organized_format(in.path)), scan.organized.size(),
                0, 0};
  scan.read_times.emplace_back("read", ms_since(t));
}

// The samples live only here: they are dropped once they are points.
void read_raw(const ScanInput& in, const PreprocessOptions& options, ProcessedScan& scan,
              const StepProgress& progress) {
  auto t = std::chrono::steady_clock::now();
  std::optional<RigProfile> rig;
  if (!in.rig.empty()) rig = resolve_rig_profile(in.rig);
  io::RawScan raw = io::load_raw_scan(in.path, rig);
  scan.read_times.emplace_back("read", ms_since(t));
  if (progress) progress(1);
  t = std::chrono::steady_clock::now();
  const std::size_t samples = raw.samples.size();
  // No stage and no output reads the beam angles, E2 or the per-cell sample counts, and the
  // samples are not needed once summed into cells: the lean form frees them before the
  // coordinates exist and never makes those channels (bench_process, peak memory).
  scan.pre = preprocess_points(std::move(raw.samples), raw.rig, options);
  scan.read_times.emplace_back("preprocess", ms_since(t));
  scan.input = {raw.path, io::raw_format_name(raw.format), samples, raw.gaps, raw.lost_samples};
  scan.rig = raw.rig;
}

}  // namespace

std::uint64_t processing_steps(const PipelineOptions& options) {
  return options.stages.size() - (options.runs(Stage::preprocess) ? 1 : 0) + 2;
}

ProcessedScan process_scan(const ScanInput& in, const PipelineOptions& options,
                           const StepProgress& progress) {
  ProcessedScan scan;
  if (in.organized_ok && io::detect_format(in.path) == io::FileFormat::organized)
    read_organized(in, scan);
  else
    read_raw(in, options.preprocess, scan, progress);
  if (progress) progress(2);
  std::uint64_t done = 2;
  scan.options = options;
  scan.result = run_pipeline(scan.grid(), options, [&](Stage) {
    if (progress) progress(++done);
  });
  return scan;
}

void rerun_pipeline(ProcessedScan& scan, const PipelineOptions& options) {
  scan.options = options;
  scan.result = run_pipeline(scan.grid(), options);
}

nlohmann::ordered_json processing_report(const ProcessedScan& scan) {
  nlohmann::ordered_json report =
      scan.pre ? make_report(scan.input, *scan.rig, *scan.pre, scan.read_times)
               : make_report(scan.input, scan.grid(), scan.read_times);
  add_pipeline_sections(report, scan.options, scan.result);
  return report;
}

}  // namespace helix::process
