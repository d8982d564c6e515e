#pragma once
/// The rig's two unservoed DC motors (SPEC §1, §5): a mean speed with an angle-locked ripple and a
/// slow drift, solved exactly so the angle at any sample time is a table lookup.

#include <cstdint>
#include <vector>

#include "core/rig_profile.hpp"

namespace helix::sim {

/// dθ/dt = ω·norm·(1 + D·sin(2πt/P + β))·(1 + r(ψ)), ψ = c·θ the ripple phase (c cycles per
/// revolution). Separating variables, G(ψ) = ∫dψ/(1 + r) equals c·ω·norm·∫(1 + drift)dt, whose
/// right side is closed-form; G is tabulated over one ripple period and inverted by interpolation.
/// So no integration error builds up over a long scan, and the angle at time t costs O(1).
class RippleMotor {
 public:
  struct Harmonic {
    double amplitude = 0.0;  ///< fraction of the mean speed
    int multiple = 1;        ///< harmonic of the ripple phase ψ
    double phase_rad = 0.0;
  };

  /// `start_angle_deg` is the angle at t = 0; angles are continuous (not wrapped).
  RippleMotor(double mean_speed_deg_s, double cycles_per_rev, std::vector<Harmonic> harmonics,
              double drift, double drift_period_s, double drift_phase_rad, double start_angle_deg);

  /// The scanner head of `rig` (ripple r(θ) = core's azimuth_ripple, drift from the profile).
  static RippleMotor azimuth(const RigProfile& rig, double mean_speed_deg_s, double start_angle_deg,
                             double drift_phase_rad);
  /// The mirror of `rig`: a small ripple locked to the gearhead's motor turns, no drift.
  static RippleMotor mirror(const RigProfile& rig, double mean_speed_deg_min,
                            double start_angle_deg, double ripple_phase_rad);

  /// Continuous angle at time t ≥ 0 (degrees, grows past 360).
  double angle_deg(double t_s) const;
  /// angle_deg at the n sample times t_i = (k0 + i)·interval into `out`: the drift's cosine by
  /// rotation from its value at t_0 (agrees with angle_deg to ~1e-12°; a pure function of k0).
  void angles_deg(std::uint64_t k0, double interval_s, std::size_t n, double* out) const;
  /// Instantaneous speed at time t.
  double speed_deg_s(double t_s) const;
  double mean_speed_deg_s() const { return mean_speed_deg_s_; }
  /// Mean over ψ of 1/(1 + r): the speed scale that keeps the revolution average at the mean.
  double norm() const { return norm_; }

 private:
  double ripple(double psi_rad) const;
  double drift_integral(double t_s) const;  ///< ∫0^t (1 + drift) dt
  double inverse_g(double g) const;         ///< ψ with G(ψ) = g

  double mean_speed_deg_s_;
  double cycles_per_rev_;
  std::vector<Harmonic> harmonics_;
  double drift_;
  double drift_period_s_;
  double drift_phase_rad_;
  double cos_drift_phase_;  ///< cos β, the drift integral's constant term
  double norm_ = 1.0;
  double g_period_ = 0.0;        ///< G over one ripple period (2π · mean of 1/(1+r))
  double g_start_ = 0.0;         ///< G at the start angle
  double g_rate_ = 0.0;          ///< dG/dt without drift: c·ω·norm (rad/s of ψ)
  double steps_per_g_ = 0.0;     ///< inverse-table steps per unit of G
  double deg_per_psi_ = 0.0;     ///< motor degrees per radian of ripple phase
  std::vector<double> inverse_;  ///< ψ at G = i·g_period/(size-1), i = 0..size-1
};

}  // namespace helix::sim
