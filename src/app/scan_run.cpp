#include "app/scan_run.hpp"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/pipeline_report.hpp"
#include "core/error.hpp"
#include "io/format_detect.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/raw_scan.hpp"

namespace helix::app {

namespace {

void read_organized(const ScanInput& in, ProcessedScan& scan) {
  const auto t = std::chrono::steady_clock::now();
  scan.organized = io::read_organized_scan(in.path, in.ouster);
  scan.input = {in.path, io::to_string(io::detect_organized_format(in.path)), scan.organized.size(),
                0, 0, std::nullopt};
  scan.read_times.emplace_back("read", ms_since(t));
}

// The samples live only here: they are dropped once they are points.
void read_raw(const ScanInput& in, const process::PreprocessOptions& options, ProcessedScan& scan,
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
  scan.pre = process::preprocess_points(std::move(raw.samples), raw.rig, options);
  scan.read_times.emplace_back("preprocess", ms_since(t));
  scan.input = {raw.path,    io::raw_format_name(raw.format), samples, raw.gaps, raw.lost_samples,
                raw.recovery};
  scan.rig = raw.rig;
}

/// A scan with no point is refused, exit 3 naming the file (docs/errors.md): a recording cut
/// inside its first chunk, one of zero chunks or of only invalid samples, an empty point cloud.
/// The stages have nothing to work on, and empty outputs would look like a scan of nothing.
void require_usable(const ProcessedScan& scan) {
  if (scan.pre) {
    const process::PreprocessResult& p = *scan.pre;
    if (p.points > 0) return;
    std::string why = std::to_string(p.input_samples) + " samples read";
    if (p.input_samples > 0)
      why += ": " + std::to_string(p.unplaced_samples) + " unplaced (" +
             std::to_string(p.damaged_samples) + " of them damaged), " +
             std::to_string(p.no_range_samples) + " without a range";
    if (scan.input.recovery && !scan.input.recovery->intact())
      why += "; the recording is damaged or cut short (helixscan inspect tells what it holds)";
    throw Error::input(scan.input.path, "no usable sample, no point to process (" + why + ")");
  }
  const auto valid = scan.organized.has(channel::kValid)
                         ? scan.organized.find<std::uint8_t>(channel::kValid)
                         : std::span<const std::uint8_t>();
  if (std::none_of(valid.begin(), valid.end(), [](std::uint8_t v) { return v != 0; }))
    throw Error::input(scan.input.path, "no valid point to process (" +
                                            std::to_string(scan.organized.size()) + " cells)");
}

}  // namespace

std::uint64_t processing_steps(const process::PipelineOptions& options) {
  return options.stages.size() - (options.runs(process::Stage::preprocess) ? 1 : 0) + 2;
}

ProcessedScan process_scan(const ScanInput& in, const process::PipelineOptions& options,
                           const StepProgress& progress) {
  ProcessedScan scan;
  if (in.organized_ok && io::detect_format(in.path) == io::FileFormat::organized)
    read_organized(in, scan);
  else
    read_raw(in, options.preprocess, scan, progress);
  require_usable(scan);
  if (progress) progress(2);
  std::uint64_t done = 2;
  scan.options = options;
  scan.result = process::run_pipeline(scan.grid(), options, [&](process::Stage) {
    if (progress) progress(++done);
  });
  return scan;
}

void rerun_pipeline(ProcessedScan& scan, const process::PipelineOptions& options) {
  scan.options = options;
  scan.result = process::run_pipeline(scan.grid(), options);
}

nlohmann::ordered_json processing_report(const ProcessedScan& scan) {
  nlohmann::ordered_json report =
      scan.pre ? make_report(scan.input, *scan.rig, *scan.pre, scan.read_times)
               : make_report(scan.input, scan.grid(), scan.read_times);
  add_pipeline_sections(report, scan.options, scan.result);
  return report;
}

}  // namespace helix::app
