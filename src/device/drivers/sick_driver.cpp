#include "device/drivers/sick_driver.hpp"

#include "core/rig_profile.hpp"
#include "device/sick/sick_device.hpp"
#include "device/sick/sick_spec.hpp"

namespace helix::drivers {

std::unique_ptr<Device> make_sick_device(const std::string& address, const DeviceRequest& r) {
  return sick::open_sick_device(
      sick::parse_sick_spec(address, resolve_rig_profile(r.rig.empty() ? "sick-turntable" : r.rig)));
}

}  // namespace helix::drivers
