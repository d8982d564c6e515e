#include "io/cloud/ply_summary.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace helix::io {

nlohmann::json ply_summary(const PlyData& ply, const std::string& path) {
  static constexpr const char* kFormats[] = {"ascii", "binary_little_endian", "binary_big_endian"};
  nlohmann::json elements = nlohmann::json::array();
  for (const auto& e : ply.header.elements) {
    nlohmann::json props = nlohmann::json::array();
    for (const auto& p : e.properties) props.push_back(p.name);
    elements.push_back({{"name", e.name}, {"count", e.count}, {"properties", props}});
  }
  return {{"file", path},
          {"bytes", std::filesystem::file_size(path)},
          {"format", "ply"},
          {"encoding", kFormats[static_cast<int>(ply.header.format)]},
          {"elements", elements},
          {"comments", ply.header.comments},
          {"vertices", ply.vertices.size()},
          {"faces", ply.faces},
          {"triangles", ply.triangles.size()}};
}

}  // namespace helix::io
