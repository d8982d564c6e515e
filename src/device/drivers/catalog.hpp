#pragma once
/// The device catalog (SPEC §2.4): the one place that knows which drivers exist. Each driver is
/// one entry of the table in catalog.cpp — its spec prefix ("sim", "replay"), what its argument
/// is, a help line and a factory — and everything that opens or lists devices goes through here:
/// `helixscan acquire|measure --device`, the web's GET /api/devices and POST /api/device. The
/// engine itself only ever sees the Device interface.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_options.hpp"
#include "io/format_detect.hpp"

namespace helix::drivers {

/// What the user asked for: the spec and the options every driver may read.
struct DeviceRequest {
  std::string spec;  ///< DRIVER:ARGUMENT, e.g. sim:flat-board
  std::string rig;   ///< rig profile name or JSON file; empty = the driver's default
  bool as_fast_as_possible = false;  ///< sim/replay: no pacing (tests, benchmarks)
  sim::SimOptions sim;               ///< sim: seed, warm-up, slow consumer, threads
  sim::OpticsOptions optics;         ///< sim: the sensor model
};

/// What a driver's argument names, so a server can confine paths to its data directory.
enum class ArgumentKind {
  scene_or_file,  ///< a built-in scene name, or else a file
  file,           ///< a file
  address,        ///< anything else (a host, a port): passed on as given
};

/// Constructs (does not open) the device; `argument` is the spec after "PREFIX:", never empty.
/// Throws Error::usage for invalid options, Error::input for an unreadable file.
using DeviceFactory = std::unique_ptr<Device> (*)(const std::string& argument,
                                                 const DeviceRequest& request);

struct Driver {
  const char* prefix;    ///< the spec's DRIVER part: "sim"
  const char* argument;  ///< what follows the colon, for help: "SCENE"
  const char* needs;     ///< for the missing-argument message: "a scene"
  const char* example;   ///< an argument that works: "two-objects"
  const char* help;      ///< one line: "the virtual rig; a built-in scene name or a scene file"
  ArgumentKind kind;
  DeviceFactory make;
};

/// Every registered driver, in the order the help lists them.
const std::vector<Driver>& drivers();

/// The driver registered under `prefix`, or nullptr.
const Driver* find_driver(const std::string& prefix);

/// The drivers as "PREFIX:ARGUMENT (help)" lines for help texts and GET /api/devices.
std::vector<std::string> driver_help();

/// A spec split at its first colon, with the driver it names.
struct ParsedSpec {
  const Driver* driver = nullptr;
  std::string argument;  ///< after the colon; may be empty
};

/// Throws Error::usage naming --device, listing the known drivers, for an unknown prefix.
ParsedSpec parse_spec(const std::string& spec);

/// Constructs (does not open) the device the spec names. Throws Error::usage naming --device
/// for an unknown driver or a missing argument, Error::input for an unreadable scene or file.
std::unique_ptr<Device> make_device(const DeviceRequest& request);

/// A device a client can open without naming a file: one per built-in scene.
struct SceneEntry {
  std::string name;
  std::string description;
  std::string spec;  ///< "sim:NAME"
};
std::vector<SceneEntry> scenes();

/// A file the replay driver can play, recognised by content (a .hxs recording or thesis text).
struct ReplayFile {
  std::filesystem::path path;
  io::FileFormat format = io::FileFormat::unknown;
  std::uint64_t size_bytes = 0;
};

/// Of `candidates`, the files `replay:` plays, in the given order; unreadable ones are left out.
/// Empty when no replay driver is registered.
std::vector<ReplayFile> replay_files(const std::vector<std::filesystem::path>& candidates);

}  // namespace helix::drivers
