#pragma once
/// The AccuRange 4000-LIR's optics (SPEC §1, thesis appendix A): amplitude from reflectivity,
/// incidence and range; range noise growing as amplitude falls; a beam footprint of sub-rays
/// that mixes the ranges of the surfaces it straddles; warm-up drift; glossy multipath.
/// docs/scenes.md ("Sensor model") gives every parameter and where its value comes from.

#include <memory>
#include <vector>

#include "core/params.hpp"
#include "core/rig_profile.hpp"
#include "device/sim/scene/beam_sensor.hpp"
#include "device/sim/scene/raycaster.hpp"

namespace helix::sim {

namespace optics_detail {
struct Ziggurat;
}

struct OpticsOptions {
  // Amplitude ≈ logarithmic in received power P = ρ_eff · 1 m² / (r² + near_field²).
  double amplitude_ref = 88.0;         ///< amplitude of P = 1 (ρ = 1, normal incidence, 1 m)
  double amplitude_per_decade = 30.0;  ///< amplitude counts per tenfold change of power
  double near_field_m = 0.3;           ///< below this the return stops growing as 1/r²
  double weak_amplitude = 8.0;         ///< below it the sensor flags a weak return
  double amplitude_noise = 0.5;        ///< σ of the amplitude reading, counts
  double max_incidence_deg = 88.0;     ///< beyond it a surface returns nothing (grazing)

  // Range noise σ(A) = sqrt(floor² + (weak · 10^(−A / decade))²).
  bool range_noise = true;            ///< false: no random range, amplitude or ambient noise
  double noise_floor_m = 0.0005;      ///< repeatability at strong returns (appendix A)
  double noise_weak_m = 0.0136;       ///< σ extrapolated to amplitude 0
  double noise_decade_counts = 91.0;  ///< amplitude rise that divides the σ above by 10

  // Systematic range errors.
  double range_walk_m = 0.076;          ///< uncalibrated weak-to-strong range spread (A.4: 3 in)
  double calibration_residual = 0.03;   ///< part of that spread the calibration leaves
  double warmup_drift_m_per_c = 0.001;  ///< extra range per °C below the set point

  // Beam footprint.
  int footprint_rays = 8;                ///< sub-rays per beam (1 = the central ray only)
  double beam_exit_diameter_m = 0.0025;  ///< 1/e² diameter at the exit
  double beam_divergence_mrad = 0.5;     ///< full-angle divergence
  double mixed_threshold_m = 0.02;       ///< sub-ray ranges this far apart make a mixed pixel

  bool multipath = true;        ///< glossy surfaces mirror part of the beam onwards
  double ambient_level = 30.0;  ///< ambient reading off a white surface, counts

  static const ParamTable<OpticsOptions>& params();
};

/// The sensor model over a scene. Thread-safe: measuring keeps no state between calls.
class Optics final : public BeamSensor {
 public:
  /// Builds the ray caster over `scene`; range limits and the warm-up set point come from `rig`.
  /// Throws Error::usage on options out of range.
  Optics(Scene scene, const RigProfile& rig, OpticsOptions options = {});

  /// Every random number of a beam (range, amplitude and ambient noise, the glossy lobe's
  /// scatter) comes from a SplitMix64 stream seeded with its noise key (normals by the ziggurat).
  BeamReturn measure_beam(const Beam& beam) const override;
  /// Consecutive beams' footprints travel through Embree together (Raycaster::packet_size()).
  void measure_beams(std::span<const Beam> beams, std::span<BeamReturn> out) const override;

  const Raycaster& raycaster() const { return raycaster_; }
  const Scene& scene() const { return raycaster_.scene(); }
  const OpticsOptions& options() const { return options_; }

  /// Noise-free amplitude (may exceed 0..255) for received power `power` (P above).
  double amplitude_for_power(double power) const;
  /// Range noise σ in metres at noise-free amplitude `amplitude`.
  double noise_sigma_m(double amplitude) const;
  /// Effective reflectivity of `m` seen at incidence cos θ (Lambert + specular lobe).
  static double effective_reflectivity(const Material& m, double cos_incidence);

 private:
  struct BeamWork;
  /// Seeds the beam's noise and lays out its footprint's sub-rays in `rays`.
  void start_beam(const Beam& beam, BeamWork& w, Ray* rays) const;
  /// A material's constants for the hot path.
  struct Shade {
    double reflectivity = 0, specular = 0, sigma_rad = 0, two_sigma2 = 1;
  };
  static double reflectivity(const Shade& m, double cos_incidence);
  /// Received power of a sub-ray's direct return per unit weight; negative: none.
  double direct_power(const Ray& ray, const RayHit& h) const;
  /// The glossy hit `h` mirrors the sub-ray onwards as `bounce`, scattered by the lobe.
  void mirror_ray(const Ray& ray, const RayHit& h, BeamWork& w, Ray& bounce) const;
  /// Adds the diffuse return of the mirrored sub-ray `bounce` (hit `h2`) off the glossy `h1`.
  void shade_bounce(const RayHit& h1, const Ray& bounce, const RayHit& h2, double weight,
                    BeamWork& w) const;
  BeamReturn finish_beam(BeamWork& w, double temperature_c) const;

  /// Most sub-rays one packet group holds: max(footprint_rays, packet size).
  static constexpr std::size_t kMaxRays = 64;

  struct SubRay {
    double x = 0, y = 0;            ///< position in the beam cross-section, in 1/e² radii
    double weight = 0;              ///< share of the beam's power
    double ox = 0, oy = 0;          ///< exit offset along u, v (metres)
    double dd = 1, dx = 0, dy = 0;  ///< unit direction along d, u, v
  };

  Raycaster raycaster_;
  OpticsOptions options_;
  double max_range_m_;
  double set_point_c_;
  const optics_detail::Ziggurat* zig_;  ///< the normal generator's tables (shared, built once)
  double cos_max_incidence_;
  double near_field2_ = 0;
  std::vector<Shade> shades_;  ///< by surface id
  std::vector<SubRay> pattern_;
};

}  // namespace helix::sim
