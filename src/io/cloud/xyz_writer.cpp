#include "io/cloud/xyz_writer.hpp"

#include "io/chunked_out.hpp"
#include "io/file_util.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

void write_rows(std::ostream& out, const CloudView& cloud, const std::string& name, char sep,
                const char* header) {
  cloud.validate(name);
  ChunkedOut sink(out, name);
  std::string& buf = sink.buf();
  buf += header;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const VertexRecord r = cloud.vertex(i);
    for (const float c : r.position_m) {
      text::append_shortest(buf, c);
      buf += sep;
    }
    text::append_integer(buf, r.amplitude);
    buf += sep;
    text::append_integer(buf, r.noisy);
    buf += sep;
    text::append_integer(buf, r.segment);
    buf += sep;
    text::append_integer(buf, r.tour);
    buf += sep;
    text::append_integer(buf, r.count);
    buf += '\n';
    sink.maybe_flush();
  }
  sink.finish();
}

}  // namespace

void write_xyz(std::ostream& out, const CloudView& cloud, const std::string& name) {
  write_rows(out, cloud, name, ' ', "");
}

void write_csv(std::ostream& out, const CloudView& cloud, const std::string& name) {
  write_rows(out, cloud, name, ',', "x_m,y_m,z_m,amplitude,noisy,segment,tour,count\n");
}

void write_xyz(const std::string& path, const CloudView& cloud) {
  cloud.validate(path);
  write_file_atomically(path, [&](std::ostream& out) { write_xyz(out, cloud, path); });
}

void write_csv(const std::string& path, const CloudView& cloud) {
  cloud.validate(path);
  write_file_atomically(path, [&](std::ostream& out) { write_csv(out, cloud, path); });
}

}  // namespace helix::io
