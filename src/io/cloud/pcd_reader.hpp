#pragma once
/// PCD v0.7 reader (PCL's format): DATA ascii, binary and binary_compressed (LZF, one block per
/// field); any FIELDS of TYPE I/U/F, SIZE 1/2/4/8 and COUNT; and the cloud as an organized,
/// non-helix Grid (rows = HEIGHT, cols = WIDTH). Hostile input gives Error::input with the header
/// line or the byte offset; nothing is allocated beyond what the file's size can fill.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid.hpp"
#include "core/huge_pages.hpp"
#include "core/params.hpp"

namespace helix::io {

enum class PcdDataKind { ascii, binary, binary_compressed };

struct PcdField {
  std::string name;
  char type = 'F';         ///< 'I' signed, 'U' unsigned, 'F' floating point
  std::size_t size = 4;    ///< bytes of one element: 1, 2, 4 or 8
  std::size_t count = 1;   ///< elements
  std::size_t offset = 0;  ///< byte offset of the field inside a record
};

struct PcdHeader {
  std::string version;
  std::vector<PcdField> fields;
  std::size_t width = 0;
  std::size_t height = 1;
  std::size_t points = 0;
  std::array<double, 7> viewpoint{0, 0, 0, 1,
                                  0, 0, 0};  ///< tx ty tz qw qx qy qz (kept, not applied)
  PcdDataKind data = PcdDataKind::ascii;
  std::size_t record_bytes = 0;  ///< sum of size × count over the fields
  std::size_t header_lines = 0;
  std::size_t body_offset = 0;  ///< first byte after the DATA line

  const PcdField* find(std::string_view name) const;
};

/// The points as packed little-endian records in field order (what DATA binary stores),
/// whatever the file's DATA kind was.
struct PcdCloud {
  PcdHeader header;
  LargeVector<unsigned char> records;  ///< points × record_bytes (huge pages: see huge_pages.hpp)

  /// Element `element` of `field` of point `i`, converted to double.
  double value(std::size_t i, const PcdField& field, std::size_t element = 0) const;
  /// The raw 32 bits of a 4-byte field (PCL's packed rgb / rgba, stored as F or U).
  std::uint32_t bits32(std::size_t i, const PcdField& field) const;
};

/// Parses the header. Throws Error::input naming "file:line".
PcdHeader parse_pcd_header(std::string_view bytes, const std::string& name);

/// Reads a whole PCD file. Throws Error::input naming the header line, the ASCII data line or
/// the binary byte offset, and what was expected.
PcdCloud read_pcd(const std::string& path);
PcdCloud read_pcd_bytes(std::string_view bytes, const std::string& name);

struct PcdGridOptions {
  /// "camera": the points are in a camera's optical frame (x right, y down, z forward);
  /// "helix": already in helixscan's frame; "auto": camera when organized (HEIGHT > 1, PCL's
  /// clouds from depth and stereo cameras), helix when not (what helixscan's write_pcd writes).
  std::string frame = "auto";

  static const ParamTable<PcdGridOptions>& params();
};

/// Channels x_m, y_m, z_m (fields x y z), range_m = |p|, valid (x, y, z all finite; NaN marks
/// an invalid cell, whose other channels are 0), amplitude when the cloud has one of rgba / rgb
/// (Rec. 601 luma of the packed colour), intensity or amplitude (clamped to 0..255), and noisy /
/// segment when it has those fields. Throws Error::input naming `name` when x, y or z is missing.
Grid grid_from_pcd(const PcdCloud& cloud, const std::string& name,
                   const PcdGridOptions& options = {});

}  // namespace helix::io
