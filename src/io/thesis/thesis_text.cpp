#include "io/thesis/thesis_text.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"
#include "io/thesis/table_lines.hpp"

namespace helix::io {

using namespace text;

std::string_view column_name(ThesisColumn c) {
  switch (c) {
    case ThesisColumn::range_mm:
      return "range_mm";
    case ThesisColumn::raw_e1:
      return "RawE1";
    case ThesisColumn::e2_deg:
      return "E2_deg";
    case ThesisColumn::amplitude:
      return "amplitude";
    case ThesisColumn::temperature_c:
      return "temperature_c";
  }
  return "?";
}

namespace {

// The sensor's internal temperature (appendix A) is about 15–45 °C; anything far outside is a
// misread column, not a temperature.
constexpr double kTemperatureMinC = -50.0;
constexpr double kTemperatureMaxC = 150.0;

struct Layout {
  std::array<ThesisColumn, 5> cols{ThesisColumn::range_mm, ThesisColumn::raw_e1,
                                   ThesisColumn::e2_deg, ThesisColumn::amplitude,
                                   ThesisColumn::temperature_c};
  int named = 0;  // columns a header line named (0: default order)
};

std::string describe(const Layout& layout) {
  std::string s;
  for (std::size_t i = 0; i < 4; ++i) {
    s += column_name(layout.cols[i]);
    s += ' ';
  }
  s += '[';
  s += column_name(layout.cols[4]);
  s += ']';
  return s;
}

/// The column a header cell names, if it names exactly one ("Range (mm)", "RawE1", "E2 angle",
/// "Q ₂ (angle)", "amplitude", "temperature_c").
std::optional<ThesisColumn> cell_column(std::string_view cell) {
  std::string low(cell);
  for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto has = [&](std::string_view k) { return low.find(k) != std::string::npos; };
  std::optional<ThesisColumn> found;
  int kinds = 0;
  auto mark = [&](bool hit, ThesisColumn c) {
    if (hit) ++kinds, found = c;
  };
  mark(has("range"), ThesisColumn::range_mm);
  mark(has("e1"), ThesisColumn::raw_e1);
  mark(has("e2") || has("q2") || has("q\xe2\x82\x82") || has("q \xe2\x82\x82") || has("angle"),
       ThesisColumn::e2_deg);
  mark(has("ampl"), ThesisColumn::amplitude);
  mark(has("temp"), ThesisColumn::temperature_c);
  return kinds == 1 ? found : std::nullopt;
}

/// A header line naming the columns: split at tabs when it has any (the thesis' tables are
/// tab-separated), else at blanks; 4 or 5 cells that each name one distinct column, the four
/// required ones all present.
std::optional<Layout> names_line(std::string_view line) {
  const bool tabs = line.find('\t') != std::string_view::npos;
  Layout layout;
  int n = 0;
  bool seen[5] = {};
  std::size_t i = 0;
  while (i < line.size()) {
    auto is_sep = [&](char c) { return tabs ? c == '\t' : is_blank(c); };
    while (i < line.size() && is_sep(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_sep(line[j])) ++j;
    std::string_view cell = line.substr(i, j - i);
    while (!cell.empty() && is_blank(cell.back())) cell.remove_suffix(1);
    while (!cell.empty() && is_blank(cell.front())) cell.remove_prefix(1);
    i = j;
    if (cell.empty()) continue;
    const auto col = cell_column(cell);
    if (!col || n == 5 || seen[static_cast<int>(*col)]) return std::nullopt;
    seen[static_cast<int>(*col)] = true;
    layout.cols[static_cast<std::size_t>(n++)] = *col;
  }
  if (n < 4 || !seen[0] || !seen[1] || !seen[2] || !seen[3]) return std::nullopt;
  if (n == 4) layout.cols[4] = ThesisColumn::temperature_c;
  layout.named = n;
  return layout;
}

/// The token at p, sanitised, without quotes (for "RawE1 7000 outside 1..6152").
std::string value_text(const char* p, const char* end) {
  std::string q = quote_token(p, end);
  return q.size() >= 2 && q.front() == '\'' ? q.substr(1, q.size() - 2) : q;
}

[[noreturn]] void bad_token(const std::string& name, std::size_t line, int col_index,
                            ThesisColumn col, const char* p, const char* end) {
  const bool integer = col == ThesisColumn::raw_e1 || col == ThesisColumn::amplitude;
  fail_at(name, line,
          "column " + std::to_string(col_index + 1) + " (" + std::string(column_name(col)) +
              ") must be " + (integer ? "an integer" : "a number") + ", got " +
              quote_token(p, end));
}

}  // namespace

ThesisText read_thesis_text_bytes(std::string_view text, const std::string& name,
                                  const RigProfile& rig) {
  const char* const end = text.data() + text.size();
  const std::int64_t e1_max = rig.azimuth_counts_per_rev;
  const std::int64_t e2_counts = rig.elevation_counts_per_rev;
  const double e2_counts_per_deg = static_cast<double>(e2_counts) / 360.0;

  ThesisText out;
  Layout layout;
  int ncols = 0;  // fixed by the first data line
  // One reservation, no regrowth: at most one sample per line, and a data line takes at least
  // 8 bytes ("0 1 0 0\n"), so a file of blank lines cannot make it reserve more than 5x its size.
  // Counting lines runs at memchr speed (GB/s), a small cost next to parsing.
  out.samples.reserve(std::min(count_lines(text), text.size() / 8 + 1));
  advise_huge_pages(out.samples.data(), out.samples.capacity() * sizeof(Sample));

  const auto on_comment = [](std::string_view, std::size_t) {};
  const auto on_header = [&](std::string_view header, std::size_t line) {
    if (ncols != 0)
      fail_at(name, line,
              "expected a data line (" + describe(layout) + "), got " +
                  quote_token(header.data(), end));
    if (auto named = names_line(header)) layout = *named;
  };
  const auto on_data = [&](const char* p, std::size_t line) {
    // A data line: parse and check each column as it comes.
    const char* const first = p;
    Sample s;
    int n = 0;
    while (true) {
      if (n == 5) {
        fail_at(name, line,
                "expected 4 or 5 columns: " + describe(layout) + ", got " +
                    std::to_string(count_tokens(first, end)));
      }
      const ThesisColumn col = layout.cols[static_cast<std::size_t>(n)];
      const char* q = nullptr;
      switch (col) {
        case ThesisColumn::range_mm: {
          double mm = 0;
          q = parse_real(p, end, mm);
          if (!q) bad_token(name, line, n, col, p, end);
          if (!std::isfinite(mm) || mm < 0)
            fail_at(name, line,
                    "range_mm " + value_text(p, end) +
                        (std::isfinite(mm) ? " is negative" : " is not finite"));
          s.range_m = mm / 1000.0 + 0.0;  // + 0.0 turns "-0" into 0
          break;
        }
        case ThesisColumn::raw_e1: {
          std::int64_t e1 = 0;
          q = parse_integer(p, end, e1);
          if (!q) bad_token(name, line, n, col, p, end);
          if (e1 < 1 || e1 > e1_max)
            fail_at(name, line,
                    "RawE1 " + value_text(p, end) + " outside 1.." + std::to_string(e1_max));
          s.raw_e1 = static_cast<std::uint32_t>(e1);
          break;
        }
        case ThesisColumn::e2_deg: {
          double e2 = 0;
          q = parse_real(p, end, e2);
          if (!q) bad_token(name, line, n, col, p, end);
          if (!(e2 >= 0.0 && e2 < 360.0))  // also rejects NaN
            fail_at(name, line, "E2_deg " + value_text(p, end) + " outside [0, 360)");
          s.e2_deg = e2 + 0.0;
          // The library computes the angle from the raw count (appendix C); invert it.
          auto raw = static_cast<std::int64_t>(std::llround(e2 * e2_counts_per_deg));
          if (raw >= e2_counts) raw -= e2_counts;  // 359.99999° rounds to a whole turn
          s.raw_e2 = static_cast<std::uint32_t>(raw);
          break;
        }
        case ThesisColumn::amplitude: {
          std::int64_t a = 0;
          q = parse_integer(p, end, a);
          if (!q) bad_token(name, line, n, col, p, end);
          if (a < 0 || a > 255)
            fail_at(name, line, "amplitude " + value_text(p, end) + " outside 0..255");
          s.amplitude = static_cast<std::uint8_t>(a);
          break;
        }
        case ThesisColumn::temperature_c: {
          float t = 0;
          q = parse_real(p, end, t);
          if (!q) bad_token(name, line, n, col, p, end);
          if (!(t >= kTemperatureMinC && t <= kTemperatureMaxC))
            fail_at(name, line, "temperature_c " + value_text(p, end) + " outside -50..150");
          s.temperature_c = t + 0.0f;
          break;
        }
      }
      ++n;
      p = skip_blanks(q, end);
      if (p == end || *p == '\n') break;
    }

    if (ncols != n) {
      if (ncols != 0) {
        fail_at(name, line,
                "expected " + std::to_string(ncols) + " columns as on line " +
                    std::to_string(out.first_data_line) + " (" + describe(layout) + "), got " +
                    std::to_string(n));
      }
      if (n < 4) {
        fail_at(name, line,
                "expected 4 or 5 columns: " + describe(layout) + ", got " + std::to_string(n));
      }
      if (layout.named == 5 && n == 4) {
        fail_at(name, line,
                "the header names 5 columns (" + describe(layout) + "), the line has 4");
      }
      ncols = n;
      out.first_data_line = line;
    }
    out.samples.push_back(s);
    return p == end ? p : p + 1;  // past the '\n'
  };
  const TableLineCounts lines = walk_table_lines(text, on_comment, on_header, on_data);
  out.blank_lines = lines.blank_lines;
  out.comment_lines = lines.comment_lines;
  out.header_lines = lines.header_lines;

  if (ncols == 0) {
    throw Error::input(name, "no data lines in " + std::to_string(lines.lines) +
                                 " lines: expected lines of " + describe(layout));
  }
  out.has_temperature = ncols == 5;
  out.columns.assign(layout.cols.begin(), layout.cols.begin() + ncols);
  out.columns_from_header = layout.named != 0;
  out.data_lines = out.samples.size();
  return out;
}

ThesisText read_thesis_text(const std::string& path, const RigProfile& rig) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_thesis_text_bytes({bytes.data(), bytes.size()}, path, rig);
}

}  // namespace helix::io
