// libFuzzer: any bytes give a PLY or an Error::input — no crash, no unbounded allocation (the
// runner's -rss_limit_mb catches one) — and what is read is consistent.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string_view>

#include "core/error.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/cloud/ply_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  helix::io::PlyData ply;
  try {
    ply = helix::io::read_ply_bytes(bytes, "fuzz.ply");
  } catch (const helix::Error& e) {
    if (e.kind() != helix::ErrorKind::input) __builtin_trap();
    return 0;
  }
  for (const auto& t : ply.triangles)
    for (const auto v : t)
      if (v >= ply.vertices.size()) __builtin_trap();
  for (const auto& p : ply.vertex_properties)
    if (p.values.size() != ply.vertices.size()) __builtin_trap();
  // What was read writes and reads back.
  const helix::io::PointCloud cloud = helix::io::cloud_from_ply(ply);
  std::ostringstream out;
  helix::io::write_ply(out, cloud);
  const auto back = helix::io::read_ply_bytes(out.str(), "fuzz-rt.ply");
  if (!(helix::io::cloud_from_ply(back) == cloud)) {
    // NaN positions compare unequal to themselves; only a size mismatch is a bug then.
    if (back.vertices.size() != cloud.size() || back.triangles.size() != cloud.faces.size())
      __builtin_trap();
  }
  return 0;
}
