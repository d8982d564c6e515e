#include "acquire/block_queue.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace helix::acquire {

namespace {
constexpr std::size_t kMaxSpares = 16;
}

BlockQueue::BlockQueue(std::uint64_t capacity_samples, bool wait_for_room)
    : capacity_(std::max<std::uint64_t>(capacity_samples, 1)), wait_for_room_(wait_for_room) {}

void BlockQueue::enqueue_locked(SampleBlock&& block) {
  block.lost_before = std::exchange(pending_lost_, 0);
  stats_.buffered += block.samples.size();
  stats_.peak_buffered = std::max(stats_.peak_buffered, stats_.buffered);
  blocks_.push_back(std::move(block));
  ready_.notify_one();
}

std::uint64_t BlockQueue::push(SampleBlock&& block) {
  std::unique_lock lock(mutex_);
  const std::uint64_t n = block.samples.size();
  if (aborted_) {
    stats_.discarded += n;
    return 0;
  }
  if (!started_) {
    next_index_ = block.first_index - block.lost_before;
    started_ = true;
  }
  pending_lost_ += block.lost_before;
  next_index_ = block.first_index + n;
  if (n == 0) return 0;

  if (wait_for_room_) {
    // No real-time clock to keep up with: wait for the consumer, so nothing is dropped. A block
    // larger than the whole buffer goes in as pieces of the buffer's size.
    for (std::uint64_t done = 0; done < n;) {
      const std::uint64_t piece = std::min(n - done, capacity_);
      if (capacity_ - stats_.buffered < piece) {
        // Sleep until half the buffer is free (or the piece fits, if larger): one wake-up per
        // few blocks instead of one per block, which halves the engine's cost as fast as
        // possible.
        room_need_ = std::max(piece, capacity_ / 2);
        room_.wait(lock, [&] { return aborted_ || capacity_ - stats_.buffered >= room_need_; });
        room_need_ = 0;
      }
      if (aborted_) {
        stats_.discarded += n - done;
        return 0;
      }
      if (done == 0 && piece == n) {
        enqueue_locked(std::move(block));
      } else {
        SampleBlock part;
        part.first_index = block.first_index + done;
        const auto from = block.samples.begin() + static_cast<std::ptrdiff_t>(done);
        part.samples.assign(from, from + static_cast<std::ptrdiff_t>(piece));
        enqueue_locked(std::move(part));
      }
      done += piece;
    }
    return 0;
  }

  // A real-time device: take what fits now, drop and count the rest (never overwrite).
  const std::uint64_t keep = std::min(n, capacity_ - stats_.buffered);
  const std::uint64_t dropped = n - keep;
  stats_.dropped += dropped;
  if (keep == 0) {
    pending_lost_ += n;
    block.samples.clear();
    if (spares_.size() < kMaxSpares) spares_.push_back(std::move(block.samples));
    return dropped;
  }
  block.samples.resize(keep);
  enqueue_locked(std::move(block));
  pending_lost_ += dropped;  // after the kept part: the next block's gap
  return dropped;
}

void BlockQueue::close() {
  std::lock_guard lock(mutex_);
  if (closed_) return;
  closed_ = true;
  if (pending_lost_ > 0 && !aborted_) {
    SampleBlock gap;
    gap.first_index = next_index_;
    enqueue_locked(std::move(gap));
  }
  ready_.notify_all();
}

bool BlockQueue::pop(SampleBlock& out, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!ready_.wait_for(lock, timeout, [&] { return !blocks_.empty() || closed_ || aborted_; }))
    return false;
  if (blocks_.empty()) return false;
  out = std::move(blocks_.front());
  blocks_.pop_front();
  return true;
}

void BlockQueue::release(std::uint64_t samples, std::vector<Sample>&& spare) {
  std::lock_guard lock(mutex_);
  stats_.buffered -= std::min(samples, stats_.buffered);
  spare.clear();
  if (spares_.size() < kMaxSpares && spare.capacity() > 0) spares_.push_back(std::move(spare));
  if (room_need_ > 0 && capacity_ - stats_.buffered >= room_need_) room_.notify_one();
}

std::uint64_t BlockQueue::abort() {
  std::lock_guard lock(mutex_);
  aborted_ = true;
  std::uint64_t emptied = 0;
  for (const auto& b : blocks_) emptied += b.samples.size();
  blocks_.clear();
  stats_.discarded += emptied;
  stats_.buffered -= std::min(emptied, stats_.buffered);
  room_.notify_all();
  ready_.notify_all();
  return emptied;
}

bool BlockQueue::finished() const {
  std::lock_guard lock(mutex_);
  return (closed_ || aborted_) && blocks_.empty();
}

std::vector<Sample> BlockQueue::take_spare() {
  std::lock_guard lock(mutex_);
  if (spares_.empty()) return {};
  std::vector<Sample> v = std::move(spares_.back());
  spares_.pop_back();
  return v;
}

QueueStats BlockQueue::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace helix::acquire
