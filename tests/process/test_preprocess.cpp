#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/e2_unwrap.hpp"
#include "process/preprocess/preprocess.hpp"

namespace helix::process {
namespace {

Sample make(std::uint32_t raw_e1, double range_mm, double e2_deg, int amplitude) {
  Sample s;
  s.raw_e1 = raw_e1;
  s.range_m = range_mm / 1000.0;
  s.e2_deg = e2_deg;
  s.amplitude = static_cast<std::uint8_t>(amplitude);
  return s;
}

// Sample i of a helix: the head at 460 °/s sampled at 15 kHz, a range wavering around 2.5 m.
Sample helix_sample(int i, double e2_deg) {
  const double azimuth_deg = std::fmod(460.0 * (i / 15000.0), 360.0);
  return make(static_cast<std::uint32_t>(azimuth_deg / 360.0 * 6152.0) + 1,
              2500.0 + 300.0 * std::sin(i * 0.001), e2_deg, 90);
}

// Table 3.4 prints its averages cut (not rounded) to the digits shown.
double truncated(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::floor(v * scale + 1e-9) / scale;
}

TEST(Preprocess, Table33AveragesToTable34) {
  const std::vector<Sample> table33 = {
      make(1, 279.853, 0.000255924, 23), make(1, 275.338, 0.000341232, 24),
      make(1, 262.107, 0.000511848, 24), make(2, 268.722, 0.000597156, 24),
      make(2, 255.491, 0.000682464, 24), make(3, 266.603, 0.000767772, 23),
      make(3, 268.722, 0.000853081, 24), make(3, 266.603, 0.000938389, 23)};
  const auto r = preprocess(table33, default_rig_profile());
  const Grid& g = r.grid;
  const auto range = g.get<double>(channel::kRangeM);
  const auto e2 = g.get<double>(channel::kE2Deg);
  const auto amp = g.get<float>(channel::kAmplitude);
  struct Row {
    double range_mm, e2_deg, amplitude;
    int amp_decimals;
  };
  const Row table34[] = {{272.432, 0.000369668, 23.666, 3},
                         {262.106, 0.000639810, 24, 0},
                         {267.309, 0.000853080, 23.333, 3}};
  for (std::size_t j = 0; j < 3; ++j) {
    SCOPED_TRACE(j + 1);
    EXPECT_DOUBLE_EQ(truncated(range[j] * 1000.0, 3), table34[j].range_mm);
    EXPECT_DOUBLE_EQ(truncated(e2[j], 9), table34[j].e2_deg);
    EXPECT_DOUBLE_EQ(truncated(amp[j], table34[j].amp_decimals), table34[j].amplitude);
  }
  EXPECT_EQ(r.points, 3u);
  EXPECT_EQ(r.averaged_from_samples, 8u);
  EXPECT_EQ(r.jumps.jumps, 0u);
  EXPECT_EQ(g.rows(), 1u);
  EXPECT_EQ(g.cols(), 6152u);
  EXPECT_TRUE(g.is_helix());
  EXPECT_EQ(g.get<std::int32_t>(channel::kSamples)[0], 3);
}

TEST(Preprocess, ConversionEquationsOnHandWorkedValues) {
  // RawE1 769 → Q1 = 769 × 360 / 6152 = 45° (Eq. 3.21); E2 15° × 2 → Q2 = 30°; r = 2 m.
  // x = 2 cos30° cos45° = 1.2247449, y = 2 sin30° = 1, z = 2 cos30° sin45° = 1.2247449.
  const auto r =
      preprocess(std::vector<Sample>{make(769, 2000.0, 15.0, 100)}, default_rig_profile());
  const std::size_t k = 768;
  EXPECT_NEAR(r.grid.get<double>(channel::kQ1Rad)[k], std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(r.grid.get<double>(channel::kQ2Rad)[k], std::numbers::pi / 6, 1e-12);
  EXPECT_NEAR(r.grid.get<double>(channel::kXM)[k], 1.2247449, 1e-7);
  EXPECT_NEAR(r.grid.get<double>(channel::kYM)[k], 1.0, 1e-12);
  EXPECT_NEAR(r.grid.get<double>(channel::kZM)[k], 1.2247449, 1e-7);

  // The thesis feeds the E2 angle straight in (3.23): a profile with factor 1 reproduces it.
  // RawE1 1538 → Q1 = 90°: x = 0, z = r cos Q2; E2 30° → y = r/2.
  RigProfile thesis;
  thesis.elevation_per_mirror_deg = 1.0;
  const auto t = preprocess(std::vector<Sample>{make(1538, 3000.0, 30.0, 50)}, thesis);
  EXPECT_NEAR(t.grid.get<double>(channel::kXM)[1537], 0.0, 1e-12);
  EXPECT_NEAR(t.grid.get<double>(channel::kYM)[1537], 1.5, 1e-12);
  EXPECT_NEAR(t.grid.get<double>(channel::kZM)[1537], 3.0 * std::cos(std::numbers::pi / 6), 1e-12);
}

TEST(Preprocess, MissingCountsAreHolesNeverShifts) {
  const std::vector<Sample> s = {make(1, 1000, 0, 10), make(2, 1001, 0, 10), make(3, 1002, 0, 10),
                                 make(5, 1004, 0, 10), make(6, 1005, 0, 10)};
  const auto r = preprocess(s, default_rig_profile());
  const auto valid = r.grid.get<std::uint8_t>(channel::kValid);
  const auto range = r.grid.get<double>(channel::kRangeM);
  EXPECT_EQ(valid[3], 0);             // count 4 was skipped: its cell stays empty
  EXPECT_DOUBLE_EQ(range[4], 1.004);  // count 5 is in its own column
  EXPECT_DOUBLE_EQ(range[5], 1.005);
  EXPECT_EQ(r.jumps.jumps, 1u);
  EXPECT_EQ(r.jumps.max_jump_counts, 2u);
  EXPECT_EQ(r.points, 5u);
}

TEST(Preprocess, ToursStartAtTheWrapAndFormAHelix) {
  const std::vector<Sample> s = {make(6151, 1000, 0.1, 10), make(6152, 1000, 0.2, 10),
                                 make(1, 1000, 0.3, 10), make(2, 1000, 0.4, 10)};
  const auto r = preprocess(s, default_rig_profile());
  const Grid& g = r.grid;
  ASSERT_EQ(g.rows(), 2u);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  EXPECT_EQ(valid[g.index(0, 6150)], 1);
  EXPECT_EQ(valid[g.index(0, 6151)], 1);
  EXPECT_EQ(valid[g.index(1, 0)], 1);
  // The last cell of tour 0 and the first of tour 1 are horizontal neighbours on the helix.
  EXPECT_EQ(g.right(g.index(0, 6151)), g.index(1, 0));
  EXPECT_EQ(r.jumps.tours, 2u);
}

TEST(Preprocess, SamplesWithoutRangeDoNotEnterTheAverage) {
  std::vector<Sample> s = {make(10, 2000, 1.0, 40), make(10, 0, 1.1, 0), make(11, 0, 1.2, 0)};
  s[1].status = sample_status::kRangeFiltered;
  const auto r = preprocess(s, default_rig_profile());
  EXPECT_DOUBLE_EQ(r.grid.get<double>(channel::kRangeM)[9], 2.0);
  EXPECT_DOUBLE_EQ(r.grid.get<double>(channel::kE2Deg)[9], 1.0);
  EXPECT_FLOAT_EQ(r.grid.get<float>(channel::kAmplitude)[9], 40.0f);
  EXPECT_EQ(r.grid.get<std::uint8_t>(channel::kValid)[10], 0);     // only a zero range there
  EXPECT_DOUBLE_EQ(r.grid.get<double>(channel::kE2Deg)[10], 1.2);  // but its angle is known
  EXPECT_EQ(r.no_range_samples, 2u);
  EXPECT_EQ(r.averaged_from_samples, 1u);
  EXPECT_EQ(r.points, 1u);
}

TEST(Preprocess, UnplaceableSamplesAreCountedNotPlaced) {
  std::vector<Sample> s = {make(0, 1000, 0, 1), make(5, 1000, 0, 1), make(7000, 1000, 0, 1)};
  const auto r = preprocess(s, default_rig_profile());
  EXPECT_EQ(r.unplaced_samples, 2u);
  EXPECT_EQ(r.points, 1u);
  EXPECT_EQ(r.input_samples, 3u);
}

TEST(Preprocess, InvalidCellsHaveNoCoordinates) {
  const auto r = preprocess(std::vector<Sample>{make(3, 1000, 0, 1)}, default_rig_profile());
  EXPECT_TRUE(std::isnan(r.grid.get<double>(channel::kXM)[0]));
  EXPECT_FALSE(std::isnan(r.grid.get<double>(channel::kXM)[2]));
}

TEST(Preprocess, EveryPointMatchesTheDirectEquationsOnALongHelix) {
  // 40 000 samples at 460 °/s, 3.4 revolutions: each cell's x, y, z against Eqs. 3.21–3.24 computed
  // directly.
  std::vector<Sample> s;
  for (int i = 0; i < 40000; ++i) {
    s.push_back(helix_sample(i, -20.0 + 1.5 * (i / 15000.0)));
  }
  const auto r = preprocess(s, default_rig_profile());
  const Grid& g = r.grid;
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  const auto range = g.get<double>(channel::kRangeM);
  const auto e2 = g.get<double>(channel::kE2Deg);
  double worst = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    const double q1 = static_cast<double>(k % 6152 + 1) * 360.0 / 6152.0 * std::numbers::pi / 180;
    const double q2 = 2.0 * e2[k] * std::numbers::pi / 180;
    worst = std::max(
        worst, std::fabs(g.get<double>(channel::kXM)[k] - range[k] * std::cos(q2) * std::cos(q1)));
    worst = std::max(worst, std::fabs(g.get<double>(channel::kYM)[k] - range[k] * std::sin(q2)));
    worst = std::max(
        worst, std::fabs(g.get<double>(channel::kZM)[k] - range[k] * std::cos(q2) * std::sin(q1)));
  }
  EXPECT_LT(worst, 1e-11);
  EXPECT_EQ(r.jumps.jumps, 0u);
  EXPECT_EQ(g.rows(), 4u);
}

TEST(Preprocess, ACellStraddlingTheE2WrapAveragesAcrossIt) {
  // The mirror passes its index (E2 359.99° → 0°) while RawE1 repeats. A plain mean of 359.7,
  // 359.9 and 0.2 is 239.93° (Q2 = 479.9°: a point far above the horizon); across the wrap it is
  // 359.9333° = −0.0667° of mirror, Q2 = −0.1333°: just below the horizon.
  const double r_m = 4.0;
  for (const auto& e2s : {std::vector<double>{359.7, 359.9, 0.2},     // mirror turning up
                          std::vector<double>{0.2, 359.9, 359.7}}) {  // or down
    std::vector<Sample> s;
    for (double e2 : e2s) s.push_back(make(1538, r_m * 1000.0, e2, 50));  // Q1 = 90°
    const auto r = preprocess(s, default_rig_profile());
    const std::size_t k = 1537;
    ASSERT_EQ(r.grid.get<std::uint8_t>(channel::kValid)[k], 1);
    const double mean_mirror_deg = (-0.3 - 0.1 + 0.2) / 3.0;
    EXPECT_NEAR(r.grid.get<double>(channel::kE2Deg)[k], 360.0 + mean_mirror_deg, 1e-9);
    const double q2 = 2.0 * mean_mirror_deg * std::numbers::pi / 180.0;
    EXPECT_NEAR(r.grid.get<double>(channel::kQ2Rad)[k], q2, 1e-12);
    EXPECT_NEAR(r.grid.get<double>(channel::kYM)[k], r_m * std::sin(q2), 1e-12);
    EXPECT_LT(r.grid.get<double>(channel::kYM)[k], 0.0);
    EXPECT_NEAR(r.grid.get<double>(channel::kZM)[k], r_m * std::cos(q2), 1e-12);
  }
  // A cell whose mean lands on the index itself reads 0°, not 360°.
  const auto r = preprocess(std::vector<Sample>{make(7, 1000, 359.9, 1), make(7, 1000, 0.1, 1)},
                            default_rig_profile());
  EXPECT_NEAR(r.grid.get<double>(channel::kE2Deg)[6], 0.0, 1e-12);
  EXPECT_NEAR(r.grid.get<double>(channel::kQ2Rad)[6], 0.0, 1e-12);
}

TEST(Preprocess, AScanWhoseE2RunsThroughZeroHasContinuousTrueElevations) {
  // As the virtual rig scans 60° (docs/virtual-rig.md): E2 starts at 345° (beam −30°), passes
  // the index (beam horizontal) and ends at 15° (beam +30°). Here the mirror turns 15 °/s so
  // 2 s suffice; the head turns 460 °/s at 15 000 samples/s (~2 samples a count).
  for (const double factor : {2.0, 1.0}) {
    SCOPED_TRACE(factor);
    RigProfile rig;
    rig.elevation_per_mirror_deg = factor;
    const double rate_hz = 15000.0, mirror_deg_s = 15.0;
    std::vector<Sample> s;
    std::vector<double>
        true_q2;  // the beam's elevation at each sample, from the signed mirror turn
    for (int i = 0; i < 30000; ++i) {
      const double t = i / rate_hz;
      const double mirror_deg = -15.0 + mirror_deg_s * t;
      const double azimuth_deg = std::fmod(460.0 * t, 360.0);
      s.push_back(make(static_cast<std::uint32_t>(azimuth_deg / 360.0 * 6152.0) + 1, 3000.0,
                       mirror_deg < 0 ? mirror_deg + 360.0 : mirror_deg, 80));
      true_q2.push_back(factor * mirror_deg * std::numbers::pi / 180.0);
    }
    const auto r = preprocess(s, rig);
    const Grid& g = r.grid;
    ASSERT_EQ(r.jumps.jumps, 0u);
    const auto q2 = g.get<double>(channel::kQ2Rad);
    const auto y = g.get<double>(channel::kYM);
    const auto valid = g.get<std::uint8_t>(channel::kValid);
    // Each cell's Q2 is the mean true elevation of the samples that fell into it.
    std::vector<double> sum(g.size(), 0.0);
    std::vector<int> n(g.size(), 0);
    for (std::size_t i = 0, tour = 0; i < s.size(); ++i) {
      if (i > 0 && s[i].raw_e1 < s[i - 1].raw_e1) ++tour;
      const std::size_t k = tour * 6152 + s[i].raw_e1 - 1;
      sum[k] += true_q2[i];
      ++n[k];
    }
    double previous = -1e9, largest_step = 0.0, worst = 0.0;
    std::size_t cells = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      if (!valid[k]) continue;
      worst = std::max(worst, std::fabs(q2[k] - sum[k] / n[k]));
      if (cells++ > 0) largest_step = std::max(largest_step, std::fabs(q2[k] - previous));
      EXPECT_GE(q2[k], previous) << k;  // the helix only climbs
      EXPECT_EQ(y[k] < 0.0, q2[k] < 0.0) << k;
      previous = q2[k];
    }
    EXPECT_LT(worst, 1e-9);
    // Neighbouring cells are a count (~0.13 ms, 0.002° of mirror) apart, never a wrap apart.
    EXPECT_LT(largest_step, factor * 0.01 * std::numbers::pi / 180.0);
    EXPECT_NEAR(q2[g.index(0, s.front().raw_e1 - 1)], -factor * 15.0 * std::numbers::pi / 180,
                1e-4);
    EXPECT_NEAR(previous, factor * 15.0 * std::numbers::pi / 180, 1e-3);
    EXPECT_GT(cells, 10000u);
  }
}

TEST(Preprocess, ThePointsFormGivesTheSamePointsWithOnlyTheirChannels) {
  // A helix across the E2 wrap with jumps, unranged and unplaceable samples: every case of the
  // three passes.
  std::vector<Sample> s;
  for (int i = 0; i < 30000; ++i) {
    Sample x = helix_sample(i, std::fmod(359.0 + 1.5 * (i / 15000.0), 360.0));
    if (i % 97 == 0) x.status = sample_status::kWeakSignal;
    if (i % 1000 == 7) x.raw_e1 = 0;
    if (i % 13 == 0) continue;  // a skipped count: a jump, and a hole
    s.push_back(x);
  }
  const PreprocessResult full = preprocess(s, default_rig_profile());
  std::vector<Sample> owned = s;
  const PreprocessResult lean = preprocess_points(std::move(owned), default_rig_profile());
  EXPECT_TRUE(owned.empty());  // taken over and freed
  EXPECT_GT(full.no_range_samples, 0u);
  EXPECT_GT(full.unplaced_samples, 0u);
  EXPECT_GT(full.jumps.jumps, 0u);
  EXPECT_EQ(lean.points, full.points);
  EXPECT_EQ(lean.input_samples, full.input_samples);
  EXPECT_EQ(lean.averaged_from_samples, full.averaged_from_samples);
  EXPECT_EQ(lean.no_range_samples, full.no_range_samples);
  EXPECT_EQ(lean.unplaced_samples, full.unplaced_samples);
  EXPECT_EQ(lean.jumps.jumps, full.jumps.jumps);
  EXPECT_EQ(lean.jumps.tours, full.jumps.tours);
  const Grid &a = full.grid, &b = lean.grid;
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (const auto name : {channel::kQ1Rad, channel::kQ2Rad, channel::kE2Deg, channel::kSamples})
    EXPECT_FALSE(b.has(name)) << name;
  const auto valid_a = a.get<std::uint8_t>(channel::kValid);
  const auto valid_b = b.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(valid_a[k], valid_b[k]) << k;
    if (!valid_a[k]) continue;
    for (const auto name : {channel::kXM, channel::kYM, channel::kZM, channel::kRangeM})
      ASSERT_EQ(a.get<double>(name)[k], b.get<double>(name)[k]) << name << " at " << k;
    ASSERT_EQ(a.get<float>(channel::kAmplitude)[k], b.get<float>(channel::kAmplitude)[k]) << k;
  }
}

// The cells are computed in fixed parallel blocks of tours: one thread or many, the same grid.
// 26 tours, three blocks.
TEST(Preprocess, SameGridWithOneThreadOrMany) {
  std::vector<Sample> s;
  for (int i = 0; i < 300000; ++i) s.push_back(helix_sample(i, -20.0 + 1.5 * (i / 15000.0)));
  const PreprocessResult many = preprocess_points(std::vector<Sample>(s), default_rig_profile());
  PreprocessResult single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    single = preprocess_points(std::vector<Sample>(s), default_rig_profile());
  }
  ASSERT_GE(many.grid.rows(), 25u);
  EXPECT_EQ(many.points, single.points);
  EXPECT_EQ(many.averaged_from_samples, single.averaged_from_samples);
  for (const auto name : {channel::kXM, channel::kYM, channel::kZM, channel::kRangeM}) {
    const std::span<const double> a = many.grid.get<double>(name),
                                  b = single.grid.get<double>(name);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), [](double u, double v) {
      return u == v || (std::isnan(u) && std::isnan(v));
    })) << name;
  }
}

TEST(Preprocess, JumpsCountedInBlocksAsOneCounterCountsThem) {
  // 400 000 samples (several of the parallel count's blocks) with skipped counts here and there,
  // a stretch of unknown encoder positions longer than a block, RawE1 outside 1..N, and jumps
  // right at block boundaries: the report equals one JumpCounter over the stream.
  std::vector<Sample> s;
  std::uint32_t skip = 0;
  for (int i = 0; i < 400000; ++i) {
    Sample x = helix_sample(i, 10.0);
    if (i % 9973 == 0 || i == 65536 || i == 3 * 65536) skip += 7;  // counts skipped from here
    x.raw_e1 = (x.raw_e1 - 1 + skip) % 6152 + 1;
    if (i > 100000 && i < 250000) x.status |= sample_status::kEncoderUnknown;
    if (i % 50021 == 17) x.raw_e1 = 7000;  // outside 1..6152
    s.push_back(x);
  }
  PreprocessOptions o;
  o.max_reported_jumps = 12;
  const PreprocessResult r = preprocess_points(std::vector<Sample>(s), default_rig_profile(), o);
  JumpCounter one(6152, 12);
  one.add(s);
  EXPECT_GT(one.jumps(), 20u);
  EXPECT_EQ(r.jumps.jumps, one.jumps());
  EXPECT_EQ(r.jumps.max_jump_counts, one.largest_jump_counts());
  EXPECT_EQ(r.jumps.positions, one.report().positions);
  EXPECT_EQ(r.jumps.tours, one.tours());
  EXPECT_EQ(r.grid.rows(), one.tours());
}

TEST(Preprocess, CellsSummedInBlocksAsOnePassSumsThem) {
  // 400 000 samples whose E2 runs through the index (359.9° → 0°) twice, one way and back, with
  // skipped counts, a stretch of unknown positions longer than a block, RawE1 outside 1..N and
  // samples without a range: every cell's range, E2 and counts equal one pass along the stream
  // (written out here with the same unwrap), bit for bit.
  std::vector<Sample> s;
  std::uint32_t skip = 0;
  for (int i = 0; i < 400000; ++i) {
    const double t = i / 400000.0;
    double e2 = 359.0 + 2.0 * std::sin(6.0 * t);  // 357..361, through 360 = 0 several times
    if (e2 >= 360.0) e2 -= 360.0;
    Sample x = helix_sample(i, e2);
    if (i % 9973 == 0) skip += 3;
    x.raw_e1 = (x.raw_e1 - 1 + skip) % 6152 + 1;
    if (i > 100000 && i < 250000 && i % 3 == 0) x.status |= sample_status::kEncoderUnknown;
    if (i > 260000 && i < 330000) x.status |= sample_status::kEncoderUnknown;
    if (i % 50021 == 17) x.raw_e1 = 7000;
    if (i % 7 == 0) x.range_m = 0.0;  // no range: its E2 still counts where no sample has one
    s.push_back(x);
  }
  const PreprocessResult r = preprocess(s, default_rig_profile());
  // One pass, the serial way.
  const std::size_t cells = r.grid.size();
  std::vector<double> range(cells, 0.0), e2(cells, 0.0), e2_unranged(cells, 0.0);
  std::vector<std::int32_t> n(cells, 0), ranged(cells, 0);
  E2Unwrapper unwrap;
  std::size_t tour = 0;
  std::uint32_t previous = 0;
  bool started = false;
  for (const Sample& x : s) {
    if (x.raw_e1 < 1 || x.raw_e1 > 6152 || (x.status & sample_status::kEncoderUnknown)) continue;
    if (started && x.raw_e1 < previous) ++tour;
    started = true;
    previous = x.raw_e1;
    const double e = unwrap(x.e2_deg);
    const std::size_t k = tour * 6152 + (x.raw_e1 - 1);
    ASSERT_LT(k, cells);
    ++n[k];
    if (x.range_m > 0.0) {
      range[k] += x.range_m;
      e2[k] += e;
      ++ranged[k];
    } else {
      e2_unranged[k] += e;
    }
  }
  const auto got_range = r.grid.get<double>(channel::kRangeM);
  const auto got_e2 = r.grid.get<double>(channel::kE2Deg);
  const auto got_n = r.grid.get<std::int32_t>(channel::kSamples);
  std::size_t points = 0, wrapped = 0;
  for (std::size_t k = 0; k < cells; ++k) {
    ASSERT_EQ(got_n[k], n[k]) << "cell " << k;
    if (n[k] == 0) continue;
    const double mean_e2 = ranged[k] > 0 ? e2[k] / ranged[k] : e2_unranged[k] / n[k];
    ASSERT_EQ(got_e2[k], reduce_e2_deg(mean_e2)) << "cell " << k;
    wrapped += mean_e2 >= 360.0;
    if (ranged[k] == 0) continue;
    ++points;
    ASSERT_EQ(got_range[k], range[k] / ranged[k]) << "cell " << k;
  }
  EXPECT_EQ(r.points, points);
  EXPECT_GT(wrapped, 1000u);  // cells past the index, unwrapped into the next turn
}

TEST(Preprocess, EmptyInputGivesAnEmptyGrid) {
  const auto r = preprocess({}, default_rig_profile());
  EXPECT_EQ(r.grid.rows(), 0u);
  EXPECT_EQ(r.points, 0u);
}

}  // namespace
}  // namespace helix::process
