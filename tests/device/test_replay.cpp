#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <vector>

#include "core/error.hpp"
#include "device/replay/replay_device.hpp"
#include "io/hxs_fixture.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/hxs/hxs_writer.hpp"
#include "io/thesis/thesis_text.hpp"

namespace helix::replay {
namespace {

using io::test::make_samples;

struct Recorded {
  std::string path;
  std::vector<Sample> samples;  // in order
  std::vector<io::Gap> gaps;
};

/// 3000 samples, a gap of 500, 6500 samples, a gap of 7 at the end: 1 s of stream at 10 kHz.
Recorded record(const std::string& name) {
  Recorded r;
  r.path = ::testing::TempDir() + name;
  // A rising temperature: each sample must replay its own.
  const auto a = make_samples(3000, 1, 0, /*temperature_step_c=*/1e-4f);
  const auto b = make_samples(6500, 2, 3500 * 100000LL, /*temperature_step_c=*/1e-4f);
  io::RecordingHeader h;
  h.device.name = "sim:test";
  io::RecordingWriter w;
  w.open(r.path, h);
  w.append(0, 0, a);
  w.append(3500, 500, b);
  w.append_gap(10000, 7);
  w.close();
  r.samples = a;
  r.samples.insert(r.samples.end(), b.begin(), b.end());
  r.gaps = {{3000, 500}, {10000, 7}};
  return r;
}

AcquisitionParams params(std::int64_t threshold = 1000, double sampling_time_s = 100) {
  AcquisitionParams p;
  p.sample_rate_hz = 10000;
  p.buffer_size_samples = 5000;
  p.callback_threshold_samples = threshold;
  p.sampling_time_s = sampling_time_s;
  return p;
}

struct Played {
  std::vector<Sample> samples;
  std::vector<io::Gap> gaps;  // from lost_before: first index − lost, lost
  std::vector<SampleBlock> blocks;
};

Played play(ReplayDevice& dev, const AcquisitionParams& p) {
  dev.open();
  dev.configure(p);
  dev.start();
  Played out;
  SampleBlock b;
  std::uint64_t next = 0;
  while (true) {
    if (!dev.read(b, std::chrono::milliseconds(200))) {
      if (dev.status().finished) break;
      continue;
    }
    EXPECT_EQ(b.first_index, next + b.lost_before);  // indices follow on across the gaps
    next = b.first_index + b.samples.size();
    if (b.lost_before) out.gaps.push_back({b.first_index - b.lost_before, b.lost_before});
    out.samples.insert(out.samples.end(), b.samples.begin(), b.samples.end());
    out.blocks.push_back(b);
  }
  return out;
}

TEST(Replay, RecordingPlaysBackExactlyWithItsGaps) {
  const Recorded r = record("replay-exact.hxs");
  for (Pacing pacing : {Pacing::as_fast_as_possible, Pacing::real_time}) {
    ReplayDevice dev(std::make_shared<ReplaySource>(load_replay_source(r.path)), pacing);
    const auto t0 = std::chrono::steady_clock::now();
    const Played p = play(dev, params());
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(p.samples, r.samples);
    EXPECT_EQ(p.gaps, r.gaps);
    // Blocks of the callback threshold, cut short only before a gap and at the end.
    for (std::size_t i = 0; i + 1 < p.blocks.size(); ++i) {
      if (p.blocks[i + 1].lost_before == 0 && !p.blocks[i + 1].samples.empty()) {
        EXPECT_EQ(p.blocks[i].samples.size(), 1000u) << i;
      }
    }
    const DeviceStatus s = dev.status();
    EXPECT_EQ(s.delivered_samples, 9500u);
    EXPECT_EQ(s.lost_samples, 507u);
    EXPECT_TRUE(s.finished);
    // Paced by its timestamps: the last sample is taken 0.9999 s after the first.
    if (pacing == Pacing::real_time) {
      EXPECT_GT(wall_s, 0.9);
    }
  }
}

TEST(Replay, SamplingTimeEndsTheReplayEarly) {
  const Recorded r = record("replay-short.hxs");
  ReplayDevice dev(std::make_shared<ReplaySource>(load_replay_source(r.path)));
  const Played p = play(dev, params(1000, 0.5));  // samples with times below 0.5 s
  ASSERT_EQ(p.samples.size(), 3000u + 1500u);
  EXPECT_EQ(p.samples.back().time_ns, 4999 * 100000LL);
  EXPECT_EQ(p.gaps, (std::vector<io::Gap>{{3000, 500}}));  // not the one at the end
}

TEST(Replay, StopHandsOverWhatIsBuffered) {
  const Recorded r = record("replay-stop.hxs");
  ReplayDevice dev(std::make_shared<ReplaySource>(load_replay_source(r.path)));
  dev.open();
  dev.configure(params(1000));
  dev.start();
  SampleBlock b;
  ASSERT_TRUE(dev.read(b, std::chrono::milliseconds(0)));
  dev.stop();
  std::uint64_t after = 0;
  while (dev.read(b, std::chrono::milliseconds(0))) after += b.samples.size();
  EXPECT_EQ(1000 + after, dev.status().delivered_samples);
  EXPECT_LT(dev.status().delivered_samples, 9500u);
  EXPECT_TRUE(dev.status().finished);
}

TEST(Replay, ThesisTextIsTimedAtTheSampleRate) {
  const std::string path = ::testing::TempDir() + "replay.txt";
  // The temperature rises along the text, so the device must report the latest sample's.
  auto samples = make_samples(2500, 3, 0, /*temperature_step_c=*/1e-4f);
  io::write_thesis_text(path, samples, true);
  const io::ThesisText text = io::read_thesis_text(path, default_rig_profile());
  ReplayDevice dev(std::make_shared<ReplaySource>(load_replay_source(path)));
  AcquisitionParams p = params(700);
  p.sample_rate_hz = 12000;  // 83 µs
  const Played played = play(dev, p);
  ASSERT_EQ(played.samples.size(), text.samples.size());
  EXPECT_TRUE(played.gaps.empty());
  for (std::size_t i = 0; i < played.samples.size(); ++i) {
    Sample expect = text.samples[i];
    expect.time_ns = static_cast<std::int64_t>(i) * 83000;
    ASSERT_EQ(played.samples[i], expect) << i;
  }
  EXPECT_NEAR(dev.read_temperature_c(), text.samples.back().temperature_c, 1e-6);
}

TEST(Replay, DamagedChunksReplayAsLost) {
  Recorded r = record("replay-damaged.hxs");
  // Flip a byte in the payload of the second sample chunk (samples 3500..): its CRC fails.
  std::fstream f(r.path, std::ios::in | std::ios::out | std::ios::binary);
  const io::RecordingContents before = io::read_recording(r.path);
  f.seekp(static_cast<std::streamoff>(before.recovery.good_end_offset - 200));
  f.put('\x5a');
  f.close();
  const io::RecordingContents after = io::read_recording(r.path);
  ASSERT_FALSE(after.recovery.intact());
  ReplayDevice dev(std::make_shared<ReplaySource>(load_replay_source(r.path)));
  const Played p = play(dev, params());
  EXPECT_EQ(p.samples.size(), after.samples.size());
  EXPECT_EQ(p.samples.size(), 3000u);  // the 6500-sample chunk is gone ...
  // ... and replays as lost, with the gaps around it, at its place in the stream.
  EXPECT_EQ(p.gaps, (std::vector<io::Gap>{{3000, 500 + 6500 + 7}}));
  EXPECT_EQ(dev.status().delivered_samples + dev.status().lost_samples, 10007u);
}

TEST(Replay, BadFilesAreInputErrors) {
  const std::string junk = ::testing::TempDir() + "replay-junk.bin";
  std::ofstream(junk, std::ios::binary) << std::string("\x01\x02\x03 not a scan \xff", 16);
  for (const std::string& path : {junk, ::testing::TempDir() + "no-such-file.hxs"}) {
    try {
      load_replay_source(path);
      ADD_FAILURE() << path;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 3) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  const std::string bad_text = ::testing::TempDir() + "replay-bad.txt";
  std::ofstream(bad_text) << "812 1 0.0001 31\n815 x 0.0002 30\n";
  try {
    load_replay_source(bad_text);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 3);
    EXPECT_NE(std::string(e.what()).find(":2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace helix::replay
