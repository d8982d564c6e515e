// PLY header parsing (Turk's PLY description: `ply`, `format`, `comment`, `obj_info`,
// `element`, `property`, `end_header`).
#include <algorithm>
#include <charconv>
#include <optional>

#include "core/error.hpp"
#include "io/cloud/ply_header.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

// Real headers are a few hundred bytes; comments can make them longer, but not this long.
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

std::optional<PlyType> type_from_name(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::int8;
  if (s == "uchar" || s == "uint8") return PlyType::uint8;
  if (s == "short" || s == "int16") return PlyType::int16;
  if (s == "ushort" || s == "uint16") return PlyType::uint16;
  if (s == "int" || s == "int32") return PlyType::int32;
  if (s == "uint" || s == "uint32") return PlyType::uint32;
  if (s == "float" || s == "float32") return PlyType::float32;
  if (s == "double" || s == "float64") return PlyType::float64;
  return std::nullopt;
}

using text::fail_at;
using text::split_blanks;

}  // namespace

std::size_t ply_type_size(PlyType t) {
  switch (t) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 1;
}

const PlyElement* PlyHeader::find(std::string_view element) const {
  for (const auto& e : elements)
    if (e.name == element) return &e;
  return nullptr;
}

PlyHeader parse_ply_header(std::string_view bytes, const std::string& name) {
  PlyHeader h;
  const std::size_t limit = std::min(bytes.size(), kMaxHeaderBytes);
  std::size_t pos = 0;
  std::size_t line_no = 0;
  bool have_format = false;

  while (true) {
    if (pos >= limit) {
      ++line_no;
      fail_at(name, line_no,
              bytes.size() > kMaxHeaderBytes ? "no end_header in the first 1 MiB"
                                             : "file ends before end_header");
    }
    const std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos || nl >= limit) {
      ++line_no;
      fail_at(name, line_no,
              bytes.size() > kMaxHeaderBytes ? "no end_header in the first 1 MiB"
                                             : "file ends before end_header");
    }
    std::string_view line = bytes.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto words = split_blanks(line);

    if (line_no == 1) {
      if (words.size() != 1 || words[0] != "ply")
        fail_at(name, line_no, "not a PLY file: expected 'ply' on the first line");
      continue;
    }
    if (words.empty()) continue;  // tolerated: a blank header line
    const std::string_view key = words[0];
    if (key == "comment" || key == "obj_info") {
      std::string_view rest =
          line.substr(static_cast<std::size_t>(key.data() - line.data()) + key.size());
      while (!rest.empty() && text::is_blank(rest.front())) rest.remove_prefix(1);
      h.comments.push_back((key == "obj_info" ? "obj_info " : "") + std::string(rest));
    } else if (key == "format") {
      if (have_format) fail_at(name, line_no, "a second 'format' line");
      if (words.size() != 3)
        fail_at(name, line_no,
                "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (words[1] == "ascii") {
        h.format = PlyFormat::ascii;
      } else if (words[1] == "binary_little_endian") {
        h.format = PlyFormat::binary_little_endian;
      } else if (words[1] == "binary_big_endian") {
        h.format = PlyFormat::binary_big_endian;
      } else {
        fail_at(name, line_no,
                "unknown format " + text::quoted(words[1]) +
                    ": expected ascii, binary_little_endian or binary_big_endian");
      }
      if (words[2] != "1.0" && words[2] != "1")
        fail_at(name, line_no, "unsupported PLY version " + text::quoted(words[2]) + ": expected 1.0");
      have_format = true;
    } else if (key == "element") {
      if (words.size() != 3) fail_at(name, line_no, "expected 'element NAME COUNT'");
      PlyElement e;
      e.name = std::string(words[1]);
      const char* b = words[2].data();
      const char* end = b + words[2].size();
      const auto [q, ec] = std::from_chars(b, end, e.count);
      if (ec != std::errc() || q != end)
        fail_at(name, line_no,
                "element count " + text::quoted(words[2]) + " is not a non-negative integer");
      for (const auto& other : h.elements)
        if (other.name == e.name) fail_at(name, line_no, "a second element " + text::quoted(words[1]));
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) fail_at(name, line_no, "'property' before any 'element'");
      PlyProperty prop;
      if (words.size() >= 2 && words[1] == "list") {
        if (words.size() != 5)
          fail_at(name, line_no, "expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        const auto ct = type_from_name(words[2]);
        const auto it = type_from_name(words[3]);
        if (!ct) fail_at(name, line_no, "unknown list count type " + text::quoted(words[2]));
        if (!it) fail_at(name, line_no, "unknown list item type " + text::quoted(words[3]));
        if (*ct == PlyType::float32 || *ct == PlyType::float64)
          fail_at(name, line_no,
                  "list count type " + text::quoted(words[2]) + " must be an integer type");
        prop.is_list = true;
        prop.count_type = *ct;
        prop.type = *it;
        prop.name = std::string(words[4]);
      } else {
        if (words.size() != 3) fail_at(name, line_no, "expected 'property TYPE NAME'");
        const auto t = type_from_name(words[1]);
        if (!t) fail_at(name, line_no, "unknown property type " + text::quoted(words[1]));
        prop.type = *t;
        prop.name = std::string(words[2]);
      }
      auto& props = h.elements.back().properties;
      for (const auto& other : props)
        if (other.name == prop.name)
          fail_at(name, line_no,
                  "a second property " + text::quoted(prop.name) + " in element " +
                      text::quoted(h.elements.back().name));
      props.push_back(std::move(prop));
    } else if (key == "end_header") {
      if (words.size() != 1) fail_at(name, line_no, "unexpected text after end_header");
      if (!have_format) fail_at(name, line_no, "no 'format' line before end_header");
      break;
    } else {
      fail_at(name, line_no,
              "unknown header keyword " + text::quoted(key) +
                  ": expected format, comment, obj_info, element, property or end_header");
    }
  }
  h.header_lines = line_no;
  h.body_offset = pos;
  return h;
}

}  // namespace helix::io
