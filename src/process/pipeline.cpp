#include "process/pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "process/preprocess/range_filter.hpp"
#include "process/stage_registry.hpp"

namespace helix::process {

std::vector<Stage> PipelineOptions::default_stages(bool line_fit) {
  std::vector<Stage> s;
  for (const StageDef* def : registered_stages())
    if (def->on_by_default || (line_fit && def->stage == Stage::line_fit)) s.push_back(def->stage);
  return s;
}

bool PipelineOptions::runs(Stage stage) const {
  return std::find(stages.begin(), stages.end(), stage) != stages.end();
}

void validate(const PipelineOptions& o, const std::string& where) {
  for (std::size_t i = 0; i < o.stages.size(); ++i) {
    const StageDef& def = stage_def(o.stages[i]);
    const std::string at = where + "[" + std::to_string(i) + "] (" + def.name + ")";
    if (i > 0 && o.stages[i - 1] >= def.stage) {
      const std::string before(stage_name(o.stages[i - 1]));
      throw Error::usage(at, (o.stages[i - 1] == def.stage ? "stage appears twice"
                                                           : "stage comes after '" + before + "'") +
                                 std::string("; stages run once each, in the order ") +
                                 known_stages());
    }
    if (def.needs && !o.runs(*def.needs))
      throw Error::usage(at, "stage '" + def.name + "' needs stage '" +
                                 std::string(stage_name(*def.needs)) + "' before it");
  }
  for (const StageDef* def : registered_stages())
    if (def->params) def->params->validate(o);
}

Stage apply_pipeline_entry(PipelineOptions& o, const nlohmann::json& item,
                           const std::string& index) {
  if (!item.is_object() || !item.contains("stage") || !item["stage"].is_string())
    throw Error::usage(index, "each entry is an object with \"stage\": one of " + known_stages() +
                                  ", got " + item.dump());
  const std::string name = item["stage"].get<std::string>();
  const std::string at = index + " (" + name + ")";
  const StageDef* def = find_stage(name);
  if (!def) throw Error::usage(at, "unknown stage '" + name + "' (known: " + known_stages() + ")");
  nlohmann::json keys = item;
  keys.erase("stage");
  if (def->params)
    def->params->apply_json(o, keys, at);
  else if (!keys.empty())
    throw Error::usage(at, "stage '" + name + "' takes no options (" + def->why_no_options +
                               "), got key '" + keys.begin().key() + "'");
  return def->stage;
}

PipelineOptions parse_pipeline(const nlohmann::json& list, const std::string& source) {
  if (!list.is_array())
    throw Error::usage(source, std::string("a pipeline is a JSON list of {\"stage\": NAME, "
                                           "options...}, got a JSON ") +
                                   list.type_name());
  PipelineOptions o;
  o.stages.clear();
  for (std::size_t i = 0; i < list.size(); ++i)
    o.stages.push_back(apply_pipeline_entry(o, list[i], source + "[" + std::to_string(i) + "]"));
  validate(o, source);
  return o;
}

nlohmann::json pipeline_to_json(const PipelineOptions& o) {
  nlohmann::json list = nlohmann::json::array();
  for (const Stage stage : o.stages) {
    const StageDef& def = stage_def(stage);
    nlohmann::json item = {{"stage", def.name}};
    if (def.params) item.update(def.params->to_json(o));
    list.push_back(std::move(item));
  }
  return list;
}

PipelineResult run_pipeline(Grid& grid, const PipelineOptions& o,
                            const std::function<void(Stage)>& on_stage_done) {
  validate(o);
  PipelineResult r;
  r.range_filtered = filter_range(grid, o.preprocess.min_range_m, o.preprocess.max_range_m);
  StageRun run{grid, o, r, {}};
  for (const Stage stage : o.stages) {  // validated: in run order, each after what it needs
    const StageDef& def = stage_def(stage);
    if (!def.run) continue;  // preprocessing: the caller's, before the grid exists
    const auto start = std::chrono::steady_clock::now();
    def.run(run);
    r.timing_ms.emplace_back(def.name, std::chrono::duration<double, std::milli>(
                                           std::chrono::steady_clock::now() - start)
                                           .count());
    if (on_stage_done) on_stage_done(stage);
  }
  return r;
}

}  // namespace helix::process
