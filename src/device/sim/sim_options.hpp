#pragma once
/// Options of the virtual rig that are not acquisition parameters: seed, the sensor's power-on
/// history, the slow-consumer model, and whether the library has tracked the encoders already.

#include <cstdint>
#include <string>

#include "core/params.hpp"

namespace helix::sim {

struct SimOptions {
  std::int64_t seed = 1;             ///< same seed → identical samples
  double room_temperature_c = 20.0;  ///< sensor temperature at power-on (2.4.2: 15–25 °C)
  double powered_s = 1800.0;         ///< sensor powered this long before sampling (warmed up)
  double consumer_rate_samples_s =
      0.0;                     ///< slow-consumer model: samples/s the reader takes; 0 = keeps up
  bool track_encoders = true;  ///< library tracked both index pulses before sampling
  bool keep_truth = false;     ///< record the ground truth of every sample (SimDevice::truth)
  int threads = 1;  ///< threads measuring the optics (0 = all cores); never changes a sample
  /// Where the rig stands in the scene: "x,y,z,yaw,pitch,roll" (m, deg; scene/rig_pose.hpp),
  /// empty = at the scene's origin. Applied where the scene is loaded (sim::place_rig).
  std::string rig_pose;

  static const ParamTable<SimOptions>& params();
};

/// How the device paces its samples.
enum class Pacing {
  real_time,            ///< a background thread produces at the actual sample rate
  as_fast_as_possible,  ///< produced on demand in read(): deterministic, no sleeping
};

}  // namespace helix::sim
