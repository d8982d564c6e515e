// LAS 1.4 export (io/cloud/las_writer.hpp): the header and records checked byte by byte against
// the R15 layout, and the same file read back by an independent reader (loaders.gl).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/sensor_channels.hpp"
#include "io/byte_order.hpp"
#include "io/cloud/las_writer.hpp"
#include "io_test_util.hpp"
#include "las_readback.hpp"

namespace helix::io {
namespace {

// 2 × 3 cells: 5 valid (one noisy, one floor, one wall, two of an object), one of them with a
// second return; one cell without a return.
Grid test_grid() {
  Grid g(2, 3, false);
  auto x = g.add<double>(channel::kXM), y = g.add<double>(channel::kYM),
       z = g.add<double>(channel::kZM);
  auto valid = g.add<std::uint8_t>(channel::kValid, 1);
  auto amp = g.add<float>(channel::kAmplitude);
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  auto seg = g.add<std::int32_t>(channel::kSegment, -1);
  auto time = g.add<double>(channel::kTimeS);
  auto r2 = g.add<double>(channel::kRange2M, 0.0);
  auto x2 = g.add<double>(channel::kX2M), y2 = g.add<double>(channel::kY2M),
       z2 = g.add<double>(channel::kZ2M);
  auto amp2 = g.add<float>(channel::kAmplitude2);
  for (std::size_t k = 0; k < 6; ++k) {
    x[k] = 1.0 + 0.25 * static_cast<double>(k);
    y[k] = -1.5 + 0.1 * static_cast<double>(k);
    z[k] = 3.0 - 0.5 * static_cast<double>(k);
    amp[k] = 40.0f * static_cast<float>(k);
    time[k] = 100.0 + 0.001 * static_cast<double>(k);
  }
  noisy[0] = 1;
  seg[1] = 4;           // floor
  seg[2] = 5;           // wall
  seg[3] = seg[4] = 0;  // an object
  valid[5] = 0;
  r2[3] = 5.0;
  x2[3] = 2.0, y2[3] = 0.5, z2[3] = 4.25;
  amp2[3] = 255.0f;
  return g;
}

struct Expected {
  double x, y, z;  // LAS axes
  std::uint16_t intensity;
  int ret, returns, cls;
  double time;
};

std::vector<Expected> expected_points(const Grid& g) {
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  const auto amp = g.get<float>(channel::kAmplitude);
  const int classes[] = {7, 2, 6, 1, 1};
  std::vector<Expected> e;
  for (std::size_t k = 0; k < 5; ++k) {
    const std::uint16_t in = static_cast<std::uint16_t>(std::lround(amp[k] * 257.0f));
    e.push_back({x[k], -z[k], y[k], in, 1, k == 3 ? 2 : 1, classes[k],
                 100.0 + 0.001 * static_cast<double>(k)});
    if (k == 3) e.push_back({2.0, -4.25, 0.5, 65535, 2, 2, 1, 100.003});
  }
  return e;
}

TEST(LasWriter, HeaderAndRecordsFollowTheR15Layout) {
  const testing::TempDir dir;
  const std::string path = dir.file("t.las");
  LasWriteOptions o;
  o.classes = {{4, 5}, 4};
  write_las(path, test_grid(), o);
  const std::string f = testing::slurp(path);
  const auto* b = reinterpret_cast<const unsigned char*>(f.data());
  ASSERT_GT(f.size(), 375u);
  EXPECT_EQ(f.substr(0, 4), "LASF");
  EXPECT_EQ(le::get_u16(b + 6), 0x10);  // WKT bit (required for PDRF 6), GPS week time
  EXPECT_EQ(b[24], 1);
  EXPECT_EQ(b[25], 4);
  EXPECT_EQ(le::get_u16(b + 94), 375);
  const std::uint32_t points_at = le::get_u32(b + 96);
  EXPECT_EQ(le::get_u32(b + 100), 1u);  // one VLR: the WKT
  EXPECT_EQ(b[104], 6);
  EXPECT_EQ(le::get_u16(b + 105), 30);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(le::get_u32(b + 107 + 4 * i), 0u);  // legacy counts
  EXPECT_EQ(le::get_u64(b + 247), 6u);
  EXPECT_EQ(le::get_u64(b + 255), 5u);  // first returns
  EXPECT_EQ(le::get_u64(b + 263), 1u);  // second returns
  EXPECT_EQ(le::get_u64(b + 271), 0u);
  EXPECT_EQ(f.substr(375 + 2, 15), "LASF_Projection");
  EXPECT_EQ(le::get_u16(b + 375 + 18), 2112);
  const std::size_t wkt_len = le::get_u16(b + 375 + 20);
  EXPECT_EQ(points_at, 375u + 54u + wkt_len);
  EXPECT_EQ(f.substr(375 + 54, 9), "LOCAL_CS[");
  EXPECT_EQ(f[375 + 54 + wkt_len - 1], '\0');
  ASSERT_EQ(f.size(), points_at + 6u * 30u);

  const auto e = expected_points(test_grid());
  double scale[3], offset[3], hi[3], lo[3];
  for (int a = 0; a < 3; ++a) {
    scale[a] = std::bit_cast<double>(le::get_u64(b + 131 + 8 * a));
    offset[a] = std::bit_cast<double>(le::get_u64(b + 155 + 8 * a));
    hi[a] = std::bit_cast<double>(le::get_u64(b + 179 + 16 * a));
    lo[a] = std::bit_cast<double>(le::get_u64(b + 187 + 16 * a));
    EXPECT_EQ(scale[a], 0.001);
    EXPECT_EQ(offset[a], std::floor(lo[a]));
  }
  for (std::size_t i = 0; i < e.size(); ++i) {
    SCOPED_TRACE(i);
    const unsigned char* r = b + points_at + 30 * i;
    const double want[3] = {e[i].x, e[i].y, e[i].z};
    for (int a = 0; a < 3; ++a) {
      const double v = static_cast<std::int32_t>(le::get_u32(r + 4 * a)) * scale[a] + offset[a];
      EXPECT_NEAR(v, want[a], 0.0005);
      EXPECT_GE(v, lo[a]);
      EXPECT_LE(v, hi[a]);
    }
    EXPECT_EQ(le::get_u16(r + 12), e[i].intensity);
    EXPECT_EQ(r[14] & 15, e[i].ret);
    EXPECT_EQ(r[14] >> 4, e[i].returns);
    EXPECT_EQ(r[16], e[i].cls);
    EXPECT_DOUBLE_EQ(std::bit_cast<double>(le::get_u64(r + 22)), e[i].time);
  }
  // Bounds of what is stored: cell 5 has no return, so x runs 1.0..2.0.
  EXPECT_NEAR(lo[0], 1.0, 0.0005);
  EXPECT_NEAR(hi[0], 2.0, 0.0005);
}

TEST(LasWriter, AnIndependentReaderReadsTheSamePoints) {
  const testing::TempDir dir;
  const std::string path = dir.file("r.las");
  LasWriteOptions o;
  o.classes = {{4, 5}, 4};
  write_las(path, test_grid(), o);
  const nlohmann::json j = test::read_las_independently(path);
  const auto e = expected_points(test_grid());
  ASSERT_EQ(j.value("count", 0), static_cast<int>(e.size()));
  EXPECT_EQ(j.at("format"), 6);
  for (std::size_t i = 0; i < e.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(j.at("position")[3 * i].get<double>(), e[i].x, 0.0005);
    EXPECT_NEAR(j.at("position")[3 * i + 1].get<double>(), e[i].y, 0.0005);
    EXPECT_NEAR(j.at("position")[3 * i + 2].get<double>(), e[i].z, 0.0005);
    EXPECT_EQ(j.at("intensity")[i].get<int>(), e[i].intensity);
    EXPECT_EQ(j.at("classification")[i].get<int>(), e[i].cls);
  }
}

TEST(LasWriter, ClassesFromTheChannels) {
  const LasClasses c{{3, 8}, 8};
  EXPECT_EQ(las_class_of(true, 8, c), las_class::kLowNoise);
  EXPECT_EQ(las_class_of(false, 8, c), las_class::kGround);
  EXPECT_EQ(las_class_of(false, 3, c), las_class::kBuilding);
  EXPECT_EQ(las_class_of(false, 4, c), las_class::kUnclassified);
  EXPECT_EQ(las_class_of(false, -1, c), las_class::kUnclassified);
  EXPECT_EQ(las_class_of(false, -1, LasClasses{}), las_class::kUnclassified);
}

}  // namespace
}  // namespace helix::io
