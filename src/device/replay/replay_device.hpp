#pragma once
/// A recording or thesis text played back as a Device (SPEC §2.4 `replay:FILE`): through the
/// library's bounded buffer in blocks of the callback threshold, the recording's gaps kept as
/// `lost_before`, paced by the samples' times (or the sample rate), or as fast as possible.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "device/device.hpp"
#include "device/hsif/sample_buffer.hpp"
#include "device/replay/replay_source.hpp"

namespace helix::replay {

enum class Pacing {
  real_time,            ///< a background thread hands over interface chunks at their times
  as_fast_as_possible,  ///< chunks are handed over on demand in read(); nothing is ever lost
};

class ReplayDevice final : public Device {
 public:
  explicit ReplayDevice(std::shared_ptr<const ReplaySource> source,
                        Pacing pacing = Pacing::as_fast_as_possible);
  ~ReplayDevice() override;
  ReplayDevice(const ReplayDevice&) = delete;
  ReplayDevice& operator=(const ReplayDevice&) = delete;

  std::string name() const override { return "replay:" + source_->path; }
  const RigProfile& rig() const override { return source_->rig; }
  void open() override;
  /// validate(params, rig); buffer size and callback threshold as the library sets them. The
  /// replay ends at the end of the recording or after the sampling time, whichever is first.
  /// Samples without times of their own are timed at the whole-µs sample interval.
  void configure(const AcquisitionParams& params) override;
  void start() override;
  void stop() override;
  bool read(SampleBlock& out, std::chrono::milliseconds timeout) override;
  DeviceStatus status() const override;
  /// The temperature of the sample at the replay position; NaN when the source has none.
  double read_temperature_c() override;
  void close() override;

  const ReplaySource& source() const { return *source_; }
  /// Samples the configured replay hands over when nothing is lost (0 before configure).
  std::size_t total_samples() const { return end_; }

 private:
  /// Hands the next chunk (at most `room` samples) and any loss before it to the buffer.
  void push_chunk(std::uint64_t room);
  std::int64_t time_ns(std::size_t ordinal) const;
  double temperature_at_cursor() const;
  void run_real_time();
  void join_producer();

  std::shared_ptr<const ReplaySource> source_;
  const Pacing pacing_;
  AcquisitionParams params_;
  bool open_ = false;
  bool configured_ = false;
  bool started_ = false;
  std::int64_t interval_ns_ = 0;
  std::size_t end_ = 0;       ///< ordinal after the last sample replayed
  std::size_t chunk_ = 1024;  ///< samples per interface interrupt (half the FIFO)
  hsif::SampleBuffer buffer_;

  // Replay position: touched by the producer, read by status().
  std::atomic<std::size_t> cursor_{0};
  std::size_t next_loss_ = 0;  ///< index into source_->losses
  std::atomic<std::uint64_t> damaged_{0};  ///< of the losses played, samples the file lost
  std::atomic<bool> done_{false};

  std::thread producer_;
  std::mutex producer_mutex_;
  std::condition_variable producer_wake_;
  bool stop_requested_ = false;
};

}  // namespace helix::replay
