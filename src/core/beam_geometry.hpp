#pragma once
/// The thesis' polar → Cartesian conversion (Eqs. 3.21–3.24) with the rig profile's factors, for
/// every stage that turns encoder readings into points: the live preview, and the preprocessing,
/// which brings its own sines and cosines (a per-column table, an incremental elevation).

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/e2_unwrap.hpp"
#include "core/rig_profile.hpp"

namespace helix {

/// The sine and cosine of one beam angle.
struct AngleTrig {
  double sin = 0.0;
  double cos = 1.0;
};

/// Beam angles and coordinates of one rig.
class BeamGeometry {
 public:
  explicit BeamGeometry(const RigProfile& rig)
      : deg_per_count_(rig.azimuth_span_deg / static_cast<double>(rig.azimuth_counts_per_rev)),
        q1_offset_deg_(rig.azimuth_offset_deg),
        q2_factor_(rig.elevation_per_mirror_deg * kDegToRad),
        q2_offset_rad_(rig.elevation_offset_deg * kDegToRad),
        turntable_(is_turntable(rig)) {}

  /// Eq. 3.21: Q1 = RawE1 × 360 / counts per rev (+ the rig's azimuth offset), radians; a rig
  /// whose counts span less than a turn (a 2D scanner's fan) takes its span for the 360.
  double q1_rad(std::uint32_t raw_e1) const {
    return (static_cast<double>(raw_e1) * deg_per_count_ + q1_offset_deg_) * kDegToRad;
  }
  /// SPEC §1: Q2 = factor × E2 + offset, with E2 as the mirror's signed turn from its index (345°
  /// is −15°), so the elevation is continuous through the index. Radians.
  double q2_rad(double e2_deg) const { return q2_factor_ * signed_e2_deg(e2_deg) + q2_offset_rad_; }

  /// The point of a beam at the rig's geometry: Eqs. 3.22–3.24 as they stand on the helical rig;
  /// on a turntable rig the fast angle Q1 is the elevation and the slow Q2 the azimuth, so the
  /// same equations take them swapped.
  void point_m(double range_m, AngleTrig q1, AngleTrig q2, double& x, double& y, double& z) const {
    if (turntable_)
      xyz_m(range_m, q2, q1, x, y, z);
    else
      xyz_m(range_m, q1, q2, x, y, z);
  }
  void point_m(double range_m, double q1_rad, double q2_rad, double& x, double& y,
               double& z) const {
    point_m(range_m, {std::sin(q1_rad), std::cos(q1_rad)}, {std::sin(q2_rad), std::cos(q2_rad)}, x,
            y, z);
  }

  /// Eqs. 3.22–3.24: y up, azimuth from x towards z.
  static void xyz_m(double range_m, double q1_rad, double q2_rad, double& x, double& y, double& z) {
    xyz_m(range_m, {std::sin(q1_rad), std::cos(q1_rad)}, {std::sin(q2_rad), std::cos(q2_rad)}, x, y,
          z);
  }
  /// Eqs. 3.22–3.24 from the angles' sines and cosines, for a caller that has them already (the
  /// preprocessing's hot loop: inline, no trigonometry of its own).
  static void xyz_m(double range_m, AngleTrig q1, AngleTrig q2, double& x, double& y, double& z) {
    const double horizontal = range_m * q2.cos;
    x = horizontal * q1.cos;  // Eq. 3.22
    y = range_m * q2.sin;     // Eq. 3.23
    z = horizontal * q1.sin;  // Eq. 3.24
  }

 private:
  static constexpr double kDegToRad = std::numbers::pi / 180.0;
  double deg_per_count_;
  double q1_offset_deg_;
  double q2_factor_;
  double q2_offset_rad_;
  bool turntable_;
};

}  // namespace helix
