/// `helixscan simulate --scene NAME|FILE [acquisition options] [--seed N] -o FILE [--truth FILE]
/// [--json]`: a scan of a scene on the virtual rig, as fast as the machine allows, recorded as
/// .hxs or as the thesis' text (SPEC §5, §8).

#include <fmt/core.h>

#include <memory>

#include "cli/common.hpp"
#include "cli/simulate_run.hpp"
#include "cli/verbs.hpp"

namespace helix::cli {

void add_simulate_verb(CLI::App& app, VerbResult& result) {
  auto o = result.keep(std::make_shared<SimulateRequest>());
  auto json = result.keep(std::make_shared<bool>(false));
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Scan a scene on the virtual rig (motors, encoders, HSIF card, library layer, sensor "
      "optics) as fast as possible and record it as .hxs or thesis text");
  cmd->add_option("--scene", o->scene, "built-in scene (helixscan scenes) or scene file")
      ->required();
  cmd->add_option("-o,--output", o->output,
                  "output: FILE.hxs (recording) or FILE.txt (thesis text)")
      ->required();
  cmd->add_option("--truth", o->truth, "also write the ground truth of every written sample here");
  cmd->add_flag("--json", *json, "end with a JSON summary on stdout");
  add_simulation_flags(*cmd, *o);
  cmd->callback([&result, o, json, cmd] {
    o->sampling_time_given = cmd->count("--sampling-time") > 0;
    result.exit_code = run_verb("simulate", [&] {
      const nlohmann::json summary = run_simulation(*o);
      if (*json)
        print_json(summary);
      else
        fmt::print("{}\n", describe_simulation(summary));
      return 0;
    });
  });
}

}  // namespace helix::cli
