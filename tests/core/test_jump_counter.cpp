#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/jump_counter.hpp"

namespace helix {
namespace {

std::vector<Sample> from_counts(std::initializer_list<std::uint32_t> counts) {
  std::vector<Sample> s;
  for (auto c : counts) {
    Sample x;
    x.raw_e1 = c;
    x.range_m = 1.0;
    s.push_back(x);
  }
  return s;
}

JumpReport check(const std::vector<Sample>& samples, std::size_t max_positions = 20) {
  JumpCounter c(6152, max_positions);
  for (const Sample& s : samples) c.add(s);
  EXPECT_EQ(c.samples(), samples.size());
  return c.report();
}

TEST(JumpCounter, RepeatsStepsAndTheWrapAreNotJumps) {
  // Eq. 3.20: difference 0 or +1, or the wrap from 6152 to 1.
  const auto r = check(from_counts({6150, 6150, 6151, 6152, 6152, 1, 1, 2, 3}));
  EXPECT_EQ(r.jumps, 0u);
  EXPECT_EQ(r.max_jump_counts, 0u);
  EXPECT_EQ(r.tours, 2u);
}

TEST(JumpCounter, SkippingAcrossTheWrapIsAJump) {
  const auto r = check(from_counts({6150, 2}));
  EXPECT_EQ(r.jumps, 1u);
  EXPECT_EQ(r.max_jump_counts, 4u);  // 6150 → 6151, 6152, 1, 2
  EXPECT_EQ(r.tours, 2u);
  ASSERT_EQ(r.positions.size(), 1u);
  EXPECT_EQ(r.positions[0], 1u);
}

TEST(JumpCounter, TheOverflowRowsOfTable28) {
  // Table 2.8: the library overwrote buffered samples between the fifth and sixth rows.
  const auto r = check(from_counts({1712, 1712, 1713, 1713, 1714, 2677, 2677, 2678, 2678, 2679}));
  EXPECT_EQ(r.jumps, 1u);
  EXPECT_EQ(r.max_jump_counts, 2677u - 1714u);
  ASSERT_EQ(r.positions.size(), 1u);
  EXPECT_EQ(r.positions[0], 5u);  // the sixth row is where the jump lands
  EXPECT_EQ(r.tours, 1u);
}

TEST(JumpCounter, Table22LowRateJumpsEverySample) {
  // Table 2.2 (1000 samples/s): every consecutive pair skips counts.
  const auto r = check(from_counts({8, 16, 25, 33, 41, 50, 58, 67, 75, 83}));
  EXPECT_EQ(r.jumps, 9u);
  EXPECT_EQ(r.max_jump_counts, 9u);
}

TEST(JumpCounter, AnyDecreaseHasPassedTheWrap) {
  // 3→5 skips 4; 6→6152 skips a turn's worth; 2→6150; 6151→3 skips 6152, 1, 2. The encoder only
  // turns forward, so 6151 → 3 is a new tour with 3 counts skipped.
  const auto r = check(from_counts({1, 1, 2, 3, 5, 6, 6152, 1, 2, 6150, 6151, 3}));
  EXPECT_EQ(r.jumps, 4u);
  EXPECT_EQ(r.tours, 3u);  // wraps at 6152→1 and 6151→3
  EXPECT_EQ(r.max_jump_counts, 6148u);
  EXPECT_EQ(r.positions, (std::vector<std::uint64_t>{4, 6, 9, 11}));
}

TEST(JumpCounter, PositionsAreBoundedButTheCountIsExact) {
  std::vector<Sample> s;
  for (std::uint32_t c = 1; c <= 6152; c += 3) {
    Sample x;
    x.raw_e1 = c;
    s.push_back(x);
  }
  const auto r = check(s, 5);
  EXPECT_EQ(r.jumps, s.size() - 1);
  EXPECT_EQ(r.positions.size(), 5u);
  EXPECT_EQ(r.max_jump_counts, 3u);
  EXPECT_TRUE(check(s, 0).positions.empty());
}

TEST(JumpCounter, UnknownEncoderSamplesAreSkippedButKeepTheirIndex) {
  // Before the index pulse the library flags kEncoderUnknown; RawE1 outside 1..N is not placed.
  auto s = from_counts({10, 0, 11, 7000, 12, 40});
  s[1].status = sample_status::kEncoderUnknown;
  JumpCounter c(6152, 20);
  for (const Sample& x : s) c.add(x);
  EXPECT_EQ(c.samples(), 6u);
  EXPECT_EQ(c.checked(), 4u);
  EXPECT_EQ(c.jumps(), 1u);  // only 12 → 40
  EXPECT_EQ(c.tours(), 1u);
  EXPECT_EQ(c.report().positions, std::vector<std::uint64_t>{5});  // the stream index of 40
  auto flagged = from_counts({100, 5000, 101});
  flagged[1].status = sample_status::kEncoderUnknown | sample_status::kWeakSignal;
  EXPECT_EQ(check(flagged).jumps, 0u);
}

TEST(JumpCounter, StreamingInBlocksGivesTheSameAsOnePass) {
  std::vector<Sample> s;
  std::uint64_t lcg = 7;
  std::uint32_t count = 1;
  for (int i = 0; i < 50000; ++i) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    count = (count - 1 + static_cast<std::uint32_t>(lcg >> 62)) % 6152 + 1;  // steps of 0..3
    Sample x;
    x.raw_e1 = count;
    s.push_back(x);
  }
  const JumpReport whole = check(s, 100);
  JumpCounter blocks(6152, 100);
  for (std::size_t b = 0; b < s.size(); b += 1000)  // as the device delivers them
    blocks.add(std::span<const Sample>(s).subspan(b, std::min<std::size_t>(1000, s.size() - b)));
  EXPECT_GT(whole.jumps, 1000u);
  EXPECT_EQ(blocks.jumps(), whole.jumps);
  EXPECT_EQ(blocks.tours(), whole.tours);
  EXPECT_EQ(blocks.largest_jump_counts(), 3u);
  EXPECT_EQ(blocks.report().positions, whole.positions);
  EXPECT_GT(whole.tours, 5u);
}

TEST(JumpCounter, EmptyInput) {
  const JumpCounter c(6152);
  EXPECT_EQ(c.jumps(), 0u);
  EXPECT_EQ(c.tours(), 0u);
  EXPECT_EQ(c.samples(), 0u);
}

TEST(JumpCounter, ForwardStep) {
  EXPECT_EQ(forward_step_counts(5, 5, 6152), 0u);
  EXPECT_EQ(forward_step_counts(6152, 1, 6152), 1u);
  EXPECT_EQ(forward_step_counts(6151, 3, 6152), 4u);
}

}  // namespace
}  // namespace helix
