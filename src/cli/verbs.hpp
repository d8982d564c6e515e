#pragma once
/// Each verb of `helixscan` lives in its own verb_<name>.cpp and registers itself here.

#include <CLI/CLI.hpp>

#include <memory>
#include <vector>

namespace helix::cli {

/// Where a verb stores its exit code once CLI11 has run its callback.
struct VerbResult {
  int exit_code = 0;

  /// Keeps a verb's parsed options alive as long as this result (main's, or a test's that
  /// replaces the verbs' callbacks): CLI11's options write into them, so they must outlive the
  /// callback that reads them.
  template <class T>
  std::shared_ptr<T> keep(std::shared_ptr<T> options) {
    kept_.push_back(options);
    return options;
  }

 private:
  std::vector<std::shared_ptr<void>> kept_;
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
