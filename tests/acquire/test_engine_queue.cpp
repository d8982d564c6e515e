// The engine's bounded buffer: drops counted and carried as gaps, never overwritten.

#include <gtest/gtest.h>

#include <thread>

#include "acquire/block_queue.hpp"
#include "test_engine_devices.hpp"

namespace helix::acquire {
namespace {

SampleBlock block(std::uint64_t first, std::uint64_t n, std::uint64_t lost = 0) {
  SampleBlock b;
  b.first_index = first;
  b.lost_before = lost;
  for (std::uint64_t i = 0; i < n; ++i) b.samples.push_back(test::indexed_sample(first + i));
  return b;
}

TEST(BlockQueue, FullBufferDropsTheTailAndTheNextBlockCarriesTheGap) {
  BlockQueue q(2500, /*wait_for_room=*/false);
  EXPECT_EQ(q.push(block(0, 1000)), 0u);
  EXPECT_EQ(q.push(block(1000, 1000)), 0u);
  EXPECT_EQ(q.push(block(2000, 1000)), 500u);  // only 500 fit: the first 500 are kept
  EXPECT_EQ(q.push(block(3000, 1000)), 1000u);
  EXPECT_EQ(q.stats().buffered, 2500u);
  EXPECT_EQ(q.stats().dropped, 1500u);
  SampleBlock b;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(q.pop(b, std::chrono::milliseconds(0)));
    q.release(b.samples.size(), std::move(b.samples));
  }
  EXPECT_EQ(q.stats().buffered, 0u);
  // The next block that gets in starts after the 1500 lost and says so; the device's own loss of
  // 200 before it adds on.
  EXPECT_EQ(q.push(block(4200, 1000, 200)), 0u);
  ASSERT_TRUE(q.pop(b, std::chrono::milliseconds(0)));
  EXPECT_EQ(b.first_index, 4200u);
  EXPECT_EQ(b.lost_before, 1700u);
  EXPECT_EQ(b.samples.front(), test::indexed_sample(4200));
  q.release(b.samples.size(), std::move(b.samples));
}

TEST(BlockQueue, LossesAtTheEndBecomeAGapOnlyBlockAtClose) {
  BlockQueue q(1000, false);
  q.push(block(0, 1000));
  q.push(block(1000, 1000));  // dropped whole
  q.push(block(2300, 400, 300));
  q.close();
  SampleBlock b;
  ASSERT_TRUE(q.pop(b, std::chrono::milliseconds(0)));
  EXPECT_EQ(b.first_index, 0u);
  q.release(b.samples.size(), std::move(b.samples));
  ASSERT_TRUE(q.pop(b, std::chrono::milliseconds(0)));
  EXPECT_TRUE(b.samples.empty());
  EXPECT_EQ(b.first_index, 2700u);
  EXPECT_EQ(b.lost_before, 1700u);  // 1000 + 300 + 400, all after stream index 1000
  EXPECT_FALSE(q.pop(b, std::chrono::milliseconds(0)));
  EXPECT_TRUE(q.finished());
}

TEST(BlockQueue, WaitForRoomNeverDropsAndSplitsBlocksLargerThanTheBuffer) {
  BlockQueue q(1500, /*wait_for_room=*/true);
  std::uint64_t popped = 0, next = 0;
  bool in_order = true;
  std::thread consumer([&] {
    SampleBlock b;
    while (true) {
      if (!q.pop(b, std::chrono::milliseconds(20))) {
        if (q.finished()) break;
        continue;
      }
      in_order = in_order && b.first_index == next && b.lost_before == 0;
      next = b.first_index + b.samples.size();
      popped += b.samples.size();
      EXPECT_LE(b.samples.size(), 1500u);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      q.release(b.samples.size(), std::move(b.samples));
    }
  });
  std::uint64_t first = 0;
  for (int i = 0; i < 50; ++i) {
    const std::uint64_t n = i % 10 == 9 ? 4000 : 1000;
    EXPECT_EQ(q.push(block(first, n)), 0u);
    first += n;
  }
  q.close();
  consumer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(popped, first);
  EXPECT_EQ(q.stats().dropped, 0u);
  EXPECT_LE(q.stats().peak_buffered, 1500u);
}

TEST(BlockQueue, AbortDiscardsWhatIsQueuedAndRefusesMore) {
  BlockQueue q(5000, true);
  q.push(block(0, 1000));
  q.push(block(1000, 1000));
  EXPECT_EQ(q.abort(), 2000u);
  EXPECT_EQ(q.push(block(2000, 1000)), 0u);  // returns at once, though it waits for room
  EXPECT_EQ(q.stats().discarded, 3000u);
  EXPECT_EQ(q.stats().buffered, 0u);
  EXPECT_TRUE(q.finished());
}

}  // namespace
}  // namespace helix::acquire
