#pragma once
/// Building blocks of the hand-written text scanners (thesis text, preprocessed text, ASCII PLY):
/// pointer-based, no iostreams, no per-line allocation. Internal to helix_io.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/error.hpp"

namespace helix::io::text {

/// Column separators and trailing blanks. '\r' counts as a blank so CRLF files need no special
/// case.
inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

/// A number may start with a digit, a sign or a decimal point (".5").
inline bool can_start_number(char c) {
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

/// A token ends at a blank, at the end of the line or at the end of the buffer.
inline bool at_separator(const char* p, const char* end) {
  return p == end || is_blank(*p) || *p == '\n';
}

inline const char* skip_blanks(const char* p, const char* end) {
  while (p != end && is_blank(*p)) ++p;
  return p;
}

/// The '\n' ending the line at p, or end.
inline const char* line_end(const char* p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  return nl ? static_cast<const char*>(nl) : end;
}

/// Lines in the text (a last line without '\n' counts).
inline std::size_t count_lines(std::string_view text) {
  std::size_t n = 0;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    ++n;
    p = line_end(p, end);
    if (p != end) ++p;
  }
  return n;
}

/// The end of the token starting at p (first blank, '\n' or end).
inline const char* token_end(const char* p, const char* end) {
  while (p != end && !is_blank(*p) && *p != '\n') ++p;
  return p;
}

/// `from_chars` takes no leading '+'; accept one when a digit or '.' follows it.
inline const char* skip_plus(const char* p, const char* end) {
  if (p != end && *p == '+' && p + 1 != end && (p[1] == '.' || (p[1] >= '0' && p[1] <= '9')))
    return p + 1;
  return p;
}

/// Parses a real number that must end at a separator; nullptr when the token is not one.
/// Non-finite results ("inf", "nan", overflow) are returned as parsed; callers check them.
inline const char* parse_real(const char* p, const char* end, double& value) {
  p = skip_plus(p, end);
  const auto [q, ec] = std::from_chars(p, end, value);
  if (ec == std::errc::result_out_of_range) {
    value = HUGE_VAL;  // "1e999": reported by the caller as not finite
    return at_separator(q, end) ? q : nullptr;
  }
  if (ec != std::errc() || !at_separator(q, end)) return nullptr;
  return q;
}

/// As parse_real, into a float (so a float written shortest round-trips bit for bit).
inline const char* parse_real(const char* p, const char* end, float& value) {
  p = skip_plus(p, end);
  const auto [q, ec] = std::from_chars(p, end, value);
  if (ec == std::errc::result_out_of_range) {
    value = HUGE_VALF;
    return at_separator(q, end) ? q : nullptr;
  }
  if (ec != std::errc() || !at_separator(q, end)) return nullptr;
  return q;
}

/// Parses a decimal integer that must end at a separator; nullptr when the token is not one
/// (a fraction, an exponent, letters). One beyond 64 bits saturates, so that the caller's range
/// check reports it.
inline const char* parse_integer(const char* p, const char* end, std::int64_t& value) {
  p = skip_plus(p, end);
  const auto [q, ec] = std::from_chars(p, end, value);
  if (ec == std::errc::result_out_of_range) {
    value = *p == '-' ? INT64_MIN : INT64_MAX;
    return at_separator(q, end) ? q : nullptr;
  }
  if (ec != std::errc() || !at_separator(q, end)) return nullptr;
  return q;
}

/// The token at p, quoted and made printable for an error message (at most 40 characters).
std::string quote_token(const char* p, const char* end);

/// Number of blank-separated tokens between p and the end of its line.
int count_tokens(const char* p, const char* end);

/// "name:line", the `where` of an Error about a text line.
inline std::string where_line(const std::string& name, std::size_t line) {
  return name + ":" + std::to_string(line);
}

/// Throws the input error "name:line: what".
[[noreturn]] inline void fail_at(const std::string& name, std::size_t line,
                                 const std::string& what) {
  throw Error::input(where_line(name, line), what);
}

/// The blank-separated words of a header line (PLY, PCD).
inline std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j])) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

/// `quote_token` of a whole word.
inline std::string quoted(std::string_view s) {
  return quote_token(s.data(), s.data() + s.size());
}

/// Appends `value` formatted by to_chars: fixed decimals, significant digits (%g-like), the
/// shortest text that reads back to the same float, or an integer.
inline void append_fixed(std::string& out, double value, int decimals) {
  char buf[400];  // fixed notation of the largest double with 3 decimals fits
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, decimals);
  out.append(buf, r.ptr);
}
inline void append_general(std::string& out, double value, int significant_digits) {
  char buf[64];
  const auto r =
      std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, significant_digits);
  out.append(buf, r.ptr);
}
inline void append_shortest(std::string& out, float value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}
inline void append_integer(std::string& out, std::int64_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, r.ptr);
}

}  // namespace helix::io::text
