#pragma once
/// Stand-in devices for the engine tests and bench_acquire: a deterministic stream whose every
/// sample names its own stream index (raw_e2 = index, time_ns = index × 20 µs), with injectable
/// pacing, device-side losses, a stall and a failure mid-scan — or, for the benchmark, copies of
/// one pre-made block, so that the figure is the engine's and not the stream's.

#include <chrono>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/error.hpp"
#include "core/rig_profile.hpp"
#include "device/device.hpp"

namespace helix::test {

/// The sample the stream holds at `index`: RawE1 steps by one count per sample (no jumps).
inline Sample indexed_sample(std::uint64_t index) {
  Sample s;
  s.range_m = 1.0 + static_cast<double>(index % 1000) * 0.001;
  s.e2_deg = static_cast<double>(index % 3600) * 0.1;
  s.time_ns = static_cast<std::int64_t>(index) * 20000;
  s.raw_e1 = static_cast<std::uint32_t>(1 + index % 6152);
  s.raw_e2 = static_cast<std::uint32_t>(index);
  s.temperature_c = 33.5f;
  s.amplitude = static_cast<std::uint8_t>(index % 251);
  return s;
}

struct FakeDeviceOptions {
  std::uint64_t total_samples = 100000;
  std::uint64_t block_samples = 1000;
  std::chrono::microseconds block_interval{0};  ///< real-time pacing: one block per interval
  std::map<std::uint64_t, std::uint64_t> lost_before_block;  ///< block number → samples lost
  std::int64_t stall_after_blocks = -1;  ///< then read() times out forever, never finished
  std::int64_t throw_after_blocks = -1;  ///< then read() throws Error::device
  /// Every block's samples are copies of the first block's (indices 0..block_samples-1), made
  /// once; first_index still counts on. No per-sample work in read().
  bool repeat_first_block = false;
};

class FakeDevice final : public Device {
 public:
  explicit FakeDevice(FakeDeviceOptions o = {}) : o_(std::move(o)) {}
  std::string name() const override { return "fake:test"; }
  const RigProfile& rig() const override { return rig_; }
  void open() override { open_ = true; }
  void configure(const AcquisitionParams& p) override {
    if (!open_) throw Error::device(name(), "configure before open");
    validate(p, rig_);
  }
  void start() override {
    started_ = true;
    t0_ = std::chrono::steady_clock::now();
  }
  void stop() override { stop_requested_ = true; }
  bool read(SampleBlock& out, std::chrono::milliseconds timeout) override {
    reader_ = std::this_thread::get_id();
    if (!started_ || finished_) return false;
    if (o_.stall_after_blocks >= 0 &&
        blocks_ >= static_cast<std::uint64_t>(o_.stall_after_blocks)) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    if (o_.throw_after_blocks >= 0 && blocks_ >= static_cast<std::uint64_t>(o_.throw_after_blocks))
      throw Error::device(name(), "cable unplugged");
    if (stop_requested_ || index_ >= o_.total_samples) {
      finished_ = true;
      return false;
    }
    if (o_.block_interval.count() > 0) {
      const auto due = t0_ + o_.block_interval * static_cast<std::int64_t>(blocks_ + 1);
      if (due > std::chrono::steady_clock::now() + timeout) {
        std::this_thread::sleep_for(timeout);
        return false;
      }
      std::this_thread::sleep_until(due);
    }
    const auto lost = o_.lost_before_block.find(blocks_);
    out.lost_before = lost == o_.lost_before_block.end() ? 0 : lost->second;
    index_ += out.lost_before;
    out.first_index = index_;
    const std::uint64_t n =
        std::min(o_.block_samples, o_.total_samples - std::min(index_, o_.total_samples));
    if (o_.repeat_first_block) {
      if (first_block_.empty())
        for (std::uint64_t i = 0; i < o_.block_samples; ++i)
          first_block_.push_back(indexed_sample(i));
      out.samples.assign(first_block_.begin(),
                         first_block_.begin() + static_cast<std::ptrdiff_t>(n));
    } else {
      out.samples.resize(n);
      for (std::uint64_t i = 0; i < n; ++i) out.samples[i] = indexed_sample(index_ + i);
    }
    index_ += n;
    ++blocks_;
    lost_ += out.lost_before;
    delivered_ += n;
    return true;
  }
  DeviceStatus status() const override {
    DeviceStatus s;
    s.open = open_;
    s.running = started_ && !finished_;
    s.finished = finished_;
    s.delivered_samples = delivered_;
    s.lost_samples = lost_;
    return s;
  }
  double read_temperature_c() override { return 33.5; }
  void close() override { open_ = false; }

  std::uint64_t delivered() const { return delivered_; }
  std::uint64_t lost() const { return lost_; }
  bool stop_called() const { return stop_requested_; }
  std::thread::id reader_thread() const { return reader_; }

 private:
  FakeDeviceOptions o_;
  RigProfile rig_ = default_rig_profile();
  bool open_ = false, started_ = false, finished_ = false, stop_requested_ = false;
  std::chrono::steady_clock::time_point t0_;
  std::thread::id reader_;
  std::uint64_t index_ = 0, blocks_ = 0, lost_ = 0, delivered_ = 0;
  std::vector<Sample> first_block_;  ///< repeat_first_block
};

}  // namespace helix::test
