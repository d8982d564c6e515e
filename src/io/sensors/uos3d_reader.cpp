#include "io/sensors/uos3d_reader.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "core/angles.hpp"
#include "io/file_util.hpp"
#include "io/sensors/sensor_frames.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

const ParamTable<Uos3dOptions>& Uos3dOptions::params() {
  static const ParamTable<Uos3dOptions> table = [] {
    ParamTable<Uos3dOptions> t("uos3d reader");
    t.real("col_step_deg", "uos-col-step", "deg", &Uos3dOptions::col_step_deg, 1e-6, 360.0,
           "in-plane angle between neighbouring points of a scan line");
    t.real("first_tilt_deg", "uos-first-tilt", "deg", &Uos3dOptions::first_tilt_deg, -360.0, 360.0,
           "tilt of the first scan line about x, from straight down towards forward");
    t.real("tilt_step_deg", "uos-tilt-step", "deg", &Uos3dOptions::tilt_step_deg, -360.0, 360.0,
           "tilt added per scan line");
    t.real("no_return_cm", "uos-no-return", "cm", &Uos3dOptions::no_return_cm, 0.0, 1e9,
           "a point this far or farther is the scanner's no-return code");
    return t;
  }();
  return table;
}

namespace {

constexpr double kCmToM = 0.01;
constexpr std::int64_t kMaxCols = 1'000'000;

struct Cursor {
  const char* p;
  const char* end;
  std::size_t line = 1;
};

// Reads `n` blank-separated reals that must make up the whole line at c.p; false (and c.p at the
// offending token) otherwise. Leaves c.p at the line's '\n' or end.
bool parse_reals(Cursor& c, double* out, int n) {
  const char* e = text::line_end(c.p, c.end);
  for (int i = 0; i < n; ++i) {
    c.p = text::skip_blanks(c.p, e);
    const char* q = c.p == e ? nullptr : text::parse_real(c.p, e, out[i]);
    if (!q || !std::isfinite(out[i])) return false;
    c.p = q;
  }
  c.p = text::skip_blanks(c.p, e);
  return c.p == e;
}

// Past the '\n' ending the current line.
void next_line(Cursor& c) {
  c.p = text::line_end(c.p, c.end);
  if (c.p != c.end) ++c.p;
  ++c.line;
}

bool blank_line(const Cursor& c) {
  return text::skip_blanks(c.p, text::line_end(c.p, c.end)) == text::line_end(c.p, c.end);
}

[[noreturn]] void fail_line(const std::string& name, const Cursor& c, const std::string& expected) {
  const char* e = text::line_end(c.p, c.end);
  const char* at = text::skip_blanks(c.p, e);
  throw Error::input(text::where_line(name, c.line),
                     "expected " + expected + ", got " + text::quote_token(at, e));
}

// Line 1: "COLS x ROWS".
std::int64_t parse_header(Cursor& c, const std::string& name) {
  const char* e = text::line_end(c.p, c.end);
  std::int64_t cols = 0;
  std::int64_t rows = 0;
  const char* q = text::parse_integer(text::skip_blanks(c.p, e), e, cols);
  if (q) {
    q = text::skip_blanks(q, e);
    q = (q != e && *q == 'x' && text::at_separator(q + 1, e)) ? text::skip_blanks(q + 1, e)
                                                              : nullptr;
  }
  if (q) q = text::parse_integer(q, e, rows);
  if (!q || text::skip_blanks(q, e) != e)
    fail_line(name, c, "the header 'COLS x ROWS' (e.g. '360 x 225')");
  if (cols < 1 || cols > kMaxCols || rows < 0)
    throw Error::input(text::where_line(name, 1), "header 'COLS x ROWS' has COLS " +
                                                      std::to_string(cols) + ", expected 1.." +
                                                      std::to_string(kMaxCols));
  next_line(c);
  return cols;
}

}  // namespace

Grid read_uos3d_bytes(std::string_view bytes, const std::string& name,
                      const Uos3dOptions& options) {
  Uos3dOptions::params().validate(options);
  Cursor c{bytes.data(), bytes.data() + bytes.size()};
  if (c.p == c.end) throw Error::input(name, "empty file, expected the header 'COLS x ROWS'");
  const auto cols = static_cast<std::size_t>(parse_header(c, name));

  // Every point is one line, so the line count bounds the allocation by the file's size.
  std::vector<std::array<double, 3>> xyz_cm;
  xyz_cm.reserve(text::count_lines(std::string_view(c.p, static_cast<std::size_t>(c.end - c.p))));
  while (c.p != c.end) {
    if (blank_line(c)) {
      next_line(c);
      continue;
    }
    std::array<double, 3> p{};
    if (!parse_reals(c, p.data(), 3)) fail_line(name, c, "a point 'x y z' (three numbers, cm)");
    xyz_cm.push_back(p);
    next_line(c);
  }
  if (xyz_cm.empty() || xyz_cm.size() % cols != 0)
    throw Error::input(name, std::to_string(xyz_cm.size()) +
                                 " points after the header, expected a "
                                 "positive multiple of COLS = " +
                                 std::to_string(cols) + " (whole scan lines)");

  Grid grid(xyz_cm.size() / cols, cols, /*helix=*/false);
  grid.set_col_step_rad(options.col_step_deg * kDegToRad);
  auto range = grid.add<double>(channel::kRangeM, 0.0);
  auto x = grid.add<double>(channel::kXM, 0.0);
  auto y = grid.add<double>(channel::kYM, 0.0);
  auto z = grid.add<double>(channel::kZM, 0.0);
  auto valid = grid.add<std::uint8_t>(channel::kValid, 0);
  auto q1 = grid.add<double>(channel::kQ1Rad, 0.0);
  auto q2 = grid.add<double>(channel::kQ2Rad, 0.0);
  for (std::size_t k = 0; k < xyz_cm.size(); ++k) {
    const std::size_t row = k / cols;
    const std::size_t col = k % cols;
    // The angles are known for every cell, measured or not (README: 0.5·j°, 41.3 + 0.517·i°).
    q1[k] = static_cast<double>(col) * options.col_step_deg * kDegToRad;
    q2[k] = (options.first_tilt_deg + static_cast<double>(row) * options.tilt_step_deg) * kDegToRad;
    const auto& p = xyz_cm[k];
    const double r_cm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    // The file prints 6 significant digits, so the code 3276.7 cm comes back as 3275.9..3276.7.
    if (r_cm >= options.no_return_cm || r_cm == 0.0) continue;
    const frames::Vec3 m = frames::from_3dtk(p[0] * kCmToM, p[1] * kCmToM, p[2] * kCmToM);
    range[k] = r_cm * kCmToM;
    x[k] = m[0];
    y[k] = m[1];
    z[k] = m[2];
    valid[k] = 1;
  }
  return grid;
}

Grid read_uos3d(const std::string& path, const Uos3dOptions& options) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_uos3d_bytes(std::string_view(bytes.data(), bytes.size()), path, options);
}

Uos3dPose read_uos3d_pose_bytes(std::string_view bytes, const std::string& name) {
  Cursor c{bytes.data(), bytes.data() + bytes.size()};
  double v[6] = {};
  for (int i = 0; i < 2; ++i) {
    while (c.p != c.end && blank_line(c)) next_line(c);
    if (c.p == c.end)
      throw Error::input(text::where_line(name, c.line),
                         i == 0 ? "expected the position 'x y z' (cm)"
                                : "expected the rotation 'rx ry rz' (deg) on the next line");
    if (!parse_reals(c, v + 3 * i, 3))
      fail_line(name, c,
                i == 0 ? "the position 'x y z' (three numbers, cm)"
                       : "the rotation 'rx ry rz' (three numbers, deg)");
    next_line(c);
  }
  while (c.p != c.end && blank_line(c)) next_line(c);
  if (c.p != c.end) fail_line(name, c, "the end of the file after two lines");
  return {{v[0] * kCmToM, v[1] * kCmToM, v[2] * kCmToM}, {v[3], v[4], v[5]}};
}

Uos3dPose read_uos3d_pose(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_uos3d_pose_bytes(std::string_view(bytes.data(), bytes.size()), path);
}

std::array<double, 16> Uos3dPose::T_world_scan() const {
  const double sx = std::sin(rotation_deg[0] * kDegToRad),
               cx = std::cos(rotation_deg[0] * kDegToRad);
  const double sy = std::sin(rotation_deg[1] * kDegToRad),
               cy = std::cos(rotation_deg[1] * kDegToRad);
  const double sz = std::sin(rotation_deg[2] * kDegToRad),
               cz = std::cos(rotation_deg[2] * kDegToRad);
  // 3DTK's EulerToMatrix4 (Rx·Ry·Rz), row-major, acting on 3DTK coordinates.
  const double m[3][3] = {{cy * cz, -cy * sz, sy},
                          {sx * sy * cz + cx * sz, -sx * sy * sz + cx * cz, -sx * cy},
                          {-cx * sy * cz + sx * sz, cx * sy * sz + sx * cz, cx * cy}};
  // In our frame p' = S·p with S the x↔z swap, so R = S·M·S (a proper rotation) and t = S·t3.
  constexpr int kSwap[3] = {2, 1, 0};
  const frames::Vec3 t = frames::from_3dtk(position_m[0], position_m[1], position_m[2]);
  std::array<double, 16> T{};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col)
      T[static_cast<std::size_t>(4 * r + col)] = m[kSwap[r]][kSwap[col]];
    T[static_cast<std::size_t>(4 * r + 3)] = t[static_cast<std::size_t>(r)];
  }
  T[15] = 1.0;
  return T;
}

std::string uos3d_pose_path(const std::string& scan_path) {
  return std::filesystem::path(scan_path).replace_extension(".pose").string();
}

void apply_pose(Grid& grid, const std::array<double, 16>& T) {
  auto x = grid.get<double>(channel::kXM), y = grid.get<double>(channel::kYM),
       z = grid.get<double>(channel::kZM);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double p[3] = {x[k], y[k], z[k]};
    double w[3];
    for (std::size_t r = 0; r < 3; ++r)
      w[r] = T[4 * r] * p[0] + T[4 * r + 1] * p[1] + T[4 * r + 2] * p[2] + T[4 * r + 3];
    x[k] = w[0];
    y[k] = w[1];
    z[k] = w[2];
  }
}

Grid read_uos3d_posed(const std::string& path, const Uos3dOptions& options, bool* pose_applied) {
  Grid grid = read_uos3d(path, options);
  const std::string pose = uos3d_pose_path(path);
  const bool has_pose = pose != path && std::filesystem::is_regular_file(pose);
  if (has_pose) apply_pose(grid, read_uos3d_pose(pose).T_world_scan());
  if (pose_applied) *pose_applied = has_pose;
  return grid;
}

}  // namespace helix::io
