#pragma once
/// The thesis' preprocessed text (3.3.1, last paragraph): one line per point — order number,
/// x, y, z (mm) and amplitude — what its main processing program reads. Rules: docs/formats.md.

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid.hpp"

namespace helix::io {

/// One line of the preprocessed text.
struct PreprocessedPoint {
  /// 1-based grid index: k = order - 1, tour = k / cols, RawE1 = k % cols + 1.
  std::uint64_t order = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  float amplitude = 0.0f;  ///< averaged over the repeats of the cell (Table 3.4), 0..255
};

struct PreprocessedText {
  std::vector<PreprocessedPoint> points;
  /// Grid size from the writer's "# helixscan preprocessed text: grid ROWS x COLS" comment;
  /// 0 when the file has none (then order numbers are only checked to increase).
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::size_t header_lines = 0;
  std::size_t comment_lines = 0;
  std::size_t blank_lines = 0;
};

/// Writes one line per valid cell of the grid (channels x_m, y_m, z_m, amplitude, valid), in
/// grid order, after a comment giving the grid size and a header line naming the columns.
/// Coordinates in mm with 3 decimals, amplitude with 3 decimals. Throws Error::usage for a
/// missing channel or a valid cell with non-finite values, Error::device when writing fails.
void write_preprocessed_text(const std::string& path, const Grid& grid);
void write_preprocessed_text(std::ostream& out, const Grid& grid,
                             const std::string& name = "preprocessed text");

/// Reads a preprocessed text file. Throws Error::input naming "file:line" and what was expected.
PreprocessedText read_preprocessed_text(const std::string& path);
PreprocessedText read_preprocessed_text_bytes(std::string_view text, const std::string& name);

}  // namespace helix::io
