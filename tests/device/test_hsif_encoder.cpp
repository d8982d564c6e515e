#include <gtest/gtest.h>

#include <vector>

#include "core/error.hpp"
#include "device/hsif/encoder_unwrapper.hpp"

namespace helix::hsif {
namespace {

// Feeds absolute encoder counts as the HSIF would present them: an 8-bit counter and the index
// level (high during count 0 of each revolution), and returns the unwrapped positions.
std::vector<std::int64_t> feed(EncoderUnwrapper& u, const std::vector<std::int64_t>& counts,
                               std::int64_t per_rev, std::vector<bool>* referenced = nullptr) {
  std::vector<std::int64_t> out;
  for (std::int64_t c : counts) {
    const bool index = ((c % per_rev) + per_rev) % per_rev == 0;
    u.update(static_cast<std::uint32_t>(c & 0xff), index);
    out.push_back(u.count());
    if (referenced) referenced->push_back(u.referenced());
  }
  return out;
}

TEST(HsifEncoder, UnwrapsEightBitCounterAcrossManyWraps) {
  // 6152 counts/rev, the counter wraps every 256: steps of up to 100 counts are unwrapped.
  EncoderUnwrapper u(6152, 8);
  std::vector<std::int64_t> counts;
  for (std::int64_t c = 0; c < 3 * 6152; c += 37) counts.push_back(c);
  const auto pos = feed(u, counts, 6152);
  for (std::size_t i = 0; i < counts.size(); ++i) EXPECT_EQ(pos[i], counts[i] % 6152) << i;
  EXPECT_TRUE(u.referenced());
  EXPECT_EQ(u.index_mismatches(), 0u);
}

TEST(HsifEncoder, ExactWrapValuesByHand) {
  // 250, 255, 0 (=256), 3 (=259): the counter wrapped once between 255 and 0.
  EncoderUnwrapper u(1000, 8);
  u.update(250, false);
  EXPECT_EQ(u.count(), 0);  // first reading: relative zero, unreferenced
  EXPECT_FALSE(u.referenced());
  u.update(255, false);
  EXPECT_EQ(u.count(), 5);
  u.update(0, false);
  EXPECT_EQ(u.count(), 6);
  u.update(3, false);
  EXPECT_EQ(u.count(), 9);
  u.update(130, false);  // +127: still forward
  EXPECT_EQ(u.count(), 136);
  u.update(2, false);  // 2 - 130 = -128 mod 256: taken as 128 back
  EXPECT_EQ(u.count(), 8);
}

TEST(HsifEncoder, FirstRevolutionBeforeAnyIndexIsRelativeAndUnreferenced) {
  // Start at absolute count 5000 of 6152: positions count from the first reading until the
  // index at 6152, then jump to the true position 0.
  EncoderUnwrapper u(6152, 8);
  std::vector<std::int64_t> counts;
  for (std::int64_t c = 5000; c <= 6152 + 20; ++c) counts.push_back(c);
  std::vector<bool> ref;
  const auto pos = feed(u, counts, 6152, &ref);
  EXPECT_EQ(pos.front(), 0);
  EXPECT_FALSE(ref.front());
  EXPECT_EQ(pos[1151], 1151);  // count 6151: still relative
  EXPECT_FALSE(ref[1151]);
  EXPECT_EQ(pos[1152], 0);  // count 6152: the index zeroes it
  EXPECT_TRUE(ref[1152]);
  EXPECT_EQ(pos.back(), 20);
  EXPECT_EQ(u.index_pulses(), 1u);
}

TEST(HsifEncoder, MissedIndexPulseKeepsCountingModuloTheRevolution) {
  // Steps of 3 counts from 1: count 6152·k is never sampled, so no index pulse is seen after the
  // first; the unwrapper still wraps modulo counts/rev and stays exact.
  EncoderUnwrapper u(6152, 8);
  std::vector<std::int64_t> counts = {0};  // start on the index
  for (std::int64_t c = 1; c < 4 * 6152; c += 3) counts.push_back(c);
  const auto pos = feed(u, counts, 6152);
  std::uint64_t expected_pulses = 0;
  for (std::int64_t c : counts) expected_pulses += (c % 6152 == 0);
  EXPECT_EQ(u.index_pulses(), expected_pulses);
  EXPECT_LT(u.index_pulses(), 4u);  // some revolutions' pulses were missed
  for (std::size_t i = 0; i < counts.size(); ++i) ASSERT_EQ(pos[i], counts[i] % 6152) << i;
  EXPECT_GT(u.counts_since_index(), 6152);  // a missed pulse: more than a revolution since one
  EXPECT_EQ(u.index_mismatches(), 0u);
}

TEST(HsifEncoder, WrongCountsPerRevIsBoundedByTheIndexAndCounted) {
  // The earlier work's 6141 against a real 6152 (Fig. 2.13): each index re-zeroes, and the
  // mismatch is counted rather than shearing every following turn.
  EncoderUnwrapper u(6141, 8);
  std::vector<std::int64_t> counts;
  for (std::int64_t c = 0; c <= 3 * 6152; ++c) counts.push_back(c);
  std::vector<std::int64_t> pos;
  for (std::int64_t c : counts) {
    u.update(static_cast<std::uint32_t>(c & 0xff), c % 6152 == 0);
    pos.push_back(u.count());
  }
  EXPECT_EQ(pos[6141], 0);   // wrapped by the wrong counts/rev
  EXPECT_EQ(pos[6151], 10);  // 11 counts too far into the "next" turn
  EXPECT_EQ(pos[6152], 0);   // the index puts it right
  EXPECT_EQ(u.index_pulses(), 4u);
  EXPECT_EQ(u.index_mismatches(), 3u);
}

TEST(HsifEncoder, IndexHeldHighOverSeveralSamplesZeroesOnce) {
  EncoderUnwrapper u(100, 8);
  u.update(0, true);
  u.update(0, true);  // slow: several samples inside the index count
  u.update(1, false);
  u.update(1, false);
  EXPECT_EQ(u.count(), 1);
  EXPECT_EQ(u.index_pulses(), 1u);
}

TEST(HsifEncoder, AssumedPositionContinuesAsIfTracked) {
  // The library that read the HSIF since an index pulse 30000 counts before the first sample
  // ends in the state assume_position() sets.
  const std::int64_t per_rev = 4220000, index_at = per_rev, first = per_rev + 30000;
  EncoderUnwrapper tracked(per_rev, 8), assumed(per_rev, 8);
  for (std::int64_t k = index_at; k <= first; k += 17)
    tracked.update(static_cast<std::uint32_t>(k & 0xff), k % per_rev == 0);
  tracked.update(static_cast<std::uint32_t>(first & 0xff), false);
  assumed.assume_position(first - index_at, static_cast<std::uint32_t>(first & 0xff), false);
  EXPECT_EQ(tracked.count(), 30000);
  EXPECT_EQ(assumed.count(), 30000);
  for (std::int64_t k = first; k < first + 60000; k += 101) {
    tracked.update(static_cast<std::uint32_t>(k & 0xff), k % per_rev == 0);
    assumed.update(static_cast<std::uint32_t>(k & 0xff), k % per_rev == 0);
    ASSERT_EQ(tracked.count(), assumed.count());
    ASSERT_EQ(assumed.count(), k - index_at);
  }
  EXPECT_TRUE(assumed.referenced());
}

TEST(HsifEncoder, ResetForgetsHistory) {
  EncoderUnwrapper u(100, 8);
  u.update(0, true);
  u.update(40, false);
  u.reset();
  EXPECT_FALSE(u.referenced());
  u.update(200, false);
  EXPECT_EQ(u.count(), 0);
}

TEST(HsifEncoder, RejectsNonsense) {
  EXPECT_THROW(EncoderUnwrapper(1, 8), Error);
  EXPECT_THROW(EncoderUnwrapper(100, 40), Error);
}

}  // namespace
}  // namespace helix::hsif
