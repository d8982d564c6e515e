/// `helixscan plan --scanner-speed DEG_S --mirror-speed DEG_MIN --vertical-range DEG
/// [--sample-rate HZ --buffer-size N --callback-threshold N --sampling-time S --max-range M
/// --range M] [--json]`: the planner of SPEC §2.1 (thesis 2.4.3–2.4.10, Table 2.6).

#include <fmt/core.h>

#include <memory>

#include "acquire/planner.hpp"
#include "cli/common.hpp"
#include "cli/verbs.hpp"
#include "core/rig_profile.hpp"

namespace helix::cli {

namespace {
struct PlanArgs {
  acquire::PlanRequest request;
  std::string rig = "ar4000-helical";
  bool json = false;
};
}  // namespace

void add_plan_verb(CLI::App& app, VerbResult& result) {
  auto a = result.keep(std::make_shared<PlanArgs>());
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan a scan: sampling time, the sample rate the scanner speed needs (speed-ripple model, "
      "Table 2.6), buffer, callback threshold, tours, resolution and warnings");
  add_param_flags(*cmd, a->request.params, AcquisitionParams::params(), "Acquisition");
  cmd->remove_option(cmd->get_option("--no-filter"));  // filtering does not change a plan
  // The three the plan is made from have no default.
  cmd->get_option("--scanner-speed")->required()->description("azimuth head speed (required)");
  cmd->get_option("--mirror-speed")->required()->description("mirror speed (required)");
  cmd->get_option("--vertical-range")
      ->required()
      ->description("beam elevation to sweep (required)");
  cmd->get_option("--sample-rate")
      ->description("samples per second to plan with (default: the recommended one)");
  cmd->get_option("--buffer-size")
      ->description("library buffer to check (default: the one helixscan needs)");
  cmd->get_option("--sampling-time")
      ->description("sampling time (default: vertical range / (2 x mirror speed), 2.4.10)");
  add_param_flags(*cmd, a->request, acquire::PlanRequest::table(), "Plan");
  cmd->add_option("--rig", a->rig, "rig profile: ar4000-helical or sick-turntable (built in) or a JSON file");
  cmd->add_flag("--json", a->json, "print the plan as JSON");
  cmd->callback([&result, a, cmd] {
    result.exit_code = run_verb("plan", [&] {
      acquire::PlanRequest request = a->request;
      request.sample_rate_given = cmd->count("--sample-rate") > 0;
      request.buffer_size_given = cmd->count("--buffer-size") > 0;
      request.sampling_time_given = cmd->count("--sampling-time") > 0;
      const acquire::Plan plan = acquire::make_plan(request, resolve_rig_profile(a->rig));
      if (a->json)
        print_json(acquire::to_json(plan));
      else
        fmt::print("{}", acquire::describe(plan));
      return 0;
    });
  });
}

}  // namespace helix::cli
