// The preprocessed text (3.3.1): one line per valid grid cell, order = k + 1; its reader's errors.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "io/thesis/preprocessed_text.hpp"
#include "io_test_util.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

/// A small helix grid with every channel the writer needs; cell k is valid unless k % 3 == 1.
Grid small_grid(std::size_t rows, std::size_t cols, unsigned seed) {
  Grid g(rows, cols, true);
  auto x = g.add<double>(channel::kXM);
  auto y = g.add<double>(channel::kYM);
  auto z = g.add<double>(channel::kZM);
  auto amp = g.add<float>(channel::kAmplitude);
  auto valid = g.add<std::uint8_t>(channel::kValid);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-15.0, 15.0);
  std::uniform_real_distribution<float> a(0.0f, 255.0f);
  for (std::size_t k = 0; k < g.size(); ++k) {
    valid[k] = k % 3 != 1;
    x[k] = coord(rng);
    y[k] = coord(rng);
    z[k] = coord(rng);
    amp[k] = a(rng);
  }
  return g;
}

TEST(PreprocessedText, WritesOrderNumberAndMillimetres) {
  Grid g(2, 3, true);
  auto x = g.add<double>(channel::kXM);
  auto y = g.add<double>(channel::kYM);
  auto z = g.add<double>(channel::kZM);
  auto amp = g.add<float>(channel::kAmplitude);
  auto valid = g.add<std::uint8_t>(channel::kValid);
  // Table 3.4's first point through Eq. 3.21–3.24 (factor 1): r = 272.432 mm, Q1 = 360/6152°,
  // Q2 = 0.000369668° → x 272.431858, y 0.001758, z 0.278241 mm.
  valid[0] = 1;
  x[0] = 0.272431858;
  y[0] = 0.000001758;
  z[0] = 0.000278241;
  amp[0] = 23.6666667f;
  valid[4] = 1;  // tour 1, RawE1 2
  x[4] = -1.5;
  y[4] = 0.25;
  z[4] = 2.0;
  amp[4] = 24.0f;
  std::ostringstream out;
  write_preprocessed_text(out, g);
  EXPECT_EQ(out.str(),
            "# helixscan preprocessed text: grid 2 x 3 (tours x counts); order = tour * 3 + RawE1\n"
            "order\tx_mm\ty_mm\tz_mm\tamplitude\n"
            "1\t272.432\t0.002\t0.278\t23.667\n"
            "5\t-1500.000\t250.000\t2000.000\t24.000\n");
}

TEST(PreprocessedText, RoundTripRecoversCellsTourAndRawE1) {
  const Grid g = small_grid(7, 11, 5);
  std::ostringstream out;
  write_preprocessed_text(out, g);
  const PreprocessedText t = read_preprocessed_text_bytes(out.str(), "p.txt");
  EXPECT_EQ(t.rows, 7u);
  EXPECT_EQ(t.cols, 11u);
  EXPECT_EQ(t.header_lines, 1u);
  EXPECT_EQ(t.comment_lines, 1u);
  const auto x = g.get<double>(channel::kXM);
  const auto y = g.get<double>(channel::kYM);
  const auto z = g.get<double>(channel::kZM);
  const auto amp = g.get<float>(channel::kAmplitude);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::size_t i = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    ASSERT_LT(i, t.points.size());
    const PreprocessedPoint& p = t.points[i++];
    ASSERT_EQ(p.order, k + 1);
    EXPECT_EQ((p.order - 1) / t.cols, k / 11);          // tour
    EXPECT_EQ((p.order - 1) % t.cols + 1, k % 11 + 1);  // RawE1
    EXPECT_NEAR(p.x_m, x[k], 0.5e-6 + 1e-12);           // 3 decimals of mm
    EXPECT_NEAR(p.y_m, y[k], 0.5e-6 + 1e-12);
    EXPECT_NEAR(p.z_m, z[k], 0.5e-6 + 1e-12);
    EXPECT_NEAR(p.amplitude, amp[k], 0.5e-3 + 1e-4);
  }
  EXPECT_EQ(i, t.points.size());
}

TEST(PreprocessedText, FileRoundTripAndMissingChannel) {
  testing::TempDir dir;
  const Grid g = small_grid(3, 4, 1);
  write_preprocessed_text(dir.file("p.txt"), g);
  EXPECT_EQ(read_preprocessed_text(dir.file("p.txt")).points.size(), 8u);  // 12 cells, 4 invalid
  Grid bare(2, 2, true);
  bare.add<std::uint8_t>(channel::kValid, 1);
  expect_error([&] { write_preprocessed_text(dir.file("q.txt"), bare); }, ErrorKind::usage,
               {"x_m"});
  Grid nan_grid = small_grid(1, 3, 2);
  nan_grid.get<double>(channel::kYM)[0] = std::nan("");
  expect_error([&] { write_preprocessed_text(dir.file("q.txt"), nan_grid); }, ErrorKind::usage,
               {"cell 0"});
  EXPECT_FALSE(std::filesystem::exists(dir.file("q.txt.tmp")));
}

TEST(PreprocessedText, ToleratesHeadersBlanksCrlfWithoutAGridComment) {
  const PreprocessedText t = read_preprocessed_text_bytes(
      "Order\tX\tY\tZ\tAmplitude\r\n\r\n1 272.432 0.002 0.278 23.667\r\n  7\t1\t2\t3\t24  \r\n",
      "p.txt");
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_EQ(t.rows, 0u);
  EXPECT_EQ(t.points[1].order, 7u);
  EXPECT_DOUBLE_EQ(t.points[1].z_m, 0.003);
  EXPECT_EQ(t.points[1].amplitude, 24.0f);
}

TEST(PreprocessedText, MalformedLinesNameFileAndLine) {
  struct Bad {
    const char* text;
    const char* where;
    const char* what;
  };
  const Bad cases[] = {
      {"1 2 3 4\n", "p.txt:1:", "expected 5 columns: order x_mm y_mm z_mm amplitude, got 4"},
      {"1 2 3 4 5 6\n", "p.txt:1:", "got 6"},
      {"0 1 2 3 4\n", "p.txt:1:", "order 0 must be >= 1"},
      {"1.5 1 2 3 4\n", "p.txt:1:", "column 1 (order) must be an integer, got '1.5'"},
      {"2 1 2 3 4\n2 1 2 3 4\n", "p.txt:2:", "order 2 must be above the previous line's 2"},
      {"1 x 2 3 4\n", "p.txt:1:", "column 2 (x_mm) must be a number, got 'x'"},
      {"1 1 inf 3 4\n", "p.txt:1:", "y_mm is not finite"},
      {"1 1 2 3 256\n", "p.txt:1:", "amplitude '256' outside 0..255"},
      {"1 1 2 3 -1\n", "p.txt:1:", "outside 0..255"},
      {"1 1 2 3 4\norder\n", "p.txt:2:", "expected a data line"},
      {"# helixscan preprocessed text: grid 2 x 3\n7 1 2 3 4\n",
       "p.txt:2:", "order 7 outside the grid's 1..6"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.text);
    expect_error([&] { read_preprocessed_text_bytes(c.text, "p.txt"); }, ErrorKind::input,
                 {c.where, c.what});
  }
  expect_error([] { read_preprocessed_text_bytes("order x y z a\n", "p.txt"); }, ErrorKind::input,
               {"p.txt", "no data lines"});
}

}  // namespace
}  // namespace helix::io
