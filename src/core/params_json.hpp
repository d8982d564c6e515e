#pragma once
/// ParamTable's JSON output (to_json, describe): include this where you call them. It is apart
/// from core/params.hpp so that the many files that only declare or validate a table need not
/// parse nlohmann/json.hpp.

#include <nlohmann/json.hpp>

#include "core/params.hpp"

namespace helix {

template <class Options>
nlohmann::json ParamTable<Options>::to_json(const Options& o) const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& e : entries_) std::visit([&](auto m) { j[e.spec.key] = o.*m; }, e.member);
  return j;
}

// g++ 12 at -O3 warns (-Warray-bounds) that reading a member of another alternative's type lies
// outside a small Options, on visit branches that are never taken for that entry.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
#endif
template <class Options>
nlohmann::json ParamTable<Options>::describe() const {
  static const Options defaults{};  // static: g++ 12 warns spuriously about a local here
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : entries_) {
    nlohmann::json p = {{"key", e.spec.key},
                        {"flag", e.spec.flag},
                        {"unit", e.spec.unit},
                        {"help", e.spec.help},
                        {"kind", to_string(e.spec.kind)}};
    std::visit([&](auto m) { p["default"] = defaults.*m; }, e.member);
    if (e.spec.kind == ParamKind::real || e.spec.kind == ParamKind::integer) {
      if (std::isfinite(e.spec.min)) p["min"] = e.spec.min;
      if (std::isfinite(e.spec.max)) p["max"] = e.spec.max;
    }
    if (e.spec.kind == ParamKind::choice) p["choices"] = e.spec.choices;
    list.push_back(std::move(p));
  }
  return list;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace helix
