/// Sustained recording throughput of the acquisition engine, as fast as possible with zero loss
/// (issue 5: ≥ 5 M samples/s and ≥ 80 % of plain write()). A synthetic device hands out pre-made
/// blocks, so the figure measures the engine (device thread → bounded buffer → consumer → .hxs
/// writer), not the simulator. In the same iteration the same number of bytes goes to the same
/// file with plain write(2) of 1 MB (the writer's own write size); the counters are both rates
/// and their ratio.

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "acquire/engine.hpp"
#include "acquire/test_engine_devices.hpp"

namespace {

using namespace helix;
using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kSamples = 4'000'000;  // 80 s of the sensor's 50 000 samples/s

/// Copies of one pre-made block until `samples` are out (tests/acquire/test_engine_devices.hpp).
test::FakeDeviceOptions blocks_of(std::uint64_t samples, std::int64_t block) {
  test::FakeDeviceOptions o;
  o.total_samples = samples;
  o.block_samples = static_cast<std::uint64_t>(block);
  o.repeat_first_block = true;
  return o;
}

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Plain write(2) of `bytes` in 1 MB pieces to `path`, truncated first; seconds taken.
double plain_write_s(const std::string& path, std::uint64_t bytes) {
  static const std::vector<unsigned char> piece(1u << 20, 0x5a);
  const auto t0 = Clock::now();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  for (std::uint64_t done = 0; done < bytes;) {
    const std::size_t n =
        static_cast<std::size_t>(std::min<std::uint64_t>(piece.size(), bytes - done));
    const ::ssize_t w = ::write(fd, piece.data(), n);
    if (w <= 0) {
      ::close(fd);
      return -1;
    }
    done += static_cast<std::uint64_t>(w);
  }
  ::close(fd);
  return seconds(t0, Clock::now());
}

/// Arg 0: buffer size, arg 1: callback threshold (samples).
void BM_AcquireVsWrite(benchmark::State& state, const char* where) {
  // "tmpfs": /dev/shm, memory only — the engine's own cost against a write() that is a memcpy,
  // the strict and steady comparison. "disk": the temp folder, where the page cache's writeback
  // to the shared disk makes both figures swing by 5× from run to run.
  const std::filesystem::path dir =
      std::string(where) == "tmpfs" && std::filesystem::exists("/dev/shm")
          ? std::filesystem::path("/dev/shm")
          : std::filesystem::temp_directory_path();
  const std::string path = (dir / "bench_acquire.hxs").string();
  AcquisitionParams p;
  p.sample_rate_hz = 50000;
  p.buffer_size_samples = state.range(0);
  p.callback_threshold_samples = state.range(1);
  p.sampling_time_s = static_cast<double>(kSamples) / 50000.0;
  acquire::AcquireOptions o;
  o.output = path;
  o.wait_for_room = true;   // as fast as possible: zero loss by back-pressure
  o.sync_on_close = false;  // page cache only, like the baseline
  double engine_s = 0, write_s = 0;
  std::uint64_t bytes = 0;
  bool engine_first = true;
  {
    // Untimed: the recording's size, which the plain write() then matches.
    test::FakeDevice dev(blocks_of(kSamples, state.range(1)));
    acquire::Acquisition acq(dev, p, o);
    acq.start();
    bytes = acq.wait()["bytes"].get<std::uint64_t>();
  }
  for (auto _ : state) {
    // Alternate which runs first, and start each on a fresh file: the page cache's writeback of
    // the previous run then burdens both alike.
    auto run_engine = [&] {
      std::filesystem::remove(path);
      test::FakeDevice dev(blocks_of(kSamples, state.range(1)));
      acquire::Acquisition acq(dev, p, o);
      const auto t0 = Clock::now();
      acq.start();
      const nlohmann::json s = acq.wait();
      engine_s += seconds(t0, Clock::now());
      bytes = s["bytes"].get<std::uint64_t>();
      return s["written"].get<std::uint64_t>() == kSamples &&
             s["dropped"].get<std::uint64_t>() == 0;
    };
    auto run_write = [&] {
      std::filesystem::remove(path);
      const double w = plain_write_s(path, bytes);
      write_s += w;
      return w >= 0;
    };
    const bool ok = engine_first ? run_engine() && run_write() : run_write() && run_engine();
    if (!ok) {
      state.SkipWithError("samples were lost or the plain write failed");
      return;
    }
    engine_first = !engine_first;
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(kSamples);
  state.counters["engine_Msamples_s"] = n / engine_s / 1e6;
  state.counters["write_Msamples_s"] = n / write_s / 1e6;
  state.counters["engine_vs_write"] = write_s / engine_s;
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  std::filesystem::remove(path);
}
BENCHMARK_CAPTURE(BM_AcquireVsWrite, tmpfs, "tmpfs")
    ->Args({5000, 1000})  // the library's smallest buffer, the default threshold
    ->Args({50000, 10000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AcquireVsWrite, disk, "disk")
    ->Args({5000, 1000})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
