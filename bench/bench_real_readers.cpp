// Reading the real-sensor scans (docs/formats.md "Real-sensor scans read by helixscan"): each
// reader on its real file, in points (grid cells) per second, against baselines in the same
// process on the same bytes — copying the file's bytes into a buffer (the floor of touching them
// once) and, for the text formats, a memchr line count.
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "io/file_util.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/sensors/ouster_reader.hpp"
#include "io/cloud/pcd_reader.hpp"
#include "io/sensors/sick_csv_reader.hpp"
#include "io/sensors/uos3d_reader.hpp"

namespace {

enum Format { kUos3d, kOuster, kPcd, kSick };

struct Input {
  std::string path;
  std::vector<char> bytes;
  std::size_t cells = 0;
};

std::string path_of(Format f) {
  const std::string shared = HELIX_SHARED_DATA_DIR;
  switch (f) {
    case kUos3d:
      return shared + "/3dtk-kurt3d/scan000.3d";
    case kOuster:
      return std::string(HELIX_SOURCE_DIR) +
             "/tests/data/real/ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap";
    case kPcd:
      return shared + "/pcl-stereo-table/table_scene_mug_stereo_textured.pcd";
    case kSick:
      return shared + "/sick-tim781s/tim781s_scans.csv";
  }
  return {};
}

const char* name_of(Format f) {
  static const char* names[] = {"kurt3d_3d", "ouster_pcap", "pcl_pcd", "sick_csv"};
  return names[f];
}

// Loaded once; null when the file is absent (the shared data folder missing).
const Input* input(Format f) {
  static Input inputs[4];
  static bool loaded[4] = {};
  if (!loaded[f]) {
    loaded[f] = true;
    inputs[f].path = path_of(f);
    if (std::filesystem::exists(inputs[f].path)) {
      inputs[f].bytes = helix::io::read_file_bytes(inputs[f].path);
      inputs[f].cells = helix::io::read_organized_scan(inputs[f].path).size();
    }
  }
  return inputs[f].bytes.empty() ? nullptr : &inputs[f];
}

const helix::io::OusterMetadata& ouster_meta() {
  static const helix::io::OusterMetadata m =
      helix::io::read_ouster_metadata(helix::io::ouster_metadata_path(path_of(kOuster)));
  return m;
}

std::size_t parse(Format f, const Input& in) {
  const std::string_view text(in.bytes.data(), in.bytes.size());
  switch (f) {
    case kUos3d:
      return helix::io::read_uos3d_bytes(text, in.path).size();
    case kOuster:
      return helix::io::read_ouster_pcap_bytes(
                 {reinterpret_cast<const unsigned char*>(in.bytes.data()), in.bytes.size()},
                 in.path, ouster_meta())
          .grid.size();
    case kPcd:
      return helix::io::grid_from_pcd(helix::io::read_pcd_bytes(text, in.path), in.path).size();
    case kSick:
      return helix::io::read_sick_csv_bytes(text, in.path).size();
  }
  return 0;
}

void report(benchmark::State& state, const Input& in) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(in.bytes.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(in.cells));
}

/// The reader on the bytes in memory: parse, convert, fill the grid's channels.
void BM_Reader(benchmark::State& state) {
  const auto f = static_cast<Format>(state.range(0));
  const Input* in = input(f);
  if (!in) return state.SkipWithError("real-sensor data not found (HELIX_SHARED_DATA_DIR)");
  state.SetLabel(name_of(f));
  for (auto _ : state) benchmark::DoNotOptimize(parse(f, *in));
  report(state, *in);
}

/// Baseline: one copy of the file's bytes (what any reader must at least touch).
void BM_CopyBytes(benchmark::State& state) {
  const auto f = static_cast<Format>(state.range(0));
  const Input* in = input(f);
  if (!in) return state.SkipWithError("real-sensor data not found (HELIX_SHARED_DATA_DIR)");
  state.SetLabel(name_of(f));
  std::vector<char> copy(in->bytes.size());
  for (auto _ : state) {
    std::memcpy(copy.data(), in->bytes.data(), in->bytes.size());
    benchmark::DoNotOptimize(copy.data());
    benchmark::ClobberMemory();
  }
  report(state, *in);
}

/// Baseline for the text formats: counting lines with memchr.
void BM_MemchrLines(benchmark::State& state) {
  const auto f = static_cast<Format>(state.range(0));
  const Input* in = input(f);
  if (!in) return state.SkipWithError("real-sensor data not found (HELIX_SHARED_DATA_DIR)");
  state.SetLabel(name_of(f));
  for (auto _ : state) {
    std::size_t lines = 0;
    const char* p = in->bytes.data();
    const char* end = p + in->bytes.size();
    while (const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p))) {
      ++lines;
      p = static_cast<const char*>(nl) + 1;
    }
    benchmark::DoNotOptimize(lines);
  }
  report(state, *in);
}

/// The whole entry point from the path: read the file, recognise it, read it.
void BM_ReadOrganizedScan(benchmark::State& state) {
  const auto f = static_cast<Format>(state.range(0));
  const Input* in = input(f);
  if (!in) return state.SkipWithError("real-sensor data not found (HELIX_SHARED_DATA_DIR)");
  state.SetLabel(name_of(f));
  for (auto _ : state) benchmark::DoNotOptimize(helix::io::read_organized_scan(in->path).size());
  report(state, *in);
}

}  // namespace

BENCHMARK(BM_CopyBytes)->DenseRange(kUos3d, kSick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MemchrLines)->Arg(kUos3d)->Arg(kSick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Reader)->DenseRange(kUos3d, kSick)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReadOrganizedScan)->DenseRange(kUos3d, kSick)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
