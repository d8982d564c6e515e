// The engine against stand-in devices: accounting, gap records, faults, disk full.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "acquire/engine.hpp"
#include "core/error.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "test_engine_devices.hpp"

namespace helix::acquire {
namespace {

using test::FakeDevice;
using test::FakeDeviceOptions;

std::string out_path(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "helix-engine" / info->name();
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

AcquisitionParams fast_params(std::int64_t buffer = 5000, std::int64_t threshold = 1000) {
  AcquisitionParams p;
  p.sample_rate_hz = 50000;
  p.buffer_size_samples = buffer;
  p.callback_threshold_samples = threshold;
  p.sampling_time_s = 2.0;
  return p;
}

AcquireOptions options_for(const std::string& path, bool wait_for_room) {
  AcquireOptions o;
  o.output = path;
  o.wait_for_room = wait_for_room;
  o.sync_on_close = false;
  return o;
}

/// Every sample in the recording sits at its own stream index (the fake's samples name it), and
/// samples plus gaps cover [0, total) without a hole.
void expect_stream_exact(const io::RecordingContents& r, std::uint64_t total) {
  std::uint64_t covered = 0;
  for (const auto& run : r.runs)
    for (std::size_t i = 0; i < run.count; ++i)
      ASSERT_EQ(r.samples[run.offset + i], test::indexed_sample(run.first_index + i))
          << "stream index " << run.first_index + i;
  for (const auto& g : r.gaps) covered += g.count;
  covered += r.samples.size();
  EXPECT_EQ(covered, total);
  EXPECT_EQ(r.recovery.missing_samples, 0u);
}

TEST(Engine, AsFastAsPossibleWritesEverySampleAndTheRemainder) {
  FakeDeviceOptions fo;
  fo.total_samples = 12345;  // 12 full blocks and a remainder of 345 (Table 2.9's lost tail)
  FakeDevice dev(fo);
  const std::string path = out_path("all.hxs");
  Acquisition acq(dev, fast_params(), options_for(path, true));
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_TRUE(s["ok"].get<bool>()) << s.dump();
  EXPECT_EQ(s["stop_reason"], "completed");
  EXPECT_EQ(s["received"], 12345u);
  EXPECT_EQ(s["written"], 12345u);
  EXPECT_EQ(s["dropped"], 0u);
  EXPECT_EQ(s["gaps"], 0u);
  EXPECT_EQ(s["jumps"], 0u);
  EXPECT_TRUE(s["accounted"].get<bool>());
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_TRUE(r.recovery.intact());
  ASSERT_EQ(r.samples.size(), 12345u);
  expect_stream_exact(r, 12345);
  EXPECT_EQ(r.header.device.name, "fake:test");
  EXPECT_EQ(r.header.acquisition.buffer_size_samples, 5000);
  const LiveStats st = acq.stats();
  EXPECT_TRUE(st.finished);
  EXPECT_FALSE(st.running);
  EXPECT_LE(st.peak_buffered, 5000u);
}

TEST(Engine, DeviceLossesBecomeGapRecordsAtTheirStreamIndices) {
  FakeDeviceOptions fo;
  fo.total_samples = 20000;
  fo.lost_before_block = {{3, 500}, {7, 1200}};
  FakeDevice dev(fo);
  const std::string path = out_path("gaps.hxs");
  Acquisition acq(dev, fast_params(), options_for(path, true));
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_EQ(s["received"], 20000u);
  EXPECT_EQ(s["device_lost"], 1700u);
  EXPECT_EQ(s["engine_dropped"], 0u);
  EXPECT_EQ(s["dropped"], 1700u);
  EXPECT_EQ(s["written"], 18300u);
  EXPECT_EQ(s["gaps"], 2u);
  const io::RecordingContents r = io::read_recording(path);
  ASSERT_EQ(r.gaps.size(), 2u);
  EXPECT_EQ(r.gaps[0], (io::Gap{3000, 500}));
  EXPECT_EQ(r.gaps[1], (io::Gap{7500, 1200}));
  expect_stream_exact(r, 20000);
}

TEST(Engine, SlowListenerOverflowsTheEngineBufferAndEveryDropIsAGapRecord) {
  // A device in real time (a block of 1000 every 2 ms = 500 000 samples/s) and a listener that
  // needs 10 ms a block: the engine's 5000-sample buffer overflows. Nothing is overwritten: the
  // dropped samples are counted, and gap records sit exactly where they were.
  FakeDeviceOptions fo;
  fo.total_samples = 150000;
  fo.block_interval = std::chrono::microseconds(2000);
  FakeDevice dev(fo);
  const std::string path = out_path("slow.hxs");
  Acquisition acq(dev, fast_params(), options_for(path, false));
  std::uint64_t seen = 0;
  acq.add_listener([&](const SampleBlock& b) {
    seen += b.samples.size();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  });
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_TRUE(s["ok"].get<bool>()) << s.dump();
  const std::uint64_t produced = dev.delivered() + dev.lost();
  EXPECT_EQ(produced, 150000u);
  EXPECT_EQ(s["received"], produced);
  EXPECT_GT(s["engine_dropped"].get<std::uint64_t>(), 50000u);
  EXPECT_EQ(s["dropped"].get<std::uint64_t>(), produced - s["written"].get<std::uint64_t>());
  EXPECT_EQ(seen, s["written"].get<std::uint64_t>());
  EXPECT_LE(s["peak_buffered"].get<std::uint64_t>(), 5000u);
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_EQ(r.samples.size(), s["written"].get<std::uint64_t>());
  EXPECT_EQ(r.lost_samples(), s["dropped"].get<std::uint64_t>());
  EXPECT_EQ(r.gaps.size(), s["gaps"].get<std::uint64_t>());
  EXPECT_GT(r.gaps.size(), 5u);
  expect_stream_exact(r, produced);
}

TEST(Engine, ListenersRunOnTheConsumerThreadNotTheDeviceThread) {
  FakeDeviceOptions fo;
  fo.total_samples = 5000;
  FakeDevice dev(fo);
  Acquisition acq(dev, fast_params(), options_for(out_path("threads.hxs"), true));
  std::thread::id listener_thread;
  std::uint64_t next = 0;
  bool in_order = true;
  acq.add_listener([&](const SampleBlock& b) {
    listener_thread = std::this_thread::get_id();
    in_order = in_order && b.first_index == next;
    next = b.first_index + b.samples.size();
  });
  acq.start();
  acq.wait();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(next, 5000u);
  EXPECT_NE(listener_thread, std::thread::id());
  EXPECT_NE(listener_thread, std::this_thread::get_id());
  EXPECT_NE(listener_thread, dev.reader_thread());
}

TEST(Engine, DeviceThatStopsDeliveringIsAFaultAndTheRecordingKeepsWhatCame) {
  FakeDeviceOptions fo;
  fo.total_samples = 100000;
  fo.stall_after_blocks = 5;
  FakeDevice dev(fo);
  const std::string path = out_path("stall.hxs");
  AcquireOptions o = options_for(path, true);
  o.watchdog_s = 0.2;
  Acquisition acq(dev, fast_params(), o);
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_EQ(s["stop_reason"], "device_stalled");
  EXPECT_NE(s["error"].get<std::string>().find("delivered no samples"), std::string::npos);
  EXPECT_EQ(s["written"], 5000u);
  EXPECT_EQ(s["received"], 5000u);
  EXPECT_TRUE(s["clean_close"].get<bool>());  // finalised with what came
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_TRUE(r.recovery.intact());
  expect_stream_exact(r, 5000);
}

TEST(Engine, DeviceThatThrowsMidScanIsAFaultAndTheRecordingKeepsWhatCame) {
  FakeDeviceOptions fo;
  fo.total_samples = 100000;
  fo.throw_after_blocks = 4;
  FakeDevice dev(fo);
  const std::string path = out_path("throw.hxs");
  Acquisition acq(dev, fast_params(), options_for(path, true));
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_EQ(s["stop_reason"], "device_error");
  EXPECT_NE(s["error"].get<std::string>().find("cable unplugged"), std::string::npos);
  EXPECT_EQ(s["written"], 4000u);
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_TRUE(r.recovery.intact());
  expect_stream_exact(r, 4000);
}

TEST(Engine, RequestStopWritesEverythingReceived) {
  FakeDeviceOptions fo;
  fo.total_samples = 100000000;
  fo.block_interval = std::chrono::microseconds(5000);
  FakeDevice dev(fo);
  const std::string path = out_path("stop.hxs");
  // A roomy buffer: this test is about the stop, not about a loaded machine's scheduling.
  Acquisition acq(dev, fast_params(400000, 1000), options_for(path, false));
  acq.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  EXPECT_TRUE(acq.stats().running);
  acq.request_stop();
  acq.request_stop();  // idempotent
  const nlohmann::json s = acq.wait();
  EXPECT_TRUE(s["ok"].get<bool>()) << s.dump();
  EXPECT_EQ(s["stop_reason"], "stop_requested");
  EXPECT_TRUE(dev.stop_called());
  EXPECT_GT(s["written"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(s["written"], s["received"]);
  EXPECT_EQ(s["written"].get<std::uint64_t>(), dev.delivered());
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_TRUE(r.recovery.intact());
  expect_stream_exact(r, dev.delivered());
}

TEST(Engine, ListenerThatThrowsStopsTheScanButTheRecordingIsComplete) {
  FakeDeviceOptions fo;
  fo.total_samples = 50000;
  FakeDevice dev(fo);
  const std::string path = out_path("listener.hxs");
  Acquisition acq(dev, fast_params(), options_for(path, true));
  acq.add_listener([](const SampleBlock& b) {
    if (b.first_index == 3000) throw std::runtime_error("preview broke");
  });
  acq.start();
  const nlohmann::json s = acq.wait();
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_EQ(s["stop_reason"], "listener_error");
  EXPECT_EQ(s["written"], s["received"]);
  EXPECT_TRUE(s["clean_close"].get<bool>());
  EXPECT_TRUE(io::read_recording(path).recovery.intact());
}

TEST(Engine, DiskFullStopsWithAClearErrorAndTheRecordingReadsToItsLastChunk) {
  // RLIMIT_FSIZE in a forked child: write() fails with EFBIG once the file reaches the limit,
  // as on a full disk (SIGXFSZ ignored, so it is an error rather than a kill).
  const std::string path = out_path("full.hxs");
  constexpr rlim_t kLimit = 1'500'000;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{kLimit, kLimit};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::string out;
    try {
      FakeDeviceOptions fo;
      fo.total_samples = 1000000;
      FakeDevice dev(fo);
      Acquisition acq(dev, fast_params(), options_for(path, true));
      acq.start();
      out = acq.wait().dump();
    } catch (const std::exception& e) {
      out = nlohmann::json{{"exception", e.what()}}.dump();
    }
    [[maybe_unused]] const auto n = write(fds[1], out.data(), out.size());
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = read(fds[0], buf, sizeof buf)) > 0;)
    text.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const nlohmann::json s = nlohmann::json::parse(text);
  ASSERT_FALSE(s.contains("exception")) << text;
  EXPECT_FALSE(s["ok"].get<bool>());
  EXPECT_EQ(s["stop_reason"], "write_error");
  const std::string error = s["error"].get<std::string>();
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("File too large"), std::string::npos) << error;
  EXPECT_FALSE(s["clean_close"].get<bool>());
  EXPECT_EQ(std::filesystem::file_size(path), kLimit);
  const io::RecordingContents r = io::read_recording(path);
  EXPECT_FALSE(r.recovery.clean_close);
  EXPECT_GT(r.samples.size(), 30000u);
  // The summary's written count is exactly what the file holds, and the rest is accounted for.
  EXPECT_EQ(s["written"].get<std::uint64_t>(), r.samples.size());
  EXPECT_EQ(s["received"].get<std::uint64_t>(), s["written"].get<std::uint64_t>() +
                                                    s["dropped"].get<std::uint64_t>() +
                                                    s["unwritten"].get<std::uint64_t>());
  EXPECT_GT(s["unwritten"].get<std::uint64_t>(), 0u);
  expect_stream_exact(r, r.samples.size());
}

TEST(Engine, InvalidParametersAreUsageErrorsAndLeaveNoFile) {
  FakeDevice dev;
  const std::string path = out_path("bad.hxs");
  Acquisition acq(dev, fast_params(4000, 1000), options_for(path, true));
  try {
    acq.start();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("--buffer-size"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Engine, UnwritableOutputIsADeviceError) {
  FakeDevice dev;
  Acquisition acq(dev, fast_params(), options_for("/nonexistent-dir/x.hxs", true));
  try {
    acq.start();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 4);
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.hxs"), std::string::npos);
  }
}

}  // namespace
}  // namespace helix::acquire
