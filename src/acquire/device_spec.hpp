#pragma once
/// Opening a device from its spec string ("sim:two-objects", "sim:my-scene.json", "sick:10.0.0.5",
/// "replay:scan.hxs"): the one place that knows which drivers exist (SPEC §2.4). The engine
/// itself only ever sees the Device interface.

#include <memory>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_options.hpp"

namespace helix::acquire {

struct DeviceRequest {
  std::string spec;  ///< DRIVER:ARGUMENT, e.g. sim:flat-board
  std::string rig;   ///< rig profile name or JSON file; empty = the driver's default
  bool as_fast_as_possible = false;  ///< sim/replay: no pacing (tests, benchmarks)
  sim::SimOptions sim;               ///< sim: seed, warm-up, slow consumer, threads
  sim::OpticsOptions optics;         ///< sim: the sensor model
};

/// The drivers `open_device` knows, as "name: what the argument is" lines for help texts.
std::vector<std::string> device_drivers();

/// Constructs (does not open) the device the spec names. Throws Error::usage naming --device
/// for an unknown driver or a missing argument, Error::input for an unreadable scene or file.
std::unique_ptr<Device> make_device(const DeviceRequest& request);

}  // namespace helix::acquire
