#pragma once
/// The axis maps from each foreign sensor's frame into helixscan's (SPEC "Frame": y up, x and z
/// horizontal, right-handed, azimuth Q1 from x towards z). One place, so docs/formats.md and the
/// readers cannot disagree.
///
/// Every map sends the sensor's "forward" to +x, "up" to +y and therefore (right-handed) "right"
/// to +z: Q1 = atan2(z, x) is 0 straight ahead and +90° to the right.

#include <array>

namespace helix::io::frames {

using Vec3 = std::array<double, 3>;

/// 3DTK / Kurt3D (left-handed: x right, y up, z forward) → ours: swap x and z. The swap is a
/// reflection (det −1), which is exactly what turns the left-handed frame into a right-handed one.
inline Vec3 from_3dtk(double x, double y, double z) {
  return {z, y, x};
}

/// Ouster sensor frame (right-handed: x forward, y left, z up) → ours: (x, z, −y).
inline Vec3 from_ouster_sensor(double x, double y, double z) {
  return {x, z, -y};
}

/// Camera optical frame, PCL's convention for organized clouds (right-handed: x right, y down,
/// z forward) → ours: (z, −y, x). A proper rotation (det +1).
inline Vec3 from_camera(double x, double y, double z) {
  return {z, -y, x};
}

/// A 2D scanner's ROS laser frame (right-handed: x forward, y left, z up; the scan in z = 0)
/// → ours: (x, z, −y), the same map as Ouster's.
inline Vec3 from_ros_laser(double x, double y, double z) {
  return {x, z, -y};
}

}  // namespace helix::io::frames
