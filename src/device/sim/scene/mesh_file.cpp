#include "device/sim/scene/mesh_file.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/cloud/ply_reader.hpp"

namespace helix::sim {

namespace {

std::vector<std::string_view> split_ws(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

}  // namespace

TriangleMesh parse_obj(std::string_view text, const std::string& source) {
  TriangleMesh mesh;
  mesh.file = source;
  std::size_t line_no = 0, pos = 0;
  std::vector<std::int64_t> face;
  while (pos < text.size()) {
    ++line_no;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    auto fail = [&](const std::string& what) -> void {
      throw Error::input(source + ":" + std::to_string(line_no), what);
    };
    const auto tok = split_ws(line);
    if (tok.empty() || tok[0][0] == '#') continue;
    if (tok[0] == "v") {
      if (tok.size() < 4 || tok.size() > 5) fail("a vertex needs 'v x y z' (optionally w)");
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k) {
        const auto t = tok[static_cast<std::size_t>(k) + 1];
        double d = 0;
        auto res = std::from_chars(t.data(), t.data() + t.size(), d);
        if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(d))
          fail("vertex coordinate '" + std::string(t) + "' is not a finite number");
        v[k] = d;
      }
      mesh.vertices_m.push_back(v);
    } else if (tok[0] == "f") {
      if (tok.size() < 4) fail("a face needs at least 3 vertices");
      face.clear();
      const auto n = static_cast<std::int64_t>(mesh.vertices_m.size());
      for (std::size_t k = 1; k < tok.size(); ++k) {
        // "i", "i/t", "i//n", "i/t/n": only the vertex index matters here.
        const auto t = tok[k].substr(0, tok[k].find('/'));
        std::int64_t idx = 0;
        auto res = std::from_chars(t.data(), t.data() + t.size(), idx);
        if (res.ec != std::errc() || res.ptr != t.data() + t.size() || idx == 0)
          fail("face vertex '" + std::string(tok[k]) + "' is not a vertex index");
        if (idx < 0) idx = n + idx + 1;  // relative index: -1 is the last vertex so far
        if (idx < 1 || idx > n)
          fail("face vertex index " + std::string(t) + " is outside 1.." + std::to_string(n));
        face.push_back(idx - 1);
      }
      for (std::size_t k = 1; k + 1 < face.size(); ++k)
        mesh.triangles.push_back({static_cast<std::uint32_t>(face[0]),
                                  static_cast<std::uint32_t>(face[k]),
                                  static_cast<std::uint32_t>(face[k + 1])});
    }
    // Other statements (vt, vn, g, o, s, usemtl, mtllib, l, p) carry nothing the beam needs.
  }
  if (mesh.triangles.empty()) throw Error::input(source, "OBJ file has no faces");
  if (mesh.vertices_m.size() > std::numeric_limits<std::uint32_t>::max())
    throw Error::input(source, "OBJ file has too many vertices");
  return mesh;
}

TriangleMesh load_mesh_file(const std::string& path) {
  const std::string ext = io::lower_extension(path);
  if (ext == "obj") {
    const std::vector<char> bytes = io::read_file_bytes(path);
    return parse_obj(std::string_view(bytes.data(), bytes.size()), path);
  }
  if (ext != "ply")
    throw Error::input(path,
                       "mesh files must be Wavefront OBJ (.obj) or PLY (.ply), got '." + ext + "'");
  const io::PlyData ply = io::read_ply(path);
  if (ply.triangles.empty()) throw Error::input(path, "PLY file has no faces");
  TriangleMesh mesh;
  mesh.file = path;
  mesh.vertices_m.reserve(ply.vertices.size());
  for (const auto& v : ply.vertices) {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      throw Error::input(path,
                         "vertex " + std::to_string(mesh.vertices_m.size()) + " is not finite");
    mesh.vertices_m.emplace_back(v[0], v[1], v[2]);
  }
  mesh.triangles = ply.triangles;
  return mesh;
}

}  // namespace helix::sim
