#pragma once
/// 3DTK "uos" scans (scanNNN.3d + scanNNN.pose, e.g. Kurt3D's tilted 2D scanner) into an organized,
/// non-helix Grid: one row per scan line, one column per point of the line.

#include <array>
#include <string>
#include <string_view>

#include "core/grid.hpp"
#include "core/params.hpp"

namespace helix::io {

/// How the scanner swept: the .3d file holds only x y z, so the beam angles of an invalid cell
/// come from this schedule (defaults: Kurt3D, /work/shared/data/real/README.md).
struct Uos3dOptions {
  double col_step_deg = 0.5;     ///< in-plane angle of point j is j · col_step_deg
  double first_tilt_deg = 41.3;  ///< tilt of line 0 about x, from straight down towards forward
  double tilt_step_deg = 0.517;  ///< tilt added per line
  double no_return_cm = 3275.0;  ///< |p| at or above this is the no-return code (3276.7 cm)

  static const ParamTable<Uos3dOptions>& params();
};

/// A scanNNN.pose: where the scan was taken, in 3DTK's frame and units as the file gives them
/// (converted cm → m); angles are 3DTK's Euler angles about its x, y, z (degrees).
struct Uos3dPose {
  std::array<double, 3> position_m{};    ///< 3DTK frame (left-handed: x right, y up, z forward)
  std::array<double, 3> rotation_deg{};  ///< rx, ry, rz

  /// T_world_scan in helixscan's frame, row-major 4×4: p_world = R · p_scan + t for points of
  /// read_uos3d. 3DTK's matrix (Rx·Ry·Rz, its EulerToMatrix4) conjugated by the x↔z swap.
  std::array<double, 16> T_world_scan() const;
};

/// Reads a .3d file: line 1 "COLS x ROWS" (3DTK writes ROWS one short: it is not trusted; the
/// rows are the data lines / COLS), then one "x y z" line (cm) per point, row-major. Channels:
/// range_m, x_m, y_m, z_m (frames::from_3dtk), valid, q1_rad (in-plane angle), q2_rad (tilt);
/// col_step_rad from the options. Throws Error::input naming "file:line" and what was expected.
Grid read_uos3d(const std::string& path, const Uos3dOptions& options = {});
Grid read_uos3d_bytes(std::string_view bytes, const std::string& name,
                      const Uos3dOptions& options = {});

/// Reads a .pose file: "x y z" (cm) then "rx ry rz" (deg). Throws Error::input naming the line.
Uos3dPose read_uos3d_pose(const std::string& path);
Uos3dPose read_uos3d_pose_bytes(std::string_view bytes, const std::string& name);

/// The pose file beside a scan: "dir/scan001.3d" → "dir/scan001.pose".
std::string uos3d_pose_path(const std::string& scan_path);

/// Moves the grid's points into the world frame, p ← R·p + t (T row-major 4×4, as T_world_scan
/// gives it). range_m, the beam angles, validity and every other channel stay as measured.
void apply_pose(Grid& grid, const std::array<double, 16>& T_world_scan);

/// read_uos3d, then the .pose beside the scan applied (3DTK's convention) when there is one;
/// `pose_applied` (optional) tells whether there was. A malformed .pose throws Error::input.
Grid read_uos3d_posed(const std::string& path, const Uos3dOptions& options = {},
                      bool* pose_applied = nullptr);

}  // namespace helix::io
