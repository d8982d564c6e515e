#include "cli/verbs.hpp"

namespace helix::cli {

void add_verbs(CLI::App& app, VerbResult& result) {
  // Verbs register here, one line each.
  add_demo_verb(app, result);
  add_scenes_verb(app, result);
  add_simulate_verb(app, result);
  add_acquire_verb(app, result);
  add_plan_verb(app, result);
  add_measure_verb(app, result);
  add_process_verb(app, result);
  add_inspect_verb(app, result);
  add_convert_verb(app, result);
  add_register_verb(app, result);
  add_serve_verb(app, result);
}

}  // namespace helix::cli
