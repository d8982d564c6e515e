// The default edge thresholds ("scan": incidence and range noise the scan itself shows) on
// synthetic grids and on the real Kurt3D scans: surfaces up to 75° of incidence meshed, a depth
// jump never, cells that are one point (a tilting scanner's axis) one vertex, and the mesh free of
// degenerate, overlapping or non-manifold triangles.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/sensors/organized_scan.hpp"
#include "mesh_checks.hpp"
#include "mesh_fixtures.hpp"
#include "process/mesh/scan_scale.hpp"
#include "process/pipeline.hpp"
#include "process/mesh/triangulate.hpp"
#include "shared_data.hpp"

namespace helix::process {
namespace {

using test::Lattice;
using test::make_grid;

constexpr double kDeg = std::numbers::pi / 180;

Mesh scan_mesh(const Grid& g, const TriangulateOptions& o = {}) {
  return triangulate(g, tour_resolutions(g, o.stepsize), o);
}

void expect_sound(const Mesh& m, const std::string& what) {
  const test::MeshSoundness s = test::check_mesh(m);
  EXPECT_EQ(s.repeated_vertex, 0u) << what;
  EXPECT_EQ(s.zero_area, 0u) << what;
  EXPECT_EQ(s.shared_positions, 0u) << what;
  EXPECT_EQ(s.non_manifold_edges, 0u) << what;
  EXPECT_EQ(s.non_manifold_vertices, 0u) << what;
  EXPECT_EQ(s.overlapping_pairs, 0u) << what;
}

// A plane turned by `incidence` about the vertical axis, 2 m ahead: beams near the lattice's
// centre meet it at about that incidence.
std::size_t plane_triangles(double incidence_deg, double noise_m) {
  Lattice l;
  l.rows = 20;
  l.cols = 40;
  l.col_step_rad = 0.5 * kDeg;
  l.row_step_rad = 0.5 * kDeg;
  l.q1_start_rad = -10 * kDeg;
  l.q2_start_rad = -5 * kDeg;
  l.noise_m = noise_m;
  const double a = incidence_deg * kDeg;
  const Grid g = make_grid(l, test::plane({std::cos(a), 0, std::sin(a)}, 2.0 * std::cos(a)));
  return scan_mesh(g).triangle_count();
}

TEST(ScanThresholds, SurfacesUpTo75DegreesOfIncidenceAreMeshedCompletely) {
  const std::size_t full = 2 * 19 * 39;
  // The lattice spans ±10° across and ±5° up: at 62° its beams meet the plane at up to ~73°.
  for (const double inc : {0.0, 30.0, 55.0, 62.0}) {
    EXPECT_EQ(plane_triangles(inc, 0), full) << inc << "°";
    // 3 mm of noise at 2 m and 0.5° (17 mm between beams): still every triangle
    EXPECT_EQ(plane_triangles(inc, 0.003), full) << inc << "° with noise";
  }
  // Beyond 75° (the plane's incidence spans ±10° over the lattice): much of it is left out.
  EXPECT_LT(plane_triangles(84, 0), full / 2);
}

TEST(ScanThresholds, ADepthJumpIsNeverMeshedAtAnyNoiseOrSpacing) {
  for (const double step_deg : {0.1, 0.5, 2.0})
    for (const double noise_m : {0.0, 0.002, 0.01}) {
      Lattice l;
      l.rows = 12;
      l.cols = 60;
      l.col_step_rad = step_deg * kDeg;
      l.row_step_rad = step_deg * kDeg;
      l.q1_start_rad = -30 * step_deg * kDeg;
      l.noise_m = noise_m;
      // Left half a wall at 2 m, right half one 0.3 m behind it (and a jump of 10 σ + 4 beam
      // spacings at the least).
      const double jump = std::max(0.3, 10 * noise_m + 4 * 2.3 * step_deg * kDeg * 4);
      const Grid g = make_grid(
          l, [&](const Eigen::Vector3d& d) { return (d.z() < 0 ? 2.0 : 2.0 + jump) / d.x(); });
      const Mesh m = scan_mesh(g);
      // Both walls meshed; where the noise (1 cm) far exceeds the beam spacing (3.5 mm at 0.1°)
      // the steepest noisy edges are left out, but most of each wall still is meshed.
      const std::size_t both_walls = 2u * 11 * 58;
      EXPECT_GT(m.triangle_count(),
                noise_m > 2 * 2.0 * step_deg * kDeg ? both_walls * 2 / 3 : both_walls * 9 / 10)
          << step_deg << "° " << noise_m;
      for (const auto& t : m.triangles) {
        double lo = 1e9, hi = 0;
        for (const auto v : t) {
          const double r = test::position(m, v).norm();
          lo = std::min(lo, r), hi = std::max(hi, r);
        }
        ASSERT_LT(hi - lo, jump / 2) << step_deg << "° " << noise_m;
      }
    }
}

// A tilting 2D scanner: row i is the scan line turned by i·step about the x axis, column j the
// beam at j·0.5° in the line's plane from that axis — column 0 is the axis itself, the same beam
// (and, on a surface, nearly the same point) in every row.
Grid tilting_scan(double noise_m, unsigned seed) {
  const std::size_t rows = 60, cols = 80;
  Grid g(rows, cols, false);
  g.set_col_step_rad(0.5 * kDeg);
  auto r = g.add<double>(channel::kRangeM, 0.0);
  auto x = g.add<double>(channel::kXM, 0.0), y = g.add<double>(channel::kYM, 0.0),
       z = g.add<double>(channel::kZM, 0.0);
  auto valid = g.add<std::uint8_t>(channel::kValid, 0);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j) {
      const double a = 0.5 * kDeg * static_cast<double>(j),
                   tilt = 0.5 * kDeg * static_cast<double>(i);
      const Eigen::Vector3d d(std::cos(a), std::sin(a) * std::cos(tilt),
                              std::sin(a) * std::sin(tilt));
      // A wall facing the scanner 3 m along its axis; the range quantised to 1 mm as Kurt3D's.
      double rk = 3.0 / d.x() + (noise_m > 0 ? noise(rng) : 0.0);
      rk = std::round(rk * 1000) / 1000;
      const std::size_t k = g.index(i, j);
      r[k] = rk;
      x[k] = rk * d.x(), y[k] = rk * d.y(), z[k] = rk * d.z();
      valid[k] = 1;
    }
  return g;
}

TEST(ScanThresholds, CellsThatAreOnePointMakeOneVertexAndASoundMesh) {
  for (const double noise_m : {0.0, 0.002, 0.01}) {
    const Grid g = tilting_scan(noise_m, 7);
    const Mesh m = scan_mesh(g);
    const std::string what = "noise " + std::to_string(noise_m);
    expect_sound(m, what);
    EXPECT_GT(m.triangle_count(), 2u * 59 * 79 * 85 / 100) << what;
    // The axis cells within the noise of each other are one vertex.
    std::size_t axis_vertices = 0;
    for (const auto c : m.vertex_cell) axis_vertices += c % g.cols() == 0;
    EXPECT_LT(axis_vertices, 10u) << what;
  }
}

TEST(ScanThresholds, TheThesisRuleStaysSelectable) {
  const Grid g = tilting_scan(0.002, 3);
  TriangulateOptions thesis;
  thesis.thresholds = "thesis";
  TriangulateOptions fig336 = thesis;
  fig336.horconst = 1.5, fig336.verconst = 1.2, fig336.diaconst = 1.5;
  // The thesis' rule keeps only edges under the mean spacing: far fewer triangles on the tilted
  // wall; its Fig. 3.36 constants more.
  const std::size_t a = scan_mesh(g, thesis).triangle_count(),
                    b = scan_mesh(g, fig336).triangle_count(), c = scan_mesh(g).triangle_count();
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
}

// Kurt3D at default settings, the whole pipeline (range filter, noise, segmentation, mesh).
void check_kurt3d(const std::string& path) {
  Grid g = io::read_organized_scan(path);
  const PipelineResult r = run_pipeline(g, PipelineOptions{});
  ASSERT_TRUE(r.mesh);
  const Mesh& m = *r.mesh;
  EXPECT_GE(m.triangle_count(), 100000u) << path;
  EXPECT_GT(r.range_filtered, 1000u) << path;  // the robot's body, at 10 cm
  expect_sound(m, path);
  // No edge longer than 8 × range × beam spacing + 1 cm: a surface at up to ~83° of incidence,
  // never a depth jump (decimetres to metres). The beam spacing is the angle between the edge's
  // two beams; the range the farther one's (as test_triangulate_scenes' check).
  std::size_t long_edges = 0, over_25cm = 0, near = 0;
  std::vector<std::size_t> histogram(8, 0);  // edge length / (range × spacing)
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d a = test::position(m, t[static_cast<std::size_t>(e)]);
      const Eigen::Vector3d b = test::position(m, t[static_cast<std::size_t>((e + 1) % 3)]);
      const double beams = std::atan2(a.cross(b).norm(), a.dot(b));
      const double r_m = std::max(a.norm(), b.norm()), len = (a - b).norm();
      long_edges += len > 8 * r_m * beams + 0.01;
      over_25cm += len > 0.25;
      near += r_m < 0.15;
      ++histogram[std::min<std::size_t>(7, static_cast<std::size_t>(len / (r_m * beams)))];
    }
  EXPECT_EQ(long_edges, 0u) << path;
  const auto range = g.find<double>(channel::kRangeM);
  std::printf(
      "%s: range noise %.2f mm\n", path.c_str(),
      1000 * measure_scan_scale(g, range, g.find<std::uint8_t>(channel::kNoisy)).range_noise_m);
  EXPECT_EQ(near, 0u) << path;
  std::printf("%s: %zu triangles, %zu vertices, %zu edges over 0.25 m; edge / (range x beams):",
              path.c_str(), m.triangle_count(), m.vertex_count(), over_25cm);
  for (const auto n : histogram) std::printf(" %zu", n);
  std::printf("\n");
}

TEST(ScanThresholds, Kurt3dScansAreMeshedFullyAtDefaults) {
  HELIX_REQUIRE_SHARED(s0, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(s1, "3dtk-kurt3d/scan001.3d");
  check_kurt3d(s0);
  check_kurt3d(s1);
}

}  // namespace
}  // namespace helix::process
