#include "device/sim/sim_device.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace helix::sim {

SimDevice::SimDevice(std::shared_ptr<const BeamSensor> sensor, RigProfile rig, SimOptions options,
                     Pacing pacing, std::string scene)
    : sensor_(std::move(sensor)),
      rig_(std::move(rig)),
      options_(options),
      pacing_(pacing),
      scene_(std::move(scene)) {
  if (!sensor_) throw Error::usage(name(), "no scene optics (BeamSensor) given");
  validate(rig_, name());
  SimOptions::params().validate(options_);
  library_ = std::make_unique<hsif::Library>(rig_);
}

SimDevice::~SimDevice() {
  join_producer();
}

void SimDevice::open() {
  if (!open_) opened_wall_ = std::chrono::steady_clock::now();
  open_ = true;
}

double SimDevice::powered_now_s() const {
  if (pacing_ == Pacing::real_time && open_)
    return options_.powered_s +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_wall_).count();
  return options_.powered_s + sim_time_s_.load();
}

void SimDevice::configure(const AcquisitionParams& params) {
  if (!open_) throw Error::device(name(), "configure before open");
  if (started_ && producing_.load()) throw Error::device(name(), "configure while sampling");
  join_producer();
  validate(params, rig_);
  params_ = params;
  library_->configure(params_);  // 2.4.11: counts/rev … clear buffer
  sim_.reset();
  started_ = false;
  configured_ = true;
}

std::uint64_t SimDevice::total_samples() const {
  if (!configured_) return 0;
  const auto us = static_cast<std::int64_t>(std::llround(params_.sampling_time_s * 1e6));
  const std::int64_t interval = sample_interval_us(params_.sample_rate_hz);
  return static_cast<std::uint64_t>((us + interval - 1) / interval);
}

void SimDevice::start() {
  if (!configured_) throw Error::device(name(), "start before configure");
  join_producer();
  // "Set sampling time" and "start continuously reading": a fresh sampling run every start().
  // In real time the sensor has warmed since open(); the run starts from that temperature.
  SimOptions run = options_;
  if (pacing_ == Pacing::real_time) run.powered_s = powered_now_s();
  sim_ = std::make_unique<SimRig>(*sensor_, rig_, params_, run, *library_);
  consumer_ready_s_ = 0.0;
  produced_ = 0;
  sim_time_s_ = 0.0;
  started_ = true;
  producing_ = !sim_->done();
  if (pacing_ == Pacing::real_time) {
    stop_requested_ = false;
    start_wall_ = std::chrono::steady_clock::now();
    producer_ = std::thread([this] { run_real_time(); });
  }
}

void SimDevice::publish() {
  produced_ = sim_->produced();
  sim_time_s_ = std::max(0.0, sim_->time_s());
  producing_ = !sim_->done();
}

void SimDevice::run_real_time() {
  // The library's background thread (C.2.2): wakes at each half-full interrupt, reads the chunk.
  using clock = std::chrono::steady_clock;
  std::unique_lock lock(producer_mutex_);
  while (!stop_requested_ && !sim_->done()) {
    const auto due = start_wall_ + std::chrono::duration_cast<clock::duration>(
                                       std::chrono::duration<double>(sim_->next_chunk_time_s()));
    if (producer_wake_.wait_until(lock, due, [this] { return stop_requested_; })) break;
    sim_->produce_chunk();
    publish();
  }
  if (!sim_->done()) {
    // Stopped early: what the card sampled until now, then its FIFO's remainder.
    const double now = std::chrono::duration<double>(clock::now() - start_wall_).count();
    sim_->produce_until(now);
    sim_->finish();
  }
  publish();
}

void SimDevice::join_producer() {
  if (!producer_.joinable()) return;
  {
    std::lock_guard lock(producer_mutex_);
    stop_requested_ = true;
  }
  producer_wake_.notify_all();
  producer_.join();
}

void SimDevice::stop() {
  if (!started_ || !sim_) return;
  if (pacing_ == Pacing::real_time) {
    join_producer();
  } else {
    sim_->finish();
    publish();
  }
}

bool SimDevice::read(SampleBlock& out, std::chrono::milliseconds timeout) {
  if (!started_ || !sim_) return false;
  return pacing_ == Pacing::real_time ? read_real_time(out, timeout) : read_fast(out);
}

bool SimDevice::read_fast(SampleBlock& out) {
  const double rate = options_.consumer_rate_samples_s;
  hsif::SampleBuffer& buffer = library_->buffer();
  while (true) {
    // The rig runs on while the modelled reader is busy with its previous block.
    if (rate > 0.0)
      while (!sim_->done() && sim_->next_chunk_time_s() <= consumer_ready_s_) sim_->produce_chunk();
    if (buffer.try_take(out)) {
      if (rate > 0.0) {
        const double now = std::max(consumer_ready_s_, sim_->time_s());
        consumer_ready_s_ = now + static_cast<double>(out.samples.size()) / rate;
      }
      publish();
      return true;
    }
    if (sim_->done()) {
      publish();
      return false;
    }
    sim_->produce_chunk();
  }
}

bool SimDevice::read_real_time(SampleBlock& out, std::chrono::milliseconds timeout) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + timeout;
  const double rate = options_.consumer_rate_samples_s;
  if (rate > 0.0) {
    // The modelled reader is still writing its previous block.
    const auto ready = start_wall_ + std::chrono::duration_cast<clock::duration>(
                                         std::chrono::duration<double>(consumer_ready_s_));
    if (ready > deadline) {
      std::this_thread::sleep_until(deadline);
      return false;
    }
    std::this_thread::sleep_until(ready);
  }
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - clock::now());
  if (!library_->buffer().wait_take(out, std::max(left, std::chrono::milliseconds(0))))
    return false;
  if (rate > 0.0) {
    const double now = std::chrono::duration<double>(clock::now() - start_wall_).count();
    consumer_ready_s_ =
        std::max(consumer_ready_s_, now) + static_cast<double>(out.samples.size()) / rate;
  }
  return true;
}

DeviceStatus SimDevice::status() const {
  const hsif::BufferStats b = library_->buffer().stats();
  DeviceStatus s;
  s.open = open_;
  s.running = started_ && producing_.load();
  s.finished = started_ && b.drained;
  s.temperature_c =
      WarmupModel{options_.room_temperature_c, rig_.temperature_set_point_c}.temperature_c(
          powered_now_s());
  s.delivered_samples = b.delivered;
  s.lost_samples = b.lost;
  s.buffered_samples = b.buffered;
  return s;
}

double SimDevice::read_temperature_c() {
  return status().temperature_c;
}

const std::vector<SampleTruth>& SimDevice::truth() const {
  static const std::vector<SampleTruth> kNone;
  return sim_ ? sim_->truth() : kNone;
}

void SimDevice::close() {
  join_producer();
  if (sim_ && !sim_->done()) sim_->finish();
  open_ = false;
}

}  // namespace helix::sim
