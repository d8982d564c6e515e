#include "app/report.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace helix::app {

namespace {

nlohmann::ordered_json head(const ReportInput& input) {
  // Ordered: keys appear as SPEC §4.1 lists them.
  nlohmann::ordered_json report;
  report["schema"] = kReportSchema;
  report["input"] = {{"path", input.path},
                     {"format", input.format},
                     {"samples", input.samples},
                     {"gaps", input.gaps},
                     {"lost_samples", input.lost_samples}};
  if (input.recovery) {
    // lost_samples above are the ones the device lost (gap records); these the file lost.
    const io::RecoveryReport& r = *input.recovery;
    std::uint64_t damaged_bytes = 0;
    for (const auto& d : r.damaged) damaged_bytes += d.bytes;
    report["input"]["recovery"] = {
        {"intact", r.intact()},
        {"clean_close", r.clean_close},
        {"end_totals_match", r.end_totals_match},
        {"damaged_regions", r.damaged.size()},
        {"damaged_bytes", damaged_bytes},
        {"cut_bytes", r.trailing_bytes},
        {"samples_lost_to_damage", r.missing_samples + r.cut_chunk_samples.value_or(0)}};
  }
  return report;
}

}  // namespace

void add_timing(nlohmann::ordered_json& report, const StageTimes& timing_ms) {
  nlohmann::ordered_json timing =
      report.contains("timing_ms") ? report["timing_ms"] : nlohmann::ordered_json::object();
  report.erase("timing_ms");
  for (const auto& [stage, ms] : timing_ms) timing[stage] = ms;
  report["timing_ms"] = std::move(timing);
}

nlohmann::ordered_json make_report(const ReportInput& input, const RigProfile& rig,
                                   const process::PreprocessResult& pre,
                                   const StageTimes& timing_ms) {
  nlohmann::ordered_json report = head(input);
  report["rig"] = {{"profile", rig.name},
                   {"azimuth_counts_per_rev", rig.azimuth_counts_per_rev},
                   {"elevation_per_mirror_deg", rig.elevation_per_mirror_deg}};
  report["preprocess"] = {{"jumps", pre.jumps.jumps},
                          {"max_jump_counts", pre.jumps.max_jump_counts},
                          {"jump_positions", pre.jumps.positions},
                          {"averaged_from_samples", pre.averaged_from_samples},
                          {"tours", pre.grid.rows()},
                          {"points", pre.points},
                          {"no_range_samples", pre.no_range_samples},
                          {"unplaced_samples", pre.unplaced_samples},
                          {"damaged_samples", pre.damaged_samples}};
  add_timing(report, timing_ms);
  return report;
}

nlohmann::ordered_json make_report(const ReportInput& input, const Grid& grid,
                                   const StageTimes& timing_ms) {
  nlohmann::ordered_json report = head(input);
  const auto valid = grid.find<std::uint8_t>(channel::kValid);
  const auto points = static_cast<std::uint64_t>(
      std::count_if(valid.begin(), valid.end(), [](std::uint8_t v) { return v != 0; }));
  report["grid"] = {
      {"rows", grid.rows()}, {"cols", grid.cols()}, {"helix", grid.is_helix()}, {"points", points}};
  add_timing(report, timing_ms);
  return report;
}

}  // namespace helix::app
