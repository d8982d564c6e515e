#pragma once
/// report.json, schema `helixscan.report/1` (SPEC §4.1): what a processing run read, found and
/// wrote. Keys may be added, never renamed; sections appear once the stage that fills them has run.

#include <chrono>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/grid.hpp"
#include "core/rig_profile.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "process/preprocess/preprocess.hpp"

namespace helix::app {

inline constexpr const char* kReportSchema = "helixscan.report/1";

/// Stage name → wall time in milliseconds, in the order the stages ran.
using StageTimes = std::vector<std::pair<std::string, double>>;

/// The wall time since `start` in milliseconds, as StageTimes hold it.
inline double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

struct ReportInput {
  std::string path;
  std::string format;  ///< "hxs", "thesis-text", or a real-sensor format ("uos3d", "pcd", …)
  std::uint64_t samples = 0;       ///< raw samples; for an organized scan its cells (beams)
  std::uint64_t gaps = 0;          ///< gap records in a recording
  std::uint64_t lost_samples = 0;  ///< samples the recording marks as lost
  /// A recording's reader recovery: becomes input.recovery (additive to SPEC §4.1's keys).
  std::optional<io::RecoveryReport> recovery;
};

/// The report of a raw helix scan up to preprocessing: schema, input, rig, preprocess, timing_ms.
nlohmann::ordered_json make_report(const ReportInput& input, const RigProfile& rig,
                                   const process::PreprocessResult& preprocess,
                                   const StageTimes& timing_ms);

/// The report of a real-sensor organized scan (no rig, no preprocessing): schema, input, and
/// "grid" {rows, cols, helix, points} in place of "preprocess", then timing_ms.
nlohmann::ordered_json make_report(const ReportInput& input, const Grid& grid,
                                   const StageTimes& timing_ms);

/// Appends stage times to the report's timing_ms (kept the last section).
void add_timing(nlohmann::ordered_json& report, const StageTimes& timing_ms);

}  // namespace helix::app
