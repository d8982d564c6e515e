// The stage registry: every stage once, in run order, reachable by name, each with what the
// pipeline JSON, the CLI and the report need; the pipeline list round-trips through every stage.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <variant>

#include "core/error.hpp"
#include "process/pipeline.hpp"
#include "process/stage_registry.hpp"

namespace helix::process {
namespace {

using nlohmann::json;

TEST(StageRegistry, EveryStageOnceInRunOrderByName) {
  const auto& stages = registered_stages();
  ASSERT_EQ(stages.size(), 7u);
  std::set<std::string> names;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageDef& def = *stages[i];
    EXPECT_EQ(static_cast<std::size_t>(def.stage), i) << def.name;
    EXPECT_TRUE(names.insert(def.name).second) << def.name << " registered twice";
    EXPECT_EQ(&stage_def(def.stage), &def);
    EXPECT_EQ(find_stage(def.name), &def);
    EXPECT_EQ(stage_from_name(def.name), def.stage);
    EXPECT_EQ(stage_name(def.stage), def.name);
    if (def.needs) {
      EXPECT_LT(*def.needs, def.stage) << def.name << " needs a later stage";
    }
    // A stage with options has a help group for its flags and its table's owner is its name
    // (the web's GET /api/params key, the CLI's "given flags" record); one without says why.
    if (def.params) {
      EXPECT_FALSE(def.help_group.empty()) << def.name;
      EXPECT_EQ(def.params->owner(), def.name);
      EXPECT_FALSE(def.params->describe().empty()) << def.name;
    } else {
      EXPECT_FALSE(def.why_no_options.empty()) << def.name;
    }
    // Every stage but preprocessing (the caller's) runs on the grid.
    EXPECT_EQ(def.run == nullptr, def.stage == Stage::preprocess) << def.name;
  }
  EXPECT_EQ(find_stage("smooth"), nullptr);
  EXPECT_EQ(stage_from_name("smooth"), std::nullopt);
  EXPECT_EQ(known_stages(),
            "preprocess, resolution, noise, segment, triangulate, sharp_features, line_fit");
}

TEST(StageRegistry, DefaultStagesAreTheRegisteredOnesOnByDefault) {
  std::vector<Stage> on;
  for (const StageDef* def : registered_stages())
    if (def->on_by_default) on.push_back(def->stage);
  EXPECT_EQ(PipelineOptions::default_stages(), on);
  on.push_back(Stage::line_fit);
  EXPECT_EQ(PipelineOptions::default_stages(true), on);
}

TEST(StageRegistry, EveryStageRoundTripsThroughThePipelineList) {
  // Every stage, each with a changed value of every one of its parameters where one is allowed:
  // the list written back reads as the same options.
  PipelineOptions o;
  o.stages = PipelineOptions::default_stages(/*line_fit=*/true);
  for (const StageDef* def : registered_stages()) {
    if (!def->params) continue;
    for (const BoundParam& p : def->params->bind(o))
      std::visit(
          [&](auto* v) {
            using V = std::remove_cvref_t<decltype(*v)>;
            if constexpr (std::is_same_v<V, bool>)
              *v = !*v;
            else if constexpr (std::is_same_v<V, double>) {
              if (*v + 0.5 * (p.spec->max - *v) <= p.spec->max && std::isfinite(p.spec->max))
                *v += 0.25 * (p.spec->max - *v);
            } else if constexpr (std::is_same_v<V, int> || std::is_same_v<V, std::int64_t>) {
              if (static_cast<double>(*v) + 1 <= p.spec->max) *v += 1;
            }
          },
          p.value);
  }
  validate(o);
  const json list = pipeline_to_json(o);
  ASSERT_EQ(list.size(), registered_stages().size());
  for (std::size_t i = 0; i < list.size(); ++i)
    EXPECT_EQ(list[i]["stage"], registered_stages()[i]->name);
  const PipelineOptions back = parse_pipeline(list, "list");
  EXPECT_EQ(back.stages, o.stages);
  EXPECT_EQ(pipeline_to_json(back), list);
}

TEST(StageRegistry, EntriesNameTheirStageAndKey) {
  PipelineOptions o;
  auto message = [&](const json& entry) {
    try {
      apply_pipeline_entry(o, entry, "p[3]");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"stage", "smooth"}}).find("p[3] (smooth)"), std::string::npos);
  EXPECT_NE(message({{"stage", "smooth"}}).find("unknown stage 'smooth' (known: preprocess, "),
            std::string::npos);
  EXPECT_NE(message({{"noise", {}}}).find("each entry is an object with \"stage\""),
            std::string::npos);
  EXPECT_NE(message({{"stage", "noise"}, {"colour", 1}}).find("unknown noise key 'colour'"),
            std::string::npos);
  EXPECT_NE(message({{"stage", "resolution"}, {"stepsize", 2}}).find("takes no options"),
            std::string::npos);
  EXPECT_EQ(apply_pipeline_entry(o, {{"stage", "triangulate"}, {"stepsize", 3}}, "p[0]"),
            Stage::triangulate);
  EXPECT_EQ(o.triangulate.stepsize, 3);
}

}  // namespace
}  // namespace helix::process
