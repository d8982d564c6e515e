/// Triangulation on hand-made grids with known answers (3.3.2.4): a plane meshed completely, a
/// step edge never bridged, a cylinder, the helix seam, stepsizes 1…100, every edge under its
/// threshold (Eqs. 3.32–3.34), invalid and noisy cells left out.

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <numbers>
#include <set>

#include "core/error.hpp"
#include "mesh_fixtures.hpp"
#include "process/mesh/triangulate.hpp"

namespace helix::process {
namespace {

using test::Lattice;
using test::make_grid;
using test::reference_resolutions;

// The thesis' rule (Eqs. 3.32–3.34): the tests of this file are about it; the scan thresholds
// (the default) are tested in test_mesh_scan.cpp.
TriangulateOptions options(int stepsize, double c = 1.5) {
  TriangulateOptions o;
  o.thresholds = "thesis";
  o.stepsize = stepsize;
  o.horconst = c;
  o.verconst = c;
  o.diaconst = c;
  return o;
}

Mesh mesh_of(const Grid& g, const TriangulateOptions& o) {
  const auto res = reference_resolutions(g, o.stepsize);
  return triangulate(g, res, o);
}

/// Every edge against Eq. 3.32/3.33/3.34 recomputed here from the cells: the earlier cell a is
/// the start, the edge kind follows from where b lies.
void expect_edges_under_thresholds(const Grid& g, const Mesh& m, const TriangulateOptions& o) {
  const auto res = reference_resolutions(g, o.stepsize);
  const auto r = g.get<double>(channel::kRangeM);
  const std::size_t cols = g.cols(), s = static_cast<std::size_t>(o.stepsize);
  std::size_t checked = 0;
  for (const auto& t : m.triangles) {
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = m.vertex_cell[t[static_cast<std::size_t>(e)]];
      std::uint32_t b = m.vertex_cell[t[static_cast<std::size_t>((e + 1) % 3)]];
      if (a > b) std::swap(a, b);
      const std::size_t ia = a / cols, ib = b / cols;
      const TourResolution& tr = res[ia];
      double resolution = 0, c = 0;
      if (ia == ib || (g.is_helix() && ib == ia + 1 && b % cols == 0 && a % cols + s >= cols)) {
        resolution = tr.horizontal_m;  // along the tour (or across the helix seam)
        c = o.horconst;
      } else if (b == a + cols) {
        resolution = tr.vertical_m;
        c = o.verconst;
      } else {
        resolution = tr.diagonal_m;
        c = o.diaconst;
      }
      const double threshold = resolution * r[a] / tr.average_range_m * c;
      const double length = (test::vertex(m, t[static_cast<std::size_t>(e)]) -
                             test::vertex(m, t[static_cast<std::size_t>((e + 1) % 3)]))
                                .norm();
      EXPECT_LT(length, threshold * (1 + 1e-6)) << "cells " << a << "–" << b;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * m.triangle_count());
}

/// Vertices are the used cells, in grid order, at the cells' coordinates.
void expect_vertices_are_cells(const Grid& g, const Mesh& m) {
  ASSERT_EQ(m.vertex_cell.size(), m.vertex_count());
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM);
  std::vector<bool> used(m.vertex_count(), false);
  for (const auto& t : m.triangles)
    for (const auto v : t) used.at(v) = true;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_TRUE(used[v]) << "vertex " << v << " in no triangle";
    if (v) {
      EXPECT_LT(m.vertex_cell[v - 1], m.vertex_cell[v]);
    }
    EXPECT_FLOAT_EQ(m.vertices_m[v][0], static_cast<float>(x[m.vertex_cell[v]]));
    EXPECT_FLOAT_EQ(m.vertices_m[v][1], static_cast<float>(y[m.vertex_cell[v]]));
  }
}

/// Counter-clockwise seen from the sensor: every normal points back at the origin.
void expect_facing_sensor(const Mesh& m) {
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d a = test::vertex(m, t[0]), b = test::vertex(m, t[1]),
                          c = test::vertex(m, t[2]);
    EXPECT_LT((b - a).cross(c - a).dot(a + b + c), 0.0);
  }
}

TEST(Triangulate, PlaneIsMeshedCompletelyWithTheThesisConstants) {
  // ±0.5 rad of a plane facing the sensor: edges at most 1/cos(0.5) = 1.14 × the chord at their
  // range, under the 1.5 of the thesis' constants.
  Lattice l;
  l.rows = 20;
  l.cols = 200;
  l.col_step_rad = 0.005;
  const Grid g = make_grid(l, test::plane({1, 0, 0}, 2.0));
  for (const int s : {1, 2, 7}) {
    const Mesh m = mesh_of(g, options(s));
    const std::size_t sampled =
        (l.cols + static_cast<std::size_t>(s) - 1) / static_cast<std::size_t>(s);
    EXPECT_EQ(m.triangle_count(), 2 * (l.rows - 1) * (sampled - 1)) << "stepsize " << s;
    EXPECT_EQ(m.vertex_count(), l.rows * sampled);
    for (const auto c : m.vertex_cell) EXPECT_EQ(c % l.cols % static_cast<std::size_t>(s), 0u);
    expect_vertices_are_cells(g, m);
    expect_edges_under_thresholds(g, m, options(s));
    expect_facing_sensor(m);
  }
}

TEST(Triangulate, ConstantsOfOneKeepOnlyEdgesUnderTheBareResolution) {
  // With every constant 1 a horizontal edge on a plane is kept only where it is no longer than
  // the chord at its own range (Eq. 3.32): part of the plane, never more than with 1.5.
  Lattice l;
  l.rows = 20;
  l.cols = 200;
  l.col_step_rad = 0.005;
  l.noise_m = 0.001;
  const Grid g = make_grid(l, test::plane({1, 0, 0.3}, 2.0));
  const Mesh strict = mesh_of(g, options(5, 1.0)), loose = mesh_of(g, options(5, 1.5));
  EXPECT_LT(strict.triangle_count(), loose.triangle_count());
  expect_edges_under_thresholds(g, strict, options(5, 1.0));
}

/// A board 1.5 m away in front of a wall at 3 m: the depth discontinuity at its border.
test::RangeFn board_before_wall() {
  return [](const Eigen::Vector3d& d) {
    const double t = 1.5 / d.x();
    const Eigen::Vector3d p = t * d;
    if (std::abs(p.z()) < 0.4 && std::abs(p.y()) < 0.3) return t;
    return 3.0 / d.x();
  };
}

TEST(Triangulate, StepEdgeIsNeverBridgedAtAnyStepsize) {
  Lattice l;
  l.rows = 40;
  l.col_step_rad = 2 * std::numbers::pi / 6152;
  l.q1_start_rad = -0.6;
  l.cols = 1175;  // ±0.6 rad
  l.q2_start_rad = -0.2;
  l.row_step_rad = 0.01;
  l.noise_m = 0.001;
  const Grid g = make_grid(l, board_before_wall());
  const auto r = g.get<double>(channel::kRangeM);
  for (const int s : {1, 2, 50, 100}) {
    const TriangulateOptions o = options(s);
    const Mesh m = mesh_of(g, o);
    std::size_t board = 0, wall = 0;
    for (const auto& t : m.triangles) {
      int near = 0;
      for (const auto v : t) near += r[m.vertex_cell[v]] < 2.2;
      EXPECT_TRUE(near == 0 || near == 3) << "stepsize " << s << ": a triangle across the edge";
      (near ? board : wall) += 1;
    }
    EXPECT_GT(board, 0u) << s;
    EXPECT_GT(wall, board) << s;
    expect_edges_under_thresholds(g, m, o);
    expect_vertices_are_cells(g, m);
  }
}

TEST(Triangulate, EdgesAlongTheBeamAreNotMeshed) {
  // A wall seen at 82–85° of incidence (1.8–3.1 m away): with constants large enough for its
  // spread-out points the thresholds keep it, but its horizontal edges run within 10° of the beams.
  Lattice l;
  l.rows = 10;
  l.cols = 60;
  l.col_step_rad = 0.001;
  l.q1_start_rad = 0.08;
  const Grid g = make_grid(l, test::plane({0, 0, 1}, 0.25));  // z = 0.25, beams nearly along x
  TriangulateOptions o = options(1, 100);
  o.min_edge_angle_deg = 0;  // the thesis' thresholds alone
  EXPECT_EQ(mesh_of(g, o).triangle_count(), 2u * 9 * 59);
  o.min_edge_angle_deg = 10;
  EXPECT_EQ(mesh_of(g, o).triangle_count(), 0u);
}

TEST(Triangulate, CylinderIsMeshedOnItsSurface) {
  Lattice l;
  l.rows = 30;
  l.cols = 300;
  l.col_step_rad = 0.002;
  l.q1_start_rad = -0.3;
  l.row_step_rad = 0.004;
  const Grid g = make_grid(l, test::cylinder(2.0, 0.0, 0.4));
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  std::size_t cells = 0;
  for (const auto v : valid) cells += v;
  ASSERT_GT(cells, 3000u);
  const Mesh m = mesh_of(g, options(1));
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Eigen::Vector3d p = test::vertex(m, static_cast<std::uint32_t>(v));
    EXPECT_NEAR(std::hypot(p.x() - 2.0, p.z()), 0.4, 1e-5);
  }
  // Points spread α·r / cos(incidence): horconst 1.5 meshes up to 48° of incidence, which on
  // this cylinder (2 m away, r 0.4 m) is 74 % of the visible cells; the grazing rims stay out.
  EXPECT_GT(m.vertex_count(), cells * 70 / 100);
  EXPECT_LT(m.vertex_count(), cells * 80 / 100);
  expect_facing_sensor(m);
  expect_edges_under_thresholds(g, m, options(1));
}

TEST(Triangulate, HelixNeighboursRunAcrossTheSeam) {
  Lattice l;
  l.rows = 6;
  l.cols = 360;
  l.col_step_rad = 2 * std::numbers::pi / 360;
  l.q1_start_rad = 0;
  l.row_step_rad = 0.05;
  for (const std::size_t s : {1u, 7u}) {
    const std::size_t sampled = (l.cols + s - 1) / s, last = (sampled - 1) * s;
    for (const bool helix : {true, false}) {
      l.helix = helix;
      const Grid g = make_grid(l, test::surrounding_cylinder(2.0));
      const Mesh m = mesh_of(g, options(static_cast<int>(s)));
      // Helix: every sampled cell but the last row's and the one before the last seam;
      // otherwise the rows end at their last sampled column.
      const std::size_t expected =
          helix ? 2 * ((l.rows - 1) * sampled - 1) : 2 * (l.rows - 1) * (sampled - 1);
      EXPECT_EQ(m.triangle_count(), expected) << "stepsize " << s << " helix " << helix;
      std::size_t seam = 0;
      for (const auto& t : m.triangles) {
        std::set<std::uint32_t> cells;
        for (const auto v : t) cells.insert(m.vertex_cell[v]);
        for (const auto c : cells)
          if (c % l.cols == last && cells.count(static_cast<std::uint32_t>(c - last + l.cols)))
            ++seam;
      }
      // Two triangles per seam crossing of rows 0..rows−3 (the quad (i,last)–(i+1,0)–(i+2,0)–
      // (i+1,last)); none without the helix.
      EXPECT_EQ(seam, helix ? 2 * (l.rows - 2) : 0u) << "stepsize " << s;
      expect_edges_under_thresholds(g, m, options(static_cast<int>(s)));
    }
  }
}

TEST(Triangulate, InvalidAndNoisyCellsMakeNoTriangle) {
  Lattice l;
  l.rows = 10;
  l.cols = 50;
  Grid g = make_grid(l, test::plane({1, 0, 0}, 2.0));
  const auto res = reference_resolutions(g, 1);
  const std::size_t full = triangulate(g, res, options(1)).triangle_count();
  ASSERT_EQ(full, 2u * 9 * 49);
  g.get<std::uint8_t>(channel::kValid)[g.index(4, 20)] = 0;  // an interior cell is in 6 triangles
  EXPECT_EQ(triangulate(g, res, options(1)).triangle_count(), full - 6);
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  noisy[g.index(7, 30)] = 1;
  const Mesh m = triangulate(g, res, options(1));
  EXPECT_EQ(m.triangle_count(), full - 12);
  for (const auto c : m.vertex_cell) {
    EXPECT_NE(c, g.index(4, 20));
    EXPECT_NE(c, g.index(7, 30));
  }
}

TEST(Triangulate, ATourWithoutResolutionStartsNoTriangle) {
  Lattice l;
  l.rows = 10;
  l.cols = 50;
  const Grid g = make_grid(l, test::plane({1, 0, 0}, 2.0));
  auto res = reference_resolutions(g, 1);
  res.erase(res.begin() + 3);
  // Tour 3's own triangles, and tour 2's lower ones (their bottom edge runs along tour 3).
  EXPECT_EQ(triangulate(g, res, options(1)).triangle_count(), 2u * 8 * 49 - 49);
}

TEST(Triangulate, RejectsBadOptionsAndResolutions) {
  Lattice l;
  const Grid g = make_grid(l, test::plane({1, 0, 0}, 2.0));
  auto res = reference_resolutions(g, 1);
  EXPECT_THROW(triangulate(g, res, options(0)), Error);
  EXPECT_THROW(triangulate(g, res, options(1, -1.0)), Error);
  res.push_back(res.back());
  EXPECT_THROW(triangulate(g, res, options(1)), Error);  // a tour twice
  res.back().tour = 99;
  EXPECT_THROW(triangulate(g, res, options(1)), Error);  // outside the grid
  Grid bare(3, 3, false);
  EXPECT_THROW(triangulate(bare, {}, options(1)), Error);  // no x/y/z/valid
}

TEST(Triangulate, SameMeshWithOneThreadOrMany) {
  Lattice l;
  l.rows = 200;
  l.cols = 1000;
  l.noise_m = 0.002;
  const Grid g = make_grid(l, board_before_wall());
  const Mesh many = mesh_of(g, options(1, 1.2));
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const Mesh single = mesh_of(g, options(1, 1.2));
  EXPECT_EQ(many.triangles, single.triangles);
  EXPECT_EQ(many.vertex_cell, single.vertex_cell);
  EXPECT_GT(many.triangle_count(), 50000u);
}

}  // namespace
}  // namespace helix::process
