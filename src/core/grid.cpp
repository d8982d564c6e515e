#include "core/grid.hpp"

#include <algorithm>

namespace helix {

Grid::Grid(std::size_t rows, std::size_t cols, bool helix) : rows_(rows), cols_(cols), helix_(helix) {}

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
