#pragma once
/// Declare-once parameter tables: each option of a stage or config has one entry (key with unit,
/// CLI flag, unit, valid range, help); the default is the member initializer of the options struct.
/// The table drives JSON config, validation, CLI flags and the web form. Only the forward
/// declaration of nlohmann::json is parsed here: apply_json's JSON work is compiled once in
/// core/params.cpp, and to_json / describe are defined in core/params_json.hpp (include it where
/// you call them).

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/error.hpp"

namespace helix {

enum class ParamKind { real, integer, boolean, choice, text };

/// What a parameter is, without its value.
struct ParamSpec {
  std::string key;   ///< JSON key; carries the unit: "sample_rate_hz"
  std::string flag;  ///< CLI long flag without dashes: "sample-rate"
  std::string unit;  ///< human unit: "Hz", "m", "deg/s", "" for none
  std::string help;
  ParamKind kind = ParamKind::real;
  double min = -std::numeric_limits<double>::infinity();  ///< inclusive
  double max = std::numeric_limits<double>::infinity();   ///< inclusive
  std::vector<std::string> choices;                        ///< for ParamKind::choice
  bool min_exclusive = false;  ///< the range is (min, max]: min itself is refused
};

std::string_view to_string(ParamKind kind);

/// One parameter bound to its value in an options object: how code that does not know the
/// options' type (the stage registry's users: CLI flags, the "given flags" overlay) reads and
/// sets it.
struct BoundParam {
  const ParamSpec* spec = nullptr;
  std::variant<double*, int*, std::int64_t*, bool*, std::string*> value;
};

/// Copies the value of `from` into `to`, two bindings of one parameter (the same alternative).
inline void copy_value(const BoundParam& from, const BoundParam& to) {
  std::visit([&](auto* dst) { *dst = *std::get<decltype(dst)>(from.value); }, to.value);
}

/// Range text for messages and help: "[32, 50000] Hz", "(0, 15] m".
std::string describe_range(const ParamSpec& spec);

/// True when `v` is a number inside the spec's range (never for NaN).
inline bool in_range(const ParamSpec& spec, double v) {
  return (spec.min_exclusive ? v > spec.min : v >= spec.min) && v <= spec.max;
}

/// The JSON side of apply_json, compiled once in core/params.cpp for every table.
namespace params_json {
/// The members of `j` in order, each key with its value (pointing into `j`); Error(kind, source)
/// unless `j` is an object ("<owner> must be a JSON object").
std::vector<std::pair<std::string, const nlohmann::json*>> members(const nlohmann::json& j,
                                                                   const std::string& owner,
                                                                   const std::string& source,
                                                                   ErrorKind kind);
/// Reads `v` into `out` of parameter `key`; Error(kind, source) when `v` has the wrong type
/// ("parameter 'k' must be a number, got ...") or an integer is out of range.
void read(const nlohmann::json& v, double& out, const std::string& key, const std::string& source,
          ErrorKind kind);
void read(const nlohmann::json& v, int& out, const std::string& key, const std::string& source,
          ErrorKind kind);
void read(const nlohmann::json& v, std::int64_t& out, const std::string& key,
          const std::string& source, ErrorKind kind);
void read(const nlohmann::json& v, bool& out, const std::string& key, const std::string& source,
          ErrorKind kind);
void read(const nlohmann::json& v, std::string& out, const std::string& key,
          const std::string& source, ErrorKind kind);
}  // namespace params_json

template <class Options>
class ParamTable {
 public:
  using Member = std::variant<double Options::*, int Options::*, std::int64_t Options::*,
                              bool Options::*, std::string Options::*>;
  struct Entry {
    ParamSpec spec;
    Member member;
  };

  /// `owner` names the stage or config in error messages ("noise", "rig profile").
  explicit ParamTable(std::string owner) : owner_(std::move(owner)) {}

  ParamTable& real(std::string key, std::string flag, std::string unit, double Options::*m,
                   double min, double max, std::string help) {
    return add({std::move(key), std::move(flag), std::move(unit), std::move(help), ParamKind::real,
                min, max, {}},
               m);
  }
  template <class Int>
  ParamTable& integer(std::string key, std::string flag, std::string unit, Int Options::*m,
                      double min, double max, std::string help) {
    static_assert(std::is_same_v<Int, int> || std::is_same_v<Int, std::int64_t>);
    return add({std::move(key), std::move(flag), std::move(unit), std::move(help),
                ParamKind::integer, min, max, {}},
               m);
  }
  ParamTable& boolean(std::string key, std::string flag, bool Options::*m, std::string help) {
    return add({std::move(key), std::move(flag), "", std::move(help), ParamKind::boolean, 0, 1, {}},
               m);
  }
  ParamTable& text(std::string key, std::string flag, std::string Options::*m, std::string help) {
    return add({std::move(key), std::move(flag), "", std::move(help), ParamKind::text, 0, 0, {}}, m);
  }
  ParamTable& choice(std::string key, std::string flag, std::string Options::*m,
                     std::vector<std::string> choices, std::string help) {
    return add({std::move(key), std::move(flag), "", std::move(help), ParamKind::choice, 0, 0,
                std::move(choices)},
               m);
  }

  /// The last entry's range excludes its minimum: (min, max] ("a window of 0 s" is no window).
  ParamTable& min_exclusive() {
    entries_.back().spec.min_exclusive = true;
    return *this;
  }

  const std::string& owner() const { return owner_; }
  const std::vector<Entry>& entries() const { return entries_; }

  const Entry* find(std::string_view key) const {
    for (const auto& e : entries_)
      if (e.spec.key == key) return &e;
    return nullptr;
  }

  /// Every entry bound to its member of `o`, in the table's order.
  std::vector<BoundParam> bind(Options& o) const {
    std::vector<BoundParam> bound;
    for (const auto& e : entries_)
      std::visit([&](auto m) { bound.push_back({&e.spec, &(o.*m)}); }, e.member);
    return bound;
  }

  /// Throws Error(kind) naming the parameter when a value is outside its range or choices.
  void validate(const Options& o, ErrorKind kind = ErrorKind::usage) const {
    for (const auto& e : entries_) check(e, o, kind, owner_);
  }

  /// Sets every key of `j` (an object). Unknown keys, wrong types and out-of-range values are
  /// errors of `kind` naming `source` and the key.
  void apply_json(Options& o, const nlohmann::json& j, const std::string& source,
                  ErrorKind kind = ErrorKind::usage) const {
    for (const auto& member : params_json::members(j, owner_, source, kind)) {
      const std::string& key = member.first;
      const nlohmann::json& value = *member.second;
      const Entry* e = find(key);
      if (!e) throw Error(kind, source, "unknown " + owner_ + " key '" + key + "'" + known());
      std::visit([&](auto m) { params_json::read(value, o.*m, e->spec.key, source, kind); },
                 e->member);
      check(*e, o, kind, source);
    }
  }

  /// Every parameter's value by key (core/params_json.hpp).
  nlohmann::json to_json(const Options& o) const;

  /// Every parameter with its unit, default (from Options{}), range and help
  /// (core/params_json.hpp).
  nlohmann::json describe() const;

 private:
  template <class M>
  ParamTable& add(ParamSpec spec, M m) {
    entries_.push_back({std::move(spec), Member{m}});
    return *this;
  }

  std::string known() const {
    std::string s = " (known: ";
    for (std::size_t i = 0; i < entries_.size(); ++i) s += (i ? ", " : "") + entries_[i].spec.key;
    return s + ")";
  }

  static void check(const Entry& e, const Options& o, ErrorKind kind, const std::string& where) {
    const auto& s = e.spec;
    auto fail = [&](const std::string& got) {
      throw Error(kind, where,
                  "parameter '" + s.key + "' (--" + s.flag + ") is " + got + ", expected " +
                      (s.kind == ParamKind::choice ? "one of " + join(s.choices)
                                                   : describe_range(s)));
    };
    std::visit(
        [&](auto m) {
          using V = std::remove_cvref_t<decltype(o.*m)>;
          const V& v = o.*m;
          if constexpr (std::is_same_v<V, double>) {
            if (!in_range(s, v)) fail(number_text(v));
          } else if constexpr (std::is_same_v<V, int> || std::is_same_v<V, std::int64_t>) {
            if (!in_range(s, static_cast<double>(v))) fail(std::to_string(v));
          } else if constexpr (std::is_same_v<V, std::string>) {
            if (s.kind == ParamKind::choice) {
              bool ok = false;
              for (const auto& c : s.choices) ok = ok || c == v;
              if (!ok) fail("'" + v + "'");
            }
          }
        },
        e.member);
  }

  static std::string join(const std::vector<std::string>& items) {
    std::string s;
    for (std::size_t i = 0; i < items.size(); ++i) s += (i ? "|" : "") + items[i];
    return s;
  }
  static std::string number_text(double v);

  std::string owner_;
  std::vector<Entry> entries_;
};

/// Shortest text that reads back as `v` ("0.5", "1e-06", "nan").
std::string format_number(double v);

template <class Options>
std::string ParamTable<Options>::number_text(double v) {
  return format_number(v);
}

}  // namespace helix
