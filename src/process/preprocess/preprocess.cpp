#include "process/preprocess/preprocess.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/beam_geometry.hpp"
#include "core/e2_unwrap.hpp"
#include "core/error.hpp"
#include "process/fixed_blocks.hpp"
#include "process/preprocess/sample_stream.hpp"
#include "process/preprocess/slow_angle_trig.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

const ParamTable<PreprocessOptions>& PreprocessOptions::params() {
  static const ParamTable<PreprocessOptions> table = [] {
    ParamTable<PreprocessOptions> t("preprocess");
    t.integer("max_reported_jumps", "max-reported-jumps", "",
              &PreprocessOptions::max_reported_jumps, 0, 1e6,
              "how many jump positions the report lists");
    t.real("min_range_m", "min-range", "m", &PreprocessOptions::min_range_m, 0, 1e4,
           "points nearer than this are filtered out (no point), for every input");
    t.real("max_range_m", "max-range", "m", &PreprocessOptions::max_range_m, 0, 1e4,
           "points farther than this are filtered out (0 = no maximum), for every input");
    return t;
  }();
  return table;
}

namespace {

using detail::has_range;
using detail::kNoSample;
using detail::placeable;

/// The grid has tours × N cells: a stream may ask for at most this many cells per sample, plus
/// kSpareTours whole tours. A real scan has thousands of samples a tour (the planner's rate never
/// skips a count, 2.4.4); a tour of fewer than N / 16 samples would need the head to skip 15 of
/// every 16 counts. The bound keeps memory a small multiple of the input (docs/errors.md).
constexpr std::uint64_t kMaxCellsPerSample = 16;
constexpr std::uint64_t kSpareTours = 64;

/// Refuses a stream whose RawE1 wraps far more often than a head turning forward can: a head
/// turning backwards, or RawE1 that is not an encoder's. Names the first sample where RawE1
/// drops by less than half a turn (a forward wrap drops from near N to near 1).
void check_tours_fit(std::span<const Sample> samples, std::uint32_t counts, std::uint64_t tours) {
  const std::uint64_t limit = kSpareTours + kMaxCellsPerSample * samples.size() / counts;
  if (tours <= limit) return;
  std::size_t at = 0, from = 0, previous = kNoSample;
  for (std::size_t i = 0; i < samples.size() && at == 0; ++i) {
    if (!placeable(samples[i], counts)) continue;
    if (previous != kNoSample && samples[i].raw_e1 < samples[previous].raw_e1 &&
        samples[previous].raw_e1 - samples[i].raw_e1 < counts / 2) {
      at = i;
      from = previous;
    }
    previous = i;
  }
  const std::string what = "RawE1 wraps " + std::to_string(tours - 1) + " times in " +
                           std::to_string(samples.size()) + " samples (at most " +
                           std::to_string(limit) + " tours fit them)";
  if (at == 0)
    throw Error::input("preprocess", what + ": not the counts of a head turning forward");
  throw Error::input("preprocess", what + "; RawE1 first turns backwards at sample " +
                                       std::to_string(at) + " (" +
                                       std::to_string(samples[from].raw_e1) + " -> " +
                                       std::to_string(samples[at].raw_e1) + ")");
}

/// The three passes. Without `owned`, every channel is made; with it (the lean form), the samples
/// it holds are freed after pass 2 and only the points' channels are made.
PreprocessResult run_passes(std::span<const Sample> samples, const RigProfile& rig,
                            const PreprocessOptions& options, std::vector<Sample>* owned) {
  PreprocessOptions::params().validate(options);
  validate(rig, "rig profile");
  const auto counts = static_cast<std::uint32_t>(rig.azimuth_counts_per_rev);

  PreprocessResult result;
  result.input_samples = samples.size();
  // Pass 1 (Eq. 3.20): jumps and the number of tours, which sizes the grid; over blocks of the
  // stream that no cell's samples straddle, in parallel (sample_stream.hpp).
  const detail::StreamBlocks stream = detail::cut_stream(samples, counts);
  const detail::StreamScan scan = detail::scan_stream(
      samples, stream, counts, static_cast<std::size_t>(options.max_reported_jumps));
  result.jumps = scan.jumps;
  check_tours_fit(samples, counts, result.jumps.tours);

  Grid grid(result.jumps.tours, counts, /*helix=*/true);
  grid.set_col_step_rad(2.0 * std::numbers::pi / counts);  // Eq. 3.26
  auto range = grid.add<double>(channel::kRangeM, 0.0);
  auto e2 = grid.add<double>(channel::kE2Deg, 0.0);
  auto amplitude = grid.add<float>(channel::kAmplitude, 0.0f);
  const std::span<std::int32_t> n_samples =
      owned ? std::span<std::int32_t>() : grid.add<std::int32_t>(channel::kSamples, 0);
  LargeVector<std::int32_t> n_ranged(grid.size(), 0);
  // E2 of samples without a range, kept apart so a point's elevation is the mean over the samples
  // whose ranges made it; allocated only if such samples occur (and only for the e2 channel of
  // cells without a point, which the lean form does not keep).
  LargeVector<double> e2_unranged;
  if (scan.any_without_range && !owned) e2_unranged.assign(grid.size(), 0.0);

  // Pass 2 (Table 3.3 → 3.4): consecutive samples with the same RawE1 fall into the same cell and
  // are averaged there. A skipped count leaves its cell empty — a hole, never a shift.
  // E2 wraps 359.99° → 0° where the mirror passes its index (mid-scan), so it is unwrapped along
  // the stream first: a cell of 359.9° and 0.1° averages to 0°, not 180°. Each block of the stream
  // starts from its seed's RawE1, tour and unwrap — the state one pass would carry there — so the
  // blocks sum their own cells in parallel, each cell's samples in stream order.
  struct Counted {
    std::uint64_t unplaced = 0, no_range = 0, damaged = 0;
    double turns_deg = 0.0;  // the unwrap's at the block's end
  };
  auto sum_into_cells = [&](std::size_t begin, std::size_t end, std::size_t tour,
                            std::uint32_t previous, bool started, E2Unwrapper unwrap_e2) {
    Counted c;
    for (std::size_t i = begin; i < end; ++i) {
      const Sample& s = samples[i];
      if (!placeable(s, counts)) {
        ++c.unplaced;
        c.damaged += is_damaged(s) ? 1u : 0u;
        continue;
      }
      if (started && s.raw_e1 < previous) ++tour;  // a new tour starts where RawE1 wraps
      started = true;
      previous = s.raw_e1;
      const double e2_deg = unwrap_e2(s.e2_deg);
      const std::size_t k = tour * counts + (s.raw_e1 - 1);
      if (!owned) ++n_samples[k];
      if (has_range(s)) {
        range[k] += s.range_m;
        e2[k] += e2_deg;
        amplitude[k] += static_cast<float>(s.amplitude);
        ++n_ranged[k];
      } else {
        ++c.no_range;
        if (!owned) e2_unranged[k] += e2_deg;
      }
    }
    c.turns_deg = unwrap_e2.turns_deg();
    return c;
  };
  std::vector<Counted> counted_in(stream.count());
  bool blockwise = scan.unwrap_blockwise;
  if (blockwise) {
    for_each_block(FixedBlocks{stream.count(), 1}, [&](std::size_t b, std::size_t, std::size_t) {
      const std::size_t seed = stream.seed[b];
      const double turns = scan.turns_before_deg[b];
      counted_in[b] =
          seed == kNoSample
              ? sum_into_cells(stream.begin[b], stream.end_of(b), 0, 0, false, E2Unwrapper())
              : sum_into_cells(stream.begin[b], stream.end_of(b), scan.seed_tour[b],
                               samples[seed].raw_e1, true,
                               E2Unwrapper(turns, samples[seed].e2_deg + turns));
    });
    // Each block must end on the turns the next one started from (the margin of scan_stream
    // makes this certain; one pass is the fallback).
    for (std::size_t b = 0; b + 1 < stream.count(); ++b)
      blockwise = blockwise && counted_in[b].turns_deg == scan.turns_before_deg[b + 1];
  }
  if (!blockwise) {
    for (const auto channel_sums : {range, e2})
      std::fill(channel_sums.begin(), channel_sums.end(), 0.0);
    std::fill(amplitude.begin(), amplitude.end(), 0.0f);
    std::fill(n_samples.begin(), n_samples.end(), 0);
    std::fill(n_ranged.begin(), n_ranged.end(), 0);
    std::fill(e2_unranged.begin(), e2_unranged.end(), 0.0);
    counted_in.assign(1, sum_into_cells(0, samples.size(), 0, 0, false, E2Unwrapper()));
  }
  for (const Counted& c : counted_in) {
    result.unplaced_samples += c.unplaced;
    result.no_range_samples += c.no_range;
    result.damaged_samples += c.damaged;
  }
  if (owned) {
    // Summed into cells: the samples (40 bytes each) go before the coordinates are allocated.
    samples = {};
    std::vector<Sample>().swap(*owned);
  }

  // Pass 3 (Eqs. 3.21–3.24): averages, beam angles and Cartesian coordinates per cell. The azimuth
  // depends only on the column, so its cosine and sine come from a table (Ouster-style LUT).
  const std::span<double> q1 = owned ? std::span<double>() : grid.add<double>(channel::kQ1Rad, 0.0);
  const std::span<double> q2 =
      owned ? std::span<double>()
            : grid.add<double>(channel::kQ2Rad, std::numeric_limits<double>::quiet_NaN());
  auto x = grid.add<double>(channel::kXM, std::numeric_limits<double>::quiet_NaN());
  auto y = grid.add<double>(channel::kYM, std::numeric_limits<double>::quiet_NaN());
  auto z = grid.add<double>(channel::kZM, std::numeric_limits<double>::quiet_NaN());
  auto valid = grid.add<std::uint8_t>(channel::kValid, 0);

  const BeamGeometry geometry(rig);
  std::vector<AngleTrig> q1_trig(counts);
  std::vector<double> q1_of_col(counts);
  for (std::uint32_t j = 0; j < counts; ++j) {
    q1_of_col[j] = geometry.q1_rad(j + 1);  // Eq. 3.21, RawE1 = j + 1
    q1_trig[j] = {std::sin(q1_of_col[j]), std::cos(q1_of_col[j])};
  }

  // Rows in fixed parallel blocks, each with its own rotation of Q2 (started exactly at the
  // block's first cell), their counts summed in block order: the same grid for any thread count.
  const auto blocks = FixedBlocks::of_rows(grid.rows(), counts);
  std::vector<std::array<std::uint64_t, 2>> counted(blocks.count(), {0, 0});
  for_each_block(blocks, [&](std::size_t block, std::size_t row_begin, std::size_t row_end) {
    SlowAngleTrig q2_trig;
    std::uint64_t points = 0, averaged = 0;
    for (std::size_t row = row_begin, k = row_begin * counts; row < row_end; ++row) {
      for (std::uint32_t j = 0; j < counts; ++j, ++k) {
        if (!owned) {
          q1[k] = q1_of_col[j];
          if (n_samples[k] == 0) continue;
          // The cell's elevation: over its ranged samples, or over all when none had a range;
          // the channel keeps the encoder's [0, 360).
          e2[k] =
              reduce_e2_deg(n_ranged[k] > 0 ? e2[k] / n_ranged[k] : e2_unranged[k] / n_samples[k]);
          q2[k] = geometry.q2_rad(e2[k]);
        }
        if (n_ranged[k] == 0) continue;
        const double q2_rad = owned ? geometry.q2_rad(reduce_e2_deg(e2[k] / n_ranged[k])) : q2[k];
        const double r = range[k] / n_ranged[k];
        range[k] = r;
        amplitude[k] /= static_cast<float>(n_ranged[k]);
        AngleTrig q2_sc;
        // Q2 creeps up along the tour: rotate, don't recompute.
        q2_trig(q2_rad, q2_sc.sin, q2_sc.cos);
        geometry.point_m(r, q1_trig[j], q2_sc, x[k], y[k], z[k]);
        valid[k] = 1;
        ++points;
        averaged += static_cast<std::uint64_t>(n_ranged[k]);
      }
    }
    counted[block] = {points, averaged};
  });
  for (const auto& [points, averaged] : counted) {
    result.points += points;
    result.averaged_from_samples += averaged;
  }
  if (owned) grid.remove(channel::kE2Deg);  // a sum of elevations; no stage reads it
  result.grid = std::move(grid);
  return result;
}

}  // namespace

PreprocessResult preprocess(std::span<const Sample> samples, const RigProfile& rig,
                            const PreprocessOptions& options) {
  return run_passes(samples, rig, options, nullptr);
}

PreprocessResult preprocess_points(std::vector<Sample>&& samples, const RigProfile& rig,
                                   const PreprocessOptions& options) {
  std::vector<Sample> owned = std::move(samples);
  return run_passes(owned, rig, options, &owned);
}

const StageDef& preprocess_stage() {
  // The samples are the caller's (app/scan_run.cpp): the grid this stage makes is where the
  // others start. Its report section is the raw scan's (app/report.cpp).
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::preprocess;
    d.name = "preprocess";
    d.help_group = "Preprocessing (3.3.1)";
    d.params = options_at(&PipelineOptions::preprocess);
    return d;
  }();
  return def;
}

}  // namespace helix::process
