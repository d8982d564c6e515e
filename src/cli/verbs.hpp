#pragma once
/// Each verb of `helixscan` lives in its own verb_<name>.cpp and registers itself here.

#include <CLI/CLI.hpp>

namespace helix::cli {

/// Where a verb stores its exit code once CLI11 has run its callback.
struct VerbResult {
  int exit_code = 0;
};

/// Every verb below, in that order (cli/verbs.cpp): main's app, and the tests that walk its flags.
void add_verbs(CLI::App& app, VerbResult& result);

// One line per verb, in the order `helixscan --help` lists them.
void add_demo_verb(CLI::App& app, VerbResult& result);
void add_scenes_verb(CLI::App& app, VerbResult& result);
void add_simulate_verb(CLI::App& app, VerbResult& result);
void add_plan_verb(CLI::App& app, VerbResult& result);
void add_measure_verb(CLI::App& app, VerbResult& result);
void add_process_verb(CLI::App& app, VerbResult& result);
void add_inspect_verb(CLI::App& app, VerbResult& result);
void add_convert_verb(CLI::App& app, VerbResult& result);
void add_register_verb(CLI::App& app, VerbResult& result);
void add_serve_verb(CLI::App& app, VerbResult& result);
void add_acquire_verb(CLI::App& app, VerbResult& result);

}  // namespace helix::cli
