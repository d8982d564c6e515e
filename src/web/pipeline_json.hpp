#pragma once
/// The processing request of docs/api.md as pipeline options.

#include <nlohmann/json.hpp>

#include "process/pipeline.hpp"

namespace helix::web {

/// The pipeline a request body asks for: {"preprocess": {...}, "noise": {...}, "segment": {...},
/// "triangulate": {...}, "sharp_features": {...}, "line_fit": false|true|{...}}, each object
/// through its stage's ParamTable, on top of `base`. Throws Error::usage naming the key.
process::PipelineOptions pipeline_from_json(const nlohmann::json& body,
                                            process::PipelineOptions base = {});

}  // namespace helix::web
