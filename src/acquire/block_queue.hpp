#pragma once
/// The engine's bounded buffer between the device thread and the consumer thread (SPEC §2.4):
/// holds at most `capacity` samples, counting those the consumer is still writing. When it is
/// full, arriving samples are dropped and counted, and the next block that gets in carries the
/// count as its gap (`lost_before`) — nothing is ever written over (Table 2.8).

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

#include "device/device.hpp"

namespace helix::acquire {

struct QueueStats {
  std::uint64_t buffered = 0;       ///< samples queued or being written
  std::uint64_t peak_buffered = 0;  ///< the most at any time
  std::uint64_t dropped = 0;        ///< samples the engine dropped because it was full
  std::uint64_t discarded = 0;      ///< samples refused after abort() (nowhere to write them)
};

/// One producer (the device thread), one consumer.
class BlockQueue {
 public:
  /// `wait_for_room`: push() waits for the consumer instead of dropping. Only for devices
  /// without a real-time clock (as fast as possible); a real sensor cannot be made to wait.
  BlockQueue(std::uint64_t capacity_samples, bool wait_for_room);

  /// Device thread: queues what fits of `block` (its lost_before is a loss upstream, carried on)
  /// and drops the rest. Returns the samples of `block` dropped.
  std::uint64_t push(SampleBlock&& block);
  /// Device thread: no more blocks. Losses not yet carried by a block become a block of no
  /// samples, so the recording ends with their gap record.
  void close();

  /// Consumer: the next block, waiting up to `timeout`. False on timeout and once closed and
  /// empty (then finished() is true).
  bool pop(SampleBlock& out, std::chrono::milliseconds timeout);
  /// Consumer: the popped block of `samples` samples is written; its vector is kept for reuse.
  void release(std::uint64_t samples, std::vector<Sample>&& spare);
  /// Consumer: it cannot write any more. Empties the queue and refuses later pushes, counting
  /// both as discarded; returns the samples it emptied out.
  std::uint64_t abort();
  bool finished() const;

  /// Device thread: an empty vector with capacity from a released block, to read into.
  std::vector<Sample> take_spare();

  QueueStats stats() const;
  std::uint64_t capacity() const { return capacity_; }

 private:
  void enqueue_locked(SampleBlock&& block);

  const std::uint64_t capacity_;
  const bool wait_for_room_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;  // a block or the end is there
  std::condition_variable room_;   // the consumer released samples
  std::deque<SampleBlock> blocks_;
  std::vector<std::vector<Sample>> spares_;
  std::uint64_t pending_lost_ = 0;  // lost since the last queued sample, not yet in a block
  std::uint64_t next_index_ = 0;    // stream index after the last block pushed
  std::uint64_t room_need_ = 0;     // free samples the waiting producer needs (0: not waiting)
  bool started_ = false;
  bool closed_ = false;
  bool aborted_ = false;
  QueueStats stats_;
};

}  // namespace helix::acquire
