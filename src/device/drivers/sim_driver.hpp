#pragma once
/// The `sim:` driver: the virtual rig scanning a scene (SPEC §5), the embedded default.

#include <memory>
#include <string>

#include "device/drivers/catalog.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_device.hpp"

namespace helix::drivers {

/// A virtual rig and the scene optics it samples (for the scene's name and source, and the
/// ground truth `helixscan simulate` writes).
struct SceneDevice {
  std::shared_ptr<const sim::Optics> optics;
  std::unique_ptr<sim::SimDevice> device;
};

/// The virtual rig of `scene` (a built-in name or a scene file) with the request's rig profile
/// (default ar4000-helical), simulator and optics options, validated. Error::usage for an
/// invalid option, Error::input for an unreadable scene.
SceneDevice make_scene_device(const std::string& scene, const DeviceRequest& request);

/// The catalog's factory: make_scene_device's device.
std::unique_ptr<Device> make_sim_device(const std::string& scene, const DeviceRequest& request);

}  // namespace helix::drivers
