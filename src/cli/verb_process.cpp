/// `helixscan process INPUT -o DIR`: the processing pipeline (3.3.1–3.3.2) on a raw helix scan or
/// a real-sensor organized scan, writing the report, the point cloud and the meshes (SPEC §4, §8).

#include <fmt/core.h>

#include <memory>

#include "cli/common.hpp"
#include "cli/process_run.hpp"
#include "cli/verbs.hpp"

namespace helix::cli {

void add_process_verb(CLI::App& app, VerbResult& result) {
  auto args = result.keep(std::make_shared<ProcessRequest>());
  auto json = result.keep(std::make_shared<bool>(false));
  CLI::App* sub = app.add_subcommand(
      "process",
      "Process a scan into report.json, points.ply (noise flag and segment filled), mesh.ply, "
      "mesh-linefit.ply with --line-fit and, for a raw helix scan, preprocessed.txt");
  sub->add_option("input", args->input,
                  "a .hxs recording, the thesis' text, or a real-sensor organized scan (3DTK .3d, "
                  "PCD, Ouster pcap + .json, SICK scan CSV)")
      ->required();  // a missing one is the reader's exit 3 (docs/errors.md), not usage
  sub->add_option("-o,--output", args->output_dir, "output folder (created if missing)")
      ->required();
  sub->add_flag("--json", *json, "print the report as JSON on stdout");
  add_processing_flags(*sub, *args);
  add_param_flags(*sub, args->ouster, io::OusterReadOptions::params(), "Ouster capture");
  sub->callback([args, json, sub, &result] {
    result.exit_code = run_verb("process", [&] {
      note_given_flags(*sub, *args);
      const nlohmann::ordered_json report = run_processing(*args);
      if (*json)
        fmt::print("{}\n", report.dump(2));
      else
        fmt::print("{}\n", describe_processing(report));
      return 0;
    });
  });
}

}  // namespace helix::cli
