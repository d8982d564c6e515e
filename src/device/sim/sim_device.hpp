#pragma once
/// The virtual rig as a Device (SPEC §2.4, §5): the embedded default driver. Paced in real time
/// by a background thread, or produced on demand as fast as possible (deterministic).

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "device/device.hpp"
#include "device/hsif/library.hpp"
#include "device/sim/scene/beam_sensor.hpp"
#include "device/sim/sim_options.hpp"
#include "device/sim/sim_rig.hpp"

namespace helix::sim {

class SimDevice final : public Device {
 public:
  /// `sensor` is the scene's optics; `scene` only names the device ("sim:<scene>").
  SimDevice(std::shared_ptr<const BeamSensor> sensor, RigProfile rig, SimOptions options = {},
            Pacing pacing = Pacing::as_fast_as_possible, std::string scene = "scene");
  ~SimDevice() override;
  SimDevice(const SimDevice&) = delete;
  SimDevice& operator=(const SimDevice&) = delete;

  std::string name() const override { return "sim:" + scene_; }
  const RigProfile& rig() const override { return rig_; }
  void open() override;
  /// validate(params, rig), then the library settings in the order of 2.4.11.
  void configure(const AcquisitionParams& params) override;
  void start() override;
  void stop() override;
  /// The next callback block. With a slow consumer (SimOptions::consumer_rate_samples_s) a block
  /// is handed over only when the modelled reader is free again: in real time read() waits for
  /// it, as fast as possible the rig's clock runs on meanwhile — so the buffer overflows as the
  /// thesis' did (Tables 2.7, 2.8), and every lost sample is counted.
  bool read(SampleBlock& out, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override;
  double read_temperature_c() override;
  void close() override;

  const AcquisitionParams& params() const { return params_; }
  const SimOptions& options() const { return options_; }
  Pacing pacing() const { return pacing_; }
  /// Samples sampling will take: sampling time / whole-µs interval (0 before configure).
  std::uint64_t total_samples() const;
  /// Samples the card has taken so far (delivered + lost + in the FIFO or library buffer).
  std::uint64_t produced_samples() const { return produced_.load(); }
  /// Ground truth per stream index (SimOptions::keep_truth). As fast as possible: any time between
  /// reads; real time: once status().finished.
  const std::vector<SampleTruth>& truth() const;
  /// The library layer (encoder state, calibration, filters) for inspection.
  const hsif::Library& library() const { return *library_; }

 private:
  void run_real_time();
  void join_producer();
  bool read_fast(SampleBlock& out);
  bool read_real_time(SampleBlock& out, std::chrono::milliseconds timeout);
  void publish();
  /// How long the sensor has been powered now: in real time since open() on the wall clock (a
  /// cold sensor warms while the rig stands open, 2.4.2), as fast as possible on the rig's clock.
  double powered_now_s() const;

  std::shared_ptr<const BeamSensor> sensor_;
  const RigProfile rig_;
  const SimOptions options_;
  const Pacing pacing_;
  const std::string scene_;
  AcquisitionParams params_;
  bool open_ = false;
  bool configured_ = false;
  bool started_ = false;
  std::unique_ptr<hsif::Library> library_;
  std::unique_ptr<SimRig> sim_;

  // Slow-consumer model: when the modelled reader is free again (seconds of sampling time).
  double consumer_ready_s_ = 0.0;

  // Real-time producer thread.
  std::thread producer_;
  std::mutex producer_mutex_;
  std::condition_variable producer_wake_;
  bool stop_requested_ = false;
  std::chrono::steady_clock::time_point start_wall_;
  std::chrono::steady_clock::time_point opened_wall_;

  std::atomic<std::uint64_t> produced_{0};
  std::atomic<double> sim_time_s_{0.0};
  std::atomic<bool> producing_{false};
};

}  // namespace helix::sim
