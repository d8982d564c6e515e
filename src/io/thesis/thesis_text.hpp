#pragma once
/// The thesis' acquisition text (Tables 2.1–2.5, 3.3): one sample a line, range (mm), RawE1,
/// E2 angle (°), amplitude and optionally temperature (°C). Rules: docs/formats.md.

#include <cstddef>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/rig_profile.hpp"
#include "core/sample.hpp"

namespace helix::io {

/// A column of the thesis text.
enum class ThesisColumn { range_mm, raw_e1, e2_deg, amplitude, temperature_c };

/// The column's name as the writer's header line spells it ("range_mm", "RawE1", ...).
std::string_view column_name(ThesisColumn c);

/// A thesis text file read into samples, with what the reader learned about its layout.
struct ThesisText {
  std::vector<Sample> samples;  ///< time_ns, ambient and status are 0 (the text has none)
  bool has_temperature = false;
  /// Column order in the file: the default (range_mm RawE1 E2_deg amplitude [temperature_c]) or
  /// what a header line naming the columns said (Table 3.3 puts RawE1 first).
  std::vector<ThesisColumn> columns;
  bool columns_from_header = false;
  std::size_t header_lines = 0;   ///< lines before the first data line (comments not counted)
  std::size_t comment_lines = 0;  ///< lines starting with '#'
  std::size_t blank_lines = 0;
  std::size_t data_lines = 0;       ///< == samples.size()
  std::size_t first_data_line = 0;  ///< 1-based line number of the first sample
};

/// Reads a whole file. Throws Error::input naming "file:line" and what was expected.
ThesisText read_thesis_text(const std::string& path, const RigProfile& rig);

/// Reads text already in memory; `name` is used in error messages. RawE1 is checked against
/// rig.azimuth_counts_per_rev and raw_e2 is derived with rig.elevation_counts_per_rev.
ThesisText read_thesis_text_bytes(std::string_view text, const std::string& name,
                                  const RigProfile& rig);

/// Writes samples as thesis text: a header line naming the columns (unless `header` is false),
/// then range mm with 3 decimals, RawE1, E2 angle with 9 significant digits, amplitude and,
/// with `with_temperature`, the temperature (shortest text that reads back the same float).
/// Throws Error::usage for a sample the format cannot hold (RawE1 0, negative or non-finite
/// range, E2 outside [0, 360)), Error::device when writing fails.
void write_thesis_text(const std::string& path, std::span<const Sample> samples,
                       bool with_temperature, bool header = true);
void write_thesis_text(std::ostream& out, std::span<const Sample> samples, bool with_temperature,
                       bool header = true, const std::string& name = "thesis text");

}  // namespace helix::io
