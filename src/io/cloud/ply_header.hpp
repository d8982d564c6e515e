#pragma once
/// The header of a PLY file (Turk's PLY description): its format, elements and their typed
/// properties, as ply_header.cpp parses it and the cursors of ply_cursors.hpp read values by.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace helix::io {

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

/// The scalar types of PLY; the old names (char, uchar, short, ushort, int, uint, float, double)
/// are aliases of these.
enum class PlyType : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

/// Bytes of one value of the type in a binary PLY.
std::size_t ply_type_size(PlyType t);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  ///< the scalar's type, or a list's item type
  bool is_list = false;
  PlyType count_type = PlyType::uint8;  ///< lists only
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<std::string> comments;  ///< `comment` lines (and `obj_info` lines, prefixed)
  std::vector<PlyElement> elements;
  std::size_t header_lines = 0;
  std::size_t body_offset = 0;  ///< byte offset of the first byte after end_header's newline

  const PlyElement* find(std::string_view element) const;
};

/// Parses the header only. Throws Error::input naming "file:line".
PlyHeader parse_ply_header(std::string_view bytes, const std::string& name);

}  // namespace helix::io
