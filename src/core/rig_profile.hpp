#pragma once
/// The rig: every number of SPEC §1 as a field, so another motor, encoder or sensor is a file edit.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/params.hpp"

namespace helix {

struct RigProfile {
  std::string name = "ar4000-helical";
  /// How the two axes make a point (Eqs. 3.22–3.24). "helical": the fast axis turns the beam in
  /// azimuth (Q1) and the slow one lifts it (Q2), the thesis' rig. "turntable": the fast axis is a
  /// 2D scanner's beams fanning in a vertical plane (Q1 = the beam's elevation in that plane) and
  /// the slow axis a turntable turning that plane about the vertical (Q2 = its azimuth).
  std::string geometry = "helical";

  // Azimuth axis: scanner head on DC Motor A, belt drive (2.3.2, 2.4).
  int azimuth_counts_per_rev = 6152;  ///< RawE1 = 1..6152 ↔ 0..360°
  /// The angle RawE1 = 1..N spans: 360° for a head that turns all round; a 2D scanner's fan of N
  /// beams spans N × its angular step (Eq. 3.21 with span / N for 360 / N).
  double azimuth_span_deg = 360.0;
  double azimuth_offset_deg = 0.0;    ///< added to Q1 (index pulse to x axis)

  // Elevation axis: mirror on DC Motor E with a 2050:1 gearhead.
  int elevation_counts_per_rev = 4220000;
  double elevation_per_mirror_deg = 2.0;  ///< a flat mirror turned by θ deflects the beam by 2θ
  double elevation_offset_deg = 0.0;      ///< Q2 = factor × E2 + offset

  // Sensor: AccuRange 4000-LIR (appendix A).
  double sensor_min_range_m = 0.0;
  double sensor_max_range_m = 15.0;
  double range_offset_m = 0.0;           ///< the library's "set range offset"
  double range_accuracy_m = 0.0025;
  double range_repeatability_m = 0.0005;
  int range_bits = 19;                   ///< HSIF range word
  double temperature_set_point_c = 33.5; ///< warm-up target (33–34 °C, 2.4.2)

  // High-speed interface (appendix B) and the CTI-HSIF library layer (appendix C).
  double sample_rate_min_hz = 32.0;
  double sample_rate_max_hz = 50000.0;
  int fifo_bytes = 16384;                ///< onboard FIFO: 2 KB or 16 KB
  int sample_bytes = 8;                  ///< one HSIF sample
  int encoder_counter_bits = 8;          ///< HSIF encoder counters wrap at 2^bits
  int buffer_min_samples = 5000;         ///< the library's smallest internal buffer
  int callback_threshold_default = 1000;

  // Mechanics.
  double mirror_axis_height_m = 0.575;   ///< mirror axis above the floor (2.3.1)

  // Motor model: the unservoed DC motors' speed (SPEC §1, §5). Azimuth speed at head angle θ and
  // time t = mean × norm × (1 + drift·sin(2πt/period + ψ)) × (1 + ripple(θ)), with
  // ripple(θ) = r1·sin θ + r2·sin(2θ + φ2) and norm chosen so the revolution-average speed is the
  // mean. Calibrated so that Table 2.6's jump / no-jump sample rates come out of it.
  double azimuth_ripple_1x = 0.17;           ///< once-per-revolution ripple (fraction of mean)
  double azimuth_ripple_2x = 0.04;           ///< twice-per-revolution ripple (belt)
  double azimuth_ripple_2x_phase_deg = 0.0;  ///< φ2
  double azimuth_drift = 0.01;               ///< slow drift amplitude (fraction of mean)
  double azimuth_drift_period_s = 45.0;      ///< slow drift period
  double mirror_ripple = 0.01;               ///< mirror speed ripple (fraction of mean)
  double mirror_ripple_cycles_per_rev = 2050.0;  ///< ripple cycles per mirror turn (gearhead)

  /// Samples per half-full FIFO interrupt (1024 with 16 KB).
  int half_fifo_samples() const { return fifo_bytes / sample_bytes / 2; }

  static const ParamTable<RigProfile>& params();
};

/// The azimuth ripple term r(θ) of the motor model, θ the head angle from the index (radians).
double azimuth_ripple(const RigProfile& rig, double head_angle_rad);
/// norm = mean over θ of 1 / (1 + r(θ)): the factor that makes the revolution-average speed the
/// mean speed (the head lingers where it is slow).
double azimuth_ripple_norm(const RigProfile& rig);
/// Largest instantaneous / mean azimuth speed the model gives: norm × (1 + max r) × (1 + drift).
double azimuth_peak_speed_factor(const RigProfile& rig);
/// Highest azimuth encoder count rate (counts/s) at a mean head speed: consecutive samples can
/// skip a RawE1 count (a jump, Eq. 3.20) only when the sample rate is below it (Table 2.6).
double azimuth_peak_count_rate_hz(double mean_speed_deg_s, const RigProfile& rig);

/// The built-in default profile `ar4000-helical`.
RigProfile default_rig_profile();
/// The built-in profile `sick-turntable`: a SICK TiM781S (811 beams of 1/3° from −135° to +135°
/// about straight ahead, 0.05–25 m; RawE1 = beam 1..811) on a turntable turning at the mirror
/// speed.
RigProfile sick_turntable_rig_profile();
/// True for `geometry == "turntable"`.
inline bool is_turntable(const RigProfile& rig) { return rig.geometry == "turntable"; }

/// Cross-field checks beyond each field's range; throws Error(kind) naming the field.
void validate(const RigProfile& rig, const std::string& where, ErrorKind kind = ErrorKind::usage);

/// Reads a profile from JSON: keys not given keep the default; unknown keys and out-of-range values
/// are errors (kind input) naming the source and key.
RigProfile rig_profile_from_json(const nlohmann::json& j, const std::string& source);
nlohmann::json to_json(const RigProfile& rig);

/// Loads a profile file (JSON). Throws Error::input naming the file.
RigProfile load_rig_profile(const std::string& path);

/// "ar4000-helical" and "sick-turntable" give the built-in profiles; anything else is read as a
/// file path.
RigProfile resolve_rig_profile(const std::string& name_or_path);

}  // namespace helix
