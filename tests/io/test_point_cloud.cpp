// cloud_from_grid: which cells become vertices, and where each attribute comes from; the writers
// give the same bytes from a view of the grid as from its copy.
#include <gtest/gtest.h>

#include <functional>
#include <sstream>

#include "io/cloud/cloud_view.hpp"
#include "io/cloud/obj_writer.hpp"
#include "io/cloud/pcd_writer.hpp"
#include "io/cloud/ply_writer.hpp"
#include "io/cloud/point_cloud.hpp"
#include "io/cloud/xyz_writer.hpp"
#include "io_test_util.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

Grid grid_2x4() {
  Grid g(2, 4, true);
  auto x = g.add<double>(channel::kXM);
  auto y = g.add<double>(channel::kYM);
  auto z = g.add<double>(channel::kZM);
  auto amp = g.add<float>(channel::kAmplitude);
  auto valid = g.add<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k) {
    x[k] = 1.0 + static_cast<double>(k);
    y[k] = 0.5 * static_cast<double>(k);
    z[k] = -static_cast<double>(k);
    amp[k] = 20.0f + 0.3f * static_cast<float>(k);  // 20, 20.3, 20.6, ... rounding both ways
    valid[k] = k != 2 && k != 5;
  }
  return g;
}

TEST(CloudFromGrid, AGridWithoutAmplitudeGivesZero) {
  Grid g = grid_2x4();  // a scanner without intensity (3DTK's .3d) has no amplitude channel
  g.remove(channel::kAmplitude);
  const PointCloud c = cloud_from_grid(g);
  ASSERT_EQ(c.size(), 6u);
  for (const auto a : c.amplitude) EXPECT_EQ(a, 0);
  g.remove(channel::kYM);
  expect_error([&] { cloud_from_grid(g); }, ErrorKind::usage, {"y_m"});
}

TEST(CloudFromGrid, ValidCellsInGridOrderWithDefaults) {
  const PointCloud c = cloud_from_grid(grid_2x4());
  ASSERT_EQ(c.size(), 6u);
  validate(c, "test");
  const std::size_t cells[] = {0, 1, 3, 4, 6, 7};
  for (std::size_t i = 0; i < 6; ++i) {
    const std::size_t k = cells[i];
    SCOPED_TRACE(k);
    EXPECT_EQ(c.positions_m[i][0], static_cast<float>(1.0 + static_cast<double>(k)));
    EXPECT_EQ(c.positions_m[i][1], static_cast<float>(0.5 * static_cast<double>(k)));
    EXPECT_EQ(c.positions_m[i][2], static_cast<float>(-static_cast<double>(k)));
    EXPECT_EQ(c.tour[i], static_cast<std::int32_t>(k / 4));
    EXPECT_EQ(c.count[i], static_cast<std::int32_t>(k % 4 + 1));  // RawE1
    EXPECT_EQ(c.noisy[i], 0);
    EXPECT_EQ(c.segment[i], -1);
  }
  // 20.0→20, 20.3→20, 20.9→21, 21.2→21, 21.8→22, 22.1→22
  const std::uint8_t amps[] = {20, 20, 21, 21, 22, 22};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(c.amplitude[i], amps[i]) << i;
  EXPECT_TRUE(c.faces.empty());
}

TEST(CloudFromGrid, NoisyAndSegmentChannelsAndAmplitudeClamping) {
  Grid g = grid_2x4();
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  auto seg = g.add<std::int32_t>(channel::kSegment, -1);
  noisy[3] = 1;
  seg[4] = 7;
  g.get<float>(channel::kAmplitude)[0] = 300.0f;
  g.get<float>(channel::kAmplitude)[1] = -4.0f;
  const PointCloud c = cloud_from_grid(g);
  EXPECT_EQ(c.noisy[2], 1);    // cell 3
  EXPECT_EQ(c.segment[3], 7);  // cell 4
  EXPECT_EQ(c.segment[0], -1);
  EXPECT_EQ(c.amplitude[0], 255);
  EXPECT_EQ(c.amplitude[1], 0);
}

TEST(CloudFromGrid, MeshVerticesTakeTheirCellsAttributes) {
  const Grid g = grid_2x4();
  Mesh m;
  m.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.vertex_cell = {0, 7, 4, Mesh::kNoCell};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  const PointCloud c = cloud_from_grid(g, &m);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.positions_m, m.vertices_m);  // the mesh's own coordinates (e.g. projected points)
  EXPECT_EQ(c.faces, m.triangles);
  EXPECT_EQ(c.tour[1], 1);
  EXPECT_EQ(c.count[1], 4);
  EXPECT_EQ(c.count[2], 1);
  EXPECT_EQ(c.amplitude[2], 21);  // cell 4: 21.2
  EXPECT_EQ(c.tour[3], -1);       // no cell: defaults
  EXPECT_EQ(c.count[3], 0);
  EXPECT_EQ(c.segment[3], -1);
  EXPECT_EQ(c.amplitude[3], 0);
}

TEST(CloudFromGrid, Errors) {
  const Grid g = grid_2x4();
  Mesh m;
  m.vertices_m = {{0, 0, 0}};
  m.vertex_cell = {8};
  expect_error([&] { cloud_from_grid(g, &m); }, ErrorKind::usage, {"cell 8", "outside"});
  m.vertex_cell = {0, 1};
  expect_error([&] { cloud_from_grid(g, &m); }, ErrorKind::usage, {"vertex_cell"});
  m.vertex_cell = {0};
  m.triangles = {{0, 0, 1}};
  expect_error([&] { cloud_from_grid(g, &m); }, ErrorKind::usage, {"face 0", "vertex index 1"});
  Grid bare(1, 1, false);
  expect_error([&] { cloud_from_grid(bare); }, ErrorKind::usage, {"x_m"});
  PointCloud c = cloud_from_grid(g);
  c.segment.pop_back();
  expect_error([&] { validate(c, "here"); }, ErrorKind::usage,
               {"here", "segment", "5 values for 6"});
}

// Every writer, from CloudView(grid[, mesh]) and from cloud_from_grid's copy: the same bytes.
// The large grid spans several rounds of the PLY writer's parallel blocks.
TEST(CloudView, WritersGiveTheSameBytesFromTheGridAsFromItsCopy) {
  using Writer = std::function<void(std::ostream&, const CloudView&)>;
  const std::vector<std::pair<const char*, Writer>> writers = {
      {"ply", [](std::ostream& o, const CloudView& c) { write_ply(o, c); }},
      {"ply ascii", [](std::ostream& o, const CloudView& c) { write_ply(o, c, {true}); }},
      {"obj", [](std::ostream& o, const CloudView& c) { write_obj(o, c); }},
      {"pcd", [](std::ostream& o, const CloudView& c) { write_pcd(o, c); }},
      {"pcd ascii", [](std::ostream& o, const CloudView& c) { write_pcd(o, c, {true}); }},
      {"xyz", [](std::ostream& o, const CloudView& c) { write_xyz(o, c); }},
      {"csv", [](std::ostream& o, const CloudView& c) { write_csv(o, c); }},
  };
  Grid small = grid_2x4();
  small.add<std::uint8_t>(channel::kNoisy, 0)[3] = 1;
  small.add<std::int32_t>(channel::kSegment, -1)[4] = 7;
  Mesh m;
  m.vertices_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.vertex_cell = {0, 7, 4, Mesh::kNoCell};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  m.sharp_edges = {{1, 2}};
  m.corners = {3};

  Grid large(300, 400, true);  // 120 000 cells (four PLY blocks), 1 in 7 invalid
  auto x = large.add<double>(channel::kXM), y = large.add<double>(channel::kYM),
       z = large.add<double>(channel::kZM);
  auto amp = large.add<float>(channel::kAmplitude);
  auto valid = large.add<std::uint8_t>(channel::kValid);
  auto seg = large.add<std::int32_t>(channel::kSegment);
  for (std::size_t k = 0; k < large.size(); ++k) {
    x[k] = 0.001 * static_cast<double>(k);
    y[k] = 1.0 / (1.0 + static_cast<double>(k % 977));
    z[k] = -0.5 * static_cast<double>(k % 13);
    amp[k] = static_cast<float>(k % 300);
    valid[k] = k % 7 != 3;
    seg[k] = static_cast<std::int32_t>(k % 5) - 1;
  }
  Mesh big;
  for (std::uint32_t k = 0; k + 601 < large.size(); k += 2) {
    big.vertices_m.push_back({static_cast<float>(x[k]), 0.0f, 1.0f});
    big.vertex_cell.push_back(k % 11 == 0 ? Mesh::kNoCell : k);
  }
  for (std::uint32_t v = 0; v + 2 < big.vertices_m.size(); ++v)
    big.triangles.push_back({v, v + 1, v + 2});

  const std::vector<std::pair<const Grid*, const Mesh*>> cases = {
      {&small, nullptr}, {&small, &m}, {&large, nullptr}, {&large, &big}};
  for (const auto& [grid, mesh] : cases) {
    const PointCloud copy = cloud_from_grid(*grid, mesh);
    const CloudView view(*grid, mesh);
    ASSERT_EQ(view.size(), copy.size());
    for (const auto& [name, write] : writers) {
      SCOPED_TRACE(std::string(name) + (mesh ? " with a mesh" : "") + ", " +
                   std::to_string(grid->size()) + " cells");
      std::ostringstream from_view, from_copy;
      write(from_view, view);
      write(from_copy, copy);
      EXPECT_EQ(from_view.str(), from_copy.str());
      EXPECT_GT(from_view.str().size(), 50u);
    }
  }
}

}  // namespace
}  // namespace helix::io
