#pragma once
/// The acquisition engine (SPEC §2.4): a device thread drains the Device into a bounded buffer, a
/// consumer thread writes the .hxs recording and feeds the listeners. Every sample the device
/// delivers is on disk or counted as dropped (with a gap record where it was lost); faults end the
/// recording cleanly and say why.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "acquire/recording_sink.hpp"
#include "core/acquisition_params.hpp"
#include "core/params.hpp"
#include "device/device.hpp"

namespace helix::acquire {

class BlockQueue;

/// What the engine knows while sampling. Thread-safe snapshots via Acquisition::stats().
/// received = written + dropped (+ unwritten after a write failure), at every snapshot.
struct LiveStats {
  std::uint64_t received = 0;  ///< stream positions the device accounted for: delivered + lost
  std::uint64_t written = 0;   ///< samples appended to the recording
  std::uint64_t dropped = 0;   ///< lost in the device (device_lost) or the engine (engine_dropped)
  std::uint64_t gaps = 0;      ///< gap records written
  std::uint64_t jumps = 0;     ///< RawE1 jumps in the written stream (Eq. 3.20)
  std::uint64_t tours = 0;     ///< tours begun in the written stream
  std::uint64_t buffered = 0;  ///< samples in the engine's buffer (queued or being written)
  std::uint64_t buffer_capacity = 0;
  double actual_rate_hz = 0;  ///< samples received per second of wall time so far
  double buffer_fill = 0;     ///< buffered / buffer_capacity, 0..1
  double temperature_c = 0;   ///< of the last sample received
  double elapsed_s = 0;       ///< wall time since start()
  double remaining_s = 0;     ///< sampling time left, by the last sample's time stamp
  bool running = false;
  bool finished = false;
  // Extensions of the contract: where the drops happened, and the write-failure remainder.
  std::uint64_t device_lost = 0;     ///< reported lost by the device or its library buffer
  std::uint64_t engine_dropped = 0;  ///< dropped because the engine's buffer was full
  std::uint64_t unwritten = 0;       ///< received but not on disk because writing failed
  std::uint64_t peak_buffered = 0;
};

nlohmann::json to_json(const LiveStats& s);

/// Engine settings that are not acquisition parameters.
struct AcquireOptions {
  std::string output;  ///< the recording to write
  RecordingFormat format = RecordingFormat::hxs;
  /// The header's start time is the wall clock at start(); off, it is left empty, so the same
  /// samples give the same file byte for byte (`helixscan simulate`).
  bool stamp_start_time = true;
  /// Driver facts for the header beside the device's name (scene, seed, ...).
  std::map<std::string, std::string> device_properties;
  /// No block for this long (on top of the time one callback block takes at the sample rate) and
  /// the device is not finished: it has stopped delivering.
  double watchdog_s = 2.0;
  /// The recording is handed to the OS at least this often, so a crash loses at most this much.
  double flush_interval_s = 0.5;
  /// Wait for room in the buffer instead of dropping: for devices without a real-time clock
  /// (sim/replay as fast as possible) only; a real sensor cannot be made to wait.
  bool wait_for_room = false;
  /// fdatasync when the recording is closed.
  bool sync_on_close = true;

  static const ParamTable<AcquireOptions>& params();
};

/// Called on the consumer thread with every block after it is written (never on the device
/// thread). A slow listener slows the consumer and can make the buffer overflow (counted).
using BlockListener = std::function<void(const SampleBlock&)>;

/// How a recording ended.
enum class StopReason {
  completed,       ///< the device finished (sampling time elapsed, end of file)
  stop_requested,  ///< request_stop(): Ctrl-C, the STOP button
  device_stalled,  ///< the device stopped delivering (watchdog)
  device_error,    ///< the device threw (disconnected, ...)
  write_error,     ///< the recording could not be written (disk full, I/O error)
  listener_error,  ///< a listener threw
};
const char* to_string(StopReason r);

class Acquisition {
 public:
  Acquisition(Device& device, AcquisitionParams params, AcquireOptions options);
  ~Acquisition();  ///< stops and joins if still running
  Acquisition(const Acquisition&) = delete;
  Acquisition& operator=(const Acquisition&) = delete;

  void add_listener(BlockListener listener);  ///< before start()
  /// Opens the recording, then opens, configures (2.4.11) and starts the device, and spawns the
  /// threads. Throws Error (usage for invalid parameters, device for an unusable device or file).
  void start();
  /// Thread-safe, idempotent: the device is stopped, what it still holds is drained and written.
  void request_stop();
  LiveStats stats() const;
  /// Joins both threads; the summary (SPEC §8): received, written, dropped, gaps, jumps, tours,
  /// actual_sample_rate_hz, output, ok, stop_reason, error, ... Call once; later calls return it
  /// again.
  nlohmann::json wait();

 private:
  struct Shared;
  void run_device();
  void run_consumer();
  void fail(StopReason reason, const std::string& message);

  Device& device_;
  AcquisitionParams params_;
  AcquireOptions options_;
  std::vector<BlockListener> listeners_;
  std::unique_ptr<BlockQueue> queue_;
  std::unique_ptr<Shared> shared_;
  std::thread device_thread_;
  std::thread consumer_thread_;
  std::atomic<bool> stop_requested_{false};
  std::optional<nlohmann::json> summary_;
};

}  // namespace helix::acquire
