#pragma once
/// The `replay:` driver: a .hxs recording or the thesis' text played back as a device.

#include <memory>
#include <string>

#include "device/drivers/catalog.hpp"

namespace helix::drivers {

/// The recording's own rig profile unless the request names one (thesis text has none of its
/// own). Error::input for a file that is neither a recording nor thesis text.
std::unique_ptr<Device> make_replay_device(const std::string& file, const DeviceRequest& request);

}  // namespace helix::drivers
