#pragma once
/// The `sick:` driver: a SICK TiM/LMS 2D scanner live over CoLa-B/TCP (device/sick/).

#include <memory>
#include <string>

#include "device/drivers/catalog.hpp"

namespace helix::drivers {

/// `address` is HOST[:PORT][?timeout_ms=..&level=..&password=..] (device/sick/sick_spec.hpp);
/// the rig profile is the request's, or sick-turntable. Error::usage for a malformed address.
std::unique_ptr<Device> make_sick_device(const std::string& address, const DeviceRequest& request);

}  // namespace helix::drivers
