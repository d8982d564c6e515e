#pragma once
/// Which appended samples sit in complete chunks on disk. The recording writer buffers encoded
/// chunks; when a write fails part-way (disk full, RLIMIT_FSIZE) the file ends at some byte, and
/// the samples of every chunk wholly before it are what the recording holds (the reader recovers
/// exactly those). Tracked per append from the chunk layout of docs/formats.md, so the count is
/// exact without reading the file back.

#include <algorithm>
#include <cstdint>
#include <deque>

#include "io/hxs/hxs_format.hpp"

namespace helix::acquire {

class DurableCount {
 public:
  /// One writer append starting at file byte `offset`: a gap chunk when `with_gap`, then sample
  /// chunks of at most hxs::kMaxChunkSamples.
  void appended(std::uint64_t offset, bool with_gap, std::uint64_t samples) {
    if (samples > 0 || with_gap) pending_.push_back({offset, with_gap, samples});
  }
  /// The writer has handed everything up to file byte `flushed` to the OS.
  void flushed(std::uint64_t flushed) {
    while (!pending_.empty()) {
      const Append& a = pending_.front();
      const std::uint64_t end = a.offset + bytes_of(a);
      if (end > flushed) break;
      durable_ += a.samples;
      pending_.pop_front();
    }
    flushed_ = std::max(flushed_, flushed);
  }
  /// Samples in complete chunks that end at or before the last flushed byte.
  std::uint64_t durable() const {
    std::uint64_t n = durable_;
    for (const Append& a : pending_) {
      std::uint64_t at = a.offset + (a.with_gap ? kGapChunkBytes : 0);
      if (at > flushed_) return n;
      for (std::uint64_t left = a.samples; left > 0;) {
        const std::uint64_t c = std::min<std::uint64_t>(left, io::hxs::kMaxChunkSamples);
        at += io::hxs::kChunkHeaderBytes + c * io::hxs::kSampleRecordBytes;
        if (at > flushed_) return n;
        n += c;
        left -= c;
      }
    }
    return n;
  }

 private:
  struct Append {
    std::uint64_t offset;
    bool with_gap;
    std::uint64_t samples;
  };
  static constexpr std::uint64_t kGapChunkBytes =
      io::hxs::kChunkHeaderBytes + io::hxs::kGapPayloadBytes;
  static std::uint64_t bytes_of(const Append& a) {
    const std::uint64_t chunks =
        (a.samples + io::hxs::kMaxChunkSamples - 1) / io::hxs::kMaxChunkSamples;
    return (a.with_gap ? kGapChunkBytes : 0) + chunks * io::hxs::kChunkHeaderBytes +
           a.samples * io::hxs::kSampleRecordBytes;
  }

  std::deque<Append> pending_;
  std::uint64_t durable_ = 0;
  std::uint64_t flushed_ = 0;
};

}  // namespace helix::acquire
