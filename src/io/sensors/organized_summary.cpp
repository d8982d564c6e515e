#include "io/sensors/organized_summary.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

namespace helix::io {

namespace {

// [min, max] of `values` over the valid cells, or null.
template <class T>
nlohmann::json value_range(std::span<const T> values, std::span<const std::uint8_t> valid) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!valid[k]) continue;
    lo = std::min(lo, static_cast<double>(values[k]));
    hi = std::max(hi, static_cast<double>(values[k]));
  }
  return lo <= hi ? nlohmann::json::array({lo, hi}) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json organized_summary(const Grid& grid, OrganizedFormat format,
                                 const std::string& path) {
  const auto valid = grid.get<std::uint8_t>(channel::kValid);
  const auto valid_points = static_cast<std::size_t>(std::count(valid.begin(), valid.end(), 1));
  nlohmann::json channels = nlohmann::json::array();
  for (const std::string& name : grid.channel_names())
    channels.push_back({{"name", name}, {"type", grid.channel_type(name)}});
  nlohmann::json extents = nullptr;
  if (valid_points > 0)
    extents = {{"x", value_range(grid.get<double>(channel::kXM), valid)},
               {"y", value_range(grid.get<double>(channel::kYM), valid)},
               {"z", value_range(grid.get<double>(channel::kZM), valid)}};
  nlohmann::json j = {{"file", path},
                      {"bytes", std::filesystem::file_size(path)},
                      {"format", to_string(format)},
                      {"description", describe(format)},
                      {"organized", true},
                      {"helix", grid.is_helix()},
                      {"rows", grid.rows()},
                      {"cols", grid.cols()},
                      {"cells", grid.size()},
                      {"valid_points", valid_points},
                      {"channels", channels},
                      {"extents_m", extents}};
  const auto range = grid.find<double>(channel::kRangeM);
  j["range_m"] = range.empty() ? nlohmann::json(nullptr) : value_range(range, valid);
  const auto amplitude = grid.find<float>(channel::kAmplitude);
  j["amplitude"] = amplitude.empty() ? nlohmann::json(nullptr) : value_range(amplitude, valid);
  return j;
}

}  // namespace helix::io
