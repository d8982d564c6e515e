#pragma once
/// Explicit byte-order loads and stores for every binary reader and writer (no struct memcpy, no
/// padding): fixed little-endian put/get for .hxs, either byte order for PLY/PCD.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

namespace helix::io::le {

// On a little-endian host the memcpy is the whole conversion (one mov); elsewhere the shifts are.
template <class T>
inline void put(unsigned char* p, T v) {
  static_assert(std::is_unsigned_v<T>);
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &v, sizeof v);
  } else {
    for (std::size_t i = 0; i < sizeof v; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
  }
}

template <class T>
inline T get(const unsigned char* p) {
  static_assert(std::is_unsigned_v<T>);
  T v = 0;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&v, p, sizeof v);
  } else {
    for (std::size_t i = 0; i < sizeof v; ++i) v = static_cast<T>(v | (T{p[i]} << (8 * i)));
  }
  return v;
}

inline void put_u16(unsigned char* p, std::uint16_t v) {
  put(p, v);
}
inline void put_u32(unsigned char* p, std::uint32_t v) {
  put(p, v);
}
inline void put_u64(unsigned char* p, std::uint64_t v) {
  put(p, v);
}
inline void put_f32(unsigned char* p, float v) {
  put(p, std::bit_cast<std::uint32_t>(v));
}
inline void put_f64(unsigned char* p, double v) {
  put(p, std::bit_cast<std::uint64_t>(v));
}

inline std::uint16_t get_u16(const unsigned char* p) {
  return get<std::uint16_t>(p);
}
inline std::uint32_t get_u32(const unsigned char* p) {
  return get<std::uint32_t>(p);
}
inline std::uint64_t get_u64(const unsigned char* p) {
  return get<std::uint64_t>(p);
}
inline float get_f32(const unsigned char* p) {
  return std::bit_cast<float>(get_u32(p));
}
inline double get_f64(const unsigned char* p) {
  return std::bit_cast<double>(get_u64(p));
}

}  // namespace helix::io::le

// Either byte order, for formats that declare theirs (PLY's binary_big_endian).
namespace helix::io::bin {

template <class T>
T byte_swap(T v) {
  static_assert(std::is_trivially_copyable_v<T>);
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  std::memcpy(&v, b, sizeof(T));
  return v;
}

/// Stores v little-endian at p (no alignment needed); returns the byte after it.
template <class T>
char* put_le(char* p, T v) {
  if constexpr (std::endian::native == std::endian::big) v = byte_swap(v);
  std::memcpy(p, &v, sizeof(T));
  return p + sizeof(T);
}

/// Appends v in little-endian byte order.
template <class T>
void append_le(std::string& out, T v) {
  char b[sizeof(T)];
  put_le(b, v);
  out.append(b, sizeof(T));
}

/// Reads a T stored in the given byte order at p (no alignment needed).
template <class T>
T load(const char* p, bool big_endian) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) v = byte_swap(v);
  return v;
}

}  // namespace helix::io::bin
