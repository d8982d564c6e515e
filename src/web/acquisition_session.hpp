#pragma once
/// START SAMPLING / STOP and the live view of it (docs/api.md "Acquisition"): one acquisition at a
/// time on the open device, recorded into a new scan folder; its statistics snapshotted on a
/// timer and its tours collected as they complete, for any number of watchers. Nothing a watcher
/// does (or fails to do) reaches the engine's threads: they only ever take one short lock to
/// hand over a finished tour.

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "acquire/engine.hpp"
#include "acquire/live_preview.hpp"
#include "web/device_session.hpp"
#include "web/scan_store.hpp"

namespace helix::web {

/// What a watcher sees of one acquisition at one moment (copied out under the lock).
struct LiveSnapshot {
  std::uint64_t run = 0;      ///< 0 = no acquisition yet; changes when a new one starts
  std::uint64_t version = 0;  ///< grows with every new snapshot, tour or end
  std::string scan;
  std::string stats;                               ///< the `stats` event's data (JSON text)
  std::vector<std::pair<int, std::size_t>> tours;  ///< tour number, points (in arrival order)
  std::optional<std::string> finished;             ///< the `finished` event's data once it ended
  std::optional<std::string> error;                ///< the `error` event's data if it failed
};

class AcquisitionSession {
 public:
  AcquisitionSession(DeviceSession& device, ScanStore& scans, const DataDir& data);
  ~AcquisitionSession();  ///< shutdown()

  /// POST /api/acquisition: {"params": {...}, "name": "..."} → 201 body.
  nlohmann::json start(const nlohmann::json& body);
  /// GET /api/acquisition (404 before the first start).
  nlohmann::json state() const;
  /// POST /api/acquisition/stop.
  nlohmann::json stop();
  /// GET /api/acquisition/history.
  nlohmann::json history() const;
  /// The HXTR bytes of tour `n` of the current acquisition, or nullopt.
  std::optional<std::string> tour_bin(int n) const;

  /// The state after `seen_version` of run `seen_run`, waiting up to `timeout_ms` for something
  /// newer (or shutdown).
  LiveSnapshot wait_for_change(std::uint64_t seen_run, std::uint64_t seen_version,
                               int timeout_ms) const;

  /// True while scan `id` is being recorded.
  bool is_recording(const std::string& id) const;

  /// Stops a running acquisition (the recording is finalised) and joins its threads.
  void shutdown();
  bool shutting_down() const;

  /// The snapshot interval (docs/api.md: 250 ms).
  static constexpr int kIntervalMs = 250;
  /// Tours kept for the preview; older ones are let go (their bins answer 404).
  static constexpr std::size_t kMaxTours = 2048;

 private:
  struct Run;
  void watch(Run& run);
  void publish(Run& run, const acquire::LiveStats& stats);
  nlohmann::json state_locked() const;
  /// The 250 ms statistics of `run` as columns (GET /api/acquisition/history, acquisition.json).
  static nlohmann::json history_json(const Run& run);

  DeviceSession& device_;
  ScanStore& scans_;
  const DataDir& data_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::unique_ptr<Run> run_;  ///< the latest acquisition
  std::uint64_t runs_ = 0;
  bool shutting_down_ = false;
};

}  // namespace helix::web
