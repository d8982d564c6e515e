#include "app/map_ply.hpp"

#include <algorithm>
#include <vector>

#include "io/byte_order.hpp"
#include "io/file_util.hpp"

namespace helix::app {

namespace {
constexpr std::size_t kVertexBytes = 6 * 4 + 4 + 1;
}

std::string map_ply_header(std::size_t vertices) {
  return "ply\nformat binary_little_endian 1.0\ncomment helixscan register: merged map\n"
         "element vertex " +
         std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\n"
         "property int scan\nproperty uchar scans\nend_header\n";
}

void write_map_ply(const std::string& path, const process::MergedMap& map) {
  const std::size_t n = map.points.size();
  io::write_file_atomically(path, [&](std::ostream& out) {
    const std::string header = map_ply_header(n);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
    std::vector<unsigned char> buf(kVertexBytes * std::min<std::size_t>(n, 65536));
    for (std::size_t i0 = 0; i0 < n; i0 += 65536) {
      const std::size_t i1 = std::min(n, i0 + 65536);
      unsigned char* p = buf.data();
      for (std::size_t i = i0; i < i1; ++i) {
        for (int a = 0; a < 3; ++a) {
          io::le::put_f32(p + 4 * a, static_cast<float>(map.points.positions_m[i][a]));
          io::le::put_f32(p + 12 + 4 * a, static_cast<float>(map.points.normals[i][a]));
        }
        io::le::put_u32(p + 24, static_cast<std::uint32_t>(map.scan[i]));
        p[28] = static_cast<unsigned char>(std::min(map.scans_in[i], 255));
        p += kVertexBytes;
      }
      out.write(reinterpret_cast<const char*>(buf.data()),
                static_cast<std::streamsize>((i1 - i0) * kVertexBytes));
    }
  });
}

}  // namespace helix::app
