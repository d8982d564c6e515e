/// Noisy-point marking (3.3.2.2) on a 1 M-cell helix grid, one core: methods `thesis` and `mixed`
/// against one pass that reads the range channel (the floor any per-cell test pays), measured in
/// the same process; precision and recall of both methods on the chapter-4 scenes as counters.

#include <benchmark/benchmark.h>

#include "noise_truth.hpp"
#include "process/noise/noise.hpp"
#include "process/preprocess/resolution.hpp"

namespace {

using helix::Grid;

/// The two-objects scene at the chapter-4 settings (13 tours), its rows repeated to 163 tours of
/// 6152 cells (1 002 776 cells): real edges, mixed pixels and holes at 1 M cells.
const Grid& grid_1m() {
  static const Grid g = [] {
    const helix::test::TruthScan scan =
        helix::test::simulate_truth_scan("two-objects", helix::test::chapter4_params());
    const Grid& src = scan.pre.grid;
    const std::size_t rows = 163, cols = src.cols();
    Grid out(rows, cols, true);
    out.set_col_step_rad(src.col_step_rad());
    auto copy = [&](auto tag, std::string_view name) {
      using T = decltype(tag);
      const auto from = src.get<T>(name);
      auto to = out.add<T>(name);
      for (std::size_t i = 0; i < rows; ++i)
        std::copy_n(from.begin() + static_cast<std::ptrdiff_t>((i % src.rows()) * cols), cols,
                    to.begin() + static_cast<std::ptrdiff_t>(i * cols));
    };
    for (auto name :
         {helix::channel::kRangeM, helix::channel::kXM, helix::channel::kYM, helix::channel::kZM})
      copy(double{}, name);
    copy(float{}, helix::channel::kAmplitude);
    copy(std::uint8_t{}, helix::channel::kValid);
    return out;
  }();
  return g;
}

struct SceneScores {
  helix::test::PrecisionRecall thesis, mixed;
};

/// P/R summed over the chapter-4 scenes (the same figures as tests/process/test_noise_truth).
const SceneScores& scene_scores() {
  static const SceneScores s = [] {
    SceneScores out;
    for (const std::string& scene : helix::test::noise_truth_scenes()) {
      helix::test::TruthScan scan =
          helix::test::simulate_truth_scan(scene, helix::test::chapter4_params());
      Grid& g = scan.pre.grid;
      const auto res = helix::process::tour_resolutions(g);
      helix::process::NoiseOptions o;
      o.method = "thesis";
      helix::process::mark_noise(g, res, o);
      out.thesis += helix::test::score_noise(g, scan.truth);
      o.method = "mixed";
      helix::process::mark_noise(g, res, o);
      out.mixed += helix::test::score_noise(g, scan.truth);
    }
    return out;
  }();
  return s;
}

void run_method(benchmark::State& state, const std::string& method) {
  Grid g = grid_1m();
  const auto res = helix::process::tour_resolutions(g);
  helix::process::NoiseOptions o;
  o.method = method;
  std::uint64_t noisy = 0;
  for (auto _ : state) {
    noisy = helix::process::mark_noise(g, res, o).noisy_points;
    benchmark::DoNotOptimize(noisy);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
  const SceneScores& s = scene_scores();
  const auto& pr = method == "thesis" ? s.thesis : s.mixed;
  state.counters["precision"] = pr.precision();
  state.counters["recall"] = pr.recall();
  state.counters["noisy_1m"] = static_cast<double>(noisy);
}

void BM_NoiseThesis(benchmark::State& state) {
  run_method(state, "thesis");
}
BENCHMARK(BM_NoiseThesis)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_NoiseMixed(benchmark::State& state) {
  run_method(state, "mixed");
}
BENCHMARK(BM_NoiseMixed)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TourResolutions(benchmark::State& state) {
  const Grid& g = grid_1m();
  for (auto _ : state) {
    auto res = helix::process::tour_resolutions(g);
    benchmark::DoNotOptimize(res.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_TourResolutions)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: one pass over the range channel counting the cells with a range.
void BM_BaselineReadRange(benchmark::State& state) {
  const Grid& g = grid_1m();
  const auto range = g.get<double>(helix::channel::kRangeM);
  for (auto _ : state) {
    std::uint64_t n = 0;
    for (double r : range) n += r > 0;
    benchmark::DoNotOptimize(n);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(g.size()));
}
BENCHMARK(BM_BaselineReadRange)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
