#pragma once
/// Every processing stage, in the only order they can run. What iterates stages — the pipeline's
/// validation, parsing, JSON and run, the report's sections, the CLI's flags, the web's forms —
/// iterates this list, so a stage registered here is a stage everywhere.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "process/stage.hpp"

namespace helix::process {

/// The registered stages in run order.
const std::vector<const StageDef*>& registered_stages();

/// The definition of `stage`.
const StageDef& stage_def(Stage stage);
/// The stage of that name, or null.
const StageDef* find_stage(std::string_view name);

/// "preprocess", "resolution", "noise", "segment", "triangulate", "sharp_features", "line_fit".
std::string_view stage_name(Stage stage);
/// The stage of that name, or nullopt.
std::optional<Stage> stage_from_name(std::string_view name);
/// The names in run order, comma-separated (for messages).
std::string known_stages();

}  // namespace helix::process
