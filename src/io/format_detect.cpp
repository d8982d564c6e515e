#include "io/format_detect.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/hxs/hxs_format.hpp"
#include "io/sensors/organized_scan.hpp"

namespace helix::io {

namespace {

bool is_numeric_token(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  return ec == std::errc() && end == t.data() + t.size();
}

/// Number of whitespace-separated tokens if every one is a number, else 0.
std::size_t numeric_columns(std::string_view line) {
  std::size_t columns = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (!is_numeric_token(line.substr(i, j - i))) return 0;
    ++columns;
    i = j;
  }
  return columns;
}

bool is_binary(unsigned char c) {
  return c == 0 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') ||
         c == 0x7f;
}

/// The thesis' acquisition text: header lines and blank lines, then rows of range mm, RawE1,
/// E2 angle °, amplitude and an optional temperature (SPEC §7).
bool looks_like_thesis_text(std::string_view text, bool whole) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte-order mark
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) {
      if (!whole) return false;  // the line goes on past what was read
      nl = text.size();
    }
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    if (std::any_of(line.begin(), line.end(),
                    [](char c) { return is_binary(static_cast<unsigned char>(c)); }))
      return false;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t' ||
                             line.back() == '\f' || line.back() == '\v'))
      line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank
    const std::size_t columns = numeric_columns(line);
    if (columns == 0) continue;  // a header line
    return columns == 4 || columns == 5;
  }
  return false;
}

}  // namespace

const char* to_string(FileFormat format) {
  switch (format) {
    case FileFormat::hxs:
      return "hxs";
    case FileFormat::thesis_text:
      return "thesis_text";
    case FileFormat::ply:
      return "ply";
    case FileFormat::organized:
      return "organized";
    case FileFormat::unknown:
      return "unknown";
  }
  return "unknown";
}

FileFormat detect_format_bytes(std::span<const std::byte> head) {
  const bool whole = head.size() < kDetectBytes;
  head = head.first(std::min(head.size(), kDetectBytes));
  const std::string_view text(reinterpret_cast<const char*>(head.data()), head.size());
  // The first four magic bytes suffice, so a recording whose CR LF was mangled still goes to the
  // .hxs reader, which then says what is wrong.
  const std::string_view magic(reinterpret_cast<const char*>(hxs::kMagic.data()), 4);
  if (text.starts_with(magic)) return FileFormat::hxs;
  if (text.starts_with("ply\n") || text.starts_with("ply\r\n")) return FileFormat::ply;
  // Before the thesis text: an ASCII PCD of four fields or a .3d with reflectances is also
  // header lines followed by rows of four numbers.
  if (detect_organized_format_bytes(text) != OrganizedFormat::unknown) return FileFormat::organized;
  if (looks_like_thesis_text(text, whole)) return FileFormat::thesis_text;
  return FileFormat::unknown;
}

FileFormat detect_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::input(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<char> head(kDetectBytes);
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (in.bad()) throw Error::input(path, "read failed");
  head.resize(static_cast<std::size_t>(in.gcount()));
  return detect_format_bytes(std::as_bytes(std::span(head)));
}

}  // namespace helix::io
