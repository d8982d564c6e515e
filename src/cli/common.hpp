#pragma once
/// Shared pieces of the verbs: error-to-exit-code handling, parameter-table flags, JSON output.

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/params.hpp"

namespace helix::cli {

/// Runs a verb body; an Error becomes "helixscan VERB: message" on stderr and its exit code
/// (2 usage, 3 input, 4 device/I/O). Anything else unexpected is reported as exit 4.
int run_verb(const std::string& verb, const std::function<int()>& body);

/// A default as the help shows it: six significant digits (33.3333, not 33.333333333333336).
std::string help_number(double v);

/// Adds one flag per table entry (`--flag`, `--no-flag` for booleans that default to true), with
/// the unit, default and range in the help text. Values are range-checked by the table afterwards.
/// Entries whose flag is in `skip` get none (the verb offers that option its own way).
template <class Options>
void add_param_flags(CLI::App& app, Options& o, const ParamTable<Options>& table,
                     const std::string& group = "", const std::set<std::string>& skip = {}) {
  for (const auto& e : table.entries()) {
    const auto& s = e.spec;
    if (skip.count(s.flag)) continue;
    std::string help = s.help;
    std::visit(
        [&](auto m) {
          using V = std::remove_cvref_t<decltype(o.*m)>;
          if constexpr (std::is_same_v<V, bool>) {
            if (o.*m) {
              auto* opt = app.add_flag_callback(
                  "--no-" + s.flag, [&o, m] { o.*m = false; }, help + " (on by default)");
              if (!group.empty()) opt->group(group);
            } else {
              auto* opt = app.add_flag("--" + s.flag, o.*m, help);
              if (!group.empty()) opt->group(group);
            }
          } else {
            std::string range = s.kind == ParamKind::choice || s.kind == ParamKind::text
                                    ? ""
                                    : ", " + describe_range(s);
            std::string def;
            if constexpr (std::is_same_v<V, std::string>)
              def = o.*m;
            else if constexpr (std::is_same_v<V, double>)
              def = help_number(o.*m);
            else
              def = std::to_string(o.*m);
            // A text without a default (a token) says nothing of one.
            const std::string note =
                def.empty() && range.empty() ? "" : " (default " + def + range + ")";
            auto* opt = app.add_option("--" + s.flag, o.*m, help + note);
            if (!s.unit.empty()) opt->type_name(s.unit);
            if (s.kind == ParamKind::choice) opt->check(CLI::IsMember(s.choices));
            if (!group.empty()) opt->group(group);
          }
        },
        e.member);
  }
}

/// Prints `j` on stdout, indented, with a final newline.
void print_json(const nlohmann::json& j);

}  // namespace helix::cli
