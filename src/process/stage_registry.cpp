#include "process/stage_registry.hpp"

#include "core/error.hpp"
#include "process/mesh/line_fit.hpp"
#include "process/mesh/sharp_edges.hpp"
#include "process/mesh/triangulate.hpp"
#include "process/noise/noise.hpp"
#include "process/preprocess/preprocess.hpp"
#include "process/preprocess/resolution.hpp"
#include "process/segment/segment.hpp"

namespace helix::process {

const std::vector<const StageDef*>& registered_stages() {
  // One line per stage, in run order (the Stage values' order); each StageDef is defined beside
  // its stage's code.
  static const std::vector<const StageDef*> stages = {
      &preprocess_stage(),  &resolution_stage(),     &noise_stage(),    &segment_stage(),
      &triangulate_stage(), &sharp_features_stage(), &line_fit_stage(),
  };
  return stages;
}

const StageDef& stage_def(Stage stage) {
  for (const StageDef* def : registered_stages())
    if (def->stage == stage) return *def;
  throw Error::usage("stage registry",
                     "stage " + std::to_string(static_cast<int>(stage)) + " is not registered");
}

const StageDef* find_stage(std::string_view name) {
  for (const StageDef* def : registered_stages())
    if (def->name == name) return def;
  return nullptr;
}

std::string_view stage_name(Stage stage) {
  return stage_def(stage).name;
}

std::optional<Stage> stage_from_name(std::string_view name) {
  const StageDef* def = find_stage(name);
  return def ? std::optional<Stage>(def->stage) : std::nullopt;
}

std::string known_stages() {
  std::string s;
  for (const StageDef* def : registered_stages()) s += (s.empty() ? "" : ", ") + def->name;
  return s;
}

}  // namespace helix::process
