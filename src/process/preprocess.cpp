#include "process/preprocess.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/beam_geometry.hpp"
#include "core/e2_unwrap.hpp"
#include "process/fixed_blocks.hpp"
#include "process/slow_angle_trig.hpp"

namespace helix::process {

const ParamTable<PreprocessOptions>& PreprocessOptions::params() {
  static const ParamTable<PreprocessOptions> table = [] {
    ParamTable<PreprocessOptions> t("preprocess");
    t.integer("max_reported_jumps", "max-reported-jumps", "",
              &PreprocessOptions::max_reported_jumps, 0, 1e6,
              "how many jump positions the report lists");
    return t;
  }();
  return table;
}

namespace {

constexpr std::uint16_t kNoRangeStatus = sample_status::kRangeFiltered | sample_status::kWeakSignal;

bool placeable(const Sample& s, std::uint32_t counts_per_rev) {
  return s.raw_e1 >= 1 && s.raw_e1 <= counts_per_rev &&
         (s.status & sample_status::kEncoderUnknown) == 0;
}

bool has_range(const Sample& s) {
  return s.range_m > 0.0 && (s.status & kNoRangeStatus) == 0;
}

/// Pass 1 (Eq. 3.20) in fixed parallel blocks of the stream: each block's counter starts from the
/// last checked sample before it, so the pair across the boundary is its first; the blocks'
/// counts merge in stream order — the report of one counter over the whole stream.
JumpReport count_jumps(std::span<const Sample> samples, std::uint32_t counts,
                       std::size_t max_positions) {
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const FixedBlocks blocks{samples.size(), std::size_t{1} << 16};
  std::vector<std::size_t> last_checked(blocks.count(), kNone);
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    for (std::size_t i = end; i > begin; --i)
      if (placeable(samples[i - 1], counts)) {
        last_checked[b] = i - 1;
        break;
      }
  });
  std::vector<std::size_t> seed(blocks.count(), kNone);
  for (std::size_t b = 1; b < blocks.count(); ++b)
    seed[b] = last_checked[b - 1] != kNone ? last_checked[b - 1] : seed[b - 1];

  struct Part {
    JumpReport report;
    bool checked = false;
  };
  std::vector<Part> parts(blocks.count());
  for_each_block(blocks, [&](std::size_t b, std::size_t begin, std::size_t end) {
    JumpCounter counter(counts, max_positions);
    const bool seeded = seed[b] != kNone;
    if (seeded) counter.add(samples[seed[b]]);
    counter.add(samples.subspan(begin, end - begin));
    parts[b] = {counter.report(), counter.checked() > (seeded ? 1u : 0u)};
    // Stream indices: the counter numbered the seed 0 and the block's samples from 1.
    for (std::uint64_t& at : parts[b].report.positions) at += begin - (seeded ? 1 : 0);
    // A seeded counter's first tour is the seed's: only its wraps are the block's.
    if (seeded) --parts[b].report.tours;
  });
  JumpReport all;
  bool any = false;
  for (const Part& part : parts) {
    const JumpReport& r = part.report;
    all.jumps += r.jumps;
    all.max_jump_counts = std::max(all.max_jump_counts, r.max_jump_counts);
    for (const std::uint64_t at : r.positions)
      if (all.positions.size() < max_positions) all.positions.push_back(at);
    // Unseeded, a block's tours count its first (1 + wraps); seeded, only its wraps.
    all.tours += r.tours;
    any = any || part.checked;
  }
  if (!any) all.tours = 0;
  return all;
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
  // Pass 1 (Eq. 3.20): jumps and the number of tours, which sizes the grid.
  result.jumps = count_jumps(samples, counts, static_cast<std::size_t>(options.max_reported_jumps));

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

  // Pass 2 (Table 3.3 → 3.4): consecutive samples with the same RawE1 fall into the same cell and
  // are averaged there. A skipped count leaves its cell empty — a hole, never a shift.
  // E2 wraps 359.99° → 0° where the mirror passes its index (mid-scan), so it is unwrapped along
  // the stream first: a cell of 359.9° and 0.1° averages to 0°, not 180°.
  std::size_t tour = 0;
  std::uint32_t previous = 0;
  bool started = false;
  E2Unwrapper unwrap_e2;
  for (const Sample& s : samples) {
    if (!placeable(s, counts)) {
      ++result.unplaced_samples;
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
      ++result.no_range_samples;
      if (owned) continue;
      if (e2_unranged.empty()) e2_unranged.assign(grid.size(), 0.0);
      e2_unranged[k] += e2_deg;
    }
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
        BeamGeometry::xyz_m(r, q1_trig[j], q2_sc, x[k], y[k], z[k]);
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

}  // namespace helix::process
