#pragma once
/// A string buffer that the writers fill and hand to an ostream in 1 MiB blocks (no per-value
/// stream calls). Internal to helix_io.

#include <cerrno>
#include <cstring>
#include <ostream>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace helix::io {

class ChunkedOut {
 public:
  static constexpr std::size_t kBlockBytes = 1 << 20;

  ChunkedOut(std::ostream& out, std::string name) : out_(out), name_(std::move(name)) {
    buf_.reserve(kBlockBytes + 4096);
  }
  std::string& buf() { return buf_; }
  /// Call after each record: writes the block once it is full.
  void maybe_flush() {
    if (buf_.size() >= kBlockBytes) write_block();
  }
  /// Writes what the buffer holds, then `bytes` straight from the caller's memory (a large
  /// block need not be copied into the buffer first).
  void write_through(std::string_view bytes) {
    write_block();
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  /// Writes what is left; throws Error::device naming the output when the stream failed.
  void finish() {
    write_block();
    if (!out_) throw Error::device(name_, std::string("write failed: ") + std::strerror(errno));
  }

 private:
  void write_block() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }
  std::ostream& out_;
  std::string name_;
  std::string buf_;
};

}  // namespace helix::io
