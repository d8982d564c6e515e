// Every registered stage's parameters are flags of `process` and `demo`, in the stage's help
// group, and a flag given on the command line reaches the pipeline the run uses.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include "cli/process_run.hpp"
#include "process/stage_registry.hpp"

namespace helix::cli {
namespace {

TEST(StageFlags, EveryRegisteredParameterIsAFlagInItsGroup) {
  CLI::App cmd("process");
  ProcessRequest request;
  add_processing_flags(cmd, request);
  std::size_t checked = 0;
  for (const process::StageDef* def : process::registered_stages()) {
    if (!def->params) continue;
    for (const BoundParam& p : def->params->bind(request.pipeline)) {
      const bool on = std::holds_alternative<bool*>(p.value) && *std::get<bool*>(p.value);
      const std::string flag = (on ? "--no-" : "--") + p.spec->flag;
      const CLI::Option* opt = cmd.get_option_no_throw(flag);
      ASSERT_NE(opt, nullptr) << def->name << ": " << flag;
      EXPECT_EQ(opt->get_group(), def->help_group) << flag;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20u);
}

TEST(StageFlags, GivenFlagsOfEveryStageReachThePipeline) {
  CLI::App cmd("process");
  ProcessRequest request;
  add_processing_flags(cmd, request);
  cmd.parse(std::vector<std::string>{"0.2", "--sharp-angle", "3", "--stepsize", "--line-fit"});
  note_given_flags(cmd, request);
  EXPECT_EQ(request.given_flags,
            (std::set<std::string>{"triangulate.stepsize", "sharp_features.angle_rad"}));
  const process::PipelineOptions o = resolve_pipeline(request);
  EXPECT_EQ(o.triangulate.stepsize, 3);
  EXPECT_DOUBLE_EQ(o.sharp_features.angle_rad, 0.2);
  EXPECT_TRUE(o.runs(process::Stage::line_fit));
}

}  // namespace
}  // namespace helix::cli
