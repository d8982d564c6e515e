#pragma once
// Internal to preprocess(): the sample stream cut into blocks for its parallel passes. Each block
// starts at the first checked sample of a new cell, so no cell's samples are split between two
// blocks, and knows the last checked sample before it (its seed), so the state a pass carries
// along the stream — the last RawE1, the tour, the E2 unwrap — can be set up at its start.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/jump_counter.hpp"
#include "core/sample.hpp"

namespace helix::process::detail {

inline constexpr std::size_t kNoSample = static_cast<std::size_t>(-1);

/// Whether preprocessing places the sample in a cell (its encoder position is known, RawE1 in
/// 1..N, not damaged); others are counted as unplaced (the damaged ones also apart). The same
/// rule as JumpCounter's.
inline bool placeable(const Sample& s, std::uint32_t counts_per_rev) {
  return s.raw_e1 >= 1 && s.raw_e1 <= counts_per_rev &&
         (s.status & sample_status::kEncoderUnknown) == 0 && !is_damaged(s);
}

/// Whether a placed sample's range goes into its cell's point (not 0, not filtered, not weak).
inline bool has_range(const Sample& s) {
  constexpr std::uint16_t kNoRange = sample_status::kRangeFiltered | sample_status::kWeakSignal;
  return s.range_m > 0.0 && (s.status & kNoRange) == 0;
}

struct StreamBlocks {
  std::vector<std::size_t> begin;  ///< ascending, begin[0] = 0; block b ends where b + 1 begins
  std::vector<std::size_t> seed;   ///< the last placeable sample before begin[b], or kNoSample
  std::size_t end = 0;             ///< the stream's length

  std::size_t count() const { return begin.size(); }
  std::size_t end_of(std::size_t b) const { return b + 1 < begin.size() ? begin[b + 1] : end; }
};

/// Fixed blocks of the stream (~65 000 samples), each start moved on to the first placeable
/// sample whose RawE1 differs from the one before it (a block with none joins the one before).
StreamBlocks cut_stream(std::span<const Sample> samples, std::uint32_t counts_per_rev);

/// What one pass over the stream in those blocks finds: the jump report of Eq. 3.20 (as one
/// JumpCounter over the stream would give it), and for each block the tour of its seed, the E2
/// unwrap's whole turns before it, and whether any placeable sample lacks a range.
struct StreamScan {
  JumpReport jumps;
  std::vector<std::size_t> seed_tour;    ///< tour index of block b's seed (0 without one)
  std::vector<double> turns_before_deg;  ///< E2 turns added before block b's first sample
  /// False when some E2 step lies within a hair of ±180° (where rounding could decide the
  /// unwrap differently block by block): the pass into cells then runs as one.
  bool unwrap_blockwise = true;
  bool any_without_range = false;
};

StreamScan scan_stream(std::span<const Sample> samples, const StreamBlocks& blocks,
                       std::uint32_t counts_per_rev, std::size_t max_positions);

}  // namespace helix::process::detail
