#include <gtest/gtest.h>

#include "core/grid.hpp"

namespace helix {
namespace {

TEST(Grid, ChannelsAreNamedTypedAndContiguous) {
  Grid g(3, 4, true);
  auto range = g.add<double>(channel::kRangeM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  ASSERT_EQ(range.size(), 12u);
  range[g.index(2, 3)] = 4.5;
  valid[5] = 1;
  EXPECT_DOUBLE_EQ(g.get<double>(channel::kRangeM)[11], 4.5);
  EXPECT_EQ(g.get<std::uint8_t>(channel::kValid)[5], 1);
  EXPECT_TRUE(g.has(channel::kValid));
  EXPECT_FALSE(g.has(channel::kNoisy));
  EXPECT_TRUE(g.find<float>(channel::kNoisy).empty());
  EXPECT_THROW(g.get<float>(channel::kRangeM), Error);  // wrong type
  EXPECT_THROW(g.get<double>("nope"), Error);
  // Adding channels must not move earlier ones.
  const double* before = g.get<double>(channel::kRangeM).data();
  for (int i = 0; i < 20; ++i) g.add<float>("extra" + std::to_string(i), 0.f);
  EXPECT_EQ(g.get<double>(channel::kRangeM).data(), before);
  g.remove("extra3");
  EXPECT_FALSE(g.has("extra3"));
  EXPECT_EQ(g.channel_names().size(), 21u);
  EXPECT_STREQ(g.channel_type(channel::kRangeM), "f64");
  EXPECT_STREQ(g.channel_type("extra4"), "f32");
  EXPECT_STREQ(g.channel_type(channel::kValid), "u8");
  g.add<std::int32_t>(channel::kSegment, -1);
  EXPECT_STREQ(g.channel_type(channel::kSegment), "i32");
  EXPECT_THROW(g.channel_type("extra3"), Error);
}

TEST(Grid, HelixNeighboursRunAcrossTheTourSeam) {
  Grid g(3, 4, true);
  EXPECT_EQ(g.right(3), 4u);  // last of tour 0 → first of tour 1
  EXPECT_EQ(g.left(4), 3u);
  EXPECT_EQ(g.right(11), Grid::npos);
  EXPECT_EQ(g.down(1), 5u);
  EXPECT_EQ(g.up(1), Grid::npos);
  EXPECT_EQ(g.right(1, 2), 3u);
  EXPECT_EQ(g.right(2, 2), 4u);
}

TEST(Grid, OrganizedNonHelixNeighboursStayInTheRow) {
  Grid g(3, 4, false);
  EXPECT_EQ(g.right(3), Grid::npos);
  EXPECT_EQ(g.left(4), Grid::npos);
  EXPECT_EQ(g.right(4), 5u);
  EXPECT_EQ(g.down(7), 11u);
  EXPECT_EQ(g.right(2, 2), Grid::npos);
}

}  // namespace
}  // namespace helix
