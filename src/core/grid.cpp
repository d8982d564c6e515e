#include "core/grid.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace helix {

template <class T>
void fill_parallel(std::span<T> values, T value) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, values.size(), std::size_t{1} << 16),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::fill(values.begin() + static_cast<std::ptrdiff_t>(r.begin()),
                                values.begin() + static_cast<std::ptrdiff_t>(r.end()), value);
                    });
}
template void fill_parallel<double>(std::span<double>, double);
template void fill_parallel<float>(std::span<float>, float);
template void fill_parallel<std::uint8_t>(std::span<std::uint8_t>, std::uint8_t);
template void fill_parallel<std::int32_t>(std::span<std::int32_t>, std::int32_t);

Grid::Grid(std::size_t rows, std::size_t cols, bool helix)
    : rows_(rows), cols_(cols), helix_(helix) {}

const Grid::Channel* Grid::find_channel(std::string_view name) const {
  for (const auto& c : channels_)
    if (c.name == name) return &c;
  return nullptr;
}

Grid::Channel* Grid::find_channel(std::string_view name) {
  for (auto& c : channels_)
    if (c.name == name) return &c;
  return nullptr;
}

void Grid::remove(std::string_view name) {
  std::erase_if(channels_, [&](const Channel& c) { return c.name == name; });
}

std::vector<std::string> Grid::channel_names() const {
  std::vector<std::string> names;
  names.reserve(channels_.size());
  for (const auto& c : channels_) names.push_back(c.name);
  return names;
}

const char* Grid::channel_type(std::string_view name) const {
  const Channel* c = find_channel(name);
  if (!c) throw Error::usage("grid", "no channel '" + std::string(name) + "'");
  static constexpr const char* kTypes[] = {"f64", "f32", "u8", "i32"};  // the order of Data
  return kTypes[c->data.index()];
}

}  // namespace helix
