/// .hxs write and read throughput (samples/s) for 1 M samples in 1000-sample callback blocks, each
/// against a raw fwrite/fread of the same number of bytes measured in the same process.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "io/file_util.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/hxs/hxs_writer.hpp"

namespace {

using namespace helix;

constexpr std::size_t kSamples = 1'000'000;
constexpr std::size_t kBlock = 1000;  // the library's default callback threshold (2.4.8)

const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> range(0.2, 15.0);
    std::vector<Sample> v(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      v[i].range_m = range(rng);
      v[i].raw_e1 = static_cast<std::uint32_t>(1 + i % 6152);
      v[i].raw_e2 = static_cast<std::uint32_t>(i * 3);
      v[i].e2_deg = v[i].raw_e2 * 360.0 / 4220000.0;
      v[i].time_ns = static_cast<std::int64_t>(i) * 20000;  // 50 000 samples/s
      v[i].temperature_c = 33.5f;
      v[i].amplitude = static_cast<std::uint8_t>(rng());
      v[i].ambient = static_cast<std::uint8_t>(rng());
    }
    return v;
  }();
  return s;
}

std::string bench_path(const char* name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

io::RecordingHeader header() {
  io::RecordingHeader h;
  h.device.name = "bench";
  return h;
}

/// Writes the benchmark recording once and returns its path.
const std::string& recording() {
  static const std::string path = [] {
    const std::string p = bench_path("bench_recording_read.hxs");
    io::RecordingWriter w;
    w.open(p, header());
    for (std::size_t i = 0; i < kSamples; i += kBlock)
      w.append(i, 0, std::span(samples()).subspan(i, kBlock));
    w.close();
    return p;
  }();
  return path;
}

void set_counters(benchmark::State& state, std::uint64_t bytes) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kSamples));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
}

void BM_WriteRecording(benchmark::State& state) {
  const std::string path = bench_path("bench_recording_write.hxs");
  io::WriterOptions options;
  options.sync_on_close = false;  // page cache only, like the baseline
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    io::RecordingWriter w(options);
    w.open(path, header());
    for (std::size_t i = 0; i < kSamples; i += kBlock)
      w.append(i, 0, std::span(samples()).subspan(i, kBlock));
    w.close();
    bytes = w.counters().bytes;
  }
  set_counters(state, bytes);
}
BENCHMARK(BM_WriteRecording)->Unit(benchmark::kMillisecond);

/// The same bytes, already encoded, through one fwrite per block: the floor for any writer.
void BM_WriteBaselineFwrite(benchmark::State& state) {
  const std::string path = bench_path("bench_recording_fwrite.bin");
  const std::vector<char> file = io::read_file_bytes(recording());
  const std::size_t block_bytes = 32 + kBlock * 40;
  for (auto _ : state) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) {
      state.SkipWithError("cannot create the baseline file");
      return;
    }
    for (std::size_t at = 0; at < file.size(); at += block_bytes)
      std::fwrite(file.data() + at, 1, std::min(block_bytes, file.size() - at), f);
    std::fclose(f);
  }
  set_counters(state, file.size());
}
BENCHMARK(BM_WriteBaselineFwrite)->Unit(benchmark::kMillisecond);

void BM_ReadRecording(benchmark::State& state) {
  const std::string& path = recording();
  for (auto _ : state) {
    io::RecordingContents r = io::read_recording(path);
    if (r.samples.size() != kSamples) state.SkipWithError("samples missing");
    benchmark::DoNotOptimize(r.samples.data());
  }
  set_counters(state, std::filesystem::file_size(path));
}
BENCHMARK(BM_ReadRecording)->Unit(benchmark::kMillisecond);

/// Decoding alone, from bytes already in memory.
void BM_ReadRecordingFromMemory(benchmark::State& state) {
  const std::vector<char> file = io::read_file_bytes(recording());
  for (auto _ : state) {
    io::RecordingContents r = io::read_recording_bytes(std::as_bytes(std::span(file)), "bench");
    benchmark::DoNotOptimize(r.samples.data());
  }
  set_counters(state, file.size());
}
BENCHMARK(BM_ReadRecordingFromMemory)->Unit(benchmark::kMillisecond);

/// The file's bytes through fread into a buffer, no decoding: the floor for any reader.
void BM_ReadBaselineFread(benchmark::State& state) {
  const std::string& path = recording();
  const auto size = std::filesystem::file_size(path);
  for (auto _ : state) {
    std::vector<char> buffer(size);
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f || std::fread(buffer.data(), 1, buffer.size(), f) != buffer.size())
      state.SkipWithError("cannot read the recording");
    if (f) std::fclose(f);
    benchmark::DoNotOptimize(buffer.data());
  }
  set_counters(state, size);
}
BENCHMARK(BM_ReadBaselineFread)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
