#include "acquire/engine.hpp"

#include <algorithm>
#include <ctime>
#include <exception>
#include <filesystem>

#include "acquire/block_queue.hpp"
#include "core/error.hpp"
#include "core/jump_counter.hpp"

namespace helix::acquire {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kReadTimeout = std::chrono::milliseconds(50);
constexpr auto kPopTimeout = std::chrono::milliseconds(50);

double seconds_since(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double>(t1 - t0).count();
}

std::string utc_now_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

/// State both threads touch. Counters under `mutex`; the sink and the jump counter belong to the
/// consumer thread.
struct Acquisition::Shared {
  mutable std::mutex mutex;
  LiveStats stats;
  bool failed = false;
  StopReason reason = StopReason::completed;
  std::string error;
  Clock::time_point start;
  Clock::time_point end;
  double last_sample_time_s = 0.0;

  std::unique_ptr<RecordingSink> sink;
  JumpCounter jumps;
  std::uint64_t max_jump_counts = 0;
  bool clean_close = false;
  std::string device_name;

  explicit Shared(std::uint32_t counts_per_rev) : jumps(counts_per_rev) {}
};

Acquisition::Acquisition(Device& device, AcquisitionParams params, AcquireOptions options)
    : device_(device), params_(params), options_(std::move(options)) {
  AcquireOptions::params().validate(options_);
  if (options_.output.empty()) throw Error::usage("-o", "no output recording given");
}

Acquisition::~Acquisition() {
  if (device_thread_.joinable() || consumer_thread_.joinable()) {
    request_stop();
    if (device_thread_.joinable()) device_thread_.join();
    if (consumer_thread_.joinable()) consumer_thread_.join();
  }
}

void Acquisition::add_listener(BlockListener listener) {
  if (shared_) throw Error::usage("acquisition", "add_listener after start");
  listeners_.push_back(std::move(listener));
}

void Acquisition::start() {
  if (shared_) throw Error::usage("acquisition", "started twice");
  validate(params_, device_.rig());
  auto shared =
      std::make_unique<Shared>(static_cast<std::uint32_t>(device_.rig().azimuth_counts_per_rev));
  shared->device_name = device_.name();
  shared->stats.buffer_capacity = static_cast<std::uint64_t>(params_.buffer_size_samples);

  // 2.4.11: the output file is opened before the device is started; the header holds the rig and
  // every parameter, so the recording describes itself even if nothing else is ever written.
  io::RecordingHeader header;
  if (options_.stamp_start_time) header.start_time_utc = utc_now_iso8601();
  header.device.name = device_.name();
  header.device.properties = options_.device_properties;
  header.rig = device_.rig();
  header.acquisition = params_;
  shared->sink =
      open_recording_sink(options_.format, options_.output, header, options_.sync_on_close);

  try {
    if (!device_.status().open) device_.open();
    device_.configure(params_);
    queue_ = std::make_unique<BlockQueue>(static_cast<std::uint64_t>(params_.buffer_size_samples),
                                          options_.wait_for_room);
    shared->start = Clock::now();
    shared->stats.running = true;
    device_.start();
  } catch (...) {
    // Nothing was sampled: leave no recording behind that looks like an empty scan.
    shared->sink.reset();
    std::error_code ignored;
    std::filesystem::remove(options_.output, ignored);
    throw;
  }
  shared_ = std::move(shared);
  consumer_thread_ = std::thread([this] { run_consumer(); });
  device_thread_ = std::thread([this] { run_device(); });
}

void Acquisition::request_stop() {
  stop_requested_.store(true);
}

void Acquisition::fail(StopReason reason, const std::string& message) {
  {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->failed) {
      shared_->failed = true;
      shared_->reason = reason;
      shared_->error = message;
    }
  }
  stop_requested_.store(true);
}

void Acquisition::run_device() {
  Shared& sh = *shared_;
  // One callback block takes threshold / rate to fill (31 s at 32 samples/s and 1000): the
  // watchdog counts from there.
  const double block_s = static_cast<double>(params_.callback_threshold_samples) /
                         actual_sample_rate_hz(params_.sample_rate_hz);
  const double silence_limit_s = options_.watchdog_s + 2.0 * block_s;
  bool stopped = false, started = false;
  std::uint64_t expected = 0;
  auto last_block = Clock::now();
  try {
    while (true) {
      if (stop_requested_.load() && !stopped) {
        device_.stop();  // what the library still holds keeps coming through read()
        stopped = true;
        last_block = Clock::now();
      }
      SampleBlock block;
      block.samples = queue_->take_spare();
      if (!device_.read(block, kReadTimeout)) {
        if (device_.status().finished) break;
        const double silent_s = seconds_since(last_block, Clock::now());
        if (silent_s > silence_limit_s) {
          if (!stopped)
            fail(StopReason::device_stalled, "device " + sh.device_name +
                                                 " delivered no samples for " +
                                                 format_number(silent_s) +
                                                 " s and did not finish; the recording holds what "
                                                 "came before");
          break;  // after a stop, a device that never says it is finished just ends here
        }
        continue;
      }
      last_block = Clock::now();
      // Stream indices must run on; indices the device skipped are lost samples.
      if (!started) {
        if (block.lost_before > block.first_index)
          throw Error::device(sh.device_name, "first block at stream index " +
                                                  std::to_string(block.first_index) + " after " +
                                                  std::to_string(block.lost_before) + " lost");
        expected = block.first_index - block.lost_before;
        started = true;
      }
      if (block.first_index < expected + block.lost_before)
        throw Error::device(sh.device_name, "stream index went back from " +
                                                std::to_string(expected) + " to " +
                                                std::to_string(block.first_index));
      block.lost_before = block.first_index - expected;
      const std::uint64_t n = block.samples.size();
      expected = block.first_index + n;
      const std::uint64_t lost = block.lost_before;
      {
        std::lock_guard lock(sh.mutex);
        sh.stats.received += lost + n;
        sh.stats.device_lost += lost;
        sh.stats.dropped += lost;
        if (n > 0) {
          sh.stats.temperature_c = block.samples.back().temperature_c;
          sh.last_sample_time_s = static_cast<double>(block.samples.back().time_ns) * 1e-9;
        }
      }
      const std::uint64_t dropped = queue_->push(std::move(block));
      last_block = Clock::now();  // time spent waiting for room is not the device's silence
      if (dropped > 0) {
        std::lock_guard lock(sh.mutex);
        sh.stats.engine_dropped += dropped;
        sh.stats.dropped += dropped;
      }
    }
  } catch (const std::exception& e) {
    fail(StopReason::device_error, std::string("device failed: ") + e.what());
  }
  try {
    if (!stopped) device_.stop();
  } catch (...) {  // the device is gone; what came is written
  }
  try {
    device_.close();
  } catch (...) {
  }
  queue_->close();
}

void Acquisition::run_consumer() {
  Shared& sh = *shared_;
  RecordingSink& sink = *sh.sink;
  bool listeners_on = !listeners_.empty();
  bool writing = true;
  auto last_flush = Clock::now();
  SampleBlock block;
  while (writing) {
    if (!queue_->pop(block, kPopTimeout)) {
      if (queue_->finished()) break;
    } else {
      const std::uint64_t n = block.samples.size();
      try {
        sink.append(block);
      } catch (const std::exception& e) {
        fail(StopReason::write_error, e.what());
        writing = false;
      }
      if (writing) {
        sh.jumps.add(block.samples);
        {
          std::lock_guard lock(sh.mutex);
          sh.stats.written += n;
          sh.stats.gaps = sink.gaps();
          sh.stats.jumps = sh.jumps.jumps();
          sh.stats.tours = sh.jumps.tours();
        }
        if (listeners_on) {
          try {
            for (const auto& l : listeners_) l(block);
          } catch (const std::exception& e) {
            // The recording goes on to the end of what was received; only the listeners stop.
            fail(StopReason::listener_error, std::string("listener failed: ") + e.what());
            listeners_on = false;
          }
        }
      }
      queue_->release(n, std::move(block.samples));
      block = {};
    }
    if (writing && seconds_since(last_flush, Clock::now()) >= options_.flush_interval_s) {
      try {
        sink.flush();
      } catch (const std::exception& e) {
        fail(StopReason::write_error, e.what());
        writing = false;
      }
      last_flush = Clock::now();
    }
  }
  if (writing) {
    try {
      sink.close();
      std::lock_guard lock(sh.mutex);
      sh.clean_close = true;
    } catch (const std::exception& e) {
      fail(StopReason::write_error, e.what());
      writing = false;
    }
  }
  if (!writing) {
    // Nowhere to write: what is still queued or arrives is counted, and the device is stopped.
    queue_->abort();
    while (!queue_->finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sink.abandon();
    std::lock_guard lock(sh.mutex);
    sh.stats.written = sink.durable_samples();
  }
  std::lock_guard lock(sh.mutex);
  sh.end = Clock::now();
  sh.max_jump_counts = sh.jumps.largest_jump_counts();
}

LiveStats Acquisition::stats() const {
  if (!shared_) return {};
  const QueueStats q = queue_->stats();
  std::lock_guard lock(shared_->mutex);
  LiveStats s = shared_->stats;
  const bool done = shared_->end != Clock::time_point{};
  s.finished = done;
  s.running = !done;
  s.elapsed_s = seconds_since(shared_->start, done ? shared_->end : Clock::now());
  s.actual_rate_hz = s.elapsed_s > 0 ? static_cast<double>(s.received) / s.elapsed_s : 0.0;
  s.buffered = q.buffered;
  s.peak_buffered = q.peak_buffered;
  s.buffer_fill = s.buffer_capacity > 0
                      ? static_cast<double>(q.buffered) / static_cast<double>(s.buffer_capacity)
                      : 0.0;
  s.remaining_s = done ? 0.0 : std::max(0.0, params_.sampling_time_s - shared_->last_sample_time_s);
  if (done) s.unwritten = s.received - std::min(s.received, s.written + s.dropped);
  return s;
}

nlohmann::json Acquisition::wait() {
  if (summary_) return *summary_;
  if (!shared_) throw Error::usage("acquisition", "wait before start");
  if (device_thread_.joinable()) device_thread_.join();
  if (consumer_thread_.joinable()) consumer_thread_.join();
  const LiveStats s = stats();
  const Shared& sh = *shared_;
  StopReason reason = sh.failed ? sh.reason : StopReason::completed;
  if (!sh.failed && stop_requested_.load()) reason = StopReason::stop_requested;
  nlohmann::json j = {{"output", options_.output},
                      {"format", to_string(options_.format)},
                      {"device", sh.device_name},
                      {"ok", !sh.failed && sh.clean_close},
                      {"stop_reason", to_string(reason)},
                      {"error", sh.failed ? nlohmann::json(sh.error) : nlohmann::json(nullptr)},
                      {"clean_close", sh.clean_close},
                      {"received", s.received},
                      {"written", s.written},
                      {"dropped", s.dropped},
                      {"device_lost", s.device_lost},
                      // Of device_lost, what a replayed file had lost to damage (docs/errors.md).
                      {"source_damaged", device_.status().source_damaged_samples},
                      {"engine_dropped", s.engine_dropped},
                      {"unwritten", s.unwritten},
                      {"accounted", s.received == s.written + s.dropped + s.unwritten},
                      {"gaps", s.gaps},
                      {"jumps", s.jumps},
                      {"max_jump_counts", sh.max_jump_counts},
                      {"tours", s.tours},
                      {"requested_sample_rate_hz", params_.sample_rate_hz},
                      {"actual_sample_rate_hz", actual_sample_rate_hz(params_.sample_rate_hz)},
                      {"measured_rate_hz", s.actual_rate_hz},
                      {"sampling_time_s", params_.sampling_time_s},
                      {"buffer_size_samples", params_.buffer_size_samples},
                      {"callback_threshold_samples", params_.callback_threshold_samples},
                      {"peak_buffered", s.peak_buffered},
                      {"temperature_c", s.temperature_c},
                      {"elapsed_s", s.elapsed_s},
                      {"bytes", sh.sink->bytes_flushed()}};
  summary_ = j;
  return j;
}

}  // namespace helix::acquire
