// SegmentOptions' parameter table and the "METHOD[:key=value,...]" spec of --segment.
#include "process/segment/segment_options.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>

namespace helix::process {

const ParamTable<SegmentOptions>& SegmentOptions::params() {
  static const ParamTable<SegmentOptions> table = [] {
    using O = SegmentOptions;
    ParamTable<O> t("segment");
    t.choice("method", "segment", &O::method, {"constant", "dietmayer", "santos", "lee", "abd"},
             "breakpoint condition between neighbours (3.2.2): the thesis' constant D_thd, "
             "Dietmayer (Eq. 3.2), Santos (3.3), Lee (3.4) or Borges & Aldon's ABD (3.5)");
    t.real("threshold_m", "segment-threshold", "m", &O::threshold_m, 1e-6, 1e3,
           "constant: split where neighbours are farther apart than this");
    t.real("c0_m", "segment-c0", "m", &O::c0_m, 0.0, 1e3, "dietmayer, santos: C0 of Eqs. 3.2/3.3");
    t.real("beta_deg", "segment-beta", "deg", &O::beta_deg, 1.0, 89.0, "santos: beta of Eq. 3.3");
    t.real("lee_ratio", "segment-lee-ratio", "", &O::lee_ratio, 1e-6, 1.0,
           "lee: split where |r_i - r_i+1| / (r_i + r_i+1) exceeds this (Eq. 3.4)");
    t.real("lambda_deg", "segment-lambda", "deg", &O::lambda_deg, 0.01, 179.0,
           "abd: lambda of Eq. 3.5 (must exceed the beam spacing)");
    t.real("sigma_r_m", "segment-sigma-r", "m", &O::sigma_r_m, 0.0, 1e3,
           "abd: sigma_r of Eq. 3.5 (range noise allowance)");
    t.integer("min_object_points", "segment-min-points", "", &O::min_object_points, 1, 1e9,
              "components with fewer points are not objects (segment -1)");
    t.integer("env_max_planes", "env-max-planes", "", &O::env_max_planes, 0, 64,
              "at most this many environment planes (floor, walls, ceiling); 0 = none");
    t.real("env_min_extent_m", "env-min-extent", "m", &O::env_min_extent_m, 0.01, 1e4,
           "a plane at least this long (1-99 % extent of its largest connected part) is "
           "environment");
    t.real("env_extent_fraction", "env-extent-fraction", "", &O::env_extent_fraction, 0.01, 1.0,
           "... or at least this fraction of the scan's own extent (1-99 %), when that is less "
           "(a table-top scene)");
    t.real("env_tolerance_m", "env-tolerance", "m", &O::env_tolerance_m, 1e-4, 10.0,
           "points this close to an environment plane belong to it");
    t.real("plane_rms_fraction", "plane-rms-fraction", "", &O::plane_rms_fraction, 0.0, 1.0,
           "an object's shape is 'plane' when its fit RMS is at most this times its width");
    t.integer("seed", "segment-seed", "", &O::seed, 0, 2147483647,
              "seed of the environment planes' RANSAC");
    return t;
  }();
  return table;
}

namespace {

// The keys of each method's own parameters; `threshold` aliases the first.
struct MethodKeys {
  std::string_view method;
  std::array<std::string_view, 2> keys;
};
constexpr MethodKeys kMethodKeys[] = {{"constant", {"threshold_m", ""}},
                                      {"dietmayer", {"c0_m", ""}},
                                      {"santos", {"c0_m", "beta_deg"}},
                                      {"lee", {"lee_ratio", ""}},
                                      {"abd", {"sigma_r_m", "lambda_deg"}}};
// Keys of every method.
constexpr std::string_view kCommonKeys[] = {"min_object_points",
                                            "env_max_planes",
                                            "env_min_extent_m",
                                            "env_extent_fraction",
                                            "env_tolerance_m",
                                            "plane_rms_fraction",
                                            "seed"};
constexpr std::string_view kMethodSpecificKeys[] = {"threshold_m", "c0_m",       "beta_deg",
                                                    "lee_ratio",   "lambda_deg", "sigma_r_m"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "c0" → "c0_m", "lambda" → "lambda_deg", "ratio" → "lee_ratio"; full keys map to themselves.
std::string full_key(std::string_view key, const MethodKeys& m) {
  if (key == "threshold") return std::string(m.keys[0]);
  for (const auto& e : SegmentOptions::params().entries()) {
    const std::string& k = e.spec.key;
    if (k == key) return k;
    if (!e.spec.unit.empty() && k.rfind('_') != std::string::npos &&
        std::string_view(k).substr(0, k.rfind('_')) == key)
      return k;  // the key without its unit suffix
    if (k == "lee_ratio" && key == "ratio") return k;
  }
  return {};
}

bool applies(std::string_view key, const MethodKeys& m) {
  for (auto k : kCommonKeys)
    if (k == key) return true;
  for (auto k : m.keys)
    if (!k.empty() && k == key) return true;
  return false;
}

std::string own_keys(const MethodKeys& m) {
  std::string s;
  for (auto k : m.keys)
    if (!k.empty()) s += (s.empty() ? "" : ", ") + std::string(k);
  for (auto k : kCommonKeys) s += ", " + std::string(k);
  return s;
}

}  // namespace

SegmentOptions parse_segment_spec(const std::string& spec) {
  const std::string where = "--segment '" + spec + "'";
  const std::string_view text(spec);
  const std::size_t colon = text.find(':');
  const std::string_view method = trim(text.substr(0, colon));
  const MethodKeys* m = nullptr;
  for (const auto& mk : kMethodKeys)
    if (mk.method == method) m = &mk;
  if (!m)
    throw Error::usage(where, "unknown method '" + std::string(method) +
                                  "', expected constant|dietmayer|santos|lee|abd "
                                  "(then optionally :key=value,...)");
  SegmentOptions o;
  o.method = std::string(method);
  if (colon == std::string_view::npos) return o;

  nlohmann::json values = nlohmann::json::object();
  std::string_view rest = text.substr(colon + 1);
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || trim(item.substr(0, eq)).empty())
      throw Error::usage(where, "expected key=value, got '" + std::string(item) + "'");
    const std::string_view key = trim(item.substr(0, eq));
    const std::string value(trim(item.substr(eq + 1)));
    const std::string k = full_key(key, *m);
    if (k.empty() || k == "method" || !applies(k, *m)) {
      bool other_method = false;
      for (auto s : kMethodSpecificKeys) other_method = other_method || s == k;
      throw Error::usage(
          where, (other_method ? "'" + std::string(key) + "' is not a parameter of " + o.method
                               : "unknown key '" + std::string(key) + "'") +
                     " (" + o.method + " takes " + own_keys(*m) + ")");
    }
    const auto* entry = SegmentOptions::params().find(k);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size())
      throw Error::usage(where, "'" + std::string(key) + "' must be a number, got '" + value + "'");
    if (entry->spec.kind == ParamKind::integer) {
      if (v != std::floor(v))
        throw Error::usage(where,
                           "'" + std::string(key) + "' must be an integer, got '" + value + "'");
      values[k] = static_cast<std::int64_t>(std::clamp(v, -9e15, 9e15));
    } else {
      values[k] = v;
    }
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  SegmentOptions::params().apply_json(o, values, where);
  return o;
}

}  // namespace helix::process
