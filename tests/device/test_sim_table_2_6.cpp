#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "core/jump_counter.hpp"
#include "device/sim/sim_device.hpp"
#include "fake_beam_sensor.hpp"

namespace helix::sim {
namespace {

// Table 2.6 out of the motor model: for each speed band, a simulated 10 s scan (buffer 800000,
// callback threshold 1000, as the thesis set them) has RawE1 jumps (Eq. 3.20) at the two lower
// sample rates where the thesis saw them and none at the two higher ones. The counts need not
// match the thesis'; the zero / non-zero pattern must, for every seed.
struct Band {
  double speed_deg_s;  // centre of the thesis' band
  double rates[4];     // the thesis' four sample rates: jumps, jumps, none, none
  int thesis_turns;    // "number of turns of scanner head" at the first clean rate
};
const Band kBands[] = {
    {360, {6000, 7000, 8000, 9000}, 10},     {410, {7000, 8000, 9000, 10000}, 11},
    {460, {8000, 9000, 10000, 11000}, 13},   {510, {9000, 10000, 11000, 12000}, 13},
    {560, {10000, 11000, 12000, 13000}, 16}, {610, {11000, 12000, 13000, 14000}, 17}};

struct Result {
  std::uint64_t jumps = 0, tours = 0, samples = 0;
};

Result scan(double speed, double rate, std::int64_t seed) {
  SimOptions o;
  o.seed = seed;
  SimDevice dev(std::make_shared<test::ConstantSensor>(), default_rig_profile(), o);
  AcquisitionParams p;
  p.scanner_speed_deg_s = speed;
  p.sample_rate_hz = rate;
  p.sampling_time_s = 10;
  p.buffer_size_samples = 800000;
  p.callback_threshold_samples = 1000;
  dev.open();
  dev.configure(p);
  dev.start();
  JumpCounter counter(6152);
  SampleBlock blk;
  Result r;
  while (dev.read(blk, std::chrono::milliseconds(0))) {
    EXPECT_EQ(blk.lost_before, 0u);
    for (const Sample& s : blk.samples) counter.add(s);
  }
  r.jumps = counter.jumps();
  r.tours = counter.tours();
  r.samples = counter.samples();
  return r;
}

class Table26 : public ::testing::TestWithParam<Band> {};

TEST_P(Table26, JumpsBelowAndNoneFromTheThesisRate) {
  const Band& band = GetParam();
  for (std::int64_t seed : {1, 2, 3}) {
    Result r[4];
    for (int i = 0; i < 4; ++i) r[i] = scan(band.speed_deg_s, band.rates[i], seed);
    std::printf(
        "  %3.0f deg/s seed %lld: %5.0f:%5llu  %5.0f:%5llu  %5.0f:%llu  %5.0f:%llu  (turns %llu)\n",
        band.speed_deg_s, static_cast<long long>(seed), band.rates[0],
        static_cast<unsigned long long>(r[0].jumps), band.rates[1],
        static_cast<unsigned long long>(r[1].jumps), band.rates[2],
        static_cast<unsigned long long>(r[2].jumps), band.rates[3],
        static_cast<unsigned long long>(r[3].jumps),
        static_cast<unsigned long long>(r[2].tours - 1));
    EXPECT_GT(r[0].jumps, 0u) << band.rates[0];
    EXPECT_GT(r[1].jumps, 0u) << band.rates[1];
    EXPECT_GT(r[0].jumps, r[1].jumps);  // fewer jumps as the rate rises, as in the thesis
    EXPECT_EQ(r[2].jumps, 0u) << band.rates[2];
    EXPECT_EQ(r[3].jumps, 0u) << band.rates[3];
    // Head turns in 10 s (wraps of RawE1): the model turns at the mean speed, and the thesis
    // counted about as many (9–17 over the bands).
    const double wraps = static_cast<double>(r[2].tours - 1);
    EXPECT_NEAR(wraps, band.speed_deg_s * 10 / 360, 1.0);
    EXPECT_NEAR(wraps, band.thesis_turns, 2.0);
  }
}

INSTANTIATE_TEST_SUITE_P(SpeedBands, Table26, ::testing::ValuesIn(kBands),
                         [](const auto& band_info) {
                           return "speed_" +
                                  std::to_string(static_cast<int>(band_info.param.speed_deg_s));
                         });

}  // namespace
}  // namespace helix::sim
