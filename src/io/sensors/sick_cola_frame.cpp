#include "io/sensors/sick_cola_frame.hpp"

#include <algorithm>
#include <array>

namespace helix::sick {

namespace {
constexpr std::array<std::uint8_t, 4> kStx = {0x02, 0x02, 0x02, 0x02};
constexpr std::size_t kHeaderBytes = 8;  // STX + u32 length
}  // namespace

std::uint8_t xor_checksum(std::span<const std::uint8_t> bytes) {
  std::uint8_t x = 0;
  for (const std::uint8_t b : bytes) x ^= b;
  return x;
}

std::vector<std::uint8_t> encode_frame(std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> f(kStx.begin(), kStx.end());
  const auto n = static_cast<std::uint32_t>(payload.size());
  for (int shift = 24; shift >= 0; shift -= 8) f.push_back(static_cast<std::uint8_t>(n >> shift));
  f.insert(f.end(), payload.begin(), payload.end());
  f.push_back(xor_checksum(payload));
  return f;
}

std::vector<std::uint8_t> encode_frame(std::string_view payload) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(payload.data());
  return encode_frame(std::span<const std::uint8_t>(p, payload.size()));
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes) {
  // Compact once the consumed prefix dominates, so a long stream keeps a small buffer.
  if (head_ > 0 && head_ >= buffer_.size() / 2) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

FrameResult FrameDecoder::next() {
  payload_ = {};
  const std::size_t avail = buffer_.size() - head_;
  const std::uint8_t* p = buffer_.data() + head_;
  if (avail < kStx.size()) return FrameResult::need_more;
  if (!std::equal(kStx.begin(), kStx.end(), p)) {
    // Resynchronise on the next STX; what lies before it is no frame.
    const auto* end = p + avail;
    const auto* at = std::search(p + 1, end, kStx.begin(), kStx.end());
    // Keep a possible STX prefix cut off at the end of the buffer.
    std::size_t skip = static_cast<std::size_t>(at - p);
    if (at == end) skip = avail >= 3 ? avail - 3 : 0;
    if (skip == 0) return FrameResult::need_more;
    head_ += skip;
    return FrameResult::bad_start;
  }
  if (avail < kHeaderBytes) return FrameResult::need_more;
  const std::size_t n = (std::size_t{p[4]} << 24) | (std::size_t{p[5]} << 16) |
                        (std::size_t{p[6]} << 8) | std::size_t{p[7]};
  if (n > max_payload_) return FrameResult::too_long;
  if (avail < kHeaderBytes + n + 1) return FrameResult::need_more;
  const std::span<const std::uint8_t> payload(p + kHeaderBytes, n);
  head_ += kHeaderBytes + n + 1;
  if (xor_checksum(payload) != p[kHeaderBytes + n]) return FrameResult::bad_checksum;
  payload_ = payload;
  return FrameResult::frame;
}

}  // namespace helix::sick
