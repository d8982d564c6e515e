#include "device/sick/sick_spec.hpp"

#include <charconv>

#include "core/error.hpp"

namespace helix::sick {

namespace {

template <class T>
T parse_number(const std::string& text, const std::string& what, int base = 10) {
  T v{};
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, base);
  if (text.empty() || ec != std::errc() || ptr != end)
    throw Error::usage("--device", "sick: " + what + " '" + text + "' is not a valid number");
  return v;
}

}  // namespace

SickSpec parse_sick_spec(const std::string& argument, RigProfile rig) {
  SickSpec s;
  s.rig = std::move(rig);
  const auto query = argument.find('?');
  const std::string address = argument.substr(0, query);
  const auto colon = address.rfind(':');
  s.host = address.substr(0, colon);
  if (colon != std::string::npos) {
    s.port = parse_number<int>(address.substr(colon + 1), "port");
    if (s.port < 1 || s.port > 65535)
      throw Error::usage("--device", "sick: port " + std::to_string(s.port) + " is not 1..65535");
  }
  if (s.host.empty())
    throw Error::usage("--device", "'sick:' needs the scanner's address, e.g. sick:192.168.0.1");
  if (query == std::string::npos) return s;
  std::string rest = argument.substr(query + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string item = rest.substr(0, amp);
    rest = amp == std::string::npos ? "" : rest.substr(amp + 1);
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "timeout_ms") {
      const int ms = parse_number<int>(value, "timeout_ms");
      if (ms < 10 || ms > 600000)
        throw Error::usage("--device", "sick: timeout_ms must be 10..600000, got " + value);
      s.timeout = std::chrono::milliseconds(ms);
    } else if (key == "level") {
      s.access_level = parse_number<int>(value, "level");
      if (s.access_level < 0 || s.access_level > 255)
        throw Error::usage("--device", "sick: level must be 0..255, got " + value);
    } else if (key == "password") {
      if (value.size() != 8)
        throw Error::usage("--device", "sick: password must be 8 hex digits, got '" + value + "'");
      s.password_hash = parse_number<std::uint32_t>(value, "password", 16);
    } else {
      throw Error::usage("--device", "sick: unknown option '" + key +
                                         "'; expected timeout_ms, level or password");
    }
  }
  return s;
}

}  // namespace helix::sick
