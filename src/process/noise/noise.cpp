#include "process/noise/noise.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "process/fixed_blocks.hpp"
#include "process/noise/mixed_pixels.hpp"
#include "process/stage_params.hpp"

namespace helix::process {

const ParamTable<NoiseOptions>& NoiseOptions::params() {
  static const ParamTable<NoiseOptions> table = [] {
    ParamTable<NoiseOptions> t("noise");
    t.choice("method", "noise", &NoiseOptions::method, {"thesis", "mixed", "off"},
             "noisy points: thesis (Eqs. 3.30-3.31, spikes), mixed (thesis + mixed pixels), off");
    t.real("min_angle_deg", "noise-min-angle", "deg", &NoiseOptions::min_angle_deg, 0.1, 45.0,
           "mixed: a neighbour seen at less than this angle from the beam is across a jump");
    t.real("min_angle_vertical_deg", "noise-min-angle-vertical", "deg",
           &NoiseOptions::min_angle_vertical_deg, 0.1, 45.0,
           "mixed: the same between rows (a floor seen at grazing incidence must stay above it)");
    t.real("min_jump_m", "noise-min-jump", "m", &NoiseOptions::min_jump_m, 0.0, 10.0,
           "mixed: a jump is at least this long (above the range noise)");
    t.real("noise_sigmas", "noise-sigmas", "", &NoiseOptions::noise_sigmas, 0.0, 100.0,
           "mixed: a jump is also longer than this many sigma of the range noise, which is "
           "estimated from the scan itself per amplitude");
    t.integer("max_run_cells", "noise-max-run", "cells", &NoiseOptions::max_run_cells, 1, 1000,
              "mixed: a run of at most this many cells along a row, between a jump to a nearer "
              "and a jump to a farther surface, is mixed (the footprint's share changes in steps)");
    t.real("amplitude_drop", "noise-amplitude-drop", "", &NoiseOptions::amplitude_drop, 0.0, 255.0,
           "mixed: amplitude below the nearer neighbour's by this much marks a point behind it "
           "with a jump on its far side as mixed");
    return t;
  }();
  return table;
}

namespace {

constexpr std::size_t npos = Grid::npos;

struct Cells {
  std::span<const double> range;
  std::span<const std::uint8_t> valid;
};

/// Eqs. 3.30–3.31 for one pair of opposite neighbours: the point's range exceeds both by more
/// than the threshold (both must be measured points).
bool spike(const Cells& c, std::size_t k, std::size_t a, std::size_t b, double threshold) {
  return a != npos && b != npos && c.valid[a] && c.valid[b] &&
         c.range[k] - c.range[a] > threshold && c.range[k] - c.range[b] > threshold;
}

}  // namespace

NoiseResult mark_noise(Grid& grid, std::span<const TourResolution> res, const NoiseOptions& o) {
  NoiseOptions::params().validate(o);
  if (res.size() != grid.rows())
    throw Error::usage("noise", "resolutions for " + std::to_string(res.size()) +
                                    " tours given, the grid has " + std::to_string(grid.rows()));
  NoiseResult result;
  result.method = o.method;
  // Reuse the channel when it is there (a re-run): no fresh pages to fault in per call.
  const auto existing = grid.find<std::uint8_t>(channel::kNoisy);
  auto noisy = existing.size() == grid.size() ? grid.get<std::uint8_t>(channel::kNoisy)
                                              : grid.add<std::uint8_t>(channel::kNoisy, 0);
  if (o.method == "off") {
    std::fill(noisy.begin(), noisy.end(), std::uint8_t{0});
    return result;
  }

  const Cells c{grid.get<double>(channel::kRangeM), grid.get<std::uint8_t>(channel::kValid)};
  const bool mixed = o.method == "mixed";
  // The mixed-pixel flags are computed into the channel itself, then replaced by 0/1 below.
  if (mixed) mixed_pixel_flags(grid, o, noisy);
  const std::size_t rows = grid.rows(), cols = grid.cols(), n = grid.size();
  const bool helix = grid.is_helix();

  // Each cell reads its neighbours' ranges and writes only its own flag: fixed parallel blocks
  // of rows, their counts summed in order.
  const auto blocks = FixedBlocks::of_rows(rows, cols);
  std::vector<std::size_t> noisy_in(blocks.count(), 0);
  for_each_block(blocks, [&](std::size_t block, std::size_t row_begin, std::size_t row_end) {
    std::size_t count = 0;
    for (std::size_t i = row_begin; i < row_end; ++i) {
      // 3.3.2.2: threshold(i) = vertical resolution(i)
      const double threshold = res[i].vertical_m;
      for (std::size_t j = 0; j < cols; ++j) {
        const std::size_t k = i * cols + j;
        if (!c.valid[k]) {
          noisy[k] = 0;
          continue;
        }
        // Horizontal neighbours run across the tour seam on a helix (SPEC §3.5).
        const std::size_t left = j > 0 || (helix && k > 0) ? k - 1 : npos;
        const std::size_t right = j + 1 < cols || (helix && k + 1 < n) ? k + 1 : npos;
        const std::size_t up = i > 0 ? k - cols : npos;
        const std::size_t down = i + 1 < rows ? k + cols : npos;
        const bool tested = threshold > 0;
        bool is_noisy = tested && spike(c, k, left, right, threshold);           // Eq. 3.30
        const bool vertical_spike = tested && spike(c, k, up, down, threshold);  // Eq. 3.31
        if (!mixed) {
          is_noisy = is_noisy || vertical_spike;
        } else {
          // Eq. 3.31 only for a point its row does not support: rows lie far apart on a helix,
          // and a strip of wall seen between the floor and a board stands out from both rows
          // while continuing smoothly along its own.
          const std::uint8_t f = noisy[k];
          is_noisy = is_noisy || (vertical_spike && !(f & mixed_flag::kRowSupported)) ||
                     (f & (mixed_flag::kRowMixed | mixed_flag::kVerticalMixed)) != 0;
        }
        noisy[k] = is_noisy ? 1 : 0;
        count += is_noisy ? 1 : 0;
      }
    }
    noisy_in[block] = count;
  });
  for (const std::size_t count : noisy_in) result.noisy_points += count;
  return result;
}

namespace {

void run_noise(StageRun& s) {
  const std::span<const TourResolution> res =
      s.options.triangulate.stepsize == 1 ? std::span<const TourResolution>(s.result.resolution)
                                          : s.resolution_step1;
  s.result.noise = mark_noise(s.grid, res, s.options.noise);
}

void noise_section(nlohmann::ordered_json& report, const PipelineOptions&,
                   const PipelineResult& r) {
  report["noise"] = {{"method", r.noise->method}, {"noisy_points", r.noise->noisy_points}};
}

}  // namespace

const StageDef& noise_stage() {
  static const StageDef def = [] {
    StageDef d;
    d.stage = Stage::noise;
    d.name = "noise";
    d.help_group = "Noisy points (3.30-3.31)";
    d.needs = Stage::resolution;
    d.params = options_at(&PipelineOptions::noise);
    d.run = run_noise;
    d.report = noise_section;
    return d;
  }();
  return def;
}

}  // namespace helix::process
