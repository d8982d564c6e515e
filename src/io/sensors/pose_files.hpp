#pragma once
/// Scan poses as other tools keep them: KITTI's pose text (one scan a line, the 3 × 4 of
/// T_world_scan row-major, metres) and 3DTK's scanNNN.pose / scanNNN.frames (its left-handed
/// frame, centimetres).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "io/sensors/uos3d_reader.hpp"

namespace helix::io {

using Pose16 = std::array<double, 16>;  ///< row-major 4 × 4, p_world = T · p_scan, metres

/// Reads KITTI pose text: per non-empty line 12 numbers, the top three rows of T. Throws
/// Error::input naming "file:line" for a line of another count or a non-number.
std::vector<Pose16> read_kitti_poses(const std::string& path);
std::vector<Pose16> read_kitti_poses_bytes(std::string_view text, const std::string& name);

/// One KITTI line of T (12 numbers, no newline).
std::string kitti_pose_line(const Pose16& T);

/// The 3DTK pose whose T_world_scan() is T (T a proper rigid motion in helixscan's frame): the
/// Euler angles of Rx·Ry·Rz in 3DTK's frame, the position in its axes.
Uos3dPose uos3d_pose_from(const Pose16& T);

/// A scanNNN.pose's text: "x y z\nrx ry rz\n" (cm, deg).
std::string uos3d_pose_text(const Uos3dPose& pose);

/// One scanNNN.frames line: 3DTK's 4 × 4 of the pose (its frame, cm) column-major as OpenGL
/// stores it, then the frame's type code 2 (a registered pose), with a newline.
std::string uos3d_frames_line(const Pose16& T);

}  // namespace helix::io
