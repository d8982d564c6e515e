#include "device/drivers/sim_driver.hpp"

#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/rig_pose.hpp"

namespace helix::drivers {

SceneDevice make_scene_device(const std::string& scene, const DeviceRequest& r) {
  const RigProfile rig = resolve_rig_profile(r.rig.empty() ? "ar4000-helical" : r.rig);
  sim::OpticsOptions::params().validate(r.optics);
  sim::SimOptions::params().validate(r.sim);
  auto optics = std::make_shared<sim::Optics>(
      sim::place_rig(sim::load_scene(scene), r.sim.rig_pose), rig, r.optics);
  const std::string name = optics->scene().name;
  auto device = std::make_unique<sim::SimDevice>(
      optics, rig, r.sim,
      r.as_fast_as_possible ? sim::Pacing::as_fast_as_possible : sim::Pacing::real_time, name);
  return {std::move(optics), std::move(device)};
}

std::unique_ptr<Device> make_sim_device(const std::string& scene, const DeviceRequest& r) {
  return make_scene_device(scene, r).device;
}

}  // namespace helix::drivers
