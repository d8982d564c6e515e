#include "io/point_cloud.hpp"

#include "io/cloud_view.hpp"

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
