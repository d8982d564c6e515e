#include "device/drivers/replay_driver.hpp"

#include <optional>

#include "core/rig_profile.hpp"
#include "device/replay/replay_device.hpp"

namespace helix::drivers {

std::unique_ptr<Device> make_replay_device(const std::string& file, const DeviceRequest& r) {
  std::optional<RigProfile> rig;
  if (!r.rig.empty()) rig = resolve_rig_profile(r.rig);
  auto source = std::make_shared<replay::ReplaySource>(replay::load_replay_source(file, rig));
  return std::make_unique<replay::ReplayDevice>(
      std::move(source),
      r.as_fast_as_possible ? replay::Pacing::as_fast_as_possible : replay::Pacing::real_time);
}

}  // namespace helix::drivers
