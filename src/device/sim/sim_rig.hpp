#pragma once
/// The virtual rig's sample source: motors, warm-up and sensor optics at each sampling instant,
/// through the simulated HSIF card into the library layer. Deterministic: sample k depends only
/// on the seed and k, whatever SimOptions::threads is.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"
#include "device/hsif/library.hpp"
#include "device/sim/hsif_interface.hpp"
#include "device/sim/motors.hpp"
#include "device/sim/scene/beam_sensor.hpp"
#include "device/sim/sim_options.hpp"
#include "device/sim/warmup.hpp"

namespace helix::sim {

/// What really happened at one sample (SPEC §5 ground truth), indexed by stream index.
struct SampleTruth {
  std::int32_t surface_id = -1;  ///< surface hit by the central ray, -1 = none
  double true_range_m = 0.0;     ///< exact range along the central ray, 0 = none
  bool mixed = false;            ///< the footprint straddled surfaces at different ranges
  double q1_rad = 0.0;           ///< true beam azimuth (continuous, not quantised)
  double q2_rad = 0.0;           ///< true beam elevation
};

/// Samples are computed ahead in blocks of kBlockSamples (stream indices m·kBlockSamples …):
/// the motors, beam and optics of each sample are a pure function of its index and its noise
/// key, so a block's samples are measured in parallel chunks of kChunkBeams beams; the keys
/// (one mt19937_64 draw per sample, in order), the HSIF card and the library stay sequential.
class SimRig {
 public:
  static constexpr std::size_t kBlockSamples = 4096;
  static constexpr std::size_t kChunkBeams = 256;

  /// The library must already be configured with `params` (it is reset here). The beam starts
  /// at elevation −vertical_range/2 and sweeps upward; the head starts at a seeded angle.
  SimRig(const BeamSensor& sensor, const RigProfile& rig, const AcquisitionParams& params,
         const SimOptions& options, hsif::Library& library);
  ~SimRig();
  SimRig(const SimRig&) = delete;
  SimRig& operator=(const SimRig&) = delete;

  std::uint64_t total_samples() const { return total_; }
  std::uint64_t produced() const { return produced_; }
  /// Every sample produced and the FIFO emptied into the library, which has finished.
  bool done() const { return done_; }
  double interval_s() const { return interval_s_; }
  /// Time of the last produced sample (−interval before the first).
  double time_s() const { return (static_cast<double>(produced_) - 1.0) * interval_s_; }
  /// Time of the sample that will raise the next half-full interrupt (or of the last sample).
  double next_chunk_time_s() const;

  /// Produces through the next half-full interrupt (its chunk reaches the library); at the last
  /// sample, finishes. Returns the samples produced.
  std::uint64_t produce_chunk();
  /// Produces every sample with time ≤ t_s (interrupts served as they come).
  void produce_until(double t_s);
  /// End of sampling here: the FIFO's remainder reaches the library, which finishes.
  void finish();

  /// Sensor temperature at sampling time t (the warm-up curve continues during sampling).
  double temperature_c(double t_s) const { return warmup_.temperature_c(options_.powered_s + t_s); }
  const std::vector<SampleTruth>& truth() const { return truth_; }
  const RippleMotor& azimuth_motor() const { return azimuth_; }
  const RippleMotor& mirror_motor() const { return mirror_; }
  /// Beam elevation at t = 0.
  double start_elevation_deg() const { return start_elevation_deg_; }

 private:
  void produce_one();
  /// Computes the block of samples that starts at produced_.
  void compute_ahead();
  /// Samples [first, first + count) of the block: beams, optics, readings, truth.
  void compute_chunk(std::size_t first, std::size_t count);

  const BeamSensor& sensor_;
  const RigProfile rig_;
  SimOptions options_;
  hsif::Library& library_;
  HsifInterface card_;
  WarmupModel warmup_;
  RippleMotor azimuth_;
  RippleMotor mirror_;
  std::mt19937_64 rng_;
  double interval_s_;
  std::uint64_t total_;
  std::uint64_t produced_ = 0;
  bool done_ = false;
  double start_elevation_deg_;
  double azimuth_counts_per_deg_;
  double elevation_counts_per_deg_;
  std::vector<std::uint64_t> chunk_;
  std::vector<SampleTruth> truth_;

  // The block computed ahead: stream indices [ahead_first_, ahead_first_ + ahead_.size()).
  std::uint64_t ahead_first_ = 0;
  std::vector<Beam> beams_;
  std::vector<BeamReturn> returns_;
  std::vector<HsifReading> ahead_;
  std::vector<SampleTruth> ahead_truth_;
  struct Workers;
  std::unique_ptr<Workers> workers_;  ///< null: one thread
};

}  // namespace helix::sim
