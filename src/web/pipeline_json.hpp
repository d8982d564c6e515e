#pragma once
/// The processing requests of docs/api.md as pipeline options: the pipeline list of
/// `--pipeline FILE` (docs/processing.md), the one pipeline JSON format.

#include <nlohmann/json.hpp>

#include "process/pipeline.hpp"

namespace helix::web {

/// The pipeline a PROCESS DATA body asks for: a pipeline list [{"stage": NAME, KEY: VALUE...}...]
/// (process::parse_pipeline), or the default stages for an empty (null) body. Throws
/// Error::usage naming the list index, the stage and the key.
process::PipelineOptions pipeline_from_json(const nlohmann::json& body);

/// A re-mesh body: a pipeline list holding the triangulate stage only, its keys applied on top of
/// `processed` (the options the scan was processed with). Throws Error::usage for another stage
/// or an invalid value.
process::PipelineOptions remesh_from_json(const nlohmann::json& body,
                                          process::PipelineOptions processed);

}  // namespace helix::web
