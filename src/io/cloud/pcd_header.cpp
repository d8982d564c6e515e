// PCD header parsing (PCL's "The PCD (Point Cloud Data) file format", v0.7): one keyword a line,
// in any order, '#' comments, the header ends with the DATA line.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/cloud/pcd_reader.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;
constexpr std::size_t kMaxFields = 4096;
constexpr std::size_t kMaxCount = 1 << 20;         // elements of one field
constexpr std::size_t kMaxRecordBytes = 1 << 24;   // bytes of one point
constexpr std::size_t kMaxDimension = 1ull << 40;  // width, height, points

using text::fail_at;
using text::split_blanks;

std::size_t parse_size(std::string_view word, std::size_t max, const std::string& name,
                       std::size_t line, const char* what) {
  std::int64_t v = 0;
  const char* e = word.data() + word.size();
  if (!text::parse_integer(word.data(), e, v) || v < 0 || static_cast<std::uint64_t>(v) > max)
    fail_at(name, line,
            std::string("expected ") + what + " (an integer in 0.." + std::to_string(max) +
                "), got " + text::quoted(word));
  return static_cast<std::size_t>(v);
}

}  // namespace

const PcdField* PcdHeader::find(std::string_view field) const {
  for (const auto& f : fields)
    if (f.name == field) return &f;
  return nullptr;
}

PcdHeader parse_pcd_header(std::string_view bytes, const std::string& name) {
  PcdHeader h;
  const std::size_t limit = std::min(bytes.size(), kMaxHeaderBytes);
  bool have_fields = false, have_size = false, have_type = false, have_width = false,
       have_height = false, have_points = false;
  std::vector<std::string_view> sizes, types, counts;
  std::size_t sizes_line = 0, types_line = 0, counts_line = 0;
  std::size_t pos = 0;
  std::size_t line = 0;
  while (true) {
    if (pos >= limit)
      fail_at(name, line + 1,
              "the header ended without a DATA line (ascii, binary or "
              "binary_compressed)");
    const std::size_t nl = bytes.find('\n', pos);
    const std::size_t stop = nl == std::string_view::npos ? bytes.size() : nl;
    const std::string_view text_line = bytes.substr(pos, stop - pos);
    pos = nl == std::string_view::npos ? bytes.size() : nl + 1;
    ++line;
    const auto words = split_blanks(text_line);
    if (words.empty() || words[0].front() == '#') continue;
    const std::string_view key = words[0];
    const std::vector<std::string_view> args(words.begin() + 1, words.end());
    auto one = [&](const char* what) {
      if (args.size() != 1)
        fail_at(name, line,
                std::string(key) + " takes one value (" + what + "), got " +
                    std::to_string(args.size()));
      return args[0];
    };
    if (key == "VERSION") {
      h.version = std::string(one("the format version"));
    } else if (key == "FIELDS" || key == "COLUMNS") {
      if (args.empty() || args.size() > kMaxFields)
        fail_at(name, line, "FIELDS takes 1.." + std::to_string(kMaxFields) + " names");
      h.fields.clear();
      for (auto a : args) h.fields.push_back({std::string(a)});
      have_fields = true;
    } else if (key == "SIZE") {
      sizes = args, sizes_line = line, have_size = true;
    } else if (key == "TYPE") {
      types = args, types_line = line, have_type = true;
    } else if (key == "COUNT") {
      counts = args, counts_line = line;
    } else if (key == "WIDTH") {
      h.width = parse_size(one("the width"), kMaxDimension, name, line, "WIDTH");
      have_width = true;
    } else if (key == "HEIGHT") {
      h.height = parse_size(one("the height"), kMaxDimension, name, line, "HEIGHT");
      have_height = true;
    } else if (key == "POINTS") {
      h.points = parse_size(one("the point count"), kMaxDimension, name, line, "POINTS");
      have_points = true;
    } else if (key == "VIEWPOINT") {
      if (args.size() != 7) fail_at(name, line, "VIEWPOINT takes 7 numbers (tx ty tz qw qx qy qz)");
      for (std::size_t i = 0; i < 7; ++i) {
        const char* e = args[i].data() + args[i].size();
        if (!text::parse_real(args[i].data(), e, h.viewpoint[i]) || !std::isfinite(h.viewpoint[i]))
          fail_at(name, line, "VIEWPOINT value " + text::quoted(args[i]) + " is not a finite number");
      }
    } else if (key == "DATA") {
      const std::string_view kind = one("ascii, binary or binary_compressed");
      if (kind == "ascii")
        h.data = PcdDataKind::ascii;
      else if (kind == "binary")
        h.data = PcdDataKind::binary;
      else if (kind == "binary_compressed")
        h.data = PcdDataKind::binary_compressed;
      else
        fail_at(name, line, "DATA must be ascii, binary or binary_compressed, got " + text::quoted(kind));
      break;
    } else {
      fail_at(name, line,
              "unknown header keyword " + text::quoted(key) +
                  " (expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, "
                  "VIEWPOINT, POINTS or DATA)");
    }
  }
  h.header_lines = line;
  h.body_offset = pos;

  auto require = [&](bool have, const char* key) {
    if (!have) fail_at(name, line, std::string("the header has no ") + key + " line before DATA");
  };
  require(have_fields, "FIELDS");
  require(have_size, "SIZE");
  require(have_type, "TYPE");
  require(have_width, "WIDTH");
  auto same_length = [&](const std::vector<std::string_view>& v, std::size_t at, const char* key) {
    if (v.size() != h.fields.size())
      fail_at(name, at,
              std::string(key) + " has " + std::to_string(v.size()) + " values for " +
                  std::to_string(h.fields.size()) + " FIELDS");
  };
  same_length(sizes, sizes_line, "SIZE");
  same_length(types, types_line, "TYPE");
  if (counts_line) same_length(counts, counts_line, "COUNT");
  std::size_t offset = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    PcdField& f = h.fields[i];
    f.size = parse_size(sizes[i], 8, name, sizes_line, "a SIZE");
    if (types[i].size() != 1 || (types[i][0] != 'I' && types[i][0] != 'U' && types[i][0] != 'F'))
      fail_at(name, types_line, "TYPE must be I, U or F, got " + text::quoted(types[i]));
    f.type = types[i][0];
    const bool ok_size = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                       : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    if (!ok_size)
      fail_at(name, sizes_line,
              "field '" + f.name + "' of TYPE " + f.type + " cannot have SIZE " +
                  std::to_string(f.size));
    f.count = counts_line ? parse_size(counts[i], kMaxCount, name, counts_line, "a COUNT") : 1;
    if (f.count == 0) fail_at(name, counts_line, "field '" + f.name + "' has COUNT 0");
    f.offset = offset;
    offset += f.size * f.count;
    if (offset > kMaxRecordBytes)
      fail_at(name, sizes_line,
              "a point of more than " + std::to_string(kMaxRecordBytes) + " bytes");
  }
  h.record_bytes = offset;
  if (!have_height) h.height = 1;  // v0.6 and older write no HEIGHT: an unorganized cloud
  if (h.height != 0 && h.width > kMaxDimension / h.height)
    fail_at(name, line, "WIDTH × HEIGHT is too large");
  if (!have_points) h.points = h.width * h.height;
  if (h.points != h.width * h.height)
    fail_at(name, line,
            "POINTS " + std::to_string(h.points) +
                " is not WIDTH × HEIGHT = " + std::to_string(h.width * h.height));
  return h;
}

}  // namespace helix::io
