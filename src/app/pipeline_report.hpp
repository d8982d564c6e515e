#pragma once
/// The report sections of the pipeline's stages (SPEC §4.1, `helixscan.report/1`): resolution,
/// noise, segmentation, objects, mesh and, with line fitting, line_fit — each written by its
/// stage (process/stage_registry.hpp), assembled here in the stages' order.

#include <nlohmann/json_fwd.hpp>

#include "process/pipeline.hpp"

namespace helix::app {

/// Adds to `report` the section of every stage that ran (a stage that did not run leaves its
/// section absent rather than faked) and appends the stages' times to its `timing_ms`.
void add_pipeline_sections(nlohmann::ordered_json& report, const process::PipelineOptions& options,
                           const process::PipelineResult& result);

}  // namespace helix::app
