#pragma once
/// Sine and cosine of an angle that changes by tiny steps from call to call — the beam elevation
/// Q2 along a tour rises by ~1e-5 rad per azimuth count. Each step rotates the previous (cos, sin)
/// by the small difference (Taylor series to d⁵, exact to rounding for |d| < 1e-3 rad) instead of
/// calling sincos, which was a third of the preprocessing time. Large steps, and every 256th call
/// to bound the rounding drift (< 1e-13), recompute exactly.

#include <cmath>

namespace helix::process {

class SlowAngleTrig {
 public:
  /// Forgets the previous angle (start of a tour, after a hole).
  void reset() { calls_since_exact_ = kExactEvery; }

  void operator()(double angle_rad, double& sin_out, double& cos_out) {
    const double d = angle_rad - angle_;
    if (calls_since_exact_ >= kExactEvery || !(std::fabs(d) < kMaxStepRad)) {
      ::sincos(angle_rad, &sin_, &cos_);
      calls_since_exact_ = 0;
    } else {
      const double d2 = d * d;
      const double cos_d = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));
      const double sin_d = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)));
      const double s = sin_ * cos_d + cos_ * sin_d;
      const double c = cos_ * cos_d - sin_ * sin_d;
      sin_ = s;
      cos_ = c;
      ++calls_since_exact_;
    }
    angle_ = angle_rad;
    sin_out = sin_;
    cos_out = cos_;
  }

 private:
  static constexpr double kMaxStepRad = 1e-3;
  static constexpr int kExactEvery = 256;
  double angle_ = 0.0;
  double sin_ = 0.0;
  double cos_ = 1.0;
  int calls_since_exact_ = kExactEvery;
};

}  // namespace helix::process
