#include "app/pipeline_report.hpp"

#include <nlohmann/json.hpp>

#include "app/report.hpp"
#include "process/stage_registry.hpp"

namespace helix::app {

void add_pipeline_sections(nlohmann::ordered_json& report, const process::PipelineOptions& options,
                           const process::PipelineResult& result) {
  // timing_ms stays last: take it out, add the sections in SPEC §4.1's order (the stages'),
  // put it back.
  nlohmann::ordered_json timing =
      report.contains("timing_ms") ? report["timing_ms"] : nlohmann::ordered_json::object();
  report.erase("timing_ms");
  for (const process::StageDef* def : process::registered_stages())
    if (def->report && options.runs(def->stage)) def->report(report, options, result);
  report["timing_ms"] = std::move(timing);
  add_timing(report, result.timing_ms);
}

}  // namespace helix::app
