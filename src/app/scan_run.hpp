#pragma once
/// One scan from its file through every stage (SPEC §3, §4): read, preprocess a raw helix scan
/// (3.3.1), the grid stages, and the report's sections — the run that `helixscan process` and the
/// web's PROCESS DATA share. The grid stays with the result, so the web can re-mesh it.

#include <cstdint>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "app/report.hpp"
#include "core/grid.hpp"
#include "core/rig_profile.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "process/pipeline.hpp"
#include "process/preprocess/preprocess.hpp"

namespace helix::app {

/// The file to process.
struct ScanInput {
  std::string path;  ///< .hxs recording, the thesis' text, or an organized scan
  std::string rig;   ///< raw helix scans: a profile name or JSON file in place of the scan's own
  bool organized_ok = true;  ///< false: a raw helix scan only (io::load_raw_scan says why not)
  io::OusterReadOptions ouster{};  ///< which frame of an Ouster capture
};

/// A processed scan: its grid with the stages' channels, what the stages found, and the times.
struct ProcessedScan {
  ReportInput input;
  std::optional<RigProfile> rig;                 ///< raw helix scans
  std::optional<process::PreprocessResult> pre;  ///< raw helix scans; its grid is the scan's grid
  Grid organized;                                ///< a real-sensor organized scan's grid
  StageTimes read_times;                         ///< "read" and, for raw helix scans, "preprocess"
  process::PipelineOptions options;              ///< of the last run_pipeline
  process::PipelineResult result;

  Grid& grid() { return pre ? pre->grid : organized; }
  const Grid& grid() const { return pre ? pre->grid : organized; }
};

/// Called with the steps done out of processing_steps(options): 1 after reading a raw helix scan,
/// 2 once the grid is there (read and preprocessed, or read organized), then one per grid stage.
using StepProgress = std::function<void(std::uint64_t steps_done)>;

/// Read and preprocess (2 steps, also for an organized scan) plus the grid stages.
std::uint64_t processing_steps(const process::PipelineOptions& options);

/// Reads the scan, preprocesses raw helix samples (dropping them once they are points, and the
/// channels no later stage or output reads), and runs the grid stages of `options`. Throws
/// helix::Error as the readers and the stages do.
ProcessedScan process_scan(const ScanInput& in, const process::PipelineOptions& options,
                           const StepProgress& progress = {});

/// Runs the grid stages again with new options on the kept grid (a re-mesh).
void rerun_pipeline(ProcessedScan& scan, const process::PipelineOptions& options);

/// The report (SPEC §4.1) of the scan as processed: input, rig and preprocess (or grid), the
/// stages' sections and timing_ms; without outputs and the time of writing them.
nlohmann::ordered_json processing_report(const ProcessedScan& scan);

}  // namespace helix::app
