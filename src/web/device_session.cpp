#include "web/device_session.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/params_json.hpp"
#include "core/rig_profile.hpp"
#include "device/drivers/catalog.hpp"
#include "web/http_error.hpp"

namespace helix::web {

namespace {

bool is_builtin_scene(const std::string& name) {
  for (const auto& s : drivers::scenes())
    if (s.name == name) return true;
  return false;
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
  for (const auto& s : drivers::scenes())
    scenes.push_back({{"name", s.name}, {"description", s.description}, {"spec", s.spec}});
  nlohmann::json replays = nlohmann::json::array();
  for (const auto& f : drivers::replay_files(data_.list_files("", 4))) {
    const std::string rel = data_.relative(f.path);
    replays.push_back({{"path", rel},
                       {"format", io::to_string(f.format)},
                       {"size_bytes", f.size_bytes},
                       {"spec", "replay:" + rel}});
  }
  return {{"drivers", drivers::driver_help()}, {"scenes", scenes}, {"replays", replays}};
}

nlohmann::json DeviceSession::open(const nlohmann::json& body) {
  auto spec_it = body.find("spec");
  if (spec_it == body.end() || !spec_it->is_string())
    throw HttpError::bad_request("spec", "give the device as {\"spec\": \"sim:SCENE\"}");
  const std::string spec = spec_it->get<std::string>();
  drivers::DeviceRequest request;
  request.spec = spec;
  request.as_fast_as_possible = body.value("as_fast_as_possible", false);
  if (auto it = body.find("sim"); it != body.end() && !it->is_null())
    sim::SimOptions::params().apply_json(request.sim, *it, "sim");

  // A client names files relative to the data directory; the drivers would take any path.
  const drivers::ParsedSpec parsed = drivers::parse_spec(spec);
  const std::string& argument = parsed.argument;
  const std::string prefix = parsed.driver->prefix;
  const drivers::ArgumentKind kind = parsed.driver->kind;
  if (kind == drivers::ArgumentKind::scene_or_file && !argument.empty() &&
      !is_builtin_scene(argument)) {
    const auto path = data_.resolve(argument, "spec");
    if (!std::filesystem::is_regular_file(path))
      throw HttpError::not_found("spec", "no built-in scene or scene file '" + argument + "'");
    request.spec = prefix + ":" + path.string();
  } else if (kind == drivers::ArgumentKind::file && !argument.empty()) {
    const auto path = data_.resolve(argument, "spec");
    if (!std::filesystem::is_regular_file(path))
      throw HttpError::not_found(
          "spec", "no " + prefix + " file '" + argument + "' in the data directory");
    request.spec = prefix + ":" + path.string();
  }

  std::lock_guard lock(mutex_);
  if (in_use_) throw HttpError::conflict("device", "an acquisition is using the open device");
  std::unique_ptr<Device> dev = drivers::make_device(request);
  dev->open();
  if (device_) device_->close();
  device_ = std::move(dev);
  spec_ = spec;
  sim_ = prefix == "sim" ? sim::SimOptions::params().to_json(request.sim) : nlohmann::json(nullptr);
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
