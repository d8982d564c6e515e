/// The whole `helixscan process` (read a recording → preprocess → every stage → report.json +
/// points.ply + mesh.ply) against the least any processing must cost, measured in the same run:
/// reading that recording and writing the same number of bytes with no processing (goal ≤ 3×).
/// Also the cost per sample at 100 k, 1 M and 10 M samples (goal: flat), both for one run in a
/// fresh process as the command makes it (BM_OneShotRun, a forked child) and for repeated runs in
/// one warm process (BM_Process, with each stage's share), and the peak memory per sample (goal
/// ≤ 100 bytes), the forked child's high-water RSS above its start.

#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/heap_policy.hpp"
#include "cli/process_run.hpp"
#include "core/beam_geometry.hpp"
#include "io/hxs/hxs_writer.hpp"
#include "io/raw_scan.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& work_dir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::temp_directory_path() / ("helix-bench-process-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A helical scan of a room: walls at x = ±3 m and z = ±4 m, floor 1.5 m below the mirror, ceiling
// 2.5 m above, and a shelf of boxes (0.4 m cubes every 0.6 m up the +x wall, 0.5 m proud of it),
// so segmentation finds environment planes and objects and triangulation meets depth steps at
// every elevation: 100 k samples (a 10° band of the mirror) hold as many steps per sample as
// 10 M (the whole sphere, several times), and a flat cost per sample means the stages scale, not
// that the scene thinned out. The head turns at 460 °/s, the mirror at 90 °/min, 15 000
// samples/s; the recording is written block by block so 10 M samples never sit in memory at once.
double room_range_m(const std::array<double, 3>& d) {
  constexpr std::array<double, 3> kLow = {-3.0, -1.5, -4.0}, kHigh = {3.0, 2.5, 4.0};
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    if (d[i] > 1e-12) t = std::min(t, kHigh[i] / d[i]);
    if (d[i] < -1e-12) t = std::min(t, kLow[i] / d[i]);
  }
  // The boxes: slab test against each cube [2.1, 2.5] × [y0, y0 + 0.4] × [−0.2, 0.2].
  for (double y0 = -1.4; y0 < 2.3; y0 += 0.6) {
    const std::array<double, 3> lo = {2.1, y0, -0.2}, hi = {2.5, y0 + 0.4, 0.2};
    double near = 0.0, far = t;
    for (std::size_t i = 0; i < 3 && near <= far; ++i) {
      if (std::abs(d[i]) < 1e-12) {
        if (lo[i] > 0.0 || hi[i] < 0.0) near = far + 1.0;  // parallel and outside the slab
        continue;
      }
      const double a = lo[i] / d[i], b = hi[i] / d[i];
      near = std::max(near, std::min(a, b));
      far = std::min(far, std::max(a, b));
    }
    if (near <= far) t = std::min(t, near);
  }
  return t;
}

void fill(std::vector<helix::Sample>& block, std::size_t first, std::uint64_t& lcg) {
  constexpr double kRateHz = 15000.0, kHeadDegS = 460.0, kMirrorDegS = 90.0 / 60.0;
  static const helix::BeamGeometry beam(helix::default_rig_profile());
  const double counts = helix::default_rig_profile().azimuth_counts_per_rev;
  for (std::size_t b = 0; b < block.size(); ++b) {
    const double t = static_cast<double>(first + b) / kRateHz;
    const double azimuth_deg = std::fmod(kHeadDegS * t, 360.0);
    helix::Sample& s = block[b];
    s = {};
    s.raw_e1 = static_cast<std::uint32_t>(azimuth_deg / 360.0 * counts) + 1;
    s.e2_deg = std::fmod(kMirrorDegS * t, 360.0);
    std::array<double, 3> d{};
    helix::BeamGeometry::xyz_m(1.0, beam.q1_rad(s.raw_e1), beam.q2_rad(s.e2_deg), d[0], d[1], d[2]);
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    const double noise_m = (static_cast<double>(lcg >> 40) / 16777216.0 - 0.5) * 0.002;
    s.range_m = room_range_m(d) + noise_m;
    s.amplitude = static_cast<std::uint8_t>(100 + (lcg >> 60));
    s.time_ns = static_cast<std::int64_t>(t * 1e9);
  }
}

const std::string& recording(std::size_t samples) {
  static std::map<std::size_t, std::string> made;
  auto it = made.find(samples);
  if (it != made.end()) return it->second;
  const std::string path = (work_dir() / ("scan-" + std::to_string(samples) + ".hxs")).string();
  helix::io::RecordingHeader header;
  header.device.name = "bench:synthetic";
  header.rig = helix::default_rig_profile();
  helix::io::RecordingWriter writer;
  writer.open(path, header);
  std::vector<helix::Sample> block(1 << 16);
  std::uint64_t lcg = 12345;
  for (std::size_t first = 0; first < samples; first += block.size()) {
    block.resize(std::min(block.size(), samples - first));
    fill(block, first, lcg);
    writer.append(first, 0, block);
  }
  writer.close();
  return made.emplace(samples, path).first->second;
}

helix::cli::ProcessRequest request(std::size_t samples, const std::string& out) {
  helix::cli::ProcessRequest r;
  r.input = recording(samples);
  r.output_dir = (work_dir() / out).string();
  r.write_preprocessed = false;  // the goal's outputs: report, points and mesh
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The baseline: read the recording, then write as many bytes as processing writes, to the same
// kind of files, with no processing at all.
struct Baseline {
  std::vector<std::pair<std::string, std::uintmax_t>> files;
  std::string bytes;

  /// The sizes of the goal's outputs (report, points, mesh) of a run that wrote them to `dir`.
  explicit Baseline(const fs::path& dir) {
    std::uintmax_t largest = 0;
    for (const char* name : {"report.json", "points.ply", "mesh.ply"}) {
      files.emplace_back(name, fs::file_size(dir / name));
      largest = std::max(largest, files.back().second);
    }
    bytes.assign(largest, 'x');
  }

  void run(const std::string& input, const fs::path& dir) const {
    const helix::io::RawScan scan = helix::io::load_raw_scan(input);
    benchmark::DoNotOptimize(scan.samples.data());
    fs::create_directories(dir);
    for (const auto& [name, size] : files) {
      std::ofstream out(dir / name, std::ios::binary);
      out.write(bytes.data(), static_cast<std::streamsize>(size));
    }
  }
};

// A field of /proc/self/status in KiB (VmRSS, VmHWM), -1 when absent.
long status_kib(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = -1;
  while (in >> key) {
    if (key == field) {
      in >> value;
      return value;
    }
    in.ignore(1 << 12, '\n');
  }
  return -1;
}

// Runs `body` in a forked child (a fresh heap: every page it touches is faulted in once, as in a
// new process) and returns the seconds `body` took and the child's high-water RSS above its start
// in bytes; nullopt when the child failed. Only before any worker thread exists (main registers
// these runs first).
std::optional<std::array<double, 2>> in_child(const std::function<void()>& body) {
  int fds[2];
  if (::pipe(fds) != 0) return std::nullopt;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    const long start_kib = status_kib("VmRSS:");
    const auto t = std::chrono::steady_clock::now();
    body();
    const double result[2] = {seconds_since(t),
                              static_cast<double>(status_kib("VmHWM:") - start_kib) * 1024.0};
    (void)!::write(fds[1], result, sizeof result);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::array<double, 2> result{-1, -1};
  const bool got =
      ::read(fds[0], result.data(), sizeof result) == static_cast<ssize_t>(sizeof result);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return result;
}

// One run as `helixscan process` makes it, in a fresh process: its time per sample, its peak
// memory, and `x_baseline` against the baseline run the same way (a fresh process reading the
// recording and writing the outputs' bytes), alternating in each iteration.
void BM_OneShotRun(benchmark::State& state) {
  const auto samples = static_cast<std::size_t>(state.range(0));
  const helix::cli::ProcessRequest req = request(samples, "one-shot");
  double bytes_per_sample = -1, process_s = 0, baseline_s = 0;
  for (auto _ : state) {
    const auto run = in_child([&] { helix::cli::run_processing(req); });
    if (!run) {
      state.SkipWithError("the child run failed");
      return;
    }
    const Baseline baseline(req.output_dir);
    const auto base = in_child([&] { baseline.run(req.input, work_dir() / "one-shot-baseline"); });
    if (!base) {
      state.SkipWithError("the baseline child failed");
      return;
    }
    state.SetIterationTime((*run)[0]);
    process_s += (*run)[0];
    baseline_s += (*base)[0];
    bytes_per_sample = (*run)[1] / static_cast<double>(samples);
  }
  state.counters["per_sample"] = benchmark::Counter(
      static_cast<double>(samples),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["peak_bytes_per_sample"] = bytes_per_sample;
  state.counters["x_baseline"] = process_s / baseline_s;
}

// The whole process, per sample.
void BM_Process(benchmark::State& state) {
  const auto samples = static_cast<std::size_t>(state.range(0));
  const helix::cli::ProcessRequest req = request(samples, "process");
  std::map<std::string, double> stage_ms;
  nlohmann::ordered_json report;
  for (auto _ : state) {
    report = helix::cli::run_processing(req);
    for (const auto& [stage, ms] : report.at("timing_ms").items())
      stage_ms[stage] += ms.get<double>();
  }
  // What the scene held, so sizes are compared on like content: triangles per sample, objects
  // and environment planes found.
  const double n = static_cast<double>(samples);
  state.counters["triangles_per_sample"] = report.at("mesh").at("triangles").get<double>() / n;
  std::size_t environment = 0;
  for (const auto& o : report.at("objects")) environment += o.at("environment").get<bool>();
  state.counters["environment"] = static_cast<double>(environment);
  state.counters["objects"] = static_cast<double>(report.at("objects").size() - environment);
  state.counters["per_sample"] = benchmark::Counter(
      static_cast<double>(samples),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  // Where the time goes, in ns per sample per stage, so a stage whose cost grows with the scan
  // stands out when the three sizes are set side by side.
  for (const auto& [stage, ms] : stage_ms)
    state.counters["ns_" + stage] =
        ms * 1e6 / static_cast<double>(state.iterations()) / static_cast<double>(samples);
}

// Process and baseline alternating in each iteration, so both see the same machine load; the
// time shown is the process', `x_baseline` the ratio of the two totals (goal ≤ 3).
void BM_ProcessVsBaseline(benchmark::State& state) {
  const auto samples = static_cast<std::size_t>(state.range(0));
  const helix::cli::ProcessRequest req = request(samples, "ratio");
  helix::cli::run_processing(req);
  const Baseline baseline(req.output_dir);
  double process_s = 0, baseline_s = 0;
  for (auto _ : state) {
    auto t = std::chrono::steady_clock::now();
    baseline.run(req.input, work_dir() / "baseline");
    const double b = seconds_since(t);
    t = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(helix::cli::run_processing(req));
    const double p = seconds_since(t);
    baseline_s += b;
    process_s += p;
    state.SetIterationTime(p);
  }
  state.counters["x_baseline"] = process_s / baseline_s;
  state.counters["baseline_ms"] = baseline_s * 1e3 / static_cast<double>(state.iterations());
}

}  // namespace

int main(int argc, char** argv) {
  // The helixscan executable's heap policy (src/cli/main.cpp), so what is timed is what runs.
  helix::cli::keep_freed_memory_for_reuse();
  // The 10 M-sample runs take minutes on a loaded machine: the `make test` smoke run
  // (HELIX_BENCH_SMOKE, bench/CMakeLists.txt) stops at 1 M.
  std::vector<std::int64_t> sizes = {100'000, 1'000'000};
  if (!std::getenv("HELIX_BENCH_SMOKE")) sizes.push_back(10'000'000);
  // Registered in this order so the forked runs come first, before any worker thread.
  for (const auto n : sizes)
    benchmark::RegisterBenchmark("BM_OneShotRun", BM_OneShotRun)
        ->Arg(n)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond)
        ->UseManualTime();
  for (const auto n : sizes)
    benchmark::RegisterBenchmark("BM_Process", BM_Process)
        ->Arg(n)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  benchmark::RegisterBenchmark("BM_ProcessVsBaseline", BM_ProcessVsBaseline)
      ->Arg(1'000'000)
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  fs::remove_all(work_dir(), ec);
  return 0;
}
