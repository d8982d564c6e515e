// Reading the thesis' acquisition text: helixscan's scanner against baselines in the same process
// (a memchr line count — the floor of touching every byte — and strtod/strtol and iostream parsers
// of the same columns). Target: >= 150 MB/s on one core for 1 M samples (issue 2).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/rig_profile.hpp"
#include "core/huge_pages.hpp"
#include "io/thesis/thesis_text.hpp"

namespace {

constexpr std::size_t kSamples = 1'000'000;

/// A helix scan as the rig produces it: RawE1 counting up with 1–2 repeats (Table 2.4), the
/// mirror angle creeping up, ranges of a room, amplitudes of a wall.
const std::string& scan_text(bool with_temperature) {
  static const auto make = [](bool temp) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> range(0.4, 12.0);
    std::uniform_int_distribution<int> amp(10, 120), repeat(0, 2);
    std::vector<helix::Sample> samples(kSamples);
    std::uint32_t e1 = 1, e2 = 0;
    for (auto& s : samples) {
      if (repeat(rng) != 0) e1 = e1 % 6152 + 1;
      e2 += 1;
      s.raw_e1 = e1;
      s.raw_e2 = e2;
      s.e2_deg = e2 * 360.0 / 4220000.0;
      s.range_m = std::round(range(rng) * 1e6) / 1e6;
      s.amplitude = static_cast<std::uint8_t>(amp(rng));
      s.temperature_c = 33.5f;
    }
    std::ostringstream out;
    helix::io::write_thesis_text(out, samples, temp);
    return out.str();
  };
  static const std::string four = make(false);
  static const std::string five = make(true);
  return with_temperature ? five : four;
}

void report(benchmark::State& state, const std::string& text) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(text.size()));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(kSamples));
}

void BM_ReadThesisText(benchmark::State& state) {
  const std::string& text = scan_text(state.range(0) == 5);
  const helix::RigProfile rig = helix::default_rig_profile();
  for (auto _ : state) {
    auto t = helix::io::read_thesis_text_bytes(text, "bench", rig);
    benchmark::DoNotOptimize(t.samples.data());
    if (t.samples.size() != kSamples) state.SkipWithError("wrong sample count");
  }
  report(state, text);
}
BENCHMARK(BM_ReadThesisText)->Arg(4)->Arg(5)->Unit(benchmark::kMillisecond);

/// Floor: find every line end and nothing else.
void BM_BaselineMemchrLines(benchmark::State& state) {
  const std::string& text = scan_text(false);
  for (auto _ : state) {
    std::size_t lines = 0;
    const char* p = text.data();
    const char* end = p + text.size();
    while (const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p))) {
      ++lines;
      p = static_cast<const char*>(nl) + 1;
    }
    benchmark::DoNotOptimize(lines);
  }
  report(state, text);
}
BENCHMARK(BM_BaselineMemchrLines)->Unit(benchmark::kMillisecond);

/// The usual C approach: strtod/strtol per field, the same checks, the same output reservation
/// (so that the ratio compares parsing, not page faults).
void BM_BaselineStrtod(benchmark::State& state) {
  const std::string& text = scan_text(false);
  for (auto _ : state) {
    std::vector<helix::Sample> out;
    out.reserve(kSamples);
    helix::advise_huge_pages(out.data(), out.capacity() * sizeof(helix::Sample));
    const char* p = std::strchr(text.c_str(), '\n') + 1;  // past the header line
    while (*p) {
      char* q = nullptr;
      helix::Sample s;
      const double mm = std::strtod(p, &q);
      const long e1 = std::strtol(q, &q, 10);
      const double e2 = std::strtod(q, &q);
      const long amp = std::strtol(q, &q, 10);
      if (!(mm >= 0) || e1 < 1 || e1 > 6152 || !(e2 >= 0 && e2 < 360) || amp < 0 || amp > 255) {
        state.SkipWithError("bad line");
        break;
      }
      s.range_m = mm / 1000.0;
      s.raw_e1 = static_cast<std::uint32_t>(e1);
      s.e2_deg = e2;
      s.raw_e2 = static_cast<std::uint32_t>(std::llround(e2 * 4220000.0 / 360.0));
      s.amplitude = static_cast<std::uint8_t>(amp);
      out.push_back(s);
      while (*q == ' ' || *q == '\t' || *q == '\r') ++q;
      if (*q == '\n') ++q;
      p = q;
    }
    benchmark::DoNotOptimize(out.data());
  }
  report(state, text);
}
BENCHMARK(BM_BaselineStrtod)->Unit(benchmark::kMillisecond);

/// What the brief rules out: iostream extraction, one std::string per line.
void BM_BaselineIostream(benchmark::State& state) {
  const std::string& text = scan_text(false);
  for (auto _ : state) {
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);  // header
    std::vector<helix::Sample> out;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      double mm = 0, e2 = 0;
      unsigned e1 = 0, amp = 0;
      ls >> mm >> e1 >> e2 >> amp;
      helix::Sample s;
      s.range_m = mm / 1000.0;
      s.raw_e1 = e1;
      s.e2_deg = e2;
      s.amplitude = static_cast<std::uint8_t>(amp);
      out.push_back(s);
    }
    benchmark::DoNotOptimize(out.data());
  }
  report(state, text);
}
BENCHMARK(BM_BaselineIostream)->Unit(benchmark::kMillisecond);

void BM_WriteThesisText(benchmark::State& state) {
  const helix::RigProfile rig = helix::default_rig_profile();
  const auto t = helix::io::read_thesis_text_bytes(scan_text(false), "bench", rig);
  for (auto _ : state) {
    std::ostringstream out;
    helix::io::write_thesis_text(out, t.samples, false);
    benchmark::DoNotOptimize(out.str().size());
  }
  report(state, scan_text(false));
}
BENCHMARK(BM_WriteThesisText)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
