#include "cli/common.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "core/error.hpp"

namespace helix::cli {

std::string help_number(double v) {
  return fmt::format("{:.6g}", v);
}

void add_param_flags(CLI::App& app, const std::vector<BoundParam>& params, const std::string& group,
                     const std::set<std::string>& skip) {
  for (const BoundParam& p : params) {
    const ParamSpec& s = *p.spec;
    if (skip.count(s.flag)) continue;
    const std::string& help = s.help;
    std::visit(
        [&](auto* value) {
          using V = std::remove_cvref_t<decltype(*value)>;
          if constexpr (std::is_same_v<V, bool>) {
            if (*value) {
              auto* opt = app.add_flag_callback(
                  "--no-" + s.flag, [value] { *value = false; }, help + " (on by default)");
              if (!group.empty()) opt->group(group);
            } else {
              auto* opt = app.add_flag("--" + s.flag, *value, help);
              if (!group.empty()) opt->group(group);
            }
          } else {
            const std::string range = s.kind == ParamKind::choice || s.kind == ParamKind::text
                                          ? ""
                                          : ", " + describe_range(s);
            std::string def;
            if constexpr (std::is_same_v<V, std::string>)
              def = *value;
            else if constexpr (std::is_same_v<V, double>)
              def = help_number(*value);
            else
              def = std::to_string(*value);
            auto* opt =
                app.add_option("--" + s.flag, *value, help + " (default " + def + range + ")");
            if (!s.unit.empty()) opt->type_name(s.unit);
            if (s.kind == ParamKind::choice) opt->check(CLI::IsMember(s.choices));
            if (!group.empty()) opt->group(group);
          }
        },
        p.value);
  }
}

int run_verb(const std::string& verb, const std::function<int()>& body) {
  try {
    return body();
  } catch (const Error& e) {
    fmt::print(stderr, "helixscan {}: {}\n", verb, e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "helixscan {}: out of memory\n", verb);
    return static_cast<int>(ErrorKind::device);
  } catch (const std::exception& e) {
    fmt::print(stderr, "helixscan {}: {}\n", verb, e.what());
    return static_cast<int>(ErrorKind::device);
  }
}

void print_json(const nlohmann::json& j) {
  fmt::print("{}\n", j.dump(2));
}

}  // namespace helix::cli
