#include "web/acquisition_session.hpp"

#include <chrono>
#include <deque>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "io/file_util.hpp"
#include "web/geometry_bin.hpp"
#include "web/http_error.hpp"

namespace helix::web {

namespace {

nlohmann::json error_json(const std::string& kind, const std::string& where,
                          const std::string& message) {
  return {{"kind", kind}, {"where", where}, {"message", message}};
}

}  // namespace

struct AcquisitionSession::Run {
  std::uint64_t id = 0;
  std::string scan;
  std::string recording;  ///< relative to the data directory
  AcquisitionParams params;
  Device* device = nullptr;
  std::unique_ptr<acquire::Acquisition> acquisition;
  std::unique_ptr<acquire::TourAssembler> assembler;
  std::thread watcher;

  // Published state, guarded by the session's mutex.
  std::uint64_t version = 0;
  acquire::LiveStats stats;
  std::string stats_text;
  struct HistoryRow {
    double elapsed_s, buffer_fill, actual_rate_hz;
    std::uint64_t received, dropped;
  };
  std::vector<HistoryRow> history;
  std::deque<std::shared_ptr<const acquire::TourPreview>> tours;
  std::optional<nlohmann::json> summary;
  std::optional<nlohmann::json> error;
  bool ended = false;
};

AcquisitionSession::AcquisitionSession(DeviceSession& device, ScanStore& scans, const DataDir& data)
    : device_(device), scans_(scans), data_(data) {}

AcquisitionSession::~AcquisitionSession() {
  shutdown();
}

nlohmann::json AcquisitionSession::start(const nlohmann::json& body) {
  {
    std::lock_guard lock(mutex_);
    if (shutting_down_) throw HttpError::conflict("acquisition", "the server is shutting down");
    if (run_ && !run_->ended)
      throw HttpError::conflict("acquisition", "an acquisition is already running");
  }
  // The parameters first, so a bad one is a 400 whatever the device state.
  const nlohmann::json given =
      body.contains("params") ? body.at("params") : nlohmann::json::object();
  if (!given.is_object()) throw HttpError::bad_request("params", "'params' must be a JSON object");
  AcquisitionParams params;
  check_sample_rate_json(given, device_.rig());  // the rig's range, before the table's
  AcquisitionParams::params().apply_json(params, given, "params");
  const std::string label = body.value("name", std::string());

  Device& device = device_.acquire_for_sampling();  // 409 without a device or while in use
  auto run = std::make_unique<Run>();
  try {
    const RigProfile& rig = device.rig();
    apply_sampling_time_rule(params, given.contains("sampling_time_s"), rig, "sampling_time_s");
    validate(params, rig);

    run->scan = scans_.create(label.empty() ? device.name() : label);
    run->recording = scans_.relative(run->scan, kRecordingName);
    run->params = params;
    run->device = &device;
    acquire::AcquireOptions options;
    options.output = (data_.root() / run->recording).string();
    // A device without a real-time clock waits for the recorder instead of losing samples.
    options.wait_for_room = device_.as_fast_as_possible();
    run->acquisition = std::make_unique<acquire::Acquisition>(device, params, options);
    Run* r = run.get();
    run->assembler =
        std::make_unique<acquire::TourAssembler>(rig, [this, r](acquire::TourPreview&& tour) {
          // The engine's consumer thread: one short lock, no I/O, no encoding.
          auto shared = std::make_shared<const acquire::TourPreview>(std::move(tour));
          std::lock_guard lock(mutex_);
          r->tours.push_back(std::move(shared));
          if (r->tours.size() > kMaxTours) r->tours.pop_front();
          ++r->version;
          changed_.notify_all();
        });
    acquire::TourAssembler* assembler = run->assembler.get();
    run->acquisition->add_listener([assembler](const SampleBlock& b) { assembler->add(b); });
    run->acquisition->start();
  } catch (...) {
    device_.release();
    throw;
  }

  std::lock_guard lock(mutex_);
  if (run_ && run_->watcher.joinable()) run_->watcher.join();  // ended: joins at once
  run->id = ++runs_;
  run->stats = run->acquisition->stats();
  run->stats_text =
      nlohmann::json{{"scan", run->scan}, {"stats", acquire::to_json(run->stats)}}.dump();
  run_ = std::move(run);
  Run* r = run_.get();
  r->watcher = std::thread([this, r] { watch(*r); });
  changed_.notify_all();
  return {{"scan", r->scan}, {"recording", r->recording}, {"params", to_json(r->params)}};
}

void AcquisitionSession::publish(Run& r, const acquire::LiveStats& s) {
  r.stats = s;
  r.stats_text = nlohmann::json{{"scan", r.scan}, {"stats", acquire::to_json(s)}}.dump();
  r.history.push_back({s.elapsed_s, s.buffer_fill, s.actual_rate_hz, s.received, s.dropped});
  ++r.version;
  changed_.notify_all();
}

void AcquisitionSession::watch(Run& r) {
  // Statistics are snapshotted here, on a timer: watchers read the copy, never the engine.
  bool stop_sent = false;
  for (;;) {
    bool stopping = false;
    {
      std::unique_lock lock(mutex_);
      if (!shutting_down_)
        changed_.wait_for(lock, std::chrono::milliseconds(kIntervalMs),
                          [&] { return shutting_down_; });
      stopping = shutting_down_;
    }
    if (stopping && !stop_sent) {
      r.acquisition->request_stop();  // the server stops: finalise the recording first
      stop_sent = true;
    } else if (stopping) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const acquire::LiveStats s = r.acquisition->stats();
    std::lock_guard lock(mutex_);
    publish(r, s);
    if (s.finished) break;
  }
  nlohmann::json summary = r.acquisition->wait();
  r.assembler->finish();  // the consumer has ended: the last, partial tour
  const acquire::LiveStats s = r.acquisition->stats();
  summary["scan"] = r.scan;
  summary["recording"] = r.recording;
  summary["device"] = r.device->name();  // the session releases the device only below
  {
    // The statistics over time stay with the recording: its buffer-fill plot outlives the run.
    std::lock_guard lock(mutex_);
    summary["history"] = history_json(r);
  }
  try {
    io::write_file_atomically((data_.root() / "scans" / r.scan / kSummaryName).string(),
                              [&](std::ostream& out) { out << summary.dump(2) << '\n'; });
  } catch (const Error& e) {
    summary["summary_write_error"] = e.what();
  }
  device_.release();
  std::lock_guard lock(mutex_);
  publish(r, s);
  if (!summary.value("ok", true))
    r.error = error_json("device", summary.value("stop_reason", std::string("acquisition")),
                         summary.value("error", std::string("the acquisition failed")));
  r.summary = std::move(summary);
  r.ended = true;
  ++r.version;
  changed_.notify_all();
}

nlohmann::json AcquisitionSession::state_locked() const {
  // No acquisition since the server started is a state like any other (a reloaded page asks).
  if (!run_)
    return {{"running", false}, {"scan", nullptr},   {"recording", nullptr}, {"params", nullptr},
            {"stats", nullptr}, {"summary", nullptr}, {"error", nullptr}};
  return {{"running", !run_->ended},
          {"scan", run_->scan},
          {"recording", run_->recording},
          {"params", to_json(run_->params)},
          {"stats", acquire::to_json(run_->stats)},
          {"summary", run_->summary ? *run_->summary : nlohmann::json(nullptr)},
          {"error", run_->error ? *run_->error : nlohmann::json(nullptr)}};
}

nlohmann::json AcquisitionSession::state() const {
  std::lock_guard lock(mutex_);
  return state_locked();
}

nlohmann::json AcquisitionSession::stop() {
  acquire::Acquisition* a = nullptr;
  {
    std::lock_guard lock(mutex_);
    if (!run_) throw HttpError::not_found("acquisition", "no acquisition was started yet");
    if (!run_->ended) a = run_->acquisition.get();
  }
  // The run cannot go away in between: only start() replaces it, and only once it has ended,
  // which needs the watcher to have returned from wait() — after request_stop is harmless.
  if (a) a->request_stop();
  return state();
}

nlohmann::json AcquisitionSession::history() const {
  std::lock_guard lock(mutex_);
  if (!run_) throw HttpError::not_found("acquisition", "no acquisition was started yet");
  nlohmann::json h = history_json(*run_);
  h["scan"] = run_->scan;
  return h;
}

nlohmann::json AcquisitionSession::history_json(const Run& run) {
  nlohmann::json elapsed = nlohmann::json::array(), fill = nlohmann::json::array(),
                 rate = nlohmann::json::array(), received = nlohmann::json::array(),
                 dropped = nlohmann::json::array();
  for (const auto& h : run.history) {
    elapsed.push_back(h.elapsed_s);
    fill.push_back(h.buffer_fill);
    rate.push_back(h.actual_rate_hz);
    received.push_back(h.received);
    dropped.push_back(h.dropped);
  }
  return {{"interval_s", kIntervalMs / 1000.0},
          {"elapsed_s", elapsed},   {"buffer_fill", fill},
          {"actual_rate_hz", rate}, {"received", received},
          {"dropped", dropped}};
}

std::optional<std::string> AcquisitionSession::tour_bin(int n) const {
  std::shared_ptr<const acquire::TourPreview> tour;
  {
    std::lock_guard lock(mutex_);
    if (!run_) return std::nullopt;
    for (const auto& t : run_->tours)
      if (t->tour == n) tour = t;
  }
  if (!tour) return std::nullopt;
  return encode_tour(tour->tour, tour->xyz_m, tour->amplitude);
}

LiveSnapshot AcquisitionSession::wait_for_change(std::uint64_t seen_run, std::uint64_t seen_version,
                                                 int timeout_ms) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] {
    return shutting_down_ || (run_ && (run_->id != seen_run || run_->version != seen_version));
  });
  LiveSnapshot snap;
  if (!run_) return snap;
  snap.run = run_->id;
  snap.version = run_->version;
  snap.scan = run_->scan;
  snap.stats = run_->stats_text;
  snap.tours.reserve(run_->tours.size());
  for (const auto& t : run_->tours) snap.tours.emplace_back(t->tour, t->amplitude.size());
  if (run_->summary)
    snap.finished = nlohmann::json{{"scan", run_->scan}, {"summary", *run_->summary}}.dump();
  if (run_->error)
    snap.error = nlohmann::json{{"scan", run_->scan}, {"error", *run_->error}}.dump();
  return snap;
}

void AcquisitionSession::shutdown() {
  std::thread watcher;
  {
    std::lock_guard lock(mutex_);
    shutting_down_ = true;
    changed_.notify_all();
    if (run_) watcher = std::move(run_->watcher);
  }
  if (watcher.joinable()) watcher.join();  // it stops the acquisition and finalises the file
}

bool AcquisitionSession::is_recording(const std::string& id) const {
  std::lock_guard lock(mutex_);
  return run_ && !run_->ended && run_->scan == id;
}

bool AcquisitionSession::shutting_down() const {
  std::lock_guard lock(mutex_);
  return shutting_down_;
}

}  // namespace helix::web
