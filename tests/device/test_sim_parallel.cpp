// The virtual rig's speed-ups must not change a single sample: the optics measured in blocks
// (beams sharing Embree packets) equal beam-by-beam measuring, and a scan is bit-identical for
// any thread count.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "device/sim/scene/builtin_scenes.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_device.hpp"

namespace helix::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same(const BeamReturn& a, const BeamReturn& b, std::size_t i) {
  EXPECT_TRUE(same_bits(a.range_m, b.range_m)) << i << ": " << a.range_m << " " << b.range_m;
  EXPECT_EQ(a.amplitude, b.amplitude) << i;
  EXPECT_EQ(a.ambient, b.ambient) << i;
  EXPECT_EQ(a.weak, b.weak) << i;
  EXPECT_EQ(a.surface_id, b.surface_id) << i;
  EXPECT_TRUE(same_bits(a.true_range_m, b.true_range_m)) << i;
  EXPECT_EQ(a.mixed, b.mixed) << i;
}

// Helix-like directions: the azimuth sweeping fast, the elevation slowly over ±60°.
std::vector<Beam> helix_beams(std::size_t n) {
  std::vector<Beam> beams(n);
  std::mt19937_64 keys(7);
  for (std::size_t i = 0; i < n; ++i) {
    const double q1 = 0.01 * static_cast<double>(i);
    const double q2 = (-60.0 + 120.0 * static_cast<double>(i) / static_cast<double>(n)) * kPi / 180;
    beams[i].direction =
        Eigen::Vector3d(std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1));
    beams[i].temperature_c = 30.0;
    beams[i].noise_key = keys();
  }
  return beams;
}

TEST(OpticsBatch, BlockEqualsBeamByBeamOnEveryScene) {
  for (const std::string name : {"flat-board", "two-objects", "corridor", "cylinder"}) {
    const Optics optics(load_builtin_scene(name), default_rig_profile());
    const std::vector<Beam> beams = helix_beams(3001);
    std::vector<BeamReturn> block(beams.size());
    optics.measure_beams(beams, block);
    // From an odd start too, so every beam shares its packet with other neighbours.
    std::vector<BeamReturn> shifted(beams.size() - 1);
    optics.measure_beams(std::span<const Beam>(beams).subspan(1), shifted);
    std::size_t other_noise = 0;
    for (std::size_t i = 0; i < beams.size(); ++i) {
      const BeamReturn one = optics.measure_beam(beams[i]);
      expect_same(block[i], one, i);
      if (i > 0) {
        expect_same(shifted[i - 1], one, i);
      }
      Beam rekeyed = beams[i];
      rekeyed.noise_key ^= 1;
      other_noise += !same_bits(optics.measure_beam(rekeyed).range_m, one.range_m);
    }
    // The comparison can fail: another key gives other noise.
    EXPECT_GT(other_noise, beams.size() * 9 / 10) << name;
  }
}

TEST(OpticsBatch, WrapperDrawsOneKeyPerBeam) {
  const Optics optics(load_builtin_scene("corridor"), default_rig_profile());
  std::mt19937_64 a(3), b(3);
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.1, 0.4).normalized();
  const BeamReturn r = optics.measure(Eigen::Vector3d::Zero(), d, 31.0, a);
  expect_same(r, optics.measure_beam(Beam{Eigen::Vector3d::Zero(), d, 31.0, b()}), 0);
  EXPECT_EQ(a(), b());
}

struct Scan {
  std::vector<Sample> samples;
  std::vector<SampleTruth> truth;
};

Scan simulate(const std::shared_ptr<const Optics>& optics, int threads, std::int64_t seed) {
  SimOptions o;
  o.keep_truth = true;
  o.threads = threads;
  o.seed = seed;
  SimDevice dev(optics, default_rig_profile(), o);
  AcquisitionParams p;
  p.sample_rate_hz = 50000;
  p.mirror_speed_deg_min = 3000;  // the whole 60° helix in 0.6 s: floor, walls and ceiling
  p.sampling_time_s = 0.6;
  dev.open();
  dev.configure(p);
  dev.start();
  Scan s;
  SampleBlock blk;
  while (dev.read(blk, std::chrono::milliseconds(0)))
    s.samples.insert(s.samples.end(), blk.samples.begin(), blk.samples.end());
  s.truth = dev.truth();
  return s;
}

void expect_same(const Scan& a, const Scan& b) {
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.truth.size(), b.truth.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k) differ += !(a.samples[k] == b.samples[k]);
  EXPECT_EQ(differ, 0u);
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    const SampleTruth &x = a.truth[k], &y = b.truth[k];
    ASSERT_TRUE(x.surface_id == y.surface_id && same_bits(x.true_range_m, y.true_range_m) &&
                x.mixed == y.mixed && same_bits(x.q1_rad, y.q1_rad) &&
                same_bits(x.q2_rad, y.q2_rad))
        << "truth of sample " << k;
  }
}

TEST(SimParallel, SameSamplesForAnyThreadCount) {
  for (const std::string name : {"corridor", "two-objects"}) {
    auto optics = std::make_shared<Optics>(load_builtin_scene(name), default_rig_profile());
    const Scan one = simulate(optics, 1, 5);
    ASSERT_EQ(one.samples.size(), 30000u);  // several blocks of SimRig::kBlockSamples
    for (int threads : {2, 3, 0}) {
      SCOPED_TRACE(name + ", threads " + std::to_string(threads));
      expect_same(one, simulate(optics, threads, 5));
    }
    // The comparison can fail: another seed changes the noise of most samples.
    const Scan other = simulate(optics, 2, 6);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < one.samples.size(); ++k)
      differ += !(one.samples[k] == other.samples[k]);
    EXPECT_GT(differ, one.samples.size() / 2) << name;
  }
}

}  // namespace
}  // namespace helix::sim
