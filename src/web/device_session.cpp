#include "web/device_session.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "acquire/device_spec.hpp"
#include "core/error.hpp"
#include "core/params_json.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/scene/builtin_scenes.hpp"
#include "io/format_detect.hpp"
#include "web/http_error.hpp"

namespace helix::web {

namespace {

bool has_driver(const std::string& name) {
  const auto drivers = acquire::device_drivers();
  return std::any_of(drivers.begin(), drivers.end(),
                     [&](const std::string& d) { return d.starts_with(name + ":"); });
}

bool is_builtin_scene(const std::string& name) {
  const auto names = sim::builtin_scene_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

nlohmann::json device_status_json(const DeviceStatus& s) {
  return {{"open", s.open},
          {"running", s.running},
          {"finished", s.finished},
          {"temperature_c", s.temperature_c},
          {"delivered_samples", s.delivered_samples},
          {"lost_samples", s.lost_samples},
          {"source_damaged_samples", s.source_damaged_samples},
          {"buffered_samples", s.buffered_samples}};
}

}  // namespace

DeviceSession::~DeviceSession() {
  std::lock_guard lock(mutex_);
  if (device_ && !in_use_) device_->close();
}

nlohmann::json DeviceSession::list() const {
  nlohmann::json scenes = nlohmann::json::array();
  for (const auto& s : sim::builtin_scenes())
    scenes.push_back({{"name", s.name}, {"description", s.description}, {"spec", "sim:" + s.name}});
  nlohmann::json replays = nlohmann::json::array();
  if (has_driver("replay")) {
    for (const auto& p : data_.list_files("", 4)) {
      io::FileFormat f = io::FileFormat::unknown;
      try {
        f = io::detect_format(p.string());
      } catch (const Error&) {
        continue;  // unreadable: not offered
      }
      if (f != io::FileFormat::hxs && f != io::FileFormat::thesis_text) continue;
      std::error_code ec;
      const auto size = std::filesystem::file_size(p, ec);
      const std::string rel = data_.relative(p);
      replays.push_back({{"path", rel},
                         {"format", io::to_string(f)},
                         {"size_bytes", ec ? 0 : size},
                         {"spec", "replay:" + rel}});
    }
  }
  return {{"drivers", acquire::device_drivers()}, {"scenes", scenes}, {"replays", replays}};
}

nlohmann::json DeviceSession::open(const nlohmann::json& body) {
  auto spec_it = body.find("spec");
  if (spec_it == body.end() || !spec_it->is_string())
    throw HttpError::bad_request("spec", "give the device as {\"spec\": \"sim:SCENE\"}");
  const std::string spec = spec_it->get<std::string>();
  acquire::DeviceRequest request;
  request.spec = spec;
  request.as_fast_as_possible = body.value("as_fast_as_possible", false);
  if (auto it = body.find("sim"); it != body.end() && !it->is_null())
    sim::SimOptions::params().apply_json(request.sim, *it, "sim");

  // A client names files relative to the data directory; the drivers would take any path.
  const auto colon = spec.find(':');
  const std::string driver = colon == std::string::npos ? spec : spec.substr(0, colon);
  const std::string argument = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (driver == "sim" && !argument.empty() && !is_builtin_scene(argument)) {
    const auto path = data_.resolve(argument, "spec");
    if (!std::filesystem::is_regular_file(path))
      throw HttpError::not_found("spec", "no built-in scene or scene file '" + argument + "'");
    request.spec = "sim:" + path.string();
  } else if (driver == "replay" && !argument.empty()) {
    const auto path = data_.resolve(argument, "spec");
    if (!std::filesystem::is_regular_file(path))
      throw HttpError::not_found("spec", "no replay file '" + argument + "' in the data directory");
    request.spec = "replay:" + path.string();
  }

  std::lock_guard lock(mutex_);
  if (in_use_) throw HttpError::conflict("device", "an acquisition is using the open device");
  std::unique_ptr<Device> dev = acquire::make_device(request);
  dev->open();
  if (device_) device_->close();
  device_ = std::move(dev);
  spec_ = spec;
  sim_ = driver == "sim" ? sim::SimOptions::params().to_json(request.sim) : nlohmann::json(nullptr);
  fast_ = request.as_fast_as_possible;
  return status_locked();
}

nlohmann::json DeviceSession::status() const {
  std::lock_guard lock(mutex_);
  return status_locked();
}

nlohmann::json DeviceSession::status_locked() const {
  if (!device_) return {{"open", false}};
  nlohmann::json j = {{"open", true},
                      {"spec", spec_},
                      {"name", device_->name()},
                      {"as_fast_as_possible", fast_},
                      {"in_use", in_use_},
                      {"sim", sim_},
                      {"rig", to_json(device_->rig())}};
  // While an acquisition owns the device its threads call it; the live statistics say more.
  if (!in_use_) j["status"] = device_status_json(device_->status());
  return j;
}

void DeviceSession::close() {
  std::lock_guard lock(mutex_);
  if (in_use_) throw HttpError::conflict("device", "an acquisition is using the open device");
  if (device_) device_->close();
  device_.reset();
  spec_.clear();
  sim_ = nullptr;
}

nlohmann::json DeviceSession::with_device(const std::function<nlohmann::json(Device&)>& f) {
  std::lock_guard lock(mutex_);
  if (!device_) throw HttpError::conflict("device", "no device is open (POST /api/device first)");
  if (in_use_) throw HttpError::conflict("device", "an acquisition is using the open device");
  return f(*device_);
}

Device& DeviceSession::acquire_for_sampling() {
  std::lock_guard lock(mutex_);
  if (!device_) throw HttpError::conflict("device", "no device is open (POST /api/device first)");
  if (in_use_) throw HttpError::conflict("acquisition", "an acquisition is already running");
  in_use_ = true;
  return *device_;
}

void DeviceSession::release() {
  std::lock_guard lock(mutex_);
  in_use_ = false;
}

std::string DeviceSession::spec() const {
  std::lock_guard lock(mutex_);
  return spec_;
}

RigProfile DeviceSession::rig() const {
  std::lock_guard lock(mutex_);
  return device_ ? device_->rig() : RigProfile{};
}

bool DeviceSession::as_fast_as_possible() const {
  std::lock_guard lock(mutex_);
  return fast_;
}

}  // namespace helix::web
