#include "io/cloud/cloud_view.hpp"

#include <limits>

#include "core/error.hpp"

namespace helix::io {

CloudView::CloudView(const PointCloud& cloud)
    : cloud_(&cloud),
      size_(cloud.size()),
      faces_(cloud.faces),
      edges_(cloud.edges),
      corners_(cloud.corners) {}

CloudView::CloudView(const Grid& grid, const Mesh* mesh)
    : mesh_(mesh),
      grid_{grid.get<double>(channel::kXM),
            grid.get<double>(channel::kYM),
            grid.get<double>(channel::kZM),
            grid.has(channel::kAmplitude) ? grid.get<float>(channel::kAmplitude)
                                          : std::span<const float>(),
            grid.get<std::uint8_t>(channel::kValid),
            grid.has(channel::kNoisy) ? grid.get<std::uint8_t>(channel::kNoisy)
                                      : std::span<const std::uint8_t>(),
            grid.has(channel::kSegment) ? grid.get<std::int32_t>(channel::kSegment)
                                        : std::span<const std::int32_t>(),
            static_cast<std::uint32_t>(grid.cols() > 0 ? grid.cols() : 1)} {
  if (grid.size() >= Mesh::kNoCell)
    throw Error::usage("grid", "too large to write (" + std::to_string(grid.size()) + " cells)");
  if (!mesh) {
    std::size_t points = 0;
    for (const std::uint8_t v : grid_.valid) points += v != 0;
    cells_.reserve(points);
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (grid_.valid[k]) cells_.push_back(static_cast<std::uint32_t>(k));
    size_ = cells_.size();
    return;
  }
  size_ = mesh->vertices_m.size();
  if (!mesh->vertex_cell.empty() && mesh->vertex_cell.size() != size_)
    throw Error::usage("mesh", "vertex_cell has " + std::to_string(mesh->vertex_cell.size()) +
                                   " entries for " + std::to_string(size_) + " vertices");
  for (std::size_t v = 0; v < mesh->vertex_cell.size(); ++v) {
    const std::uint32_t cell = mesh->vertex_cell[v];
    if (cell != Mesh::kNoCell && cell >= grid.size())
      throw Error::usage("mesh", "vertex " + std::to_string(v) + " refers to cell " +
                                     std::to_string(cell) + " outside the grid's " +
                                     std::to_string(grid.size()));
  }
  faces_ = mesh->triangles;
  edges_ = mesh->sharp_edges;
  corners_ = mesh->corners;
}

void CloudView::validate(const std::string& where) const {
  const std::size_t n = size_;
  if (cloud_) {
    auto check = [&](std::size_t size, const char* field) {
      if (size != n)
        throw Error::usage(where, std::string("point cloud field '") + field + "' has " +
                                      std::to_string(size) + " values for " + std::to_string(n) +
                                      " vertices");
    };
    check(cloud_->amplitude.size(), "amplitude");
    check(cloud_->noisy.size(), "noisy");
    check(cloud_->segment.size(), "segment");
    check(cloud_->tour.size(), "tour");
    check(cloud_->count.size(), "count");
  }
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error::usage(where, "more than 2^31-1 vertices");
  auto check_index = [&](std::uint32_t v, const char* what, std::size_t i) {
    if (v >= n)
      throw Error::usage(where, std::string(what) + " " + std::to_string(i) + " has vertex index " +
                                    std::to_string(v) + " outside 0.." + std::to_string(n) + "-1");
  };
  for (std::size_t f = 0; f < faces_.size(); ++f)
    for (const std::uint32_t v : faces_[f]) check_index(v, "face", f);
  for (std::size_t e = 0; e < edges_.size(); ++e)
    for (const std::uint32_t v : edges_[e]) check_index(v, "edge", e);
  for (std::size_t c = 0; c < corners_.size(); ++c) check_index(corners_[c], "corner", c);
}

void validate(const PointCloud& cloud, const std::string& where) {
  CloudView(cloud).validate(where);
}

PointCloud cloud_from_grid(const Grid& grid, const Mesh* mesh) {
  const CloudView view(grid, mesh);
  PointCloud cloud;
  cloud.reserve(view.size());
  for (std::size_t i = 0; i < view.size(); ++i) {
    const VertexRecord v = view.vertex(i);
    cloud.push_back(v.position_m, v.amplitude, v.noisy, v.segment, v.tour, v.count);
  }
  if (mesh) {
    cloud.faces = mesh->triangles;
    cloud.edges = mesh->sharp_edges;
    cloud.corners = mesh->corners;
    validate(cloud, "mesh");
  }
  return cloud;
}

}  // namespace helix::io
