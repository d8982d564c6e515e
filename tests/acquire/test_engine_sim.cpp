// The engine on the virtual rig: the zero-loss claims at 50 000 samples/s with the
// library's smallest buffer, the thesis' losing rows of Tables 2.7 and 2.9, and overflow counted
// exactly when the consumer is slow (the rig's slow-consumer model, a slow listener).

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "device/drivers/catalog.hpp"
#include "acquire/engine.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace helix::acquire {
namespace {

using drivers::DeviceRequest;
using drivers::make_device;

std::string out_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "helix-engine-sim" / info->name();
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

DeviceRequest sim_request(bool fast, double consumer_rate = 0) {
  DeviceRequest r;
  r.spec = "sim:flat-board";
  r.as_fast_as_possible = fast;
  r.sim.consumer_rate_samples_s = consumer_rate;
  return r;
}

AcquisitionParams params(double rate, std::int64_t buffer, std::int64_t threshold, double time_s) {
  AcquisitionParams p;
  p.sample_rate_hz = rate;
  p.buffer_size_samples = buffer;
  p.callback_threshold_samples = threshold;
  p.sampling_time_s = time_s;
  return p;
}

std::uint64_t expected_samples(const AcquisitionParams& p) {
  const auto us = static_cast<std::int64_t>(std::llround(p.sampling_time_s * 1e6));
  const std::int64_t interval = sample_interval_us(p.sample_rate_hz);
  return static_cast<std::uint64_t>((us + interval - 1) / interval);
}

struct Recorded {
  nlohmann::json summary;
  io::RecordingContents recording;
};

Recorded record(const DeviceRequest& request, const AcquisitionParams& p, const std::string& path,
                BlockListener listener = {}) {
  auto dev = make_device(request);
  AcquireOptions o;
  o.output = path;
  o.wait_for_room = request.as_fast_as_possible;
  o.sync_on_close = false;
  Acquisition acq(*dev, p, o);
  if (listener) acq.add_listener(std::move(listener));
  acq.start();
  Recorded run;
  run.summary = acq.wait();
  run.recording = io::read_recording(path);
  return run;
}

/// The device's whole stream, drained directly (no engine): blocks with their gaps.
struct Reference {
  std::vector<Sample> by_index;  // all produced stream positions; lost ones stay default
  std::vector<io::Gap> gaps;
  std::uint64_t produced = 0;
};

Reference drain_directly(const DeviceRequest& request, const AcquisitionParams& p) {
  auto dev = make_device(request);
  dev->open();
  dev->configure(p);
  dev->start();
  Reference ref;
  SampleBlock b;
  while (true) {
    if (!dev->read(b, std::chrono::milliseconds(200))) {
      if (dev->status().finished) break;
      continue;
    }
    if (b.lost_before > 0) ref.gaps.push_back({b.first_index - b.lost_before, b.lost_before});
    ref.by_index.resize(b.first_index + b.samples.size());
    std::copy(b.samples.begin(), b.samples.end(),
              ref.by_index.begin() + static_cast<std::ptrdiff_t>(b.first_index));
  }
  ref.produced = ref.by_index.size();
  return ref;
}

void expect_zero_loss(const Recorded& run, std::uint64_t expected) {
  const auto& s = run.summary;
  EXPECT_TRUE(s["ok"].get<bool>()) << s.dump();
  EXPECT_EQ(s["received"].get<std::uint64_t>(), expected);
  EXPECT_EQ(s["written"].get<std::uint64_t>(), expected);
  EXPECT_EQ(s["dropped"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(s["gaps"].get<std::uint64_t>(), 0u);
  EXPECT_TRUE(run.recording.recovery.intact());
  EXPECT_EQ(run.recording.samples.size(), expected);
  EXPECT_TRUE(run.recording.gaps.empty());
}

TEST(EngineSim, RealTime50kPerSecondBuffer5000Threshold1000ShortScanLosesNothing) {
  // In real time (the rig paced by the clock) for 3 s: 150 000 samples, none dropped.
  const AcquisitionParams p = params(50000, 5000, 1000, 3.0);
  const Recorded run = record(sim_request(false), p, out_path("rt.hxs"));
  expect_zero_loss(run, 150000);
  EXPECT_GT(run.summary["elapsed_s"].get<double>(), 2.9);  // it really was paced
  EXPECT_LE(run.summary["peak_buffered"].get<std::uint64_t>(), 5000u);
  EXPECT_EQ(run.summary["jumps"].get<std::uint64_t>(), 0u);
}

TEST(EngineSim, AsFastAsPossibleFull20sScanAt50kBuffer5000Threshold1000LosesNothing) {
  // The whole 20 s scan of the issue (60° at 90 °/min), faster than real time, same buffer and
  // threshold: 1 000 000 samples, every one on disk in stream order.
  const AcquisitionParams p = params(50000, 5000, 1000, 20.0);
  const Recorded run = record(sim_request(true), p, out_path("fast20.hxs"));
  expect_zero_loss(run, 1000000);
  EXPECT_EQ(run.summary["jumps"].get<std::uint64_t>(), 0u);
  const auto& runs = run.recording.runs;
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].first_index, 0u);
}

TEST(EngineSim, Table27RowsThatLostDataLoseNothingInRealTime) {
  // Table 2.7 (460 °/s, threshold 1000): these buffer sizes and rates overflowed in the thesis
  // (jumps from the overwritten buffer). Here, in real time, each loses nothing. 1 s per row
  // instead of 15 s keeps the test short; the buffer is what the row used.
  const std::pair<std::int64_t, double> rows[] = {{200000, 20000}, {100000, 12000}, {100000, 15000},
                                                  {100000, 20000}, {50000, 12000},  {50000, 15000},
                                                  {50000, 20000},  {30000, 9000},   {30000, 10000},
                                                  {30000, 12000},  {30000, 15000},  {30000, 20000}};
  for (const auto& [buffer, rate] : rows) {
    SCOPED_TRACE("buffer " + std::to_string(buffer) + ", rate " + std::to_string(rate));
    const AcquisitionParams p = params(rate, buffer, 1000, 1.0);
    const Recorded run = record(sim_request(false), p, out_path("row.hxs"));
    expect_zero_loss(run, expected_samples(p));
    // Table 2.6: at 460 °/s, 10 000 samples/s and above take every count; the thesis' jumps in
    // these rows were its overflow.
    if (rate >= 10000) {
      EXPECT_EQ(run.summary["jumps"].get<std::uint64_t>(), 0u);
    }
  }
}

TEST(EngineSim, Table29EveryCallbackThresholdWritesTheRemainder) {
  // Table 2.9 (buffer 800 000, 15 s): the thesis never wrote the last partial block (140 000 of
  // 150 000 with threshold 20 000). Here every threshold writes all of it.
  const std::pair<double, std::vector<std::int64_t>> rows[] = {
      {10000.0, {100, 500, 1000, 3000, 5000, 10000, 15000, 20000}},
      {20000.0, {100, 20000}}};  // the smallest and the largest of the 20 000 samples/s rows
  for (const auto& [rate, thresholds] : rows) {
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
      // Under ASan + UBSan (HELIX_TEST_SANITIZED) every other threshold and the largest, 6 of the
      // 10 scans; Release scans them all.
      if (HELIX_TEST_SANITIZED && k % 2 == 1 && k + 1 != thresholds.size()) continue;
      const std::int64_t threshold = thresholds[k];
      SCOPED_TRACE("rate " + std::to_string(rate) + ", threshold " + std::to_string(threshold));
      const AcquisitionParams p = params(rate, 800000, threshold, 15.0);
      const Recorded run = record(sim_request(true), p, out_path("t29.hxs"));
      expect_zero_loss(run, rate == 10000.0 ? 150000u : 300000u);
    }
  }
}

TEST(EngineSim, RigSlowConsumerOverflowIsCountedExactlyWithGapsWhereTheSamplesWereLost) {
  // The rig's slow-consumer model (the thesis' ≈ 8000 samples/s to disk) at 20 000 samples/s with
  // the smallest buffer: the library overflows. The engine writes every sample it gets and a gap
  // record for every loss, at the stream index the device reported.
  const AcquisitionParams p = params(20000, 5000, 1000, 5.0);
  const DeviceRequest request = sim_request(true, 8000);
  const Recorded run = record(request, p, out_path("slowrig.hxs"));
  const Reference ref = drain_directly(request, p);
  const auto& s = run.summary;
  EXPECT_EQ(ref.produced, 100000u);
  EXPECT_EQ(s["received"].get<std::uint64_t>(), ref.produced);
  EXPECT_GT(s["dropped"].get<std::uint64_t>(), 50000u);
  EXPECT_EQ(s["dropped"].get<std::uint64_t>(), ref.produced - s["written"].get<std::uint64_t>());
  EXPECT_EQ(s["device_lost"], s["dropped"]);
  EXPECT_EQ(run.recording.gaps, ref.gaps);
  for (const auto& r : run.recording.runs)
    for (std::size_t i = 0; i < r.count; ++i)
      ASSERT_EQ(run.recording.samples[r.offset + i], ref.by_index[r.first_index + i]);
  EXPECT_EQ(run.recording.lost_samples() + run.recording.samples.size(), ref.produced);
}

TEST(EngineSim, SlowListenerInRealTimeOverflowsTheEngineAndCountsItExactly) {
  // A listener that needs 40 ms per 1000-sample block (25 000 samples/s) behind a rig at 50 000
  // samples/s in real time: the engine's buffer of 5000 overflows. Every written sample is the
  // rig's sample at that stream index (the rig is deterministic: the same seed as fast as
  // possible gives the reference), and the gaps cover exactly the rest.
  const AcquisitionParams p = params(50000, 5000, 1000, 2.0);
  const Recorded run = record(
      sim_request(false), p, out_path("slowlistener.hxs"),
      [](const SampleBlock&) { std::this_thread::sleep_for(std::chrono::milliseconds(40)); });
  const Reference ref = drain_directly(sim_request(true), p);
  const auto& s = run.summary;
  EXPECT_EQ(s["received"].get<std::uint64_t>(), 100000u);
  EXPECT_GT(s["engine_dropped"].get<std::uint64_t>(), 20000u);
  EXPECT_EQ(s["device_lost"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(s["dropped"].get<std::uint64_t>(), 100000u - s["written"].get<std::uint64_t>());
  const auto& rec = run.recording;
  EXPECT_EQ(rec.lost_samples(), s["dropped"].get<std::uint64_t>());
  EXPECT_EQ(rec.lost_samples() + rec.samples.size(), 100000u);
  EXPECT_EQ(rec.recovery.missing_samples, 0u);
  for (const auto& r : rec.runs)
    for (std::size_t i = 0; i < r.count; ++i)
      ASSERT_EQ(rec.samples[r.offset + i], ref.by_index[r.first_index + i]);
}

}  // namespace
}  // namespace helix::acquire
