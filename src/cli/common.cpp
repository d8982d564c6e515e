#include "cli/common.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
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
          } else if constexpr (std::is_same_v<V, std::string>) {
            const std::string range =
                s.kind == ParamKind::choice || s.kind == ParamKind::text ? ""
                                                                         : ", " + describe_range(s);
            // A text without a default (a token) says nothing of one.
            const std::string note =
                value->empty() && range.empty() ? "" : " (default " + *value + range + ")";
            auto* opt = app.add_option("--" + s.flag, *value, help + note);
            if (!s.unit.empty()) opt->type_name(s.unit);
            if (s.kind == ParamKind::choice) opt->check(CLI::IsMember(s.choices));
            if (!group.empty()) opt->group(group);
          } else {
            auto* opt = add_number_flag(app, *value, s, help);
            if (!group.empty()) opt->group(group);
          }
        },
        p.value);
  }
}

double read_number_flag(const std::string& text, const ParamSpec& spec) {
  const std::string flag = "--" + spec.flag;
  auto refuse = [&](const std::string& why) -> double {
    throw CLI::ValidationError(flag, why + "; expected " + describe_range(spec));
  };
  if (text.empty()) return refuse("an empty value is not a number");
  const char* first = text.data();
  const char* last = first + text.size();
  double v = 0;
  if (spec.kind == ParamKind::integer) {
    long long i = 0;
    const auto [end, ec] = std::from_chars(first, last, i);
    if (ec == std::errc::result_out_of_range) return refuse("'" + text + "' is out of range");
    if (ec != std::errc() || end != last) return refuse("'" + text + "' is not an integer");
    v = static_cast<double>(i);
  } else {
    const auto [end, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range) return refuse("'" + text + "' is out of range");
    if (ec != std::errc() || end != last) return refuse("'" + text + "' is not a number");
    if (!std::isfinite(v)) return refuse("'" + text + "' is not a finite number");
  }
  if (!in_range(spec, v)) return refuse(text + " is out of range");
  return v;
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
