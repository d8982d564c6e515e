/// helixscan: one application for the helical-scanning 3D laser rangefinder (SPEC §8).

#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include "cli/heap_policy.hpp"
#include "cli/verbs.hpp"

int main(int argc, char** argv) {
  helix::cli::keep_freed_memory_for_reuse();
  CLI::App app{"helixscan: acquire, process and view helical 3D laser scans", "helixscan"};
  app.set_version_flag("--version", "helixscan 0.1.0");
  app.require_subcommand(1);
  app.fallthrough(false);

  helix::cli::VerbResult result;
  // Verbs register here, one line each.
  helix::cli::add_demo_verb(app, result);
  helix::cli::add_scenes_verb(app, result);
  helix::cli::add_simulate_verb(app, result);
  helix::cli::add_acquire_verb(app, result);
  helix::cli::add_plan_verb(app, result);
  helix::cli::add_measure_verb(app, result);
  helix::cli::add_process_verb(app, result);
  helix::cli::add_inspect_verb(app, result);
  helix::cli::add_convert_verb(app, result);
  helix::cli::add_register_verb(app, result);
  helix::cli::add_serve_verb(app, result);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage line
    return 2;     // SPEC §8: bad usage
  }
  return result.exit_code;
}
