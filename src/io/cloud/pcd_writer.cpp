#include "io/cloud/pcd_writer.hpp"

#include "io/byte_order.hpp"
#include "io/chunked_out.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

void write_pcd(std::ostream& out, const CloudView& cloud, const PcdWriteOptions& options,
               const std::string& name) {
  cloud.validate(name);
  ChunkedOut sink(out, name);
  std::string& buf = sink.buf();
  const std::string n = std::to_string(cloud.size());
  // The header lines and their order as PCL's PCDWriter writes them.
  buf += "# .PCD v0.7 - Point Cloud Data file format\n";
  buf += "VERSION 0.7\n";
  buf += "FIELDS x y z amplitude noisy segment\n";
  buf += "SIZE 4 4 4 1 1 4\n";
  buf += "TYPE F F F U U I\n";
  buf += "COUNT 1 1 1 1 1 1\n";
  buf += "WIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\n";
  buf += options.ascii ? "DATA ascii\n" : "DATA binary\n";
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const VertexRecord r = cloud.vertex(i);
    if (options.ascii) {
      for (const float c : r.position_m) {
        text::append_shortest(buf, c);
        buf += ' ';
      }
      text::append_integer(buf, r.amplitude);
      buf += ' ';
      text::append_integer(buf, r.noisy);
      buf += ' ';
      text::append_integer(buf, r.segment);
      buf += '\n';
    } else {
      // Packed records in field order, little-endian (what PCL reads on every common host).
      for (const float c : r.position_m) bin::append_le(buf, c);
      bin::append_le(buf, r.amplitude);
      bin::append_le(buf, r.noisy);
      bin::append_le(buf, r.segment);
    }
    sink.maybe_flush();
  }
  sink.finish();
}

void write_pcd(const std::string& path, const CloudView& cloud, const PcdWriteOptions& options) {
  cloud.validate(path);
  write_file_atomically(path, [&](std::ostream& out) { write_pcd(out, cloud, options, path); });
}

}  // namespace helix::io
