#include "device/drivers/catalog.hpp"

#include <algorithm>
#include <system_error>

#include "core/error.hpp"
#include "device/drivers/replay_driver.hpp"
#include "device/drivers/sick_driver.hpp"
#include "device/drivers/sim_driver.hpp"
#include "device/sim/scene/builtin_scenes.hpp"

namespace helix::drivers {

const std::vector<Driver>& drivers() {
  // The registry: one line a driver — prefix, argument, what a missing one is, an example, help,
  // what the argument names, factory.
  static const std::vector<Driver> all = {
      {"sim", "SCENE", "a scene", "two-objects",
       "the virtual rig; a built-in scene name or a scene file", ArgumentKind::scene_or_file,
       &make_sim_device},
      {"replay", "FILE", "a file", "scan.hxs",
       "a .hxs recording or thesis text played back as a device", ArgumentKind::file,
       &make_replay_device},
      {"sick", "HOST[:PORT]", "the scanner's address", "192.168.0.1",
       "a SICK TiM/LMS scanner over CoLa-B/TCP, port 2112 by default", ArgumentKind::address,
       &make_sick_device},
  };
  return all;
}

const Driver* find_driver(const std::string& prefix) {
  for (const Driver& d : drivers())
    if (prefix == d.prefix) return &d;
  return nullptr;
}

std::vector<std::string> driver_help() {
  std::vector<std::string> lines;
  for (const Driver& d : drivers())
    lines.push_back(std::string(d.prefix) + ":" + d.argument + " (" + d.help + ")");
  return lines;
}

ParsedSpec parse_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  const std::string prefix = colon == std::string::npos ? spec : spec.substr(0, colon);
  ParsedSpec parsed;
  parsed.driver = find_driver(prefix);
  if (!parsed.driver) {
    std::string known;
    for (const auto& d : driver_help()) known += "\n  " + d;
    throw Error::usage("--device", "unknown device '" + spec + "'; expected one of:" + known);
  }
  parsed.argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  return parsed;
}

std::unique_ptr<Device> make_device(const DeviceRequest& request) {
  const ParsedSpec parsed = parse_spec(request.spec);
  const Driver& d = *parsed.driver;
  if (parsed.argument.empty())
    throw Error::usage("--device", "'" + std::string(d.prefix) + ":' needs " + d.needs + ", e.g. " +
                                       d.prefix + ":" + d.example);
  return d.make(parsed.argument, request);
}

std::vector<SceneEntry> scenes() {
  std::vector<SceneEntry> out;
  if (!find_driver("sim")) return out;
  for (const auto& s : sim::builtin_scenes()) out.push_back({s.name, s.description, "sim:" + s.name});
  return out;
}

std::vector<ReplayFile> replay_files(const std::vector<std::filesystem::path>& candidates) {
  std::vector<ReplayFile> out;
  if (!find_driver("replay")) return out;
  for (const auto& p : candidates) {
    io::FileFormat f = io::FileFormat::unknown;
    try {
      f = io::detect_format(p.string());
    } catch (const Error&) {
      continue;  // unreadable: not offered
    }
    if (f != io::FileFormat::hxs && f != io::FileFormat::thesis_text) continue;
    std::error_code ec;
    const auto size = std::filesystem::file_size(p, ec);
    out.push_back({p, f, ec ? 0 : static_cast<std::uint64_t>(size)});
  }
  return out;
}

}  // namespace helix::drivers
