/// `helixscan register SCAN SCAN... -o DIR`: scans taken from several places registered into the
/// first one's frame by point-to-plane ICP, refined in a pose graph, merged into one map
/// (issue 19, docs/registration.md).

#include <fmt/core.h>

#include <memory>

#include "app/register_run.hpp"
#include "cli/common.hpp"
#include "cli/verbs.hpp"

namespace helix::cli {

void add_register_verb(CLI::App& app, VerbResult& result) {
  auto args = result.keep(std::make_shared<app::RegisterRequest>());
  auto json = result.keep(std::make_shared<bool>(false));
  CLI::App* sub = app.add_subcommand(
      "register",
      "Register scans into the first one's frame (point-to-plane ICP, coarse to fine; a pose "
      "graph over the overlapping pairs) and merge them: poses.json, poses.kitti.txt, "
      "3dtk/scanNNN.pose/.frames, map.ply, report.json");
  sub->add_option("inputs", args->inputs,
                  "two or more scans: .hxs recordings, the thesis' text, or real-sensor organized "
                  "scans (3DTK .3d, PCD, Ouster pcap + .json, SICK scan CSV)")
      ->required()
      ->expected(2, -1)
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->output_dir, "output folder (created if missing)")
      ->required();
  sub->add_option("--rig", args->rig, "raw helix scans: rig profile in place of the recording's");
  sub->add_option("--init-poses", args->init_poses,
                  "initial guess: KITTI pose text, one line of 12 numbers (T_world_scan's top "
                  "3 × 4, metres) per scan; default identity")
      ->check(CLI::ExistingFile);
  sub->add_flag("--uos-poses", args->uos_poses,
                "initial guess from the 3DTK scanNNN.pose beside each scan");
  sub->add_flag("--noise", args->noise,
                "run the noise stage (with its defaults) and leave the noisy cells out");
  sub->add_flag("--json", *json, "print the report as JSON on stdout");
  add_param_flags(*sub, args->registration, process::RegistrationOptions::params(), "Registration");
  add_param_flags(*sub, args->registration.normals, process::NormalOptions::params(), "Normals");
  add_param_flags(*sub, args->registration.icp, process::IcpOptions::params(), "ICP");
  add_param_flags(*sub, args->registration.graph, process::PoseGraphOptions::params(),
                  "Pose graph");
  add_param_flags(*sub, args->map, process::MapOptions::params(), "Map");
  sub->callback([args, json, &result] {
    result.exit_code = run_verb("register", [&] {
      const nlohmann::ordered_json report = app::run_registration(*args);
      if (*json)
        fmt::print("{}\n", report.dump(2));
      else
        fmt::print("{}\n", app::describe_registration(report));
      return 0;
    });
  });
}

}  // namespace helix::cli
