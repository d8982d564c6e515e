/// Preprocessing throughput (3.3.1) on 1 M samples, one core, against the cost of merely reading
/// every sample once (the memory-bandwidth floor), measured in the same process.

#include <benchmark/benchmark.h>

#include "process/preprocess/preprocess.hpp"
#include "synthetic_scan.hpp"

namespace {

const std::vector<helix::Sample>& input() {
  static const auto samples = helix::bench::synthetic_helix(1'000'000);
  return samples;
}

void BM_Preprocess(benchmark::State& state) {
  const auto& samples = input();
  const auto rig = helix::default_rig_profile();
  for (auto _ : state) {
    auto result = helix::process::preprocess(samples, rig);
    benchmark::DoNotOptimize(result.points);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}
BENCHMARK(BM_Preprocess)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: one pass summing the ranges — the least any preprocessing must do.
void BM_BaselineReadEverySample(benchmark::State& state) {
  const auto& samples = input();
  for (auto _ : state) {
    double sum = 0;
    for (const auto& s : samples) sum += s.range_m + s.raw_e1;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}
BENCHMARK(BM_BaselineReadEverySample)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
