#pragma once
/// The jump check of Eq. 3.20 on RawE1, streaming: consecutive readings differ by 0 or +1, or wrap
/// from the last count to 1; anything else means encoder positions were skipped. Tours are counted
/// where RawE1 wraps (SPEC §3). One implementation for the acquisition's live statistics, the
/// preprocessing and `inspect`.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "core/sample.hpp"

namespace helix {

/// Forward step from count `a` to count `b` on an encoder of `counts_per_rev` counts numbered
/// 1..counts_per_rev: 0 = repeat, 1 = next (incl. the wrap N → 1), k = k−1 counts skipped. The
/// encoder only turns forward, so any decrease has passed the wrap.
inline std::uint32_t forward_step_counts(std::uint32_t a, std::uint32_t b,
                                         std::uint32_t counts_per_rev) {
  return b >= a ? b - a : b + counts_per_rev - a;
}

/// What the check found.
struct JumpReport {
  std::uint64_t jumps = 0;            ///< consecutive pairs that violate Eq. 3.20
  std::uint32_t max_jump_counts = 0;  ///< largest forward step in counts (0 without jumps)
  std::vector<std::uint64_t>
      positions;            ///< stream index of the sample after each jump, the first few
  std::uint64_t tours = 0;  ///< revolutions touched: 1 + wraps once a sample is checked
};

class JumpCounter {
 public:
  /// `max_positions` bounds the recorded jump positions; the count and the largest jump are exact.
  explicit JumpCounter(std::uint32_t counts_per_rev, std::size_t max_positions = 0)
      : n_(counts_per_rev), max_positions_(max_positions) {}

  /// The next samples in stream order. A sample whose position is not known — the library flags
  /// kEncoderUnknown before the index pulse — or whose RawE1 is outside 1..N is not checked (the
  /// preprocessing leaves it unplaced), nor is a damaged one (core/sample.hpp), but each still
  /// takes its stream index.
  void add(std::span<const Sample> samples) {
    // The state lives in locals over the block, where the compiler can keep it in registers
    // (this pass is a tenth of the preprocessing).
    const std::uint32_t n = n_;
    std::uint64_t index = offered_, checked = checked_, tours = report_.tours,
                  jumps = report_.jumps;
    std::uint32_t last = last_, largest = report_.max_jump_counts;
    for (const Sample& s : samples) {
      const std::uint32_t count = s.raw_e1;
      if (count >= 1 && count <= n && (s.status & sample_status::kEncoderUnknown) == 0 &&
          !is_damaged(s)) {
        if (checked++ == 0) {
          tours = 1;
        } else {
          if (count < last) ++tours;  // 3.3.1: a new tour starts where RawE1 wraps
          const std::uint32_t step = forward_step_counts(last, count, n);
          if (step > 1) {  // Eq. 3.20 violated
            ++jumps;
            largest = std::max(largest, step);
            if (report_.positions.size() < max_positions_) report_.positions.push_back(index);
          }
        }
        last = count;
      }
      ++index;
    }
    offered_ = index;
    checked_ = checked;
    last_ = last;
    report_.tours = tours;
    report_.jumps = jumps;
    report_.max_jump_counts = largest;
  }
  void add(const Sample& s) { add(std::span<const Sample>(&s, 1)); }

  /// Samples offered to add(), checked or not.
  std::uint64_t samples() const { return offered_; }
  /// Samples whose RawE1 was checked.
  std::uint64_t checked() const { return checked_; }
  std::uint64_t jumps() const { return report_.jumps; }
  /// Largest forward step between consecutive readings that was a jump (counts).
  std::uint32_t largest_jump_counts() const { return report_.max_jump_counts; }
  /// Tours begun: 1 + wraps once a sample has been checked.
  std::uint64_t tours() const { return report_.tours; }
  const JumpReport& report() const { return report_; }

 private:
  std::uint32_t n_;
  std::size_t max_positions_;
  std::uint32_t last_ = 0;
  std::uint64_t offered_ = 0;
  std::uint64_t checked_ = 0;
  JumpReport report_;
};

}  // namespace helix
