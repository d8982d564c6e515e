#include "device/sim/sim_options.hpp"

namespace helix::sim {

const ParamTable<SimOptions>& SimOptions::params() {
  static const ParamTable<SimOptions> table = [] {
    using S = SimOptions;
    ParamTable<S> t("simulator");
    t.integer("seed", "seed", "", &S::seed, 0, 9.0e15,
              "random seed: the same seed gives the same samples");
    t.real("room_temperature_c", "room-temperature", "degC", &S::room_temperature_c, -20, 45,
           "sensor temperature at power-on (the thesis' rooms: 15–25 °C)");
    t.real("powered_s", "powered", "s", &S::powered_s, 0, 1e7,
           "how long the sensor has been powered when sampling starts (0 = cold start; "
           "the default is warmed up)");
    t.real("consumer_rate_samples_s", "consumer-rate", "samples/s", &S::consumer_rate_samples_s, 0,
           1e9,
           "slow-consumer model: samples per second the reader takes (the thesis wrote "
           "7000–11000/s to disk, Table 2.7); 0 = keeps up");
    t.boolean("track_encoders", "track-encoders", &S::track_encoders,
              "the library has tracked both encoders through an index pulse before sampling "
              "(off: positions count from the first sample until each index pulse)");
    t.integer("threads", "threads", "", &S::threads, 0, 256,
              "threads computing the sensor optics (0 = all cores); the samples are the same "
              "for any count");
    t.text("rig_pose", "pose", &S::rig_pose,
           "where the rig stands in the scene: x,y,z,yaw,pitch,roll (m, deg; yaw turns x "
           "towards z about the up axis y); empty = the scene's origin. Scans of one scene from "
           "several poses are registration's ground truth");
    return t;
  }();
  return table;
}

}  // namespace helix::sim
