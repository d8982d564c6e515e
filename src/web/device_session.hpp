#pragma once
/// The one open device of a server session: which devices exist, opening one from a client's
/// spec (paths confined to the data directory), its status, and exclusive use by measurements
/// or an acquisition.

#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "device/device.hpp"
#include "web/data_dir.hpp"

namespace helix::web {

class DeviceSession {
 public:
  explicit DeviceSession(const DataDir& data) : data_(data) {}
  ~DeviceSession();

  /// docs/api.md GET /api/devices: drivers, built-in scenes, replay files in the data directory.
  nlohmann::json list() const;

  /// POST /api/device: {"spec", "as_fast_as_possible", "sim": {...}}. Closes the device open so
  /// far. Throws HttpError 409 while the device is in use, 403/404 for a bad path, Error otherwise.
  nlohmann::json open(const nlohmann::json& body);
  /// GET /api/device.
  nlohmann::json status() const;
  /// DELETE /api/device; 409 while in use.
  void close();

  /// Runs `f` on the open device with the session locked (measurements). 409 when no device is
  /// open or it is in use by an acquisition.
  nlohmann::json with_device(const std::function<nlohmann::json(Device&)>& f);

  /// Hands the device to an acquisition until release(): 409 when none is open or it is in use.
  Device& acquire_for_sampling();
  void release();

  /// The spec the device was opened with ("" when none).
  std::string spec() const;
  /// The open device's rig profile, or the built-in default when none is open.
  RigProfile rig() const;
  /// Whether the open device runs without pacing (sim/replay as fast as possible).
  bool as_fast_as_possible() const;

 private:
  nlohmann::json status_locked() const;

  const DataDir& data_;
  mutable std::mutex mutex_;
  std::unique_ptr<Device> device_;
  std::string spec_;
  nlohmann::json sim_;  ///< the simulator options the device was opened with (all keys), or null
  bool fast_ = false;
  bool in_use_ = false;
};

}  // namespace helix::web
