#include "process/preprocess/sample_stream.hpp"

#include <algorithm>
#include <cmath>

#include "core/e2_unwrap.hpp"
#include "process/fixed_blocks.hpp"

namespace helix::process::detail {

namespace {
constexpr std::size_t kBlock = std::size_t{1} << 16;  // samples per nominal block
// An E2 step this close to ±180° (degrees) could be unwrapped either way by rounding that differs
// with the whole turns already added; real steps are ~0.001° or ~360° (the wrap).
constexpr double kHalfTurnMarginDeg = 1e-6;
}  // namespace

StreamBlocks cut_stream(std::span<const Sample> samples, std::uint32_t counts) {
  const FixedBlocks nominal{samples.size(), kBlock};
  std::vector<std::size_t> last(nominal.count(), kNoSample);
  for_each_block(nominal, [&](std::size_t b, std::size_t begin, std::size_t end) {
    for (std::size_t i = end; i > begin; --i)
      if (placeable(samples[i - 1], counts)) {
        last[b] = i - 1;
        break;
      }
  });
  // The last placeable sample before each nominal block (a long stretch of unplaceable samples
  // passes it on from block to block).
  std::vector<std::size_t> before(nominal.count(), kNoSample);
  for (std::size_t b = 1; b < nominal.count(); ++b)
    before[b] = last[b - 1] != kNoSample ? last[b - 1] : before[b - 1];
  // Each start moved on past the samples of the cell in progress.
  std::vector<std::size_t> start(nominal.count(), kNoSample), seed(nominal.count(), kNoSample);
  for_each_block(nominal, [&](std::size_t b, std::size_t begin, std::size_t end) {
    if (b == 0) return;
    std::size_t previous = before[b];
    for (std::size_t i = begin; i < end; ++i) {
      if (!placeable(samples[i], counts)) continue;
      if (previous == kNoSample || samples[i].raw_e1 != samples[previous].raw_e1) {
        start[b] = i;
        seed[b] = previous;
        return;
      }
      previous = i;
    }
  });
  StreamBlocks blocks;
  blocks.end = samples.size();
  blocks.begin.push_back(0);
  blocks.seed.push_back(kNoSample);
  for (std::size_t b = 1; b < nominal.count(); ++b)
    if (start[b] != kNoSample) {
      blocks.begin.push_back(start[b]);
      blocks.seed.push_back(seed[b]);
    }
  return blocks;
}

StreamScan scan_stream(std::span<const Sample> samples, const StreamBlocks& blocks,
                       std::uint32_t counts, std::size_t max_positions) {
  struct Part {
    JumpReport report;
    bool checked = false;
    double turns_deg = 0.0;  // of the E2 unwrap, from the block's seed on
    bool clear_steps = true;
    bool without_range = false;
  };
  std::vector<Part> parts(blocks.count());
  for_each_block(FixedBlocks{blocks.count(), 1}, [&](std::size_t b, std::size_t, std::size_t) {
    const std::size_t begin = blocks.begin[b], end = blocks.end_of(b), seed = blocks.seed[b];
    const bool seeded = seed != kNoSample;
    Part part;
    // Eq. 3.20: the counter starts from the seed, so the pair across the start is its first.
    JumpCounter counter(counts, max_positions);
    if (seeded) counter.add(samples[seed]);
    counter.add(samples.subspan(begin, end - begin));
    part.report = counter.report();
    part.checked = counter.checked() > (seeded ? 1u : 0u);
    // Stream indices: the counter numbered the seed 0 and the block's samples from 1.
    for (std::uint64_t& at : part.report.positions) at += begin - (seeded ? 1 : 0);
    // A seeded counter's first tour is the seed's: only its wraps are the block's.
    if (seeded) --part.report.tours;
    // The E2 unwrap's turns over the block, counted from the seed's E2 as it is.
    E2Unwrapper unwrap;
    double previous = 0.0;
    bool started = seeded;
    if (seeded) previous = unwrap(samples[seed].e2_deg);
    for (std::size_t i = begin; i < end; ++i) {
      const Sample& s = samples[i];
      if (!placeable(s, counts)) continue;
      part.without_range = part.without_range || !has_range(s);
      if (started) {
        const double step = s.e2_deg + unwrap.turns_deg() - previous;
        part.clear_steps =
            part.clear_steps && std::abs(std::abs(step) - 180.0) > kHalfTurnMarginDeg;
      }
      previous = unwrap(s.e2_deg);
      started = true;
    }
    part.turns_deg = unwrap.turns_deg();
    parts[b] = std::move(part);
  });

  StreamScan scan;
  scan.seed_tour.resize(blocks.count());
  scan.turns_before_deg.resize(blocks.count());
  bool any = false;
  double turns_deg = 0.0;  // whole turns: sums of ±360 are exact
  for (std::size_t b = 0; b < blocks.count(); ++b) {
    const JumpReport& r = parts[b].report;
    // Tours begun before this block's first sample: the seed's tour is one less (0-based).
    scan.seed_tour[b] = scan.jumps.tours > 0 ? scan.jumps.tours - 1 : 0;
    scan.turns_before_deg[b] = turns_deg;
    scan.jumps.jumps += r.jumps;
    scan.jumps.max_jump_counts = std::max(scan.jumps.max_jump_counts, r.max_jump_counts);
    for (const std::uint64_t at : r.positions)
      if (scan.jumps.positions.size() < max_positions) scan.jumps.positions.push_back(at);
    // Unseeded, a block's tours count its first (1 + wraps); seeded, only its wraps.
    scan.jumps.tours += r.tours;
    turns_deg += parts[b].turns_deg;
    any = any || parts[b].checked;
    scan.unwrap_blockwise = scan.unwrap_blockwise && parts[b].clear_steps;
    scan.any_without_range = scan.any_without_range || parts[b].without_range;
  }
  if (!any) scan.jumps.tours = 0;
  return scan;
}

}  // namespace helix::process::detail
