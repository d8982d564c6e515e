/// Sharp edges and corners on meshes with known answers: a cube corner, a hinge just under and
/// just over 0.5 rad, a folded grid meshed by triangulate, and the PLY `edge`/`corner` elements.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/cloud/ply_writer.hpp"
#include "io/cloud/point_cloud.hpp"
#include "mesh_fixtures.hpp"
#include "process/sharp_edges.hpp"
#include "process/triangulate.hpp"

namespace helix::process {
namespace {

Mesh cube_corner() {
  // The three faces of a cube meeting at the origin, wound so their normals point outwards
  // (−x, −y, −z): every two share an edge at 90°.
  Mesh m;
  m.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}};
  return m;
}

/// Two triangles sharing the edge 0–1 along z, the second turned up by `angle` about it.
Mesh hinge(double angle) {
  Mesh m;
  m.vertices_m = {
      {0, 0, 0},
      {0, 0, 1},
      {1, 0, 0.5},
      {static_cast<float>(-std::cos(angle)), static_cast<float>(std::sin(angle)), 0.5f}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  return m;
}

TEST(SharpEdges, CubeCornerHasThreeEdgesAndOneCorner) {
  const SharpFeatures f = find_sharp_features(cube_corner());
  using E = std::array<std::uint32_t, 2>;
  EXPECT_EQ(f.edges, (std::vector<E>{{0, 1}, {0, 2}, {0, 3}}));
  EXPECT_EQ(f.corners, (std::vector<std::uint32_t>{0}));
}

TEST(SharpEdges, TheAngleDecides) {
  // hinge(a): the second normal turns by a from the first; flat at a = 0.
  EXPECT_TRUE(find_sharp_features(hinge(0.0)).edges.empty());
  EXPECT_TRUE(find_sharp_features(hinge(0.45)).edges.empty());
  EXPECT_EQ(find_sharp_features(hinge(0.55)).edges.size(), 1u);
  EXPECT_TRUE(find_sharp_features(hinge(0.55), 0.6).edges.empty());
  EXPECT_TRUE(find_sharp_features(hinge(0.55)).corners.empty());  // one edge is no corner
}

TEST(SharpEdges, DegenerateTrianglesAndBadInput) {
  Mesh m = hinge(1.0);
  m.vertices_m[3] = {0, 0, 0.5f};  // on the shared edge: no area, no normal
  EXPECT_TRUE(find_sharp_features(m).edges.empty());
  EXPECT_THROW(find_sharp_features(m, 0.0), Error);
  EXPECT_THROW(find_sharp_features(m, 4.0), Error);
  m.triangles.push_back({0, 1, 9});
  EXPECT_THROW(find_sharp_features(m), Error);
}

TEST(SharpEdges, FoldedGridMarksOnlyTheFold) {
  // Two walls meeting in a vertical edge at x = 2, z = 0 pointing at the sensor (the 90°
  // boards): faces at ±45° of the beam.
  test::Lattice l;
  l.rows = 20;
  l.cols = 120;
  l.col_step_rad = 0.005;
  l.q1_start_rad = -0.3;
  const test::RangeFn fold = [](const Eigen::Vector3d& d) {
    const double a = 2.0 / (d.x() + d.z()), b = 2.0 / (d.x() - d.z());  // x ± z = 2
    return std::max(a, b);
  };
  const Grid g = test::make_grid(l, fold);
  TriangulateOptions o;
  o.stepsize = 10;
  // Points spread α·r / cos(incidence) along a face: up to 62° here, so horconst 3 (Eq. 3.32).
  o.horconst = o.diaconst = 3;
  o.verconst = 1.5;
  Mesh m = triangulate(g, test::reference_resolutions(g, o.stepsize), o);
  ASSERT_EQ(m.triangle_count(), 2u * 19 * 11);
  mark_sharp_features(m);
  ASSERT_FALSE(m.sharp_edges.empty());
  for (const auto& e : m.sharp_edges)
    for (const auto v : e) EXPECT_LT(std::abs(m.vertices_m[v][2]), 0.15) << "vertex " << v;
  // The crease runs down every row: at least one sharp edge per row pair.
  EXPECT_GE(m.sharp_edges.size(), l.rows - 1);
}

TEST(SharpEdges, GridMeshesGiveTheSameFeaturesEitherWay) {
  // A noisy box corner on a helix and on a plain grid, meshed at several stepsizes: the grid
  // search (neighbours among the triangles of a triangle's own vertices) against the general one.
  const test::RangeFn room = [](const Eigen::Vector3d& d) {
    const double a = d.x() > 0 ? 2.0 / d.x() : 1e9, b = d.z() > 0 ? 2.5 / d.z() : 1e9;
    const double c = d.y() < 0 ? -1.2 / d.y() : 1e9;
    return std::min({a, b, c});
  };
  std::size_t compared = 0;
  for (const bool helix : {false, true})
    for (const int stepsize : {1, 2, 3, 7}) {
      test::Lattice l;
      l.rows = 30;
      l.cols = 140;
      l.helix = helix;
      l.q1_start_rad = 0.1;
      l.q2_start_rad = -0.4;
      l.row_step_rad = 0.025;
      l.noise_m = 0.004;
      const Grid g = test::make_grid(l, room);
      TriangulateOptions o;
      o.stepsize = stepsize;
      o.horconst = o.verconst = o.diaconst = 4;
      const Mesh m = triangulate(g, test::reference_resolutions(g, o.stepsize), o);
      ASSERT_GT(m.triangle_count(), 100u) << "stepsize " << stepsize;
      const SharpFeatures general = find_sharp_features(m, 0.3, MeshKind::general);
      const SharpFeatures grid = find_sharp_features(m, 0.3, MeshKind::grid);
      EXPECT_FALSE(general.edges.empty());
      EXPECT_EQ(grid.edges, general.edges) << "helix " << helix << " stepsize " << stepsize;
      EXPECT_EQ(grid.corners, general.corners) << "helix " << helix << " stepsize " << stepsize;
      ++compared;
    }
  EXPECT_EQ(compared, 8u);
}

TEST(SharpEdges, GridSearchOfAnUnorderedMeshFallsBackToTheGeneralOne) {
  // A 90° fold along the edge 2–3 whose two triangles (lowest vertices 1, then 0) are not in the
  // order of their lowest vertex: the grid search alone would look for the fold among the
  // triangles whose lowest vertex is 2, and find none.
  Mesh m;
  m.vertices_m = {{1, 0, 0.5f}, {0, 1, 0.5f}, {0, 0, 0}, {0, 0, 1}};
  m.triangles = {{3, 2, 1}, {2, 3, 0}};
  const SharpFeatures general = find_sharp_features(m, 0.5, MeshKind::general);
  ASSERT_EQ(general.edges, (std::vector<std::array<std::uint32_t, 2>>{{2, 3}}));
  EXPECT_EQ(find_sharp_features(m, 0.5, MeshKind::grid).edges, general.edges);
}

TEST(SharpEdges, WrittenToPlyAsEdgeAndCornerElements) {
  Mesh m = cube_corner();
  mark_sharp_features(m);
  io::PointCloud cloud;
  for (const auto& p : m.vertices_m) cloud.push_back(p, 0, 0, -1, -1, 0);
  cloud.faces = m.triangles;
  cloud.edges = m.sharp_edges;
  cloud.corners = m.corners;
  const std::string header = io::ply_header(cloud);
  EXPECT_NE(header.find("element edge 3\nproperty int vertex1\nproperty int vertex2\n"),
            std::string::npos);
  EXPECT_NE(header.find("element corner 1\nproperty int vertex_index\n"), std::string::npos);
  const auto dir = std::filesystem::temp_directory_path() / "helix_test_sharp_edges";
  std::filesystem::create_directories(dir);
  for (const bool ascii : {true, false}) {
    const std::string path = (dir / (ascii ? "a.ply" : "b.ply")).string();
    io::write_ply(path, cloud, {ascii});
    const io::PlyData back = io::read_ply(path);  // readers skip what they do not know
    EXPECT_EQ(back.vertices.size(), 4u);
    EXPECT_EQ(back.triangles, m.triangles);
    ASSERT_NE(back.header.find("edge"), nullptr);
    EXPECT_EQ(back.header.find("edge")->count, 3u);
    EXPECT_EQ(back.header.find("corner")->count, 1u);
    EXPECT_EQ(back.trailing_bytes, 0u);
  }
  cloud.edges.push_back({0, 7});  // vertex 7 of 4
  EXPECT_THROW(io::write_ply((dir / "c.ply").string(), cloud), Error);
}

}  // namespace
}  // namespace helix::process
