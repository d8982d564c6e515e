#pragma once
/// Small stand-ins for the scene optics, so the rig's motion and interface are tested alone.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "device/sim/scene/beam_sensor.hpp"

namespace helix::test {

/// Every beam returns the same range (plus optional seeded noise): a spherical room.
class ConstantSensor : public sim::BeamSensor {
 public:
  explicit ConstantSensor(double range_m = 3.0, double noise_m = 0.0, std::uint8_t amplitude = 120)
      : range_m_(range_m), noise_m_(noise_m), amplitude_(amplitude) {}
  sim::BeamReturn measure_beam(const sim::Beam& beam) const override {
    sim::BeamReturn r;
    r.range_m = range_m_;
    if (noise_m_ > 0) {
      std::mt19937_64 rng(beam.noise_key);
      r.range_m += std::normal_distribution<double>(0.0, noise_m_)(rng);
    }
    r.amplitude = amplitude_;
    r.ambient = 10;
    r.surface_id = 0;
    r.true_range_m = range_m_;
    return r;
  }

 private:
  double range_m_, noise_m_;
  std::uint8_t amplitude_;
};

/// An axis-aligned box room around the mirror centre, exact ranges: for geometry checks.
/// Surfaces: 0/1 walls at x = lo/hi, 2 floor, 3 ceiling, 4/5 walls at z = lo/hi.
class BoxRoomSensor : public sim::BeamSensor {
 public:
  BoxRoomSensor(Eigen::Vector3d lo, Eigen::Vector3d hi) : lo_(lo), hi_(hi) {}
  sim::BeamReturn measure_beam(const sim::Beam& beam) const override {
    const Eigen::Vector3d& origin = beam.origin_m;
    const Eigen::Vector3d& d = beam.direction;
    double best = std::numeric_limits<double>::infinity();
    int id = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (d[axis] == 0.0) continue;
      const double wall = d[axis] > 0 ? hi_[axis] : lo_[axis];
      const double t = (wall - origin[axis]) / d[axis];
      if (t > 0 && t < best) {
        best = t;
        const int side = d[axis] > 0 ? 1 : 0;
        id = axis == 0 ? side : axis == 1 ? 2 + side : 4 + side;
      }
    }
    sim::BeamReturn r;
    r.range_m = best;
    r.true_range_m = best;
    r.surface_id = id;
    r.amplitude = 100;
    return r;
  }

 private:
  Eigen::Vector3d lo_, hi_;
};

}  // namespace helix::test
