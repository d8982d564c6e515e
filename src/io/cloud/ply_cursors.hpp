#pragma once
/// The two ways through a PLY body: binary (either byte order, byte offsets in messages) and
/// ASCII (a token stream, line numbers in messages). Every read is bounds-checked. Internal to
/// helix_io; the element logic in ply_reader.cpp is written once against both.

#include <cstdint>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/cloud/ply_header.hpp"
#include "io/text_scan.hpp"

namespace helix::io::ply {

inline bool is_integer_type(PlyType t) {
  return t != PlyType::float32 && t != PlyType::float64;
}

/// Binary body: values are read at p, every read checked against the end first.
struct BinaryCursor {
  const char* begin;
  const char* p;
  const char* end;
  bool big_endian;
  const std::string& name;

  std::string where(const char* at) const { return name + ": byte " + std::to_string(at - begin); }
  [[noreturn]] void fail(const std::string& what) const { fail_at(p, what); }
  /// Fails naming the offset `at` (where the offending value starts).
  [[noreturn]] void fail_at(const char* at, const std::string& what) const {
    throw Error::input(where(at), what);
  }
  std::size_t remaining() const { return static_cast<std::size_t>(end - p); }

  double scalar(PlyType t) {
    const std::size_t n = ply_type_size(t);
    if (remaining() < n) fail("file ends inside a value (truncated?)");
    double v = 0;
    switch (t) {
      case PlyType::int8:
        v = static_cast<std::int8_t>(*p);
        break;
      case PlyType::uint8:
        v = static_cast<std::uint8_t>(*p);
        break;
      case PlyType::int16:
        v = bin::load<std::int16_t>(p, big_endian);
        break;
      case PlyType::uint16:
        v = bin::load<std::uint16_t>(p, big_endian);
        break;
      case PlyType::int32:
        v = bin::load<std::int32_t>(p, big_endian);
        break;
      case PlyType::uint32:
        v = bin::load<std::uint32_t>(p, big_endian);
        break;
      case PlyType::float32:
        v = static_cast<double>(bin::load<float>(p, big_endian));
        break;
      case PlyType::float64:
        v = bin::load<double>(p, big_endian);
        break;
    }
    p += n;
    return v;
  }
  /// A list count or index (integer types only; checked by the caller).
  std::int64_t integer(PlyType t) { return static_cast<std::int64_t>(scalar(t)); }
  /// At most how many values of type t can still follow.
  std::uint64_t max_values(PlyType t) const { return remaining() / ply_type_size(t); }
  void skip_values(std::uint64_t n, PlyType t) {
    if (n > max_values(t)) fail("file ends inside a list of " + std::to_string(n) + " values");
    p += n * ply_type_size(t);
  }
  /// At most how many elements of at least `min_bytes` each can still follow.
  std::uint64_t capacity(std::size_t min_bytes) const {
    return min_bytes == 0 ? std::numeric_limits<std::uint64_t>::max() : remaining() / min_bytes;
  }
};

/// ASCII body: blank- or newline-separated tokens; line numbers for messages.
struct AsciiCursor {
  const char* p;
  const char* end;
  std::size_t line;
  const std::string& name;

  std::string where() const { return text::where_line(name, line); }
  [[noreturn]] void fail(const std::string& what) const { throw Error::input(where(), what); }
  /// The line of the value just read is still the current line.
  [[noreturn]] void fail_at(const char*, const std::string& what) const { fail(what); }
  std::size_t remaining() const { return static_cast<std::size_t>(end - p); }

  void skip_space() {
    while (p != end && (text::is_blank(*p) || *p == '\n')) {
      if (*p == '\n') ++line;
      ++p;
    }
  }
  double scalar(PlyType t) {
    skip_space();
    if (p == end) fail("file ends before the last element (fewer values than the header says)");
    const char* q = nullptr;
    double v = 0;
    if (t == PlyType::float32) {
      float f = 0;
      q = text::parse_real(p, end, f);
      v = static_cast<double>(f);
    } else if (t == PlyType::float64) {
      q = text::parse_real(p, end, v);
    } else {
      std::int64_t i = 0;
      q = text::parse_integer(p, end, i);
      if (!q) fail("expected an integer, got " + text::quote_token(p, end));
      if (!in_range(i, t)) fail("value " + text::quote_token(p, end) + " does not fit its type");
      v = static_cast<double>(i);
    }
    if (!q) fail("expected a number, got " + text::quote_token(p, end));
    p = q;
    return v;
  }
  std::int64_t integer(PlyType t) { return static_cast<std::int64_t>(scalar(t)); }
  /// Each value takes at least one character and a separator.
  std::uint64_t max_values(PlyType) const { return (remaining() + 1) / 2; }
  void skip_values(std::uint64_t n, PlyType t) {
    if (n > max_values(t)) fail("list of " + std::to_string(n) + " values is longer than the file");
    for (std::uint64_t i = 0; i < n; ++i) scalar(t);
  }
  std::uint64_t capacity(std::size_t min_values) const {
    // Each value takes at least one character and a separator.
    return min_values == 0 ? std::numeric_limits<std::uint64_t>::max()
                           : (remaining() + 1) / (2 * min_values);
  }
  static bool in_range(std::int64_t v, PlyType t) {
    switch (t) {
      case PlyType::int8:
        return v >= -128 && v <= 127;
      case PlyType::uint8:
        return v >= 0 && v <= 255;
      case PlyType::int16:
        return v >= -32768 && v <= 32767;
      case PlyType::uint16:
        return v >= 0 && v <= 65535;
      case PlyType::int32:
        return v >= INT32_MIN && v <= INT32_MAX;
      case PlyType::uint32:
        return v >= 0 && v <= UINT32_MAX;
      default:
        return true;
    }
  }
};

}  // namespace helix::io::ply
