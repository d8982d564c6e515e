#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/jump_counter.hpp"
#include "device/sim/sim_device.hpp"
#include "fake_beam_sensor.hpp"

namespace helix::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Drained {
  std::vector<Sample> samples;
  std::vector<SampleBlock> blocks;  // without their samples
  std::uint64_t lost = 0;
};

// Drains a device: checks that blocks follow on (stream indices count the lost samples) from
// stream index `next`.
Drained drain(Device& dev, std::uint64_t next = 0,
              std::chrono::milliseconds timeout = std::chrono::milliseconds(2000)) {
  Drained run;
  SampleBlock blk;
  while (true) {
    if (!dev.read(blk, timeout)) {
      if (dev.status().finished) break;
      continue;
    }
    EXPECT_EQ(blk.first_index, next + blk.lost_before);
    next = blk.first_index + blk.samples.size();
    run.lost += blk.lost_before;
    run.samples.insert(run.samples.end(), blk.samples.begin(), blk.samples.end());
    blk.samples.clear();
    run.blocks.push_back(blk);
  }
  return run;
}

AcquisitionParams short_scan(double seconds = 2.0, double rate = 10000) {
  AcquisitionParams p;
  p.sample_rate_hz = rate;
  p.sampling_time_s = seconds;
  return p;
}

std::unique_ptr<SimDevice> make(std::shared_ptr<const BeamSensor> sensor, SimOptions o = {},
                                Pacing pacing = Pacing::as_fast_as_possible) {
  return std::make_unique<SimDevice>(std::move(sensor), default_rig_profile(), o, pacing, "test");
}

TEST(SimDevice, SameSeedSameSamplesOtherSeedOthers) {
  auto sensor = std::make_shared<test::ConstantSensor>(3.0, 0.002);
  auto scan = [&](std::int64_t seed) {
    SimOptions o;
    o.seed = seed;
    auto dev = make(sensor, o);
    dev->open();
    dev->configure(short_scan(1.0));
    dev->start();
    return drain(*dev).samples;
  };
  const auto a = scan(7), b = scan(7), c = scan(8);
  ASSERT_EQ(a.size(), 10000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_NE(a.front().raw_e1, c.front().raw_e1);  // the head starts at a seeded angle
}

TEST(SimDevice, DeliversEverySampleInThresholdBlocksAndFlushesTheRemainder) {
  auto dev = make(std::make_shared<test::ConstantSensor>());
  dev->open();
  AcquisitionParams p = short_scan(1.2345, 10000);  // 12345 samples
  p.callback_threshold_samples = 1000;
  dev->configure(p);
  EXPECT_EQ(dev->total_samples(), 12345u);
  dev->start();
  const Drained run = drain(*dev);
  ASSERT_EQ(run.samples.size(), 12345u);
  for (std::size_t i = 0; i + 1 < run.blocks.size(); ++i)
    EXPECT_EQ(run.blocks[i].first_index, i * 1000);
  EXPECT_EQ(run.blocks.size(), 13u);  // 12 full blocks and the 345 remainder
  EXPECT_EQ(run.lost, 0u);
  const DeviceStatus s = dev->status();
  EXPECT_TRUE(s.finished);
  EXPECT_FALSE(s.running);
  EXPECT_EQ(s.delivered_samples, 12345u);
  EXPECT_EQ(s.lost_samples, 0u);
  EXPECT_EQ(dev->produced_samples(), 12345u);
  EXPECT_EQ(run.samples.back().time_ns, 12344LL * 100 * 1000);
}

TEST(SimDevice, SlowConsumerOverflowsAndEveryLostSampleIsCounted) {
  // The thesis' program wrote ≈ 7000–11000 samples/s to disk (Tables 2.7–2.9). With the
  // library's smallest buffer and 20000 samples/s it overflows; helixscan counts every loss.
  SimOptions o;
  o.consumer_rate_samples_s = 8000;
  auto dev = make(std::make_shared<test::ConstantSensor>(), o);
  dev->open();
  AcquisitionParams p = short_scan(5.0, 20000);
  p.buffer_size_samples = 5000;
  p.callback_threshold_samples = 1000;
  dev->configure(p);
  dev->start();
  const Drained run = drain(*dev);
  const DeviceStatus s = dev->status();
  EXPECT_EQ(dev->produced_samples(), 100000u);
  EXPECT_GT(run.lost, 50000u);
  EXPECT_EQ(run.samples.size() + run.lost,
            dev->produced_samples());  // delivered + lost == produced
  EXPECT_EQ(s.delivered_samples, run.samples.size());
  EXPECT_EQ(s.lost_samples, run.lost);
  // ≈ what the reader can take in 5 s plus the buffer it drains afterwards.
  EXPECT_NEAR(static_cast<double>(run.samples.size()), 8000 * 5.0 + 5000, 3000);
  // The overflow breaks RawE1's continuity (Table 2.8) — but at a gap the reader is told of.
  JumpCounter jumps(6152);
  for (const Sample& x : run.samples) jumps.add(x);
  std::uint64_t gaps = 0;
  for (const auto& b : run.blocks) gaps += b.lost_before > 0;
  EXPECT_GT(gaps, 10u);
  EXPECT_GE(jumps.jumps(), gaps - 1);
}

TEST(SimDevice, LargeBufferAbsorbsTheSlowConsumer) {
  // Table 2.7: a buffer of at least sampling time × rate loses nothing, however slow the disk.
  SimOptions o;
  o.consumer_rate_samples_s = 7000;
  auto dev = make(std::make_shared<test::ConstantSensor>(), o);
  dev->open();
  AcquisitionParams p = short_scan(3.0, 12000);
  p.buffer_size_samples = 36000;
  dev->configure(p);
  dev->start();
  const Drained run = drain(*dev);
  EXPECT_EQ(run.lost, 0u);
  EXPECT_EQ(run.samples.size(), dev->total_samples());  // 3 s at 12048.19 samples/s (83 µs)
  JumpCounter jumps(6152);
  for (const Sample& x : run.samples) jumps.add(x);
  EXPECT_EQ(jumps.jumps(), 0u);  // 12000 samples/s is above 460 °/s's no-jump rate
}

TEST(SimDevice, StopEarlyDeliversWhatWasSampled) {
  auto dev = make(std::make_shared<test::ConstantSensor>());
  dev->open();
  dev->configure(short_scan(10.0));
  dev->start();
  SampleBlock blk;
  ASSERT_TRUE(dev->read(blk, std::chrono::milliseconds(100)));
  std::uint64_t got = blk.samples.size();
  dev->stop();
  got += drain(*dev, got).samples.size();
  EXPECT_EQ(got, dev->produced_samples());
  EXPECT_LT(got, 100000u);
  EXPECT_TRUE(dev->status().finished);
}

TEST(SimDevice, BeamSweepsFromBelowTheHorizonAndEncodersMatchTheTrueAngles) {
  // A box room: reconstructing each sample as processing will (Q1 from RawE1, Q2 = 2·E2) puts
  // it on the wall the true beam hit, within the encoders' quantisation.
  const Eigen::Vector3d lo(-3.0, -0.575, -2.5), hi(4.0, 2.0, 3.5);
  SimOptions o;
  o.keep_truth = true;
  auto dev = make(std::make_shared<test::BoxRoomSensor>(lo, hi), o);
  dev->open();
  AcquisitionParams p = short_scan(0, 20000);
  p.vertical_range_deg = 60;
  p.sampling_time_s = sampling_time_for_vertical_range_s(60, 90, dev->rig());  // 20 s
  p.max_range_m = 15;
  dev->configure(p);
  dev->start();
  const Drained run = drain(*dev);
  const auto& truth = dev->truth();
  ASSERT_EQ(run.samples.size(), 400000u);
  ASSERT_EQ(truth.size(), run.samples.size());
  EXPECT_NEAR(truth.front().q2_rad * 180 / kPi, -30.0, 1e-6);
  EXPECT_NEAR(truth.back().q2_rad * 180 / kPi, 30.0, 0.05);
  EXPECT_NEAR(run.samples.front().e2_deg, 345.0, 1e-4);  // 2 × 345° ≡ −30°
  bool wrapped = false;
  double worst_m = 0;
  std::uint64_t floor_hits = 0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const Sample& s = run.samples[k];
    ASSERT_GE(s.raw_e1, 1u);
    ASSERT_LE(s.raw_e1, 6152u);
    ASSERT_EQ(s.status & sample_status::kEncoderUnknown, 0);
    ASSERT_LT(s.e2_deg, 360.0);
    if (k && s.e2_deg < run.samples[k - 1].e2_deg) wrapped = true;
    // The true angle lies in the count's bin [RawE1 − 1, RawE1) × 360/6152.
    const double q1_true = std::fmod(truth[k].q1_rad * 180 / kPi, 360.0);
    const double bin = 360.0 / 6152;
    ASSERT_GE(q1_true, (s.raw_e1 - 1) * bin - 1e-6);
    ASSERT_LT(q1_true, s.raw_e1 * bin + 1e-6);
    const double q2 = (2.0 * s.e2_deg) * kPi / 180, q1 = (s.raw_e1 - 0.5) * bin * kPi / 180;
    const Eigen::Vector3d pt =
        s.range_m *
        Eigen::Vector3d(std::cos(q2) * std::cos(q1), std::sin(q2), std::cos(q2) * std::sin(q1));
    double d = 1e9;  // distance to the nearest wall plane
    for (int a = 0; a < 3; ++a) d = std::min({d, std::abs(pt[a] - lo[a]), std::abs(pt[a] - hi[a])});
    worst_m = std::max(worst_m, d);
    floor_hits += truth[k].surface_id == 2;
  }
  EXPECT_TRUE(wrapped);  // E2 passes the mirror's index (beam horizontal) mid-scan
  // Half a count of azimuth at ≤ 6 m: 3 mm; plus the range word's LSB.
  EXPECT_LT(worst_m, 0.004);
  EXPECT_GT(floor_hits, 10000u);  // below the horizon the floor is in view
}

TEST(SimDevice, ColdLibraryFlagsPositionsUntilTheIndexPulses) {
  SimOptions o;
  o.track_encoders = false;
  auto dev = make(std::make_shared<test::ConstantSensor>(), o);
  dev->open();
  dev->configure(short_scan(2.0, 20000));
  dev->start();
  const Drained run = drain(*dev);
  ASSERT_FALSE(run.samples.empty());
  EXPECT_TRUE(run.samples.front().status & sample_status::kEncoderUnknown);
  EXPECT_EQ(run.samples.front().raw_e1, 1u);  // relative to the first sample
  // 2 s at 460 °/s is 2.6 head turns: two or three index pulses, each seen (20000 samples/s).
  const std::uint64_t pulses = dev->library().azimuth().index_pulses();
  EXPECT_GE(pulses, 2u);
  EXPECT_LE(pulses, 3u);
  // E2 stays unknown (the mirror's index is far off), so every sample is flagged.
  for (const Sample& x : run.samples) ASSERT_TRUE(x.status & sample_status::kEncoderUnknown);
  // At the first azimuth index RawE1 snaps to 1, wherever the relative count had got to.
  std::size_t k = 0;
  while (k < run.samples.size() && !(run.samples[k].status & sample_status::kIndexAzimuth)) ++k;
  ASSERT_LT(k, run.samples.size());
  EXPECT_EQ(run.samples[k].raw_e1, 1u);
  EXPECT_NE(run.samples[k - 1].raw_e1, 6152u);
  EXPECT_FALSE(dev->library().elevation().referenced());  // the mirror's index is far off
}

TEST(SimDevice, IndexPulsesOnTheGeneralPurposeInputs) {
  auto dev = make(std::make_shared<test::ConstantSensor>());
  dev->open();
  dev->configure(short_scan(2.0, 20000));
  dev->start();
  const Drained run = drain(*dev);
  std::uint64_t pulses = 0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const bool idx = run.samples[k].status & sample_status::kIndexAzimuth;
    if (idx) {
      EXPECT_EQ(run.samples[k].raw_e1, 1u);  // the pulse marks count 0 → RawE1 1
    }
    pulses += idx && (k == 0 || !(run.samples[k - 1].status & sample_status::kIndexAzimuth));
  }
  EXPECT_EQ(pulses, dev->library().azimuth().index_pulses());
  EXPECT_GE(pulses, 2u);
  EXPECT_EQ(dev->library().azimuth().index_mismatches(), 0u);
}

TEST(SimDevice, ColdStartWarmsUpDuringSampling) {
  SimOptions o;
  o.powered_s = 0;
  o.room_temperature_c = 18;
  auto dev = make(std::make_shared<test::ConstantSensor>(), o);
  dev->open();
  EXPECT_NEAR(dev->read_temperature_c(), 18.0, 1e-9);
  dev->configure(short_scan(60.0, 1000));
  dev->start();
  const Drained run = drain(*dev);
  EXPECT_FLOAT_EQ(run.samples.front().temperature_c, 18.0f);
  EXPECT_GT(run.samples.back().temperature_c, 19.5f);  // a minute of heating
  EXPECT_GT(dev->read_temperature_c(), 19.5);
  auto warm = make(std::make_shared<test::ConstantSensor>());
  warm->open();
  EXPECT_DOUBLE_EQ(warm->read_temperature_c(), 33.5);  // default: warmed up
}

TEST(SimDevice, InvalidParametersNameTheFlag) {
  auto dev = make(std::make_shared<test::ConstantSensor>());
  EXPECT_THROW(dev->configure(short_scan()), Error);  // not open
  dev->open();
  EXPECT_THROW(dev->start(), Error);  // not configured
  AcquisitionParams p = short_scan();
  p.sample_rate_hz = 60000;
  try {
    dev->configure(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_NE(std::string(e.what()).find("--sample-rate"), std::string::npos);
  }
  p = short_scan();
  p.buffer_size_samples = 6000;
  p.callback_threshold_samples = 7000;
  EXPECT_THROW(dev->configure(p), Error);
  EXPECT_EQ(dev->name(), "sim:test");
}

TEST(SimDevice, RealTimeDeliversAtTheActualRate) {
  // Loose bounds: the machine is shared. 1.5 s at 20000 samples/s = 30000 samples.
  auto dev = make(std::make_shared<test::ConstantSensor>(), {}, Pacing::real_time);
  dev->open();
  dev->configure(short_scan(1.5, 20000));
  const auto t0 = std::chrono::steady_clock::now();
  dev->start();
  SampleBlock blk;
  ASSERT_TRUE(dev->read(blk, std::chrono::milliseconds(2000)));
  const double first_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(first_s, 1.0);  // blocks arrive while sampling, not at the end
  EXPECT_TRUE(dev->status().running);
  std::uint64_t got = blk.samples.size() + drain(*dev, blk.samples.size()).samples.size();
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(got, 30000u);
  EXPECT_GT(total_s, 1.4);  // cannot run ahead of the clock
  EXPECT_LT(total_s, 6.0);
  EXPECT_EQ(dev->status().lost_samples, 0u);
}

TEST(SimDevice, RealTimeSlowConsumerCountsItsLosses) {
  SimOptions o;
  o.consumer_rate_samples_s = 10000;
  auto dev = make(std::make_shared<test::ConstantSensor>(), o, Pacing::real_time);
  dev->open();
  AcquisitionParams p = short_scan(1.0, 40000);
  p.buffer_size_samples = 5000;
  dev->configure(p);
  dev->start();
  const Drained run = drain(*dev);
  EXPECT_GT(run.lost, 0u);
  EXPECT_EQ(run.samples.size() + run.lost, dev->produced_samples());
  EXPECT_EQ(dev->produced_samples(), 40000u);
}

TEST(SimDevice, RealTimeStopFinishesCleanly) {
  auto dev = make(std::make_shared<test::ConstantSensor>(), {}, Pacing::real_time);
  dev->open();
  dev->configure(short_scan(30.0, 10000));
  dev->start();
  SampleBlock blk;
  ASSERT_TRUE(dev->read(blk, std::chrono::milliseconds(2000)));
  dev->stop();
  const std::uint64_t got = blk.samples.size() + drain(*dev, blk.samples.size()).samples.size();
  EXPECT_EQ(got, dev->produced_samples());
  EXPECT_LT(got, 300000u);
  EXPECT_TRUE(dev->status().finished);
}

// 2.4.2: a cold sensor warms from power-on. In real time the virtual rig's clock is the wall
// clock from open() (so "wait until warm" can finish while it stands open); as fast as possible
// it runs only while sampling, and an idle rig keeps its temperature.
TEST(SimDevice, AColdSensorWarmsOnTheWallClockInRealTimeOnly) {
  SimOptions o;
  o.powered_s = 0;
  o.room_temperature_c = 18;
  auto real = make(std::make_shared<test::ConstantSensor>(), o, Pacing::real_time);
  real->open();
  const double t0 = real->status().temperature_c;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const double t1 = real->status().temperature_c;
  EXPECT_NEAR(t0, 18.0, 0.05);
  EXPECT_GT(t1, t0);
  auto fast = make(std::make_shared<test::ConstantSensor>(), o, Pacing::as_fast_as_possible);
  fast->open();
  const double f0 = fast->status().temperature_c;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(fast->status().temperature_c, f0);
}

}  // namespace
}  // namespace helix::sim
