/// `helixscan process INPUT -o DIR`: preprocess a raw scan (3.3.1) and write the report, the
/// point cloud and the preprocessed text (SPEC §3, §4.1, §8).

#include <fmt/core.h>

#include <memory>

#include "cli/common.hpp"
#include "cli/process_run.hpp"
#include "cli/verbs.hpp"

namespace helix::cli {

void add_process_verb(CLI::App& app, VerbResult& result) {
  auto args = std::make_shared<ProcessRequest>();
  auto json = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "process",
      "Preprocess a raw scan (.hxs or thesis text) into report.json, points.ply and "
      "preprocessed.txt");
  sub->add_option("input", args->input, "raw scan: a .hxs recording or the thesis' text")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", args->output_dir, "output folder (created if missing)")
      ->required();
  sub->add_flag("--json", *json, "print the report as JSON on stdout");
  add_processing_flags(*sub, *args);
  sub->callback([args, json, &result] {
    result.exit_code = run_verb("process", [&] {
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
