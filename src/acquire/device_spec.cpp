#include "acquire/device_spec.hpp"

#include <memory>
#include <optional>

#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "device/replay/replay_device.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sick/sick_device.hpp"
#include "device/sim/scene/rig_pose.hpp"
#include "device/sim/sim_device.hpp"

namespace helix::acquire {

namespace {

std::unique_ptr<Device> make_sim(const std::string& scene, const DeviceRequest& r) {
  const RigProfile rig = resolve_rig_profile(r.rig.empty() ? "ar4000-helical" : r.rig);
  sim::OpticsOptions::params().validate(r.optics);
  sim::SimOptions::params().validate(r.sim);
  auto optics = std::make_shared<sim::Optics>(
      sim::place_rig(sim::load_scene(scene), r.sim.rig_pose), rig, r.optics);
  const std::string name = optics->scene().name;
  return std::make_unique<sim::SimDevice>(
      std::move(optics), rig, r.sim,
      r.as_fast_as_possible ? sim::Pacing::as_fast_as_possible : sim::Pacing::real_time, name);
}

std::unique_ptr<Device> make_replay(const std::string& file, const DeviceRequest& r) {
  // The recording's own rig profile unless one is given; thesis text has none of its own.
  std::optional<RigProfile> rig;
  if (!r.rig.empty()) rig = resolve_rig_profile(r.rig);
  auto source = std::make_shared<replay::ReplaySource>(replay::load_replay_source(file, rig));
  return std::make_unique<replay::ReplayDevice>(
      std::move(source),
      r.as_fast_as_possible ? replay::Pacing::as_fast_as_possible : replay::Pacing::real_time);
}

std::unique_ptr<Device> make_sick(const std::string& address, const DeviceRequest& r) {
  return sick::open_sick_device(
      sick::parse_sick_spec(address, resolve_rig_profile(r.rig.empty() ? "sick-turntable" : r.rig)));
}

}  // namespace

std::vector<std::string> device_drivers() {
  return {"sim:SCENE (the virtual rig; a built-in scene name or a scene file)",
          "replay:FILE (a .hxs recording or thesis text played back as a device)",
          "sick:HOST[:PORT] (a SICK TiM/LMS scanner over CoLa-B/TCP, port 2112 by default)"};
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
  if (driver == "replay") {
    if (argument.empty())
      throw Error::usage("--device", "'replay:' needs a file, e.g. replay:scan.hxs");
    return make_replay(argument, r);
  }
  if (driver == "sick") {
    if (argument.empty())
      throw Error::usage("--device", "'sick:' needs the scanner's address, e.g. sick:192.168.0.1");
    return make_sick(argument, r);
  }
  std::string known;
  for (const auto& d : device_drivers()) known += "\n  " + d;
  throw Error::usage("--device", "unknown device '" + r.spec + "'; expected one of:" + known);
}

}  // namespace helix::acquire
