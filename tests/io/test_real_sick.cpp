// SICK TiM781S scans (Apache-2.0 data, read from HELIX_SHARED_DATA_DIR): 140 scans × 811 beams as
// an organized grid over time; the angle convention; malformed lines.
#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "io/sensors/sick_csv_reader.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char* kScans = "sick-tim781s/tim781s_scans.csv";

TEST(RealSick, DimensionsCountsAndRanges) {
  HELIX_REQUIRE_SHARED(path, kScans);
  const Grid g = read_sick_csv(path);
  EXPECT_EQ(g.rows(), 140u);
  EXPECT_EQ(g.cols(), 811u);
  EXPECT_FALSE(g.is_helix());
  EXPECT_NEAR(g.col_step_rad(), 0.3333 * kDeg, 1e-12);
  EXPECT_EQ(testing::valid_count(g), 140u * 811u);  // this capture has an echo on every beam
  const auto r = g.get<double>(channel::kRangeM);
  const auto amplitude = g.get<float>(channel::kAmplitude);
  const auto y = g.get<double>(channel::kYM);
  EXPECT_EQ(*std::min_element(r.begin(), r.end()), 0.277);
  EXPECT_EQ(*std::max_element(r.begin(), r.end()), 2.983);
  // RSSI 7501..34807 of 16 bits → 29.2..135.4 of 255.
  EXPECT_NEAR(*std::min_element(amplitude.begin(), amplitude.end()), 7501.0 / 257.0, 1e-4);
  EXPECT_NEAR(*std::max_element(amplitude.begin(), amplitude.end()), 34807.0 / 257.0, 1e-4);
  for (const double v : y) EXPECT_EQ(v, 0.0);
}

TEST(RealSick, AnglesRunFromRightBehindToLeftBehind) {
  HELIX_REQUIRE_SHARED(path, kScans);
  const Grid g = read_sick_csv(path);
  const auto q1 = g.get<double>(channel::kQ1Rad);
  const auto x = g.get<double>(channel::kXM), z = g.get<double>(channel::kZM),
             r = g.get<double>(channel::kRangeM);
  // SICK −45° (first beam) is 45° behind the scanner's right: our Q1 = 90° − (−45°) = 135°.
  EXPECT_NEAR(q1[0], 135.0 * kDeg, 1e-12);
  EXPECT_NEAR(q1[405], (90.0 - (-45.0 + 405 * 0.3333)) * kDeg, 1e-12);  // ≈ 0: straight ahead
  EXPECT_NEAR(q1[810], (90.0 - (-45.0 + 810 * 0.3333)) * kDeg, 1e-12);
  for (std::size_t k = 0; k < g.size(); k += 97) {
    EXPECT_NEAR(x[k], r[k] * std::cos(q1[k]), 1e-12);
    EXPECT_NEAR(z[k], r[k] * std::sin(q1[k]), 1e-12);
  }
}

TEST(RealSick, TheWallAheadIsAStraightLineAcrossTheForwardBeams) {
  HELIX_REQUIRE_SHARED(path, kScans);
  const Grid g = read_sick_csv(path);
  const auto q1 = g.get<double>(channel::kQ1Rad);
  std::vector<Eigen::Vector2d> pts;  // (x, z) of the beams within ±40° of straight ahead
  for (const auto& p :
       testing::points_where(g, [&](std::size_t k) { return std::abs(q1[k]) < 40.0 * kDeg; }))
    pts.emplace_back(p.x(), p.z());
  // Seeded RANSAC for a 2D line n·p = d, no orientation assumed.
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> pick(0, pts.size() - 1);
  Eigen::Vector2d best_n = Eigen::Vector2d::Zero();
  double best_d = 0;
  std::size_t best = 0;
  for (int it = 0; it < 300; ++it) {
    const Eigen::Vector2d a = pts[pick(rng)], b = pts[pick(rng)];
    if ((b - a).norm() < 0.2) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(-(b - a).y(), (b - a).x()).normalized();
    std::size_t count = 0;
    for (const auto& p : pts) count += std::abs(n.dot(p) - n.dot(a)) < 0.02;
    if (count > best) best = count, best_n = n, best_d = n.dot(a);
  }
  if (best_n.x() < 0) best_n = -best_n, best_d = -best_d;
  // A wall 1.0 m ahead, square to the scanner's forward axis (our x): proves SICK 90° = ahead
  // and the 1/3° step (a wrong step or offset bends or turns it).
  EXPECT_GT(best, pts.size() * 3 / 4);
  EXPECT_GT(best_n.x(), 0.995) << best_n.transpose();
  EXPECT_NEAR(best_d, 1.0, 0.05);
}

TEST(RealSick, ConsecutiveScansOfTheStillSceneAgree) {
  HELIX_REQUIRE_SHARED(path, kScans);
  std::size_t pairs = 0;
  EXPECT_GT(testing::neighbour_close_fraction(read_sick_csv(path), 0.1, 0.05, &pairs), 0.98);
  EXPECT_EQ(pairs, 140u * 810u + 139u * 811u);
}

TEST(RealSick, PlyRoundTrip) {
  HELIX_REQUIRE_SHARED(path, kScans);
  const testing::TempDir dir;
  testing::expect_ply_round_trip(read_sick_csv(path), dir);
}

TEST(SickCsvReader, ASmallFileAndItsNoEchoCells) {
  const std::string text =
      "# comment\n\n1;100;-45.0;90.0;3;1000;0;2000;65535;5;514\r\n2;200;-45.0;90.0;3;1;2;3;0;0;0\n";
  EXPECT_TRUE(looks_like_sick_csv(text));
  const Grid g = read_sick_csv_bytes(text, "s.csv");
  ASSERT_EQ(g.rows(), 2u);
  ASSERT_EQ(g.cols(), 3u);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  EXPECT_EQ(valid[1], 0);  // range 0 = no echo
  EXPECT_EQ(g.get<double>(channel::kRangeM)[1], 0.0);
  EXPECT_EQ(g.get<float>(channel::kAmplitude)[0], 255.0f);
  EXPECT_EQ(g.get<float>(channel::kAmplitude)[2], 2.0f);
  // Beam 2 at SICK 135°: 45° left of ahead → our Q1 = −45°, z < 0.
  EXPECT_NEAR(g.get<double>(channel::kZM)[2], -2.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(g.get<double>(channel::kXM)[2], 2.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(g.col_step_rad(), std::numbers::pi / 2, 1e-12);
}

TEST(SickCsvReader, MalformedLinesNameTheField) {
  using E = ErrorKind;
  auto read = [](const std::string& s) { return [s] { read_sick_csv_bytes(s, "m.csv"); }; };
  expect_error(read("# only\n"), E::input, {"m.csv", "no scan lines"});
  expect_error(read("1;2;-45;1;2;5;6;7\n"), E::input, {"m.csv:1", "field 9", "RSSI 2 of 2"});
  expect_error(read("1;2;-45;1;2;5;6;7;8;9\n"), E::input, {"m.csv:1", "more than the 5 + 2 × 2"});
  expect_error(read("1;2;-45;1;2;5;x;7;8\n"), E::input,
               {"m.csv:1", "field 7", "range 2 of 2", "'x'"});
  expect_error(read("1;2;-45;1;2;5;70000;7;8\n"), E::input, {"field 7", "0..65535"});
  expect_error(read("1;2;-45;1;0\n"), E::input, {"field 5", "beam count"});
  expect_error(read("1;2;abc;1;1;5;6\n"), E::input, {"field 3", "start angle"});
  expect_error(read("1;2;-45;1;1;5;6\n1;2;-45;2;1;5;6\n"), E::input,
               {"m.csv:2", "differs from the first scan's on line 1"});
  EXPECT_FALSE(looks_like_sick_csv("360 x 225\n10.1 0 0\n"));
  EXPECT_FALSE(looks_like_sick_csv("1;2;3\n"));
}

}  // namespace
}  // namespace helix::io
