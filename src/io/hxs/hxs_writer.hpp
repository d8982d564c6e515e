#pragma once
/// Append-only writer of .hxs recordings: a header, then checksummed sample and gap chunks.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/sample.hpp"
#include "io/hxs/hxs_format.hpp"

namespace helix::io {

struct WriterOptions {
  /// Encoded chunks held in memory before one write(2); 0 writes every append through at once.
  std::size_t buffer_bytes = 1u << 20;
  /// flush() also calls fdatasync, so a flushed file survives a power cut, not only a crash.
  bool sync_on_flush = false;
  /// close() calls fdatasync before it returns, so a cleanly closed recording is on the disk.
  bool sync_on_close = true;
};

/// What a writer has accepted so far.
struct WriterCounters {
  std::uint64_t samples = 0;        ///< samples appended
  std::uint64_t sample_chunks = 0;  ///< sample chunks encoded
  std::uint64_t gaps = 0;           ///< gap chunks encoded
  std::uint64_t lost_samples = 0;   ///< samples those gaps cover
  std::uint64_t bytes = 0;          ///< file length once flushed: header and every chunk
  std::uint64_t bytes_flushed = 0;  ///< of those, handed to the operating system
};

/// Writes one recording. Stream indices must follow on: each block's first index is the previous
/// block's end plus the samples lost in between. Not thread-safe; one writer per file.
class RecordingWriter {
 public:
  explicit RecordingWriter(WriterOptions options = {});
  /// Writes out what is buffered but no end chunk: a recording left unclosed reads as not clean.
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;
  RecordingWriter(RecordingWriter&& other) noexcept;
  RecordingWriter& operator=(RecordingWriter&& other) noexcept;

  /// Creates (truncates) `path` and writes the header through. Error::device naming the file.
  void open(const std::string& path, const RecordingHeader& header);

  /// One block: a gap chunk first when `lost_before` > 0, then sample chunks of at most
  /// hxs::kMaxChunkSamples each. The first block fixes the stream start at first_index -
  /// lost_before. Error::usage when the indices do not follow on; Error::device when writing fails.
  void append(std::uint64_t first_index, std::uint64_t lost_before,
              std::span<const Sample> samples);
  /// `count` samples known lost, starting at stream index `first_index`.
  void append_gap(std::uint64_t first_index, std::uint64_t count);

  /// Hands every buffered chunk to the OS (and fdatasync when asked): the file is readable up to
  /// here.
  void flush();
  /// Writes the end chunk with the totals, syncs (sync_on_close) and closes. Nothing when not open.
  void close();

  bool is_open() const { return fd_ >= 0; }
  const std::string& path() const { return path_; }
  const WriterCounters& counters() const { return counters_; }
  /// Stream index the next block must start at (plus its lost_before).
  std::uint64_t next_index() const { return next_index_; }

 private:
  void require_writable(const char* what) const;
  void follow_on(std::uint64_t first_index, std::uint64_t lost_before);
  void encode_gap(std::uint64_t first_index, std::uint64_t count);
  unsigned char* reserve_chunk(hxs::ChunkHeader& h);
  void write_out();
  void sync();
  void release() noexcept;
  void abandon() noexcept;

  WriterOptions options_;
  std::string path_;
  int fd_ = -1;
  bool started_ = false;
  bool failed_ = false;
  std::uint64_t next_index_ = 0;
  WriterCounters counters_;
  std::vector<unsigned char> buffer_;
};

}  // namespace helix::io
