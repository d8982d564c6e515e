// The binary geometry of docs/api.md read back exactly as the browser reads it: header words,
// offsets on 4-byte boundaries, arrays in order.

#include <gtest/gtest.h>

#include <cstring>

#include "web/geometry_bin.hpp"

namespace helix::web {
namespace {

std::uint32_t word(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
template <class T>
T elem(const std::string& b, std::size_t offset, std::size_t i) {
  T v{};
  std::memcpy(&v, b.data() + offset + i * sizeof(T), sizeof(T));
  return v;
}

/// 2 tours × 3 columns; cells 1 and 4 invalid.
Grid small_grid() {
  Grid g(2, 3, true);
  auto x = g.add<double>(channel::kXM);
  auto y = g.add<double>(channel::kYM);
  auto z = g.add<double>(channel::kZM);
  auto valid = g.add<std::uint8_t>(channel::kValid, 1);
  auto amp = g.add<float>(channel::kAmplitude);
  auto noisy = g.add<std::uint8_t>(channel::kNoisy);
  auto seg = g.add<std::int32_t>(channel::kSegment, -1);
  for (std::size_t k = 0; k < g.size(); ++k) {
    x[k] = static_cast<double>(k);
    y[k] = 10.0 + static_cast<double>(k);
    z[k] = -static_cast<double>(k);
    amp[k] = static_cast<float>(k) * 40.4f;
    seg[k] = static_cast<std::int32_t>(k % 2);
  }
  valid[1] = 0;
  valid[4] = 0;
  noisy[5] = 1;
  amp[5] = 300.0f;  // clamped to 255
  return g;
}

TEST(WebGeometry, PointsHoldEveryValidCellInGridOrder) {
  const Grid g = small_grid();
  const std::string b = encode_points(g);
  ASSERT_EQ(b.substr(0, 4), "HXPT");
  EXPECT_EQ(word(b, 4), 1u);
  const std::uint32_t n = word(b, 8);
  ASSERT_EQ(n, 4u);
  EXPECT_EQ(word(b, 12), 2u);
  EXPECT_EQ(word(b, 16), 3u);
  EXPECT_EQ(word(b, 20), 1u);  // helix
  const std::uint32_t xyz = word(b, 24), amp = word(b, 28), noisy = word(b, 32), seg = word(b, 36),
                      cell = word(b, 40);
  EXPECT_EQ(xyz, 64u);
  for (std::uint32_t off : {xyz, seg, cell}) EXPECT_EQ(off % 4, 0u);
  EXPECT_EQ(amp, xyz + 12 * n);
  EXPECT_EQ(noisy, amp + n);
  EXPECT_EQ(b.size(), cell + 4 * n);
  const std::size_t cells[] = {0, 2, 3, 5};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = cells[i];
    EXPECT_EQ(elem<std::uint32_t>(b, cell, i), k);
    EXPECT_FLOAT_EQ(elem<float>(b, xyz, 3 * i), static_cast<float>(k));
    EXPECT_FLOAT_EQ(elem<float>(b, xyz, 3 * i + 1), 10.0f + static_cast<float>(k));
    EXPECT_FLOAT_EQ(elem<float>(b, xyz, 3 * i + 2), -static_cast<float>(k));
    EXPECT_EQ(elem<std::int32_t>(b, seg, i), static_cast<std::int32_t>(k % 2));
  }
  EXPECT_EQ(elem<std::uint8_t>(b, amp, 1), 81);   // 2 × 40.4 = 80.8 rounds to 81
  EXPECT_EQ(elem<std::uint8_t>(b, amp, 3), 255);  // clamped
  EXPECT_EQ(elem<std::uint8_t>(b, noisy, 3), 1);
  EXPECT_EQ(elem<std::uint8_t>(b, noisy, 0), 0);
}

TEST(WebGeometry, PointsWithoutNoiseOrSegmentChannels) {
  Grid g = small_grid();
  g.remove(channel::kNoisy);
  g.remove(channel::kSegment);
  const std::string b = encode_points(g);
  for (std::size_t i = 0; i < word(b, 8); ++i) {
    EXPECT_EQ(elem<std::uint8_t>(b, word(b, 32), i), 0);
    EXPECT_EQ(elem<std::int32_t>(b, word(b, 36), i), -1);
  }
}

TEST(WebGeometry, MeshCarriesVertexAttributesFromTheGrid) {
  const Grid g = small_grid();
  Mesh m;
  m.vertices_m = {{0, 10, 0}, {2, 12, -2}, {3, 13, -3}, {9, 9, 9}};
  m.vertex_cell = {0, 2, 3, Mesh::kNoCell};
  m.triangles = {{0, 1, 2}, {1, 2, 3}};
  const std::string b = encode_mesh(m, g, 50);
  ASSERT_EQ(b.substr(0, 4), "HXMS");
  EXPECT_EQ(word(b, 8), 4u);
  EXPECT_EQ(word(b, 12), 2u);
  EXPECT_EQ(word(b, 16), 50u);
  const std::uint32_t xyz = word(b, 20), amp = word(b, 24), seg = word(b, 28), idx = word(b, 32);
  EXPECT_EQ(xyz, 64u);
  EXPECT_EQ(seg % 4, 0u);
  EXPECT_EQ(idx % 4, 0u);
  EXPECT_EQ(b.size(), idx + 24u);
  EXPECT_FLOAT_EQ(elem<float>(b, xyz, 4), 12.0f);
  EXPECT_EQ(elem<std::uint8_t>(b, amp, 2), 121);  // 3 × 40.4
  EXPECT_EQ(elem<std::uint8_t>(b, amp, 3), 0);    // no cell
  EXPECT_EQ(elem<std::int32_t>(b, seg, 2), 1);
  EXPECT_EQ(elem<std::int32_t>(b, seg, 3), -1);
  EXPECT_EQ(elem<std::uint32_t>(b, idx, 5), 3u);
}

TEST(WebGeometry, TourPreview) {
  const std::vector<float> xyz = {1, 2, 3, 4, 5, 6};
  const std::vector<std::uint8_t> amp = {7, 8};
  const std::string b = encode_tour(12, xyz, amp);
  ASSERT_EQ(b.substr(0, 4), "HXTR");
  EXPECT_EQ(word(b, 8), 12u);
  EXPECT_EQ(word(b, 12), 2u);
  EXPECT_EQ(word(b, 16), 32u);
  EXPECT_EQ(word(b, 20), 32u + 24u);
  EXPECT_EQ(b.size(), 32u + 24u + 2u);
  EXPECT_FLOAT_EQ(elem<float>(b, 32, 5), 6.0f);
  EXPECT_EQ(elem<std::uint8_t>(b, 56, 1), 8);
  EXPECT_THROW(encode_tour(0, xyz, std::vector<std::uint8_t>{1}), std::exception);
}

}  // namespace
}  // namespace helix::web
