#pragma once
/// CoLa-B framing (SICK's binary command language over TCP): STX 02 02 02 02, the payload length
/// as u32 big-endian, the payload, and one checksum byte = XOR of every payload byte. The decoder
/// is fed whatever the socket returned and cuts whole frames out of it; it never throws.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace helix::sick {

/// A payload framed for sending.
std::vector<std::uint8_t> encode_frame(std::span<const std::uint8_t> payload);
std::vector<std::uint8_t> encode_frame(std::string_view payload);

/// XOR of the bytes: CoLa-B's checksum.
std::uint8_t xor_checksum(std::span<const std::uint8_t> bytes);

enum class FrameResult {
  frame,          ///< a whole frame: payload() holds it until the next call
  need_more,      ///< not yet a whole frame
  bad_checksum,   ///< a whole frame whose checksum does not match; it is skipped
  bad_start,      ///< bytes before an STX that are no frame; they are skipped
  too_long,       ///< a length above the limit: the stream cannot be trusted any more
};

class FrameDecoder {
 public:
  /// Frames longer than `max_payload_bytes` are refused (a scan telegram is a few KB).
  explicit FrameDecoder(std::size_t max_payload_bytes = 1u << 20)
      : max_payload_(max_payload_bytes) {}

  void feed(std::span<const std::uint8_t> bytes);
  /// The next frame out of what was fed.
  FrameResult next();
  std::span<const std::uint8_t> payload() const { return payload_; }
  /// Bytes fed but not yet cut into frames (a truncated frame at the end of a stream).
  std::size_t pending_bytes() const { return buffer_.size() - head_; }

 private:
  std::size_t max_payload_;
  std::vector<std::uint8_t> buffer_;
  std::size_t head_ = 0;  ///< start of the unread bytes in buffer_
  std::span<const std::uint8_t> payload_;
};

}  // namespace helix::sick
