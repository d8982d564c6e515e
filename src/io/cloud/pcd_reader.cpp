#include "io/cloud/pcd_reader.hpp"

#include <lzf.h>

#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

// LZF's longest back reference turns 3 input bytes into 264 output bytes, so no valid stream
// expands more than this; a larger declared size is refused before anything is allocated.
constexpr std::uint64_t kLzfMaxExpansion = 88;

std::string at_byte(const std::string& name, std::size_t offset) {
  return name + ": byte " + std::to_string(offset);
}

// Stores one parsed ASCII value into the record at p, in the field's binary type.
bool store_ascii(const PcdField& f, const char* s, const char* e, unsigned char* p) {
  if (f.type == 'F') {
    double v = 0;
    if (!text::parse_real(s, e, v)) return false;
    if (f.size == 4)
      le::put_f32(p, static_cast<float>(v));  // "nan" stays NaN
    else
      le::put_f64(p, v);
    return true;
  }
  std::int64_t v = 0;
  if (!text::parse_integer(s, e, v)) {
    // PCL writes a packed rgb(a) stored as U through a float formatter on some versions.
    double d = 0;
    if (!text::parse_real(s, e, d) || !(d == std::floor(d)) || std::abs(d) > 9.2e18) return false;
    v = static_cast<std::int64_t>(d);
  }
  const unsigned bits = static_cast<unsigned>(8 * f.size);
  if (f.type == 'U') {
    if (v < 0 || (bits < 64 && static_cast<std::uint64_t>(v) >> bits)) return false;
  } else if (bits < 64 &&
             (v < -(std::int64_t{1} << (bits - 1)) || v >= (std::int64_t{1} << (bits - 1)))) {
    return false;
  }
  const auto u = static_cast<std::uint64_t>(v);
  for (std::size_t b = 0; b < f.size; ++b) p[b] = static_cast<unsigned char>(u >> (8 * b));
  return true;
}

void read_ascii(std::string_view bytes, const std::string& name, PcdCloud& c) {
  const PcdHeader& h = c.header;
  std::size_t values = 0;
  for (const auto& f : h.fields) values += f.count;
  const char* p = bytes.data() + h.body_offset;
  const char* end = bytes.data() + bytes.size();
  // Each value takes at least one character and one separator.
  if (h.points > 0 && (static_cast<std::size_t>(end - p) + 1) / 2 / values < h.points)
    throw Error::input(at_byte(name, h.body_offset),
                       "POINTS " + std::to_string(h.points) + " of " + std::to_string(values) +
                           " values cannot fit in the " + std::to_string(end - p) + " bytes left");
  c.records.assign(h.points * h.record_bytes, 0);
  std::size_t line = h.header_lines;
  std::size_t point = 0;
  while (p != end) {
    ++line;
    const char* e = text::line_end(p, end);
    const char* q = text::skip_blanks(p, e);
    if (q == e) {  // blank lines are skipped, as PCL does
      p = e == end ? e : e + 1;
      continue;
    }
    if (point == h.points)
      throw Error::input(text::where_line(name, line),
                         "data after the " + std::to_string(h.points) + " points POINTS declares");
    unsigned char* rec = c.records.data() + point * h.record_bytes;
    for (const auto& f : h.fields) {
      for (std::size_t k = 0; k < f.count; ++k) {
        q = text::skip_blanks(q, e);
        const char* t = text::token_end(q, e);
        if (q == e || !store_ascii(f, q, t, rec + f.offset + k * f.size))
          throw Error::input(text::where_line(name, line),
                             "expected a value of field '" + f.name + "' (TYPE " + f.type +
                                 ", SIZE " + std::to_string(f.size) + "), got " +
                                 text::quote_token(q, e) + " (point " + std::to_string(point) +
                                 ")");
        q = t;
      }
    }
    if (text::skip_blanks(q, e) != e)
      throw Error::input(text::where_line(name, line),
                         "more than the " + std::to_string(values) + " values of a point: " +
                             text::quote_token(text::skip_blanks(q, e), e));
    ++point;
    p = e == end ? e : e + 1;
  }
  if (point != h.points)
    throw Error::input(text::where_line(name, line),
                       "the data ends after " + std::to_string(point) + " of the " +
                           std::to_string(h.points) + " points POINTS declares");
}

void read_binary(std::string_view bytes, const std::string& name, PcdCloud& c) {
  const PcdHeader& h = c.header;
  const std::size_t left = bytes.size() - h.body_offset;
  if (h.record_bytes != 0 && left / h.record_bytes < h.points)
    throw Error::input(at_byte(name, h.body_offset),
                       "DATA binary of " + std::to_string(h.points) + " points × " +
                           std::to_string(h.record_bytes) + " bytes needs more than the " +
                           std::to_string(left) + " bytes left");
  const char* p = bytes.data() + h.body_offset;
  c.records.assign(p, p + h.points * h.record_bytes);
}

// binary_compressed: u32 compressed size, u32 uncompressed size, then LZF data that inflates to
// the fields one after another (all points' x, then all y, ...), each field a block.
void read_compressed(std::string_view bytes, const std::string& name, PcdCloud& c) {
  const PcdHeader& h = c.header;
  const std::size_t at = h.body_offset;
  if (bytes.size() - at < 8)
    throw Error::input(at_byte(name, at), "DATA binary_compressed needs its two 4-byte sizes");
  const auto* u = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t packed = le::get_u32(u + at);
  const std::uint32_t unpacked = le::get_u32(u + at + 4);
  if (packed > bytes.size() - at - 8)
    throw Error::input(at_byte(name, at),
                       "compressed size " + std::to_string(packed) + " is more than the " +
                           std::to_string(bytes.size() - at - 8) + " bytes left");
  const std::uint64_t expected = std::uint64_t{h.points} * h.record_bytes;
  if (unpacked != expected)
    throw Error::input(at_byte(name, at + 4),
                       "uncompressed size " + std::to_string(unpacked) + " is not POINTS × " +
                           std::to_string(h.record_bytes) + " bytes = " + std::to_string(expected));
  if (expected == 0) return;
  if (expected > std::uint64_t{packed} * kLzfMaxExpansion)
    throw Error::input(at_byte(name, at), "compressed size " + std::to_string(packed) +
                                              " cannot inflate to " + std::to_string(expected) +
                                              " bytes (LZF expands at most 88 times)");
  LargeVector<unsigned char> soa(expected);
  const unsigned got = lzf_decompress(u + at + 8, packed, soa.data(), unpacked);
  if (got != unpacked)
    throw Error::input(at_byte(name, at + 8), "the LZF data is damaged (inflated to " +
                                                  std::to_string(got) + " of " +
                                                  std::to_string(unpacked) + " bytes)");
  c.records.resize(expected);
  std::size_t block = 0;
  for (const auto& f : h.fields) {
    const std::size_t fb = f.size * f.count;
    const unsigned char* src = soa.data() + block;
    unsigned char* dst = c.records.data() + f.offset;
    for (std::size_t i = 0; i < h.points; ++i, src += fb, dst += h.record_bytes)
      std::memcpy(dst, src, fb);
    block += fb * h.points;
  }
}

}  // namespace

double PcdCloud::value(std::size_t i, const PcdField& f, std::size_t element) const {
  const unsigned char* p = records.data() + i * header.record_bytes + f.offset + element * f.size;
  switch (f.type) {
    case 'F':
      return f.size == 4 ? static_cast<double>(le::get_f32(p)) : le::get_f64(p);
    case 'U':
      switch (f.size) {
        case 1:
          return p[0];
        case 2:
          return le::get_u16(p);
        case 4:
          return le::get_u32(p);
        default:
          return static_cast<double>(le::get_u64(p));
      }
    default:
      switch (f.size) {
        case 1:
          return static_cast<std::int8_t>(p[0]);
        case 2:
          return static_cast<std::int16_t>(le::get_u16(p));
        case 4:
          return static_cast<std::int32_t>(le::get_u32(p));
        default:
          return static_cast<double>(static_cast<std::int64_t>(le::get_u64(p)));
      }
  }
}

std::uint32_t PcdCloud::bits32(std::size_t i, const PcdField& f) const {
  return le::get_u32(records.data() + i * header.record_bytes + f.offset);
}

PcdCloud read_pcd_bytes(std::string_view bytes, const std::string& name) {
  PcdCloud c;
  c.header = parse_pcd_header(bytes, name);
  switch (c.header.data) {
    case PcdDataKind::ascii:
      read_ascii(bytes, name, c);
      break;
    case PcdDataKind::binary:
      read_binary(bytes, name, c);
      break;
    case PcdDataKind::binary_compressed:
      read_compressed(bytes, name, c);
      break;
  }
  return c;
}

PcdCloud read_pcd(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_pcd_bytes(std::string_view(bytes.data(), bytes.size()), path);
}

}  // namespace helix::io
