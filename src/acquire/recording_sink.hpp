#pragma once
/// Where the engine's consumer puts the blocks it received: a .hxs recording (the default, with
/// gap records), or the thesis' acquisition text (`helixscan simulate -o FILE.txt`), which has no
/// gap records — a gap there shows in the counts only.

#include <cstdint>
#include <memory>
#include <string>

#include "device/device.hpp"
#include "io/hxs/hxs_format.hpp"

namespace helix::acquire {

enum class RecordingFormat { hxs, thesis_text };
/// "hxs", "thesis_text" (the summary's `format`).
const char* to_string(RecordingFormat f);

class RecordingSink {
 public:
  virtual ~RecordingSink() = default;
  /// One block, in stream order. Throws Error::device when writing fails.
  virtual void append(const SampleBlock& block) = 0;
  /// Hands what is buffered to the OS. Throws Error::device.
  virtual void flush() = 0;
  /// The clean end (the .hxs end chunk with the totals), synced when asked. Throws Error::device.
  virtual void close() = 0;
  /// After a failed write: releases the file; never throws.
  virtual void abandon() noexcept = 0;
  virtual std::uint64_t gaps() const = 0;  ///< gap records (blocks with samples lost before)
  /// Appended samples wholly in what was handed to the OS: after a failed write, exactly what a
  /// reader recovers.
  virtual std::uint64_t durable_samples() const = 0;
  virtual std::uint64_t bytes_flushed() const = 0;
};

/// Creates (truncates) `path` and writes the header: all of it for .hxs, the column line for
/// thesis text. Error::device naming the file when it cannot be created.
std::unique_ptr<RecordingSink> open_recording_sink(RecordingFormat format, const std::string& path,
                                                   const io::RecordingHeader& header,
                                                   bool sync_on_close);

}  // namespace helix::acquire
