#include "io/sensors/sick_scan_telegram.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string_view>

namespace helix::sick {

namespace {

constexpr std::string_view kCommand = "sSN LMDscandata ";

/// Big-endian reads that fail softly at the end of the payload.
class Cursor {
 public:
  explicit Cursor(std::span<const std::uint8_t> b) : b_(b) {}
  bool ok() const { return ok_; }
  std::size_t pos() const { return pos_; }
  bool skip(std::size_t n) {
    if (!ok_ || b_.size() - pos_ < n) return ok_ = false;
    pos_ += n;
    return true;
  }
  std::uint32_t u(std::size_t n) {  // n = 1, 2 or 4 bytes
    if (!ok_ || b_.size() - pos_ < n) {
      ok_ = false;
      return 0;
    }
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | b_[pos_ + i];
    pos_ += n;
    return v;
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(u(2)); }
  std::uint32_t u32() { return u(4); }
  float f32() { return std::bit_cast<float>(u32()); }
  std::string text(std::size_t n) {
    if (!skip(n)) return {};
    return std::string(reinterpret_cast<const char*>(b_.data() + pos_ - n), n);
  }
  std::span<const std::uint8_t> bytes(std::size_t n) {
    if (!skip(n)) return {};
    return b_.subspan(pos_ - n, n);
  }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

bool read_channels(Cursor& c, int bits, std::vector<ScanChannel>& out, std::string& why) {
  const std::uint16_t n = c.u16();
  if (!c.ok()) {
    why = "telegram ends before its " + std::to_string(bits) + "-bit channel count";
    return false;
  }
  out.resize(n);
  for (ScanChannel& ch : out) {
    ch.name = c.text(5);
    ch.bits = bits;
    ch.scale = c.f32();
    ch.offset = c.f32();
    ch.start_angle_1e4_deg = static_cast<std::int32_t>(c.u32());
    ch.step_1e4_deg = c.u16();
    const std::uint16_t count = c.u16();
    const auto raw = c.bytes(std::size_t{count} * static_cast<std::size_t>(bits / 8));
    if (!c.ok()) {
      why = "telegram ends inside channel " + (ch.name.empty() ? "?" : ch.name) + " (" +
            std::to_string(count) + " values announced)";
      return false;
    }
    ch.values.resize(count);
    if (bits == 16) {
      for (std::size_t i = 0; i < count; ++i)
        ch.values[i] = static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]);
    } else {
      std::copy(raw.begin(), raw.end(), ch.values.begin());
    }
  }
  return true;
}

}  // namespace

const ScanChannel* ScanTelegram::channel(const std::string& name) const {
  for (const auto* list : {&channels16, &channels8})
    for (const ScanChannel& c : *list)
      if (c.name == name) return &c;
  return nullptr;
}

bool is_scan_telegram(std::span<const std::uint8_t> payload) {
  return payload.size() >= kCommand.size() &&
         std::memcmp(payload.data(), kCommand.data(), kCommand.size()) == 0;
}

bool decode_scan_telegram(std::span<const std::uint8_t> payload, ScanTelegram& t,
                          std::string& why) {
  if (!is_scan_telegram(payload)) {
    why = "not an sSN LMDscandata telegram";
    return false;
  }
  Cursor c(payload.subspan(kCommand.size()));
  t.version = c.u16();
  t.device_number = c.u16();
  t.serial_number = c.u32();
  t.device_status = c.u16();
  t.telegram_counter = c.u16();
  t.scan_counter = c.u16();
  t.time_since_startup_us = c.u32();
  t.time_of_transmission_us = c.u32();
  c.skip(2 + 2 + 2);  // input status, output status, reserved layer angle
  t.scan_frequency_1e2_hz = c.u32();
  t.measurement_frequency_1e2_hz = c.u32();
  const std::uint16_t encoders = c.u16();
  c.skip(std::size_t{encoders} * 6);  // u32 position, u16 speed each
  if (!c.ok()) {
    why = "telegram ends inside its header (" + std::to_string(payload.size()) + " bytes)";
    return false;
  }
  if (!read_channels(c, 16, t.channels16, why) || !read_channels(c, 8, t.channels8, why))
    return false;
  // Position, name, comment, time and event blocks follow; nothing of them is needed here.
  return true;
}

}  // namespace helix::sick
