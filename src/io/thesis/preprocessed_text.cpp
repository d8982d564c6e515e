#include "io/thesis/preprocessed_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "io/chunked_out.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"
#include "io/thesis/table_lines.hpp"

namespace helix::io {

using namespace text;

namespace {

constexpr std::string_view kGridComment = "# helixscan preprocessed text: grid ";
constexpr std::string_view kColumns = "order x_mm y_mm z_mm amplitude";

/// "# helixscan preprocessed text: grid 12 x 6152 ..." → rows, cols (left 0 if it is not that).
void read_grid_comment(std::string_view line, std::size_t& rows, std::size_t& cols) {
  if (line.substr(0, kGridComment.size()) != kGridComment) return;
  const char* p = line.data() + kGridComment.size();
  const char* end = line.data() + line.size();
  std::size_t r = 0, c = 0;
  auto [q, ec] = std::from_chars(p, end, r);
  if (ec != std::errc() || end - q < 3 || std::string_view(q, 3) != " x ") return;
  auto [q2, ec2] = std::from_chars(q + 3, end, c);
  if (ec2 != std::errc() || r == 0 || c == 0 || r > SIZE_MAX / c) return;
  rows = r;
  cols = c;
}

}  // namespace

PreprocessedText read_preprocessed_text_bytes(std::string_view text, const std::string& name) {
  const char* const end = text.data() + text.size();
  PreprocessedText out;
  bool data = false;
  std::uint64_t last_order = 0;
  std::uint64_t max_order = 0;  // 0: unknown
  // At most one point per line, and a point line takes at least 10 bytes ("1 0 0 0 0\n").
  out.points.reserve(std::min(count_lines(text), text.size() / 10 + 1));
  advise_huge_pages(out.points.data(), out.points.capacity() * sizeof(PreprocessedPoint));

  const auto on_comment = [&](std::string_view comment, std::size_t) {
    if (!data) {
      read_grid_comment(comment, out.rows, out.cols);
      max_order = out.rows * out.cols;
    }
  };
  const auto on_header = [&](std::string_view header, std::size_t line) {
    if (data)
      fail_at(name, line,
              "expected a data line (" + std::string(kColumns) + "), got " +
                  quote_token(header.data(), end));
  };
  const auto on_data = [&](const char* p, std::size_t line) {
    data = true;
    const char* const e = line_end(p, end);
    const char* const first = p;
    auto columns = [&] {
      return "expected 5 columns: " + std::string(kColumns) + ", got " +
             std::to_string(count_tokens(first, end));
    };
    PreprocessedPoint pt;
    std::int64_t order = 0;
    const char* q = parse_integer(p, end, order);
    if (!q) fail_at(name, line, "column 1 (order) must be an integer, got " + quote_token(p, end));
    if (order < 1) fail_at(name, line, "order " + std::to_string(order) + " must be >= 1");
    pt.order = static_cast<std::uint64_t>(order);
    if (pt.order <= last_order)
      fail_at(name, line,
              "order " + std::to_string(pt.order) + " must be above the previous line's " +
                  std::to_string(last_order));
    if (max_order != 0 && pt.order > max_order)
      fail_at(name, line,
              "order " + std::to_string(pt.order) + " outside the grid's 1.." +
                  std::to_string(max_order));
    last_order = pt.order;

    double* xyz[3] = {&pt.x_m, &pt.y_m, &pt.z_m};
    static constexpr const char* kXyz[3] = {"x_mm", "y_mm", "z_mm"};
    for (int i = 0; i < 3; ++i) {
      p = skip_blanks(q, e);
      if (p == e) fail_at(name, line, columns());
      double mm = 0;
      q = parse_real(p, end, mm);
      if (!q)
        fail_at(name, line,
                "column " + std::to_string(i + 2) + " (" + kXyz[i] + ") must be a number, got " +
                    quote_token(p, end));
      if (!std::isfinite(mm)) fail_at(name, line, std::string(kXyz[i]) + " is not finite");
      *xyz[i] = mm / 1000.0 + 0.0;
    }
    p = skip_blanks(q, e);
    if (p == e) fail_at(name, line, columns());
    q = parse_real(p, end, pt.amplitude);
    if (!q)
      fail_at(name, line, "column 5 (amplitude) must be a number, got " + quote_token(p, end));
    if (!(pt.amplitude >= 0.0f && pt.amplitude <= 255.0f))
      fail_at(name, line, "amplitude " + quote_token(p, end) + " outside 0..255");
    p = skip_blanks(q, e);
    if (p != e) fail_at(name, line, columns());
    out.points.push_back(pt);
    return e == end ? e : e + 1;
  };
  const TableLineCounts lines = walk_table_lines(text, on_comment, on_header, on_data);
  out.blank_lines = lines.blank_lines;
  out.comment_lines = lines.comment_lines;
  out.header_lines = lines.header_lines;
  if (!data) throw Error::input(name, "no data lines: expected lines of " + std::string(kColumns));
  return out;
}

PreprocessedText read_preprocessed_text(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_preprocessed_text_bytes({bytes.data(), bytes.size()}, path);
}

void write_preprocessed_text(std::ostream& out, const Grid& grid, const std::string& name) {
  const auto x = grid.get<double>(channel::kXM);
  const auto y = grid.get<double>(channel::kYM);
  const auto z = grid.get<double>(channel::kZM);
  const auto amp = grid.get<float>(channel::kAmplitude);
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k]) continue;
    if (!std::isfinite(x[k] * 1000) || !std::isfinite(y[k] * 1000) || !std::isfinite(z[k] * 1000) ||
        !(amp[k] >= 0.0f && amp[k] <= 255.0f))
      throw Error::usage(name, "grid cell " + std::to_string(k) +
                                   " is valid but has a non-finite coordinate or an amplitude "
                                   "outside 0..255");
  }

  ChunkedOut sink(out, name);
  std::string& buf = sink.buf();
  // The comment lets a reader recover tour and RawE1 from the order number.
  buf += kGridComment;
  append_integer(buf, static_cast<std::int64_t>(grid.rows()));
  buf += " x ";
  append_integer(buf, static_cast<std::int64_t>(grid.cols()));
  buf += " (tours x counts); order = tour * ";
  append_integer(buf, static_cast<std::int64_t>(grid.cols()));
  buf += " + RawE1\norder\tx_mm\ty_mm\tz_mm\tamplitude\n";
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!valid[k]) continue;
    append_integer(buf, static_cast<std::int64_t>(k + 1));
    for (const double v : {x[k], y[k], z[k]}) {
      buf += '\t';
      append_fixed(buf, v * 1000.0, 3);
    }
    buf += '\t';
    append_fixed(buf, static_cast<double>(amp[k]), 3);
    buf += '\n';
    sink.maybe_flush();
  }
  sink.finish();
}

void write_preprocessed_text(const std::string& path, const Grid& grid) {
  write_file_atomically(path, [&](std::ostream& out) { write_preprocessed_text(out, grid, path); });
}

}  // namespace helix::io
