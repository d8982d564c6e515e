#include "io/hxs/hxs_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "io/byte_order.hpp"

namespace helix::io {

namespace {

constexpr const char* kWhere = "recording writer";

std::string errno_text(int err) {
  return std::strerror(err);
}

}  // namespace

RecordingWriter::RecordingWriter(WriterOptions options) : options_(options) {}

RecordingWriter::~RecordingWriter() {
  abandon();
}

void RecordingWriter::abandon() noexcept {
  if (fd_ < 0) return;
  if (!failed_) {
    try {
      write_out();
    } catch (...) {  // must not throw here; the file stays readable to its last whole chunk
    }
  }
  release();
}

RecordingWriter::RecordingWriter(RecordingWriter&& other) noexcept
    : options_(other.options_),
      path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      started_(other.started_),
      failed_(other.failed_),
      next_index_(other.next_index_),
      counters_(other.counters_),
      buffer_(std::move(other.buffer_)) {}

RecordingWriter& RecordingWriter::operator=(RecordingWriter&& other) noexcept {
  if (this != &other) {
    abandon();
    options_ = other.options_;
    path_ = std::move(other.path_);
    fd_ = std::exchange(other.fd_, -1);
    started_ = other.started_;
    failed_ = other.failed_;
    next_index_ = other.next_index_;
    counters_ = other.counters_;
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

void RecordingWriter::open(const std::string& path, const RecordingHeader& header) {
  if (fd_ >= 0) throw Error::usage(kWhere, "already open on " + path_);
  const std::vector<unsigned char> head = hxs::encode_file_header(header);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error::device(path, "cannot create recording: " + errno_text(errno));
  path_ = path;
  fd_ = fd;
  started_ = failed_ = false;
  next_index_ = 0;
  counters_ = {};
  buffer_.clear();
  // Room for the buffer and one largest chunk, so appends rarely reallocate (a hint, so capped).
  buffer_.reserve(std::min<std::size_t>(options_.buffer_bytes, 64u << 20) + hxs::kChunkHeaderBytes +
                  hxs::kMaxChunkSamples * hxs::kSampleRecordBytes);
  buffer_.insert(buffer_.end(), head.begin(), head.end());
  counters_.bytes = head.size();
  write_out();  // a file holding only its header is already a readable, empty recording
}

void RecordingWriter::require_writable(const char* what) const {
  if (fd_ < 0) throw Error::usage(kWhere, std::string(what) + ": no recording is open");
  if (failed_) throw Error::device(path_, std::string(what) + ": an earlier write failed");
}

void RecordingWriter::follow_on(std::uint64_t first_index, std::uint64_t lost_before) {
  if (!started_) {
    if (lost_before > first_index)
      throw Error::usage(kWhere, "first block at stream index " + std::to_string(first_index) +
                                     " cannot follow " + std::to_string(lost_before) +
                                     " lost samples");
    next_index_ = first_index - lost_before;
    started_ = true;
  }
  // A mismatch means the caller's loss accounting is wrong; picking one number would hide it.
  if (first_index < next_index_ || first_index - next_index_ != lost_before)
    throw Error::usage(kWhere, "block at stream index " + std::to_string(first_index) + " with " +
                                   std::to_string(lost_before) +
                                   " lost before it does not follow on from stream index " +
                                   std::to_string(next_index_));
}

unsigned char* RecordingWriter::reserve_chunk(hxs::ChunkHeader& h) {
  const std::size_t at = buffer_.size();
  buffer_.resize(at + hxs::kChunkHeaderBytes + h.payload_bytes);
  return buffer_.data() + at;
}

void RecordingWriter::encode_gap(std::uint64_t first_index, std::uint64_t count) {
  if (count > std::numeric_limits<std::uint64_t>::max() - first_index)
    throw Error::usage(kWhere, "gap of " + std::to_string(count) + " samples overflows the index");
  hxs::ChunkHeader h;
  h.kind = hxs::ChunkKind::gap;
  h.payload_bytes = hxs::kGapPayloadBytes;
  h.first_index = first_index;
  unsigned char* chunk = reserve_chunk(h);
  le::put_u64(chunk + hxs::kChunkHeaderBytes, count);
  hxs::seal_chunk(h, chunk + hxs::kChunkHeaderBytes);
  hxs::encode_chunk_header(h, chunk);
  next_index_ = first_index + count;
  counters_.gaps += 1;
  counters_.lost_samples += count;
  counters_.bytes += hxs::kChunkHeaderBytes + h.payload_bytes;
}

void RecordingWriter::append(std::uint64_t first_index, std::uint64_t lost_before,
                             std::span<const Sample> samples) {
  require_writable("append");
  follow_on(first_index, lost_before);
  if (samples.size() > std::numeric_limits<std::uint64_t>::max() - first_index)
    throw Error::usage(kWhere, "block overflows the stream index");
  if (lost_before > 0) encode_gap(next_index_, lost_before);
  for (std::size_t done = 0; done < samples.size();) {
    const std::size_t n = std::min<std::size_t>(samples.size() - done, hxs::kMaxChunkSamples);
    hxs::ChunkHeader h;
    h.kind = hxs::ChunkKind::samples;
    h.sample_count = static_cast<std::uint32_t>(n);
    h.payload_bytes = static_cast<std::uint32_t>(n * hxs::kSampleRecordBytes);
    h.first_index = next_index_;
    unsigned char* chunk = reserve_chunk(h);
    unsigned char* payload = chunk + hxs::kChunkHeaderBytes;
    for (std::size_t i = 0; i < n; ++i)
      hxs::encode_sample(samples[done + i], payload + i * hxs::kSampleRecordBytes);
    hxs::seal_chunk(h, payload);
    hxs::encode_chunk_header(h, chunk);
    done += n;
    next_index_ += n;
    counters_.samples += n;
    counters_.sample_chunks += 1;
    counters_.bytes += hxs::kChunkHeaderBytes + h.payload_bytes;
  }
  if (buffer_.size() >= options_.buffer_bytes) write_out();
}

void RecordingWriter::append_gap(std::uint64_t first_index, std::uint64_t count) {
  require_writable("append_gap");
  if (!started_) {
    next_index_ = first_index;
    started_ = true;
  }
  if (first_index != next_index_)
    throw Error::usage(kWhere, "gap at stream index " + std::to_string(first_index) +
                                   " does not follow on from stream index " +
                                   std::to_string(next_index_));
  if (count == 0) return;
  encode_gap(first_index, count);
  if (buffer_.size() >= options_.buffer_bytes) write_out();
}

void RecordingWriter::write_out() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ::ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      failed_ = true;
      throw Error::device(path_, "write failed at byte " + std::to_string(counters_.bytes_flushed) +
                                     ": " + errno_text(err) + "; " +
                                     std::to_string(buffer_.size() - done) +
                                     " bytes not written, the recording is readable up to its "
                                     "last complete chunk");
    }
    done += static_cast<std::size_t>(n);
    counters_.bytes_flushed += static_cast<std::uint64_t>(n);
  }
  buffer_.clear();
}

void RecordingWriter::sync() {
  // EINVAL: the file (a pipe, /dev/null) cannot be synced; there is nothing more to make durable.
  if (::fdatasync(fd_) != 0 && errno != EINVAL) {
    failed_ = true;
    throw Error::device(path_, "fdatasync failed: " + errno_text(errno));
  }
}

void RecordingWriter::flush() {
  require_writable("flush");
  write_out();
  if (options_.sync_on_flush) sync();
}

void RecordingWriter::close() {
  if (fd_ < 0) return;
  if (failed_) {
    release();
    throw Error::device(path_, "close: an earlier write failed, no end chunk written");
  }
  hxs::ChunkHeader h;
  h.kind = hxs::ChunkKind::end;
  h.payload_bytes = hxs::kEndPayloadBytes;
  h.first_index = next_index_;
  unsigned char* chunk = reserve_chunk(h);
  hxs::encode_end_totals({counters_.samples, counters_.sample_chunks, counters_.gaps,
                          counters_.lost_samples, next_index_},
                         chunk + hxs::kChunkHeaderBytes);
  hxs::seal_chunk(h, chunk + hxs::kChunkHeaderBytes);
  hxs::encode_chunk_header(h, chunk);
  counters_.bytes += hxs::kChunkHeaderBytes + h.payload_bytes;
  write_out();
  if (options_.sync_on_close) sync();
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0) throw Error::device(path_, "close failed: " + errno_text(errno));
}

void RecordingWriter::release() noexcept {
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
}

}  // namespace helix::io
