#include "device/replay/replay_device.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace helix::replay {

ReplayDevice::ReplayDevice(std::shared_ptr<const ReplaySource> source, Pacing pacing)
    : source_(std::move(source)), pacing_(pacing) {
  if (!source_) throw Error::usage("replay", "no source given");
  validate(source_->rig, name());
  chunk_ = static_cast<std::size_t>(source_->rig.half_fifo_samples());
}

ReplayDevice::~ReplayDevice() {
  join_producer();
}

void ReplayDevice::open() {
  open_ = true;
}

void ReplayDevice::configure(const AcquisitionParams& params) {
  if (!open_) throw Error::device(name(), "configure before open");
  join_producer();
  validate(params, source_->rig);
  params_ = params;
  // 2.4.11: sample rate, buffer size, callback threshold, clear buffer.
  interval_ns_ = sample_interval_us(params.sample_rate_hz) * 1000;
  buffer_.configure(static_cast<std::uint64_t>(params.buffer_size_samples),
                    static_cast<std::uint64_t>(params.callback_threshold_samples));
  // Sampling time: the samples whose time from the first is below it.
  const double limit_ns = params.sampling_time_s * 1e9;
  const auto& s = source_->samples;
  std::size_t end = s.size();
  if (limit_ns < static_cast<double>(time_ns(end - 1) - time_ns(0)) + 1.0) {
    std::size_t lo = 0, hi = end;  // first ordinal at or past the limit (times non-decreasing)
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (static_cast<double>(time_ns(mid) - time_ns(0)) < limit_ns)
        lo = mid + 1;
      else
        hi = mid;
    }
    end = lo;
  }
  end_ = end;
  cursor_ = 0;
  next_loss_ = 0;
  done_ = false;
  started_ = false;
  configured_ = true;
}

std::int64_t ReplayDevice::time_ns(std::size_t ordinal) const {
  if (source_->timed) return source_->samples[ordinal].time_ns;
  return static_cast<std::int64_t>(ordinal) * interval_ns_;
}

void ReplayDevice::start() {
  if (!configured_) throw Error::device(name(), "start before configure");
  join_producer();
  buffer_.configure(buffer_.capacity(), buffer_.threshold());
  cursor_ = 0;
  next_loss_ = 0;
  done_ = false;
  started_ = true;
  if (pacing_ == Pacing::real_time) {
    stop_requested_ = false;
    producer_ = std::thread([this] { run_real_time(); });
  }
}

void ReplayDevice::push_chunk(std::uint64_t room) {
  const auto& losses = source_->losses;
  std::size_t cursor = cursor_.load();
  if (next_loss_ < losses.size() && losses[next_loss_].ordinal == cursor && cursor < end_) {
    buffer_.lose(losses[next_loss_].lost);
    damaged_ += losses[next_loss_].damaged;
    ++next_loss_;
  }
  std::size_t n = std::min<std::size_t>(chunk_, end_ - cursor);
  n = static_cast<std::size_t>(std::min<std::uint64_t>(n, room));
  if (next_loss_ < losses.size() && losses[next_loss_].ordinal > cursor)
    n = std::min(n, losses[next_loss_].ordinal - cursor);
  if (n > 0) {
    std::vector<Sample> chunk(source_->samples.begin() + static_cast<std::ptrdiff_t>(cursor),
                              source_->samples.begin() + static_cast<std::ptrdiff_t>(cursor + n));
    if (!source_->timed)
      for (std::size_t i = 0; i < n; ++i) chunk[i].time_ns = time_ns(cursor + i);
    buffer_.push(chunk);
    cursor += n;
    cursor_ = cursor;
  }
  if (cursor == end_) {
    // A loss after the last sample belongs to the replay only when the whole recording plays.
    if (end_ == source_->samples.size() && next_loss_ < losses.size() &&
        losses[next_loss_].ordinal == end_) {
      buffer_.lose(losses[next_loss_].lost);
      damaged_ += losses[next_loss_].damaged;
      ++next_loss_;
    }
    buffer_.finish();
    done_ = true;
  }
}

void ReplayDevice::run_real_time() {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const std::int64_t t0 = time_ns(0);
  std::unique_lock lock(producer_mutex_);
  while (!stop_requested_ && !done_) {
    // The interface hands a chunk over once its last sample is taken.
    const std::size_t cursor = cursor_.load();
    std::size_t last = std::min(cursor + chunk_, end_) - 1;
    const auto& losses = source_->losses;
    if (next_loss_ < losses.size() && losses[next_loss_].ordinal > cursor)
      last = std::min(last, losses[next_loss_].ordinal - 1);
    const auto due = start + std::chrono::nanoseconds(
                                 std::max<std::int64_t>(0, time_ns(std::min(last, end_ - 1)) - t0));
    if (producer_wake_.wait_until(lock, due, [this] { return stop_requested_; })) break;
    push_chunk(std::numeric_limits<std::uint64_t>::max());
  }
  if (!done_) {
    buffer_.finish();
    done_ = true;
  }
}

void ReplayDevice::join_producer() {
  if (!producer_.joinable()) return;
  {
    std::lock_guard lock(producer_mutex_);
    stop_requested_ = true;
  }
  producer_wake_.notify_all();
  producer_.join();
}

void ReplayDevice::stop() {
  if (!started_) return;
  if (pacing_ == Pacing::real_time) {
    join_producer();
  } else if (!done_) {
    buffer_.finish();
    done_ = true;
  }
}

bool ReplayDevice::read(SampleBlock& out, std::chrono::milliseconds timeout) {
  if (!started_) return false;
  if (pacing_ == Pacing::real_time) return buffer_.wait_take(out, timeout);
  while (true) {
    if (buffer_.try_take(out)) return true;
    if (done_) return false;
    const hsif::BufferStats b = buffer_.stats();
    push_chunk(buffer_.capacity() - b.buffered);
  }
}

DeviceStatus ReplayDevice::status() const {
  const hsif::BufferStats b = buffer_.stats();
  DeviceStatus s;
  s.open = open_;
  s.running = started_ && !done_.load();
  s.finished = started_ && b.drained;
  s.temperature_c = temperature_at_cursor();
  s.delivered_samples = b.delivered;
  s.lost_samples = b.lost;
  s.source_damaged_samples = damaged_.load();
  s.buffered_samples = b.buffered;
  return s;
}

double ReplayDevice::read_temperature_c() {
  return temperature_at_cursor();
}

double ReplayDevice::temperature_at_cursor() const {
  if (!source_->has_temperature) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t cursor = cursor_.load();
  return source_->samples[cursor > 0 ? cursor - 1 : 0].temperature_c;
}

void ReplayDevice::close() {
  join_producer();
  open_ = false;
}

}  // namespace helix::replay
