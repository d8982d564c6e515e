#pragma once
/// Breakpoint detection between neighbouring cells (3.2.2): D(r_i, r_i+1) of Eq. 3.1 against the
/// threshold condition of the chosen method (Eqs. 3.2–3.5 and the thesis' constant).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"

namespace helix::process {

struct SegmentOptions;

/// Eq. 3.1: the distance between two points on beams Δα apart (law of cosines). For beams from one
/// origin it equals the points' 3D distance, which is what segment() measures (any rigid frame).
inline double breakpoint_distance(double r_i, double r_j, double delta_alpha_rad) {
  return std::sqrt(
      std::max(0.0, r_i * r_i + r_j * r_j - 2.0 * r_i * r_j * std::cos(delta_alpha_rad)));
}

/// One method's condition, precomputed for one Δα (the angle between the two neighbours' beams).
class BreakpointTest {
 public:
  /// Throws Error::usage when the method cannot work at this Δα (abd: λ ≤ Δα). `between_rows`:
  /// the pair are consecutive tours/scan lines; the constant method then adds their spacing on a
  /// surface facing the beam, C1·min(r_i, r_j) (the thesis sets per-tour thresholds from the
  /// vertical resolution, 3.3.2.2): tours 2.35° apart are 6 cm apart at 1.5 m, so a fixed D_thd
  /// of 5 cm could never join them. Along the rows the constant is used as it is.
  BreakpointTest(const SegmentOptions& options, double delta_alpha_rad, bool between_rows = false);

  /// D_thd for the pair (r_i first in scan order); for `lee`, the ratio threshold. Inline: it is
  /// asked twice per cell of every scan.
  double threshold(double r_i, double r_j) const {
    switch (kind_) {
      case Kind::constant:
        return c0_;
      case Kind::dietmayer:
      case Kind::santos:
        return c0_ + slope_ * std::min(r_i, r_j);
      case Kind::abd:
        return c0_ + slope_ * r_i;
      case Kind::lee:
        return ratio_;
    }
    return c0_;
  }
  /// True when the points lie in different segments: D(r_i, r_j) > D_thd (lee: the ratio).
  bool split(double r_i, double r_j, double distance_m) const {
    if (kind_ == Kind::lee) return std::abs(r_i - r_j) > ratio_ * (r_i + r_j);  // Eq. 3.4
    return distance_m > threshold(r_i, r_j);
  }

 private:
  enum class Kind { constant, dietmayer, santos, lee, abd };
  Kind kind_ = Kind::constant;
  double c0_ = 0.0;     // constant term (m): threshold, C0 or σ_r
  double slope_ = 0.0;  // multiplies min(r_i, r_j) or r_i
  double ratio_ = 0.0;  // lee
};

/// Angle between the beams of neighbouring cells k and k+1 (horizontal) or k+cols (vertical), per
/// row, from each pair's ranges and 3D distance (Eq. 3.1 solved for Δα: sin²(Δα/2) =
/// (D² − (r_i − r_j)²) / (4 r_i r_j)); the median over the row's usable pairs, 0 where none.
/// Rigid-motion invariant, so it holds after a scan's pose is applied. Horizontal angles use the
/// grid's col_step_rad when it is known.
std::vector<double> neighbour_angles_rad(const Grid& grid, const std::vector<std::uint8_t>& usable,
                                         bool vertical);

}  // namespace helix::process
