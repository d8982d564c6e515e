#include "io/cloud/point_cloud.hpp"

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

}  // namespace helix::io
