#pragma once
/// The elevation encoder angle E2 runs 0..360° from the mirror's index and wraps 359.99° → 0° where
/// the mirror passes it — mid-scan, with the beam horizontal (SPEC §1). Averages, extents and
/// elevations must be taken across that wrap: these helpers unwrap E2 along a sample stream and
/// map it back.

#include <cmath>
#include <limits>

namespace helix {

/// Unwraps E2 along a stream: adds whole turns so that consecutive values differ by less than
/// 180°. The mirror turns ~1.5 °/s, so a larger step between two samples can only be the wrap.
class E2Unwrapper {
 public:
  E2Unwrapper() = default;
  /// Resumes a stream whose unwrapping has so far added `turns_deg` (a multiple of 360) and
  /// whose last continuous value was `previous_deg`.
  E2Unwrapper(double turns_deg, double previous_deg)
      : turns_deg_(turns_deg), previous_deg_(previous_deg), started_(true) {}

  /// The next E2 (degrees, any turn) → the continuous value (the first one is kept as it is).
  double operator()(double e2_deg) {
    double v = e2_deg + turns_deg_;
    if (started_) {
      if (v - previous_deg_ < -180.0) {
        turns_deg_ += 360.0;
        v += 360.0;
      } else if (v - previous_deg_ > 180.0) {
        turns_deg_ -= 360.0;
        v -= 360.0;
      }
    }
    started_ = true;
    previous_deg_ = v;
    return v;
  }
  /// The whole turns added so far (a multiple of 360).
  double turns_deg() const { return turns_deg_; }

 private:
  double turns_deg_ = 0.0;  // a multiple of 360
  double previous_deg_ = 0.0;
  bool started_ = false;
};

/// An unwrapped E2 back into the encoder's [0, 360); NaN for a non-finite one. Values within a
/// turn of [0, 360) take one exact subtraction or addition (cheaper than fmod); others fmod, so
/// no value (1e20, inf) decides how long this runs.
inline double reduce_e2_deg(double e2_deg) {
  if (!std::isfinite(e2_deg)) return std::numeric_limits<double>::quiet_NaN();
  if (e2_deg >= 720.0 || e2_deg < -360.0) e2_deg = std::fmod(e2_deg, 360.0);  // in (−360, 360)
  if (e2_deg >= 360.0) e2_deg -= 360.0;
  if (e2_deg < 0.0) e2_deg += 360.0;
  return e2_deg < 360.0 ? e2_deg : 0.0;  // −1e-17 + 360 rounds to 360
}

/// E2 as the mirror's signed turn from its index, [−180, 180): 345° is −15°. Q2 = factor × this +
/// offset is then the beam's elevation, continuous through the index (2 × 345° = 690° would point
/// the same way only for a whole factor, and is not an elevation).
inline double signed_e2_deg(double e2_deg) {
  const double e = reduce_e2_deg(e2_deg);
  return e >= 180.0 ? e - 360.0 : e;
}

}  // namespace helix
