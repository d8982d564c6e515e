#include "io/sensors/sick_csv_reader.hpp"

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "core/angles.hpp"
#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

constexpr std::int64_t kMaxBeams = 100'000;

// One ';'-separated line.
struct Fields {
  const char* p;
  const char* end;  // the line's end
  std::size_t index = 0;

  // The next field [s, e), or false at the end of the line.
  bool next(const char*& s, const char*& e) {
    if (p == nullptr) return false;
    s = p;
    const void* semi = std::memchr(p, ';', static_cast<std::size_t>(end - p));
    e = semi ? static_cast<const char*>(semi) : end;
    p = semi ? e + 1 : nullptr;
    ++index;
    return true;
  }
};

// Trims blanks (and the '\r' of CRLF) around a field.
void trim(const char*& s, const char*& e) {
  s = text::skip_blanks(s, e);
  while (e > s && text::is_blank(e[-1])) --e;
}

struct Header {
  std::int64_t n = 0;
  double start_deg = 0, step_deg = 0;
};

[[noreturn]] void fail_field(const std::string& name, std::size_t line, std::size_t field,
                             const std::string& expected, const char* s, const char* e) {
  throw Error::input(text::where_line(name, line),
                     "field " + std::to_string(field) + ": expected " + expected + ", got " +
                         (s == e ? std::string("nothing") : text::quote_token(s, e)));
}

// `what()` names the field; it is called only to build an error message (not per value).
template <class What>
std::int64_t integer_field(Fields& f, const std::string& name, std::size_t line, std::int64_t lo,
                           std::int64_t hi, const What& what) {
  const char *s = nullptr, *e = nullptr;
  if (!f.next(s, e)) fail_field(name, line, f.index + 1, what(), f.end, f.end);
  trim(s, e);
  std::int64_t v = 0;
  if (s == e || !text::parse_integer(s, e, v) || v < lo || v > hi)
    fail_field(name, line, f.index,
               what() + " (an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ")",
               s, e);
  return v;
}

auto named(const char* what) {
  return [what] { return std::string(what); };
}

double real_field(Fields& f, const std::string& name, std::size_t line, const std::string& what) {
  const char *s = nullptr, *e = nullptr;
  if (!f.next(s, e)) fail_field(name, line, f.index + 1, what, f.end, f.end);
  trim(s, e);
  double v = 0;
  if (s == e || !text::parse_real(s, e, v) || !std::isfinite(v) || std::abs(v) > 3600.0)
    fail_field(name, line, f.index, what + " (a number of degrees)", s, e);
  return v;
}

Header parse_header(Fields& f, const std::string& name, std::size_t line) {
  integer_field(f, name, line, 0, INT64_MAX, named("the scan counter"));
  integer_field(f, name, line, 0, INT64_MAX, named("the device time (µs)"));
  Header h;
  h.start_deg = real_field(f, name, line, "the start angle");
  h.step_deg = real_field(f, name, line, "the angle step");
  h.n = integer_field(f, name, line, 1, kMaxBeams, named("the beam count n"));
  return h;
}

bool comment_or_blank(const char* p, const char* e) {
  p = text::skip_blanks(p, e);
  return p == e || *p == '#';
}

}  // namespace

bool looks_like_sick_csv(std::string_view head) {
  const char* p = head.data();
  const char* end = p + head.size();
  std::size_t line = 0;
  while (p != end) {
    ++line;
    const char* e = text::line_end(p, end);
    if (!comment_or_blank(p, e)) {
      try {
        Fields f{p, e};
        const Header h = parse_header(f, "", line);
        std::size_t fields = 5;
        const char *s = nullptr, *t = nullptr;
        while (f.next(s, t)) ++fields;
        return fields == 5 + 2 * static_cast<std::size_t>(h.n);
      } catch (const Error&) {
        return false;
      }
    }
    p = e == end ? e : e + 1;
  }
  return false;
}

Grid read_sick_csv_bytes(std::string_view bytes, const std::string& name) {
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  std::vector<std::uint16_t> ranges_mm, rssi;
  Header first;
  std::size_t rows = 0;
  std::size_t line = 0;
  std::size_t first_line = 0;
  while (p != end) {
    ++line;
    const char* e = text::line_end(p, end);
    const char* next = e == end ? e : e + 1;
    if (comment_or_blank(p, e)) {
      p = next;
      continue;
    }
    Fields f{p, e};
    const Header h = parse_header(f, name, line);
    if (rows == 0) {
      first = h;
      first_line = line;
    } else if (h.n != first.n || h.start_deg != first.start_deg || h.step_deg != first.step_deg) {
      throw Error::input(text::where_line(name, line),
                         "scan geometry (n, start, step) differs from the first scan's on line " +
                             std::to_string(first_line) + ": an organized grid needs one geometry");
    }
    const auto n = static_cast<std::size_t>(h.n);
    for (std::size_t j = 0; j < n; ++j)
      ranges_mm.push_back(static_cast<std::uint16_t>(integer_field(f, name, line, 0, 65535, [&] {
        return "range " + std::to_string(j + 1) + " of " + std::to_string(n) + " (mm)";
      })));
    for (std::size_t j = 0; j < n; ++j)
      rssi.push_back(static_cast<std::uint16_t>(integer_field(f, name, line, 0, 65535, [&] {
        return "RSSI " + std::to_string(j + 1) + " of " + std::to_string(n);
      })));
    const char *s = nullptr, *t = nullptr;
    if (f.next(s, t))
      throw Error::input(text::where_line(name, line),
                         "more than the 5 + 2 × " + std::to_string(n) + " fields of a scan");
    ++rows;
    p = next;
  }
  if (rows == 0) throw Error::input(name, "no scan lines (only comments or nothing)");

  const auto cols = static_cast<std::size_t>(first.n);
  Grid g(rows, cols, /*helix=*/false);
  g.set_col_step_rad(std::abs(first.step_deg) * kDegToRad);
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto amplitude = g.add<float>(channel::kAmplitude, 0.0f);
  auto q1 = g.add<double>(channel::kQ1Rad, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0);
  g.add<double>(channel::kYM, 0.0);  // the scan plane is our horizontal plane y = 0
  auto z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::vector<double> cos_q1(cols), sin_q1(cols), angle(cols);
  for (std::size_t j = 0; j < cols; ++j) {
    // SICK: 90° straight ahead, angles growing to the left (ROS angle = SICK − 90°, counter-
    // clockwise from x forward). Ours: Q1 from x (forward) towards z (right), so Q1 = 90° − SICK.
    angle[j] = (90.0 - (first.start_deg + static_cast<double>(j) * first.step_deg)) * kDegToRad;
    cos_q1[j] = std::cos(angle[j]);
    sin_q1[j] = std::sin(angle[j]);
  }
  for (std::size_t k = 0; k < g.size(); ++k) {
    const std::size_t j = k % cols;
    q1[k] = angle[j];
    if (ranges_mm[k] == 0) continue;  // no echo
    const double r = ranges_mm[k] * 1e-3;
    range[k] = r;
    amplitude[k] = static_cast<float>(rssi[k]) / 257.0f;  // 65535 → 255
    x[k] = r * cos_q1[j];
    z[k] = r * sin_q1[j];
    valid[k] = 1;
  }
  return g;
}

Grid read_sick_csv(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_sick_csv_bytes(std::string_view(bytes.data(), bytes.size()), path);
}

}  // namespace helix::io
