#include "io/sensors/pose_files.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/file_util.hpp"

namespace helix::io {

namespace {

constexpr double kPoseRadToDeg = 180.0 / std::numbers::pi;
constexpr double kPoseMToCm = 100.0;
// helixscan ↔ 3DTK: x and z swapped (io/sensor_frames.hpp); its own inverse.
constexpr int kAxisSwap[3] = {2, 1, 0};

// T in 3DTK's frame: M = S·R·S, t3 = S·t.
void to_3dtk(const Pose16& T, double M[3][3], double t3[3]) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      M[r][c] = T[static_cast<std::size_t>(4 * kAxisSwap[r] + kAxisSwap[c])];
    t3[r] = T[static_cast<std::size_t>(4 * kAxisSwap[r] + 3)];
  }
}

// "%.9g" of v.
std::string pose_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

std::vector<Pose16> read_kitti_poses_bytes(std::string_view text, const std::string& name) {
  std::vector<Pose16> poses;
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view() : text.substr(eol + 1);
    ++line_no;
    std::vector<double> v;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == ',')) ++p;
      if (p == end) break;
      double x = 0;
      const auto [next, ec] = std::from_chars(p, end, x);
      if (ec != std::errc())
        throw Error::input(name + ":" + std::to_string(line_no), "expected a number");
      v.push_back(x);
      p = next;
    }
    if (v.empty()) continue;
    if (v.size() != 12)
      throw Error::input(name + ":" + std::to_string(line_no),
                         "a KITTI pose line has 12 numbers (3 × 4 row-major), not " +
                             std::to_string(v.size()));
    Pose16 T{};
    for (std::size_t i = 0; i < 12; ++i) T[i] = v[i];
    T[15] = 1.0;
    poses.push_back(T);
  }
  return poses;
}

std::vector<Pose16> read_kitti_poses(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_kitti_poses_bytes(std::string_view(bytes.data(), bytes.size()), path);
}

std::string kitti_pose_line(const Pose16& T) {
  std::string s;
  for (std::size_t i = 0; i < 12; ++i) {
    if (i) s += ' ';
    s += pose_number(T[i]);
  }
  return s;
}

Uos3dPose uos3d_pose_from(const Pose16& T) {
  double M[3][3], t3[3];
  to_3dtk(T, M, t3);
  // M = Rx·Ry·Rz: M[0][2] = sin ry, M[1][2] = −sin rx cos ry, M[2][2] = cos rx cos ry,
  // M[0][1] = −cos ry sin rz, M[0][0] = cos ry cos rz (uos3d_reader.cpp).
  Uos3dPose pose;
  pose.rotation_deg = {std::atan2(-M[1][2], M[2][2]) * kPoseRadToDeg,
                       std::asin(std::clamp(M[0][2], -1.0, 1.0)) * kPoseRadToDeg,
                       std::atan2(-M[0][1], M[0][0]) * kPoseRadToDeg};
  pose.position_m = {t3[0], t3[1], t3[2]};
  return pose;
}

std::string uos3d_pose_text(const Uos3dPose& p) {
  return pose_number(p.position_m[0] * kPoseMToCm) + " " + pose_number(p.position_m[1] * kPoseMToCm) + " " +
         pose_number(p.position_m[2] * kPoseMToCm) + "\n" + pose_number(p.rotation_deg[0]) + " " +
         pose_number(p.rotation_deg[1]) + " " + pose_number(p.rotation_deg[2]) + "\n";
}

std::string uos3d_frames_line(const Pose16& T) {
  double M[3][3], t3[3];
  to_3dtk(T, M, t3);
  std::string s;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double v = 0;
      if (r < 3 && c < 3) v = M[r][c];
      else if (r < 3) v = t3[r] * kPoseMToCm;
      else v = c == 3 ? 1.0 : 0.0;
      s += pose_number(v) + " ";
    }
  return s + "2\n";
}

}  // namespace helix::io
