#pragma once
/// Shared pieces of the verbs: error-to-exit-code handling, parameter-table flags, JSON output.

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace helix::cli {

/// Runs a verb body; an Error becomes "helixscan VERB: message" on stderr and its exit code
/// (2 usage, 3 input, 4 device/I/O). Anything else unexpected is reported as exit 4.
int run_verb(const std::string& verb, const std::function<int()>& body);

/// A default as the help shows it: six significant digits (33.3333, not 33.333333333333336).
std::string help_number(double v);

/// Adds one flag per bound parameter (`--flag`, `--no-flag` for booleans that default to true),
/// with the unit, default and range in the help text. Values are range-checked by the table
/// afterwards. Parameters whose flag is in `skip` get none (the verb offers that option its own
/// way).
void add_param_flags(CLI::App& app, const std::vector<BoundParam>& params,
                     const std::string& group = "", const std::set<std::string>& skip = {});

/// The same for every entry of `table` with its member of `o`.
template <class Options>
void add_param_flags(CLI::App& app, Options& o, const ParamTable<Options>& table,
                     const std::string& group = "", const std::set<std::string>& skip = {}) {
  add_param_flags(app, table.bind(o), group, skip);
}

/// Prints `j` on stdout, indented, with a final newline.
void print_json(const nlohmann::json& j);

}  // namespace helix::cli
