#pragma once
/// The line walk the thesis' text tables share (acquisition text, preprocessed text): blank
/// lines counted and skipped, '#' comment lines, header lines (anything that cannot start a
/// number) and data lines, each handed to the reader's own callback. Internal to helix_io.

#include <cstddef>
#include <string_view>

#include "io/text_scan.hpp"

namespace helix::io::text {

/// How many lines of each kind the walk met, and how many lines in all.
struct TableLineCounts {
  std::size_t lines = 0;
  std::size_t blank_lines = 0;
  std::size_t comment_lines = 0;
  std::size_t header_lines = 0;
};

/// Walks `text` one line at a time (numbered from 1, leading blanks skipped). For a '#' line it
/// calls on_comment(line, number); for a line that cannot start a number, on_header(line,
/// number), which may throw (a header after the data) — it counts as a header line only when it
/// returns; for a data line, on_data(p, number) with p at its first character, which parses the
/// line and returns the first byte after it (past its '\n', or the end of the text). `line` is
/// the line without its '\n'. Every callback is inlined: the walk is the readers' hot loop.
template <class OnComment, class OnHeader, class OnData>
TableLineCounts walk_table_lines(std::string_view text, OnComment&& on_comment,
                                 OnHeader&& on_header, OnData&& on_data) {
  TableLineCounts n;
  const char* p = text.data();
  const char* const end = p + text.size();
  while (p != end) {
    ++n.lines;
    p = skip_blanks(p, end);
    if (p == end || *p == '\n') {
      ++n.blank_lines;
      if (p != end) ++p;
      continue;
    }
    if (*p == '#' || !can_start_number(*p)) {
      const char* e = line_end(p, end);
      const std::string_view line(p, static_cast<std::size_t>(e - p));
      if (*p == '#') {
        ++n.comment_lines;
        on_comment(line, n.lines);
      } else {
        on_header(line, n.lines);
        ++n.header_lines;
      }
      p = e == end ? e : e + 1;
      continue;
    }
    p = on_data(p, n.lines);
  }
  return n;
}

}  // namespace helix::io::text
