#include "acquire/device_spec.hpp"

#include <memory>

#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/sim_device.hpp"

namespace helix::acquire {

namespace {

std::unique_ptr<Device> make_sim(const std::string& scene, const DeviceRequest& r) {
  const RigProfile rig = resolve_rig_profile(r.rig.empty() ? "ar4000-helical" : r.rig);
  sim::OpticsOptions::params().validate(r.optics);
  sim::SimOptions::params().validate(r.sim);
  auto optics = std::make_shared<sim::Optics>(sim::load_scene(scene), rig, r.optics);
  const std::string name = optics->scene().name;
  return std::make_unique<sim::SimDevice>(
      std::move(optics), rig, r.sim,
      r.as_fast_as_possible ? sim::Pacing::as_fast_as_possible : sim::Pacing::real_time, name);
}

}  // namespace

std::vector<std::string> device_drivers() {
  return {"sim:SCENE (the virtual rig; a built-in scene name or a scene file)"};
}

std::unique_ptr<Device> make_device(const DeviceRequest& r) {
  const auto colon = r.spec.find(':');
  const std::string driver = colon == std::string::npos ? r.spec : r.spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : r.spec.substr(colon + 1);
  if (driver == "sim") {
    if (argument.empty())
      throw Error::usage("--device", "'sim:' needs a scene, e.g. sim:two-objects");
    return make_sim(argument, r);
  }
  std::string known;
  for (const auto& d : device_drivers()) known += "\n  " + d;
  throw Error::usage("--device", "unknown device '" + r.spec + "'; expected one of:" + known);
}

}  // namespace helix::acquire
