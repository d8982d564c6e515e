#include "io/cloud/ply_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "core/huge_pages.hpp"
#include "io/cloud/ply_cursors.hpp"
#include "io/text_scan.hpp"

namespace helix::io {

namespace {

using ply::AsciiCursor;
using ply::BinaryCursor;
using ply::is_integer_type;

/// The least an element can occupy: bytes (binary) or values (ASCII), lists taken as empty.
std::size_t min_element_size(const PlyElement& e, bool ascii) {
  std::size_t n = 0;
  for (const auto& prop : e.properties)
    n += ascii ? 1 : ply_type_size(prop.is_list ? prop.count_type : prop.type);
  return n;
}

template <class Cursor>
std::uint64_t read_list_count(Cursor& c, const PlyProperty& prop) {
  const std::int64_t n = c.integer(prop.count_type);
  if (n < 0)
    c.fail("negative list length " + std::to_string(n) + " in property '" + prop.name + "'");
  return static_cast<std::uint64_t>(n);
}

template <class Cursor>
void skip_property(Cursor& c, const PlyProperty& prop) {
  if (prop.is_list) {
    c.skip_values(read_list_count(c, prop), prop.type);
  } else {
    c.scalar(prop.type);
  }
}

template <class Cursor>
void read_vertices(Cursor& c, const PlyElement& e, PlyData& out) {
  int xyz[3] = {-1, -1, -1};
  std::vector<int> slot(e.properties.size(), -1);  // property → vertex_properties index
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const auto& prop = e.properties[i];
    if (prop.is_list) continue;
    const int axis = prop.name == "x" ? 0 : prop.name == "y" ? 1 : prop.name == "z" ? 2 : -1;
    if (axis >= 0) {
      xyz[axis] = static_cast<int>(i);
    } else {
      slot[i] = static_cast<int>(out.vertex_properties.size());
      out.vertex_properties.push_back({prop.name, prop.type, {}});
      out.vertex_properties.back().values.reserve(e.count);
    }
  }
  if (e.count > 0) {
    for (int a = 0; a < 3; ++a)
      if (xyz[a] < 0)
        throw Error::input(
            c.name,
            std::string("the header's element 'vertex' has no scalar property ") + "xyz"[a]);
  }
  out.vertices.reserve(e.count);
  advise_huge_pages(out.vertices.data(), out.vertices.capacity() * sizeof(out.vertices[0]));
  for (std::uint64_t v = 0; v < e.count; ++v) {
    std::array<double, 3> pos{};
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const auto& prop = e.properties[i];
      if (prop.is_list) {
        skip_property(c, prop);
        continue;
      }
      const double value = c.scalar(prop.type);
      const int idx = static_cast<int>(i);
      if (idx == xyz[0]) {
        pos[0] = value;
      } else if (idx == xyz[1]) {
        pos[1] = value;
      } else if (idx == xyz[2]) {
        pos[2] = value;
      } else {
        out.vertex_properties[static_cast<std::size_t>(slot[i])].values.push_back(value);
      }
    }
    out.vertices.push_back(pos);
  }
}

template <class Cursor>
void read_faces(Cursor& c, const PlyElement& e, std::uint64_t vertex_count, PlyData& out) {
  int indices = -1;
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const auto& prop = e.properties[i];
    if (prop.is_list && (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
      if (!is_integer_type(prop.type))
        c.fail("face property '" + prop.name + "' must have an integer item type");
      indices = static_cast<int>(i);
    }
  }
  if (indices < 0) {  // no vertex list: nothing to triangulate, skip like an unknown element
    for (std::uint64_t f = 0; f < e.count; ++f)
      for (const auto& prop : e.properties) skip_property(c, prop);
    return;
  }
  // A triangle needs at least one index value of its own: bounded by the bytes left.
  out.triangles.reserve(
      out.triangles.size() +
      std::min<std::uint64_t>(e.count,
                              c.max_values(e.properties[static_cast<std::size_t>(indices)].type)));
  for (std::uint64_t f = 0; f < e.count; ++f) {
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
      const auto& prop = e.properties[i];
      if (static_cast<int>(i) != indices) {
        skip_property(c, prop);
        continue;
      }
      const char* count_at = c.p;
      const std::uint64_t n = read_list_count(c, prop);
      if (n > c.max_values(prop.type))
        c.fail_at(count_at, "face " + std::to_string(f) + " lists " + std::to_string(n) +
                                " vertices, more than the file holds");
      std::uint32_t first = 0, prev = 0;
      for (std::uint64_t k = 0; k < n; ++k) {
        const char* at = c.p;
        const std::int64_t v = c.integer(prop.type);
        if (v < 0 || static_cast<std::uint64_t>(v) >= vertex_count)
          c.fail_at(at, "face " + std::to_string(f) + ": vertex index " + std::to_string(v) +
                            " outside 0.." + std::to_string(vertex_count) + "-1");
        const auto u = static_cast<std::uint32_t>(v);
        if (k == 0) first = u;
        if (k >= 2) out.triangles.push_back({first, prev, u});  // fan around the first vertex
        prev = u;
      }
      ++out.faces;
      if (n < 3) ++out.skipped_faces;
    }
  }
}

template <class Cursor>
void read_body(Cursor& c, const PlyHeader& h, bool ascii, PlyData& out) {
  const PlyElement* vertex = h.find("vertex");
  const std::uint64_t vertex_count = vertex ? vertex->count : 0;
  if (vertex_count > std::numeric_limits<std::uint32_t>::max()) c.fail("more than 2^32 vertices");
  for (const auto& e : h.elements) {
    if (e.properties.empty()) continue;  // nothing stored per element
    if (e.count > c.capacity(min_element_size(e, ascii)))
      c.fail("element '" + e.name + "' declares " + std::to_string(e.count) +
             " entries, more than the remaining " + std::to_string(c.remaining()) +
             " bytes can hold");
    if (e.name == "vertex") {
      read_vertices(c, e, out);
    } else if (e.name == "face") {
      read_faces(c, e, vertex_count, out);
    } else {
      for (std::uint64_t i = 0; i < e.count; ++i)
        for (const auto& prop : e.properties) skip_property(c, prop);
    }
  }
}

}  // namespace

const PlyValues* PlyData::property(std::string_view name) const {
  for (const auto& p : vertex_properties)
    if (p.name == name) return &p;
  return nullptr;
}

PlyData read_ply_bytes(std::string_view bytes, const std::string& name) {
  PlyData out;
  out.header = parse_ply_header(bytes, name);
  const PlyHeader& h = out.header;
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  if (h.format == PlyFormat::ascii) {
    AsciiCursor c{begin + h.body_offset, end, h.header_lines + 1, name};
    read_body(c, h, true, out);
    c.skip_space();
    if (c.p != end) c.fail("extra data after the last element: " + text::quote_token(c.p, end));
  } else {
    BinaryCursor c{begin, begin + h.body_offset, end, h.format == PlyFormat::binary_big_endian,
                   name};
    read_body(c, h, false, out);
    out.trailing_bytes = c.remaining();
  }
  return out;
}

PlyData read_ply(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_ply_bytes({bytes.data(), bytes.size()}, path);
}

namespace {

template <class T>
T to_field(double v, T fallback) {
  if (std::isnan(v)) return fallback;
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  return static_cast<T>(std::llround(std::clamp(v, lo, hi)));
}

template <class T>
void fill(std::vector<T>& field, const PlyData& ply, std::string_view name, T fallback) {
  const PlyValues* values = ply.property(name);
  field.assign(ply.vertices.size(), fallback);
  if (!values) return;
  for (std::size_t i = 0; i < field.size() && i < values->values.size(); ++i)
    field[i] = to_field(values->values[i], fallback);
}

}  // namespace

PointCloud cloud_from_ply(const PlyData& ply) {
  PointCloud cloud;
  cloud.positions_m.reserve(ply.vertices.size());
  for (const auto& v : ply.vertices)
    cloud.positions_m.push_back(
        {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])});
  fill<std::uint8_t>(cloud.amplitude, ply, "amplitude", 0);
  fill<std::uint8_t>(cloud.noisy, ply, "noisy", 0);
  fill<std::int32_t>(cloud.segment, ply, "segment", -1);
  fill<std::int32_t>(cloud.tour, ply, "tour", -1);
  fill<std::int32_t>(cloud.count, ply, "count", 0);
  cloud.faces = ply.triangles;
  return cloud;
}

}  // namespace helix::io
