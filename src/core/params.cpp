#include "core/params.hpp"

#include <charconv>
#include <nlohmann/json.hpp>

namespace helix {

std::string_view to_string(ParamKind kind) {
  switch (kind) {
    case ParamKind::real: return "real";
    case ParamKind::integer: return "integer";
    case ParamKind::boolean: return "boolean";
    case ParamKind::choice: return "choice";
    case ParamKind::text: return "text";
  }
  return "real";
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string describe_range(const ParamSpec& spec) {
  if (spec.kind == ParamKind::boolean) return "true or false";
  if (spec.kind == ParamKind::text) return "text";
  std::string lo = std::isfinite(spec.min) ? format_number(spec.min) : "-inf";
  std::string hi = std::isfinite(spec.max) ? format_number(spec.max) : "inf";
  std::string s = (spec.min_exclusive ? "(" : "[") + lo + ", " + hi + "]";
  if (spec.kind == ParamKind::integer) s = "an integer in " + s;
  if (!spec.unit.empty()) s += " " + spec.unit;
  return s;
}

namespace params_json {

std::vector<std::pair<std::string, const nlohmann::json*>> members(const nlohmann::json& j,
                                                                   const std::string& owner,
                                                                   const std::string& source,
                                                                   ErrorKind kind) {
  if (!j.is_object()) throw Error(kind, source, owner + " must be a JSON object");
  std::vector<std::pair<std::string, const nlohmann::json*>> out;
  out.reserve(j.size());
  for (auto it = j.begin(); it != j.end(); ++it) out.emplace_back(it.key(), &it.value());
  return out;
}

namespace {

[[noreturn]] void wrong(const nlohmann::json& v, const std::string& key, const std::string& source,
                        ErrorKind kind, const char* expected) {
  throw Error(kind, source, "parameter '" + key + "' must be " + expected + ", got " + v.dump());
}

template <class Int>
void read_integer(const nlohmann::json& v, Int& out, const std::string& key,
                  const std::string& source, ErrorKind kind) {
  if (v.is_number_integer()) {
    const auto wide = v.get<std::int64_t>();
    if constexpr (std::is_same_v<Int, int>) {
      if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
        wrong(v, key, source, kind, "an integer in range");
    }
    out = static_cast<Int>(wide);
  } else if (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()) {
    // 1e12 is a whole number but no int: refuse it before the cast (which is undefined).
    const double d = v.get<double>();
    const double limit = std::is_same_v<Int, int> ? 2147483647.0 : 9.0e15;
    if (!(std::fabs(d) <= limit)) wrong(v, key, source, kind, "an integer in range");
    out = static_cast<Int>(d);
  } else {
    wrong(v, key, source, kind, "an integer");
  }
}

}  // namespace

void read(const nlohmann::json& v, double& out, const std::string& key, const std::string& source,
          ErrorKind kind) {
  if (!v.is_number()) wrong(v, key, source, kind, "a number");
  out = v.get<double>();
}

void read(const nlohmann::json& v, int& out, const std::string& key, const std::string& source,
          ErrorKind kind) {
  read_integer(v, out, key, source, kind);
}

void read(const nlohmann::json& v, std::int64_t& out, const std::string& key,
          const std::string& source, ErrorKind kind) {
  read_integer(v, out, key, source, kind);
}

void read(const nlohmann::json& v, bool& out, const std::string& key, const std::string& source,
          ErrorKind kind) {
  if (!v.is_boolean()) wrong(v, key, source, kind, "true or false");
  out = v.get<bool>();
}

void read(const nlohmann::json& v, std::string& out, const std::string& key,
          const std::string& source, ErrorKind kind) {
  if (!v.is_string()) wrong(v, key, source, kind, "a string");
  out = v.get<std::string>();
}

}  // namespace params_json

}  // namespace helix
