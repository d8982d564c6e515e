#include "io/point_cloud.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace helix::io {

void PointCloud::reserve(std::size_t n) {
  positions_m.reserve(n);
  amplitude.reserve(n);
  noisy.reserve(n);
  segment.reserve(n);
  tour.reserve(n);
  count.reserve(n);
}

void PointCloud::push_back(const std::array<float, 3>& p, std::uint8_t amp, std::uint8_t is_noisy,
                           std::int32_t seg, std::int32_t row, std::int32_t col_count) {
  positions_m.push_back(p);
  amplitude.push_back(amp);
  noisy.push_back(is_noisy);
  segment.push_back(seg);
  tour.push_back(row);
  count.push_back(col_count);
}

void validate(const PointCloud& cloud, const std::string& where) {
  const std::size_t n = cloud.size();
  auto check = [&](std::size_t size, const char* field) {
    if (size != n)
      throw Error::usage(where, std::string("point cloud field '") + field + "' has " +
                                    std::to_string(size) + " values for " + std::to_string(n) +
                                    " vertices");
  };
  check(cloud.amplitude.size(), "amplitude");
  check(cloud.noisy.size(), "noisy");
  check(cloud.segment.size(), "segment");
  check(cloud.tour.size(), "tour");
  check(cloud.count.size(), "count");
  // PLY and PCD store indices as int32.
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error::usage(where, "more than 2^31-1 vertices");
  for (std::size_t f = 0; f < cloud.faces.size(); ++f) {
    for (const std::uint32_t v : cloud.faces[f]) {
      if (v >= n)
        throw Error::usage(where, "face " + std::to_string(f) + " has vertex index " +
                                      std::to_string(v) + " outside 0.." + std::to_string(n) +
                                      "-1");
    }
  }
  auto check_index = [&](std::uint32_t v, const char* what, std::size_t i) {
    if (v >= n)
      throw Error::usage(where, std::string(what) + " " + std::to_string(i) + " has vertex index " +
                                    std::to_string(v) + " outside 0.." + std::to_string(n) + "-1");
  };
  for (std::size_t e = 0; e < cloud.edges.size(); ++e)
    for (const std::uint32_t v : cloud.edges[e]) check_index(v, "edge", e);
  for (std::size_t c = 0; c < cloud.corners.size(); ++c) check_index(cloud.corners[c], "corner", c);
}

namespace {

std::uint8_t round_amplitude(float a) {
  if (!(a > 0.0f)) return 0;  // also NaN
  if (a >= 255.0f) return 255;
  return static_cast<std::uint8_t>(std::lround(a));
}

struct GridChannels {
  std::span<const double> x, y, z;
  std::span<const float> amp;
  std::span<const std::uint8_t> valid, noisy;
  std::span<const std::int32_t> segment;

  explicit GridChannels(const Grid& g)
      : x(g.get<double>(channel::kXM)),
        y(g.get<double>(channel::kYM)),
        z(g.get<double>(channel::kZM)),
        amp(g.has(channel::kAmplitude) ? g.get<float>(channel::kAmplitude)
                                       : std::span<const float>()),
        valid(g.get<std::uint8_t>(channel::kValid)),
        noisy(g.has(channel::kNoisy) ? g.get<std::uint8_t>(channel::kNoisy)
                                     : std::span<const std::uint8_t>()),
        segment(g.has(channel::kSegment) ? g.get<std::int32_t>(channel::kSegment)
                                         : std::span<const std::int32_t>()) {}

  // Scanners without an intensity (3DTK's plain .3d) have no amplitude channel: 0.
  std::uint8_t amplitude_at(std::size_t k) const {
    return amp.empty() ? 0 : round_amplitude(amp[k]);
  }
  std::uint8_t noisy_at(std::size_t k) const { return noisy.empty() ? 0 : (noisy[k] ? 1 : 0); }
  std::int32_t segment_at(std::size_t k) const { return segment.empty() ? -1 : segment[k]; }
};

}  // namespace

PointCloud cloud_from_grid(const Grid& grid, const Mesh* mesh) {
  const GridChannels ch(grid);
  const std::size_t cols = grid.cols();
  PointCloud cloud;
  auto add_cell = [&](const std::array<float, 3>& p, std::size_t k) {
    cloud.push_back(p, ch.amplitude_at(k), ch.noisy_at(k), ch.segment_at(k),
                    static_cast<std::int32_t>(k / cols), static_cast<std::int32_t>(k % cols + 1));
  };

  if (!mesh) {
    std::size_t points = 0;
    for (std::size_t k = 0; k < grid.size(); ++k) points += ch.valid[k] != 0;
    cloud.reserve(points);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      if (!ch.valid[k]) continue;
      add_cell(
          {static_cast<float>(ch.x[k]), static_cast<float>(ch.y[k]), static_cast<float>(ch.z[k])},
          k);
    }
    return cloud;
  }

  const std::size_t n = mesh->vertices_m.size();
  if (!mesh->vertex_cell.empty() && mesh->vertex_cell.size() != n)
    throw Error::usage("mesh", "vertex_cell has " + std::to_string(mesh->vertex_cell.size()) +
                                   " entries for " + std::to_string(n) + " vertices");
  cloud.reserve(n);
  for (std::size_t v = 0; v < n; ++v) {
    const std::uint32_t cell = mesh->vertex_cell.empty() ? Mesh::kNoCell : mesh->vertex_cell[v];
    if (cell == Mesh::kNoCell) {
      cloud.push_back(mesh->vertices_m[v], 0, 0, -1, -1, 0);
      continue;
    }
    if (cell >= grid.size())
      throw Error::usage("mesh", "vertex " + std::to_string(v) + " refers to cell " +
                                     std::to_string(cell) + " outside the grid's " +
                                     std::to_string(grid.size()));
    add_cell(mesh->vertices_m[v], cell);
  }
  cloud.faces = mesh->triangles;
  cloud.edges = mesh->sharp_edges;
  cloud.corners = mesh->corners;
  validate(cloud, "mesh");
  return cloud;
}

}  // namespace helix::io
