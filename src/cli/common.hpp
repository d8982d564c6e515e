#pragma once
/// Shared pieces of the verbs: error-to-exit-code handling, parameter-table flags, JSON output.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "core/params.hpp"

namespace helix::cli {

/// Runs a verb body; an Error becomes "helixscan VERB: message" on stderr and its exit code
/// (2 usage, 3 input, 4 device/I/O). Anything else unexpected is reported as exit 4.
int run_verb(const std::string& verb, const std::function<int()>& body);

/// A default as the help shows it: six significant digits (33.3333, not 33.333333333333336).
std::string help_number(double v);

/// The value of a numeric flag, read strictly: the whole text must be a finite number (an integer
/// for ParamKind::integer) inside the spec's range. Anything else (empty, "abc", "1.5" for an
/// integer, "nan", "1e400", out of range) throws CLI::ValidationError naming the flag and its
/// range, which main turns into exit 2. CLI11's own conversion reads "" as 0.
double read_number_flag(const std::string& text, const ParamSpec& spec);

/// Adds `--flag` for the number `value` through read_number_flag; every numeric flag of every
/// verb is added by this (tests/cli/test_flags.cpp walks them all). The help shows the default
/// and the range after `help`.
template <class V>
CLI::Option* add_number_flag(CLI::App& app, V& value, ParamSpec spec, const std::string& help) {
  static_assert(std::is_arithmetic_v<V> && !std::is_same_v<V, bool>);
  if constexpr (std::is_integral_v<V>) {
    spec.kind = ParamKind::integer;
    // An integer flag's range never exceeds its type's.
    spec.min = std::max(spec.min, static_cast<double>(std::numeric_limits<V>::min()));
    spec.max = std::min(spec.max, static_cast<double>(std::numeric_limits<V>::max()));
  }
  const std::string def =
      std::is_integral_v<V> ? std::to_string(value) : help_number(static_cast<double>(value));
  const std::string flag = "--" + spec.flag;
  const std::string type =
      !spec.unit.empty() ? spec.unit : (std::is_integral_v<V> ? "INTEGER" : "NUMBER");
  auto* opt = app.add_option_function<std::string>(
      flag,
      [&value, spec](const std::string& text) {
        value = static_cast<V>(read_number_flag(text, spec));
      },
      help + " (default " + def + ", " + describe_range(spec) + ")");
  opt->type_name(type);
  return opt;
}

/// Adds one flag per bound parameter (`--flag`, `--no-flag` for booleans that default to true),
/// with the unit, default and range in the help text. Numbers are read by add_number_flag;
/// choices are checked by CLI11. Parameters whose flag is in `skip` get none (the verb offers that option its own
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
