#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "grid_fixtures.hpp"
#include "process/noise/noise.hpp"
#include "process/preprocess/resolution.hpp"

namespace helix::process {
namespace {

using test::BeamGrid;
using test::make_grid;
using test::set_range;
using test::wall_range;
using Cell = std::pair<std::size_t, std::size_t>;

std::set<Cell> run(Grid& g, const std::string& method) {
  NoiseOptions o;
  o.method = method;
  const auto res = tour_resolutions(g);
  const NoiseResult r = mark_noise(g, res, o);
  EXPECT_EQ(r.method, method);
  const auto noisy = g.get<std::uint8_t>(channel::kNoisy);
  std::set<Cell> cells;
  for (std::size_t k = 0; k < g.size(); ++k)
    if (noisy[k]) cells.insert({k / g.cols(), k % g.cols()});
  EXPECT_EQ(r.noisy_points, cells.size());
  return cells;
}

Grid wall(const BeamGrid& b, double d_m) {
  return make_grid(
      b, [&](std::size_t, std::size_t, double q1, double q2) { return wall_range(d_m, q1, q2); });
}

TEST(Noise, APlaneHasNoNoise) {
  BeamGrid b;
  b.rows = 6;
  b.cols = 300;
  Grid g = wall(b, 1.5);
  EXPECT_TRUE(run(g, "thesis").empty());
  EXPECT_TRUE(run(g, "mixed").empty());
  // With 1 mm of range noise (the sensor's at strong returns), seeded: still none.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.001);
  const auto r = g.get<double>(channel::kRangeM);
  for (std::size_t i = 0; i < b.rows; ++i)
    for (std::size_t j = 0; j < b.cols; ++j) set_range(g, i, j, r[g.index(i, j)] + noise(rng));
  EXPECT_TRUE(run(g, "thesis").empty());
  EXPECT_TRUE(run(g, "mixed").empty());
}

TEST(Noise, ASpikeIsNoisyForBothMethodsAndItsNeighboursAreNot) {
  BeamGrid b;
  b.rows = 5;
  Grid g = wall(b, 1.5);
  set_range(g, 2, 40, 1.5 + 0.3);  // Eq. 3.30/3.31: 30 cm above all four neighbours
  const std::set<Cell> spike = {{2, 40}};
  EXPECT_EQ(run(g, "thesis"), spike);
  EXPECT_EQ(run(g, "mixed"), spike);
}

TEST(Noise, AStepEdgeFlagsOnlyItsMixedPixels) {
  // Fig. 3.29: a board at 1.5 m in front of a wall at 3 m; the two beams straddling the edge
  // return ranges between the two (shares 0.5 and 0.8 of the wall). The thesis' test misses them
  // (they are below the wall behind); `mixed` finds exactly them, not the board's or the wall's
  // edge points.
  BeamGrid b;
  b.rows = 5;
  b.cols = 200;
  Grid g = make_grid(b, [](std::size_t, std::size_t j, double q1, double q2) {
    return wall_range(j < 100 ? 1.5 : 3.0, q1, q2);
  });
  std::set<Cell> mixed;
  const auto r = g.get<double>(channel::kRangeM);
  for (std::size_t i = 0; i < b.rows; ++i) {
    const double near = r[g.index(i, 99)], far = r[g.index(i, 102)];
    set_range(g, i, 100, near + 0.5 * (far - near));
    set_range(g, i, 101, near + 0.8 * (far - near));
    mixed.insert({i, 100});
    mixed.insert({i, 101});
  }
  EXPECT_TRUE(run(g, "thesis").empty());
  EXPECT_EQ(run(g, "mixed"), mixed);
  // With no mixed pixel at all the edge itself is clean.
  Grid clean = make_grid(b, [](std::size_t, std::size_t j, double q1, double q2) {
    return wall_range(j < 100 ? 1.5 : 3.0, q1, q2);
  });
  EXPECT_TRUE(run(clean, "mixed").empty());
}

TEST(Noise, AStaircaseOfMixedPixelsAlongTheRowIsFlaggedAsARun) {
  // A footprint's share of the far surface changes in steps (the simulator's 8 sub-rays, a real
  // spot's speckle): along an edge nearly parallel to the row it stays on one step for several
  // beams. 12 cells at shares 1/4, 1/2, 3/4 (4 each) between board and wall: all mixed. A strip
  // of 20 cells (more than max_run_cells) at one depth between them is taken for a surface.
  BeamGrid b;
  b.rows = 3;
  b.cols = 300;
  auto make = [&](std::size_t strip) {
    Grid g = make_grid(b, [](std::size_t, std::size_t j, double q1, double q2) {
      return wall_range(j < 100 ? 1.5 : 3.0, q1, q2);
    });
    const auto r = g.get<double>(channel::kRangeM);
    std::set<Cell> cells;
    for (std::size_t i = 0; i < b.rows; ++i) {
      const double near = r[g.index(i, 99)], far = r[g.index(i, 150)];
      for (std::size_t j = 100; j < 100 + strip; ++j) {
        const double share = strip == 12 ? 0.25 * static_cast<double>((j - 100) / 4 + 1) : 0.5;
        set_range(g, i, j, near + share * (far - near));
        cells.insert({i, j});
      }
    }
    return std::pair{std::move(g), cells};
  };
  auto [stairs, mixed] = make(12);
  EXPECT_EQ(run(stairs, "mixed"), mixed);
  EXPECT_TRUE(run(stairs, "thesis").empty());
  auto [strip, cells] = make(20);
  EXPECT_TRUE(run(strip, "mixed").empty());
}

TEST(Noise, AThinObjectSeenByOneBeamIsKept) {
  // A pole nearer than the wall on both sides is a real object, not a mix: a mix lies between.
  BeamGrid b;
  b.rows = 3;
  Grid g = wall(b, 3.0);
  for (std::size_t i = 0; i < b.rows; ++i) set_range(g, i, 50, 1.0);
  EXPECT_TRUE(run(g, "mixed").empty());
  EXPECT_TRUE(run(g, "thesis").empty());  // Eqs. 3.30-3.31 look for points above, not below
}

TEST(Noise, ANoisyFloorAtGrazingIncidenceIsClean) {
  // The floor 0.5 m below the sensor, rows 2.6° apart from −30° up to −7.6° (a grazing angle of
  // 7.6°, 3.8 m away), with range noise of 1 mm at strong and 6 mm at weak returns (amplitude
  // falling with range): no row is a spike, no cell a mix.
  BeamGrid b;
  b.rows = 10;
  b.cols = 2000;
  b.first_q2_rad = -30.0 * 3.14159265358979323846 / 180;
  b.row_step_rad = 2.6 * 3.14159265358979323846 / 180;
  Grid g =
      make_grid(b, [](std::size_t, std::size_t, double, double q2) { return 0.5 / std::sin(-q2); });
  std::mt19937_64 rng(3);
  std::normal_distribution<double> unit(0.0, 1.0);
  const auto r = g.get<double>(channel::kRangeM);
  auto amplitude = g.get<float>(channel::kAmplitude);
  for (std::size_t i = 0; i < b.rows; ++i) {
    for (std::size_t j = 0; j < b.cols; ++j) {
      const std::size_t k = g.index(i, j);
      const double range = r[k];
      amplitude[k] = static_cast<float>(std::round(80.0 - 15.0 * range));
      const double sigma = range < 2.0 ? 0.001 : 0.006;
      set_range(g, i, j, range + sigma * unit(rng));
    }
  }
  EXPECT_TRUE(run(g, "thesis").empty());
  EXPECT_TRUE(run(g, "mixed").empty());
}

TEST(Noise, CylinderSilhouettesGiveTheirMixedPixels) {
  // An upright cylinder (radius 0.2 m, axis 1.5 m ahead) before a wall at 3 m; at each silhouette
  // one beam straddles limb and wall (half each). Flagged: those two per row, and at most the
  // cylinder's own points seen at grazing incidence (beyond 80°) next to them.
  BeamGrid b;
  b.rows = 3;
  b.cols = 400;
  const double step = b.col_step_rad, radius = 0.2, axis = 1.5;
  auto cylinder = [&](double q1) {  // range to the cylinder along azimuth q1 (horizontal), or 0
    const double c = std::cos(q1), s = std::sin(q1);
    const double disc = radius * radius - axis * axis * s * s;
    return disc < 0 ? 0.0 : axis * c - std::sqrt(disc);
  };
  auto az = [&](std::size_t j) { return (static_cast<double>(j) - 200.0) * step; };
  Grid g = make_grid(b, [&](std::size_t, std::size_t j, double, double q2) {
    const double rc = cylinder(az(j));
    return rc > 0 ? rc / std::cos(q2) : wall_range(3.0, az(j), q2);
  });
  std::set<Cell> mixed, grazing;
  const auto r = g.get<double>(channel::kRangeM);
  for (std::size_t i = 0; i < b.rows; ++i) {
    for (std::size_t j = 1; j + 1 < b.cols; ++j) {
      const bool on = cylinder(az(j)) > 0;
      if (on && (cylinder(az(j - 1)) <= 0 || cylinder(az(j + 1)) <= 0)) {
        const std::size_t out = cylinder(az(j - 1)) <= 0 ? j - 1 : j + 1;
        const double near = r[g.index(i, j)], far = r[g.index(i, out)];
        set_range(g, i, out, near + 0.5 * (far - near));
        mixed.insert({i, out});
      }
      if (on) {  // incidence: angle between the beam and the cylinder's normal
        const double q1 = az(j), rc = cylinder(q1);
        const double px = rc * std::cos(q1) - axis, pz = rc * std::sin(q1);
        const double cos_inc = -(px * std::cos(q1) + pz * std::sin(q1)) / radius;
        if (cos_inc < std::cos(80.0 * 3.14159265358979323846 / 180)) grazing.insert({i, j});
      }
    }
  }
  ASSERT_EQ(mixed.size(), 2 * b.rows);
  const std::set<Cell> flagged = run(g, "mixed");
  for (const Cell& c : mixed) EXPECT_TRUE(flagged.count(c)) << c.first << "," << c.second;
  for (const Cell& c : flagged)
    EXPECT_TRUE(mixed.count(c) || grazing.count(c)) << c.first << "," << c.second;
  EXPECT_TRUE(run(g, "thesis").empty());
}

TEST(Noise, TheAmplitudeDropConfirmsAMixedPixelBehindTheNearerSurface) {
  // Vertically the rows are 6 cm apart: a beam at the board's top edge that lost a little of its
  // footprint to the wall reads 5 cm behind the board — no steep segment towards the board, but
  // a jump to the wall above and an amplitude 10 counts below the board's.
  BeamGrid b;
  b.rows = 5;
  b.row_step_rad = 0.04;
  b.first_q2_rad = -0.08;
  Grid g = make_grid(b, [](std::size_t i, std::size_t, double q1, double q2) {
    return wall_range(i < 4 ? 1.5 : 3.0, q1, q2);
  });
  const auto r = g.get<double>(channel::kRangeM);
  for (std::size_t j = 0; j < b.cols; ++j) set_range(g, 3, j, r[g.index(3, j)] + 0.05);
  EXPECT_TRUE(run(g, "mixed").empty());  // same amplitude: nothing says it is mixed
  auto amplitude = g.get<float>(channel::kAmplitude);
  for (std::size_t j = 0; j < b.cols; ++j) amplitude[g.index(3, j)] -= 10.0f;
  const std::set<Cell> flagged = run(g, "mixed");
  EXPECT_EQ(flagged.size(), b.cols);
  for (const Cell& c : flagged) EXPECT_EQ(c.first, 3u);
  EXPECT_TRUE(run(g, "thesis").empty());
}

TEST(Noise, HorizontalNeighboursCrossTheTourSeamOnAHelixOnly) {
  // Two rows: the spike at (1, 0) has no row below, so only Eq. 3.30 can find it, through the
  // last cell of row 0 — on a helix that is its left neighbour, on a plain grid it has none.
  BeamGrid b;
  b.rows = 2;
  b.cols = 50;
  for (bool helix : {true, false}) {
    b.helix = helix;
    Grid g = make_grid(b, [](std::size_t, std::size_t, double, double) { return 2.0; });
    set_range(g, 1, 0, 2.5);
    EXPECT_EQ(run(g, "thesis").size(), helix ? 1u : 0u) << helix;
  }
}

TEST(Noise, HolesAreNeverNoisyAndValidIsUntouched) {
  BeamGrid b;
  b.rows = 3;
  Grid g = make_grid(b, [](std::size_t i, std::size_t j, double, double) {
    return i == 1 && j == 10 ? 0.0 : 2.0;
  });
  set_range(g, 1, 11, 2.6);  // next to the hole: Eq. 3.30 needs both neighbours measured
  const auto before = std::vector<std::uint8_t>(g.get<std::uint8_t>(channel::kValid).begin(),
                                                g.get<std::uint8_t>(channel::kValid).end());
  const std::set<Cell> flagged = run(g, "thesis");
  EXPECT_EQ(flagged, (std::set<Cell>{{1, 11}}));  // found vertically (Eq. 3.31)
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  EXPECT_TRUE(std::equal(valid.begin(), valid.end(), before.begin()));
  EXPECT_EQ(g.get<std::uint8_t>(channel::kNoisy)[g.index(1, 10)], 0);
}

TEST(Noise, OffClearsTheChannelAndBadInputIsAUsageError) {
  BeamGrid b;
  Grid g = wall(b, 1.5);
  set_range(g, 1, 5, 2.0);
  EXPECT_EQ(run(g, "mixed").size(), 1u);
  EXPECT_TRUE(run(g, "off").empty());
  const auto res = tour_resolutions(g);
  NoiseOptions o;
  o.method = "median";
  EXPECT_THROW(mark_noise(g, res, o), Error);
  o = {};
  o.min_angle_deg = 0;
  EXPECT_THROW(mark_noise(g, res, o), Error);
  o = {};
  EXPECT_THROW(mark_noise(g, std::span(res).first(1), o), Error);
}

// The cells are marked in fixed parallel blocks of rows: one thread or many mark the same cells.
// Boxes of varying depth before a wall, in a grid of many blocks, with range noise and dimmer
// returns at the edges so every test (spikes, runs, vertical mixes, amplitude drop) has work.
TEST(Noise, SameCellsWithOneThreadOrMany) {
  BeamGrid b;
  b.rows = 240;
  b.cols = 1500;
  b.helix = true;
  b.row_step_rad = 0.004;
  b.first_q2_rad = -0.5;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise_m(0.0, 0.004);
  Grid g0 = make_grid(b, [&](std::size_t i, std::size_t j, double q1, double q2) {
    const bool box = (j / 60) % 3 == 1 && (i / 40) % 2 == 0;
    const double depth = box ? 1.0 + 0.2 * static_cast<double>((j / 180) % 4) : 0.0;
    return wall_range(3.0 - depth, q1, q2) + noise_m(rng);
  });
  auto amp = g0.get<float>(channel::kAmplitude);
  for (std::size_t k = 0; k < g0.size(); ++k)
    if (k % 60 == 0 || k % 60 == 59) amp[k] = 40.0f;
  for (const char* method : {"thesis", "mixed"}) {
    SCOPED_TRACE(method);
    Grid many = g0, single = g0;
    const std::set<Cell> from_many = run(many, method);
    std::set<Cell> from_single;
    {
      tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      from_single = run(single, method);
    }
    EXPECT_EQ(from_many, from_single);
    EXPECT_GT(from_many.size(), 100u);
  }
}

TEST(Noise, ParamTableDescribesEveryOption) {
  const auto& t = NoiseOptions::params();
  EXPECT_EQ(t.owner(), "noise");
  ASSERT_NE(t.find("method"), nullptr);
  EXPECT_EQ(t.find("method")->spec.flag, "noise");
  NoiseOptions o;
  t.apply_json(o, nlohmann::json{{"method", "thesis"}, {"min_angle_deg", 5.0}}, "pipeline.json");
  EXPECT_EQ(o.method, "thesis");
  EXPECT_EQ(o.min_angle_deg, 5.0);
  EXPECT_THROW(t.apply_json(o, nlohmann::json{{"method", "x"}}, "pipeline.json"), Error);
}

}  // namespace
}  // namespace helix::process
