#pragma once
/// The contract between the virtual rig's motion/interface model (sim/) and its optics
/// (sim/scene/): what the sensor returns for one beam fired into the scene, with the truth.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>

namespace helix::sim {

/// One beam to fire: where from, which way, at what sensor temperature, and the key its random
/// numbers follow from (the same key gives the same return).
struct Beam {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit, scan frame (y up, Q1 x→z)
  double temperature_c = 0.0;                            ///< drives the warm-up range drift
  std::uint64_t noise_key = 0;
};

/// One sample's optical outcome, before the interface quantises and the library filters it.
struct BeamReturn {
  double range_m = 0.0;        ///< measured range (noise, mixing, warm-up drift included); 0 = none
  std::uint8_t amplitude = 0;  ///< 0..255, ≈ logarithmic in received power
  std::uint8_t ambient = 0;    ///< 0..255
  bool weak = false;           ///< too little power for a usable range
  // Ground truth (SPEC §5).
  std::int32_t surface_id = -1;  ///< surface hit by the central ray, -1 = none
  double true_range_m = 0.0;     ///< exact range along the central ray, 0 = none
  bool mixed = false;            ///< the footprint straddled surfaces at different ranges
};

/// A pure function of each Beam: no state between calls, so blocks of beams may be measured
/// concurrently (the rig does, on disjoint blocks) and the result never depends on the thread.
class BeamSensor {
 public:
  virtual ~BeamSensor() = default;
  /// One beam.
  virtual BeamReturn measure_beam(const Beam& beam) const = 0;
  /// A block of beams into `out` (as long as `beams`). Each return equals measure_beam of its
  /// beam; a sensor overrides this to share work across the block (ray packets).
  virtual void measure_beams(std::span<const Beam> beams, std::span<BeamReturn> out) const {
    for (std::size_t i = 0; i < beams.size(); ++i) out[i] = measure_beam(beams[i]);
  }
  /// One beam with its key drawn from `rng` (exactly one value per call).
  BeamReturn measure(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& direction,
                     double temperature_c, std::mt19937_64& rng) const {
    return measure_beam(Beam{origin_m, direction, temperature_c, rng()});
  }
};

}  // namespace helix::sim
