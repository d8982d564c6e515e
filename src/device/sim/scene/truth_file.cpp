// The truth file (docs/formats.md, "Ground truth"): one line of JSON header, padded with spaces
// so the binary columns that follow start 8-byte aligned (typed arrays in JS, numpy.frombuffer
// in Python), then the columns, little-endian: true_range_m float64, surface_id int32, mixed u8.

#include <zlib.h>

#include <bit>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/error.hpp"
#include "core/json_read.hpp"
#include "device/sim/scene/json_reader.hpp"
#include "device/sim/scene/truth.hpp"
#include "io/file_util.hpp"

namespace helix::sim {

static_assert(std::endian::native == std::endian::little,
              "the truth file's columns are written as the host's little-endian memory");

namespace {

constexpr const char* kSchema = "helixscan.truth/1";
constexpr std::uint64_t kBytesPerSample = 8 + 4 + 1;

std::uint32_t crc_of(const char* data, std::size_t n, std::uint32_t crc = 0) {
  uLong c = crc;
  while (n > 0) {
    const auto chunk = static_cast<uInt>(std::min<std::size_t>(n, 1u << 30));
    c = ::crc32(c, reinterpret_cast<const Bytef*>(data), chunk);
    data += chunk;
    n -= chunk;
  }
  return static_cast<std::uint32_t>(c);
}

template <class T>
std::uint32_t crc_of(const std::vector<T>& v, std::uint32_t crc) {
  return crc_of(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T), crc);
}

void write_file(const std::string& path, const std::string& name, const std::string& description,
                const std::string& source, const std::vector<SurfaceTruth>& surfaces,
                const TruthColumns& c) {
  const std::uint64_t n = c.size();
  if (c.true_range_m.size() != n || c.mixed.size() != n)
    throw Error::usage("truth file " + path, "truth columns differ in length");
  nlohmann::json surfaces_json = nlohmann::json::array();
  for (const auto& s : surfaces) surfaces_json.push_back(to_json(s));
  const std::uint32_t crc = crc_of(c.mixed, crc_of(c.surface_id, crc_of(c.true_range_m, 0)));
  const nlohmann::json header = {
      {"schema", kSchema},
      {"scene", {{"name", name}, {"description", description}, {"source", source}}},
      {"surfaces", surfaces_json},
      {"samples", n},
      {"byte_order", "little"},
      {"columns",
       {{{"name", "true_range_m"}, {"dtype", "<f8"}, {"offset_bytes", 0}},
        {{"name", "surface_id"}, {"dtype", "<i4"}, {"offset_bytes", 8 * n}},
        {{"name", "mixed"}, {"dtype", "|u1"}, {"offset_bytes", 12 * n}}}},
      {"data_bytes", kBytesPerSample * n},
      {"crc32", crc}};
  // dump() escapes control characters, so the header holds no raw newline.
  std::string line = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  line.append((8 - (line.size() + 1) % 8) % 8, ' ');
  line += '\n';
  io::write_file_atomically(path, [&](std::ostream& os) {
    os.write(line.data(), static_cast<std::streamsize>(line.size()));
    os.write(reinterpret_cast<const char*>(c.true_range_m.data()),
             static_cast<std::streamsize>(8 * n));
    os.write(reinterpret_cast<const char*>(c.surface_id.data()),
             static_cast<std::streamsize>(4 * n));
    os.write(reinterpret_cast<const char*>(c.mixed.data()), static_cast<std::streamsize>(n));
  });
}

Eigen::Vector3d opt_vec(const JsonReader& r, const char* key) {
  return r.has(key) ? r.at(key).vec3() : Eigen::Vector3d::Zero();
}
double opt_num(const JsonReader& r, const char* key) {
  return r.has(key) ? r.at(key).number(-1e9, 1e9) : 0.0;
}

SurfaceTruth read_surface(const JsonReader& r) {
  r.expect_object({"id", "name", "object", "kind", "material", "bbox_min_m", "bbox_max_m", "normal",
                   "offset_m", "center_m", "up", "width_m", "height_m", "radius_m", "axis", "file",
                   "triangles"});
  SurfaceTruth s;
  s.id = static_cast<std::int32_t>(r.at("id").number(0, std::numeric_limits<std::int32_t>::max()));
  s.name = r.at("name").text();
  s.object = r.at("object").text();
  s.kind = r.at("kind").text();
  if (s.kind != "plane" && s.kind != "disc" && s.kind != "sphere" && s.kind != "cylinder" &&
      s.kind != "mesh")
    r.at("kind").fail("expected plane, disc, sphere, cylinder or mesh");
  const auto m = r.at("material");
  m.expect_object({"name", "reflectivity", "specular"});
  s.material = m.at("name").text();
  s.reflectivity = m.at("reflectivity").number(0, 1);
  s.specular = m.at("specular").number(0, 1);
  s.bbox_min_m = r.at("bbox_min_m").vec3();
  s.bbox_max_m = r.at("bbox_max_m").vec3();
  s.normal = opt_vec(r, "normal");
  s.offset_m = opt_num(r, "offset_m");
  s.center_m = opt_vec(r, "center_m");
  s.up = opt_vec(r, "up");
  s.axis = opt_vec(r, "axis");
  s.width_m = opt_num(r, "width_m");
  s.height_m = opt_num(r, "height_m");
  s.radius_m = opt_num(r, "radius_m");
  if (r.has("file")) s.file = r.at("file").text();
  if (r.has("triangles"))
    s.triangles = static_cast<std::uint64_t>(r.at("triangles").number(0, 1e15));
  return s;
}

template <class T>
std::vector<T> column(std::span<const char> data, std::uint64_t offset, std::uint64_t n) {
  std::vector<T> v(n);
  if (n > 0) std::memcpy(v.data(), data.data() + offset, n * sizeof(T));
  return v;
}

}  // namespace

void TruthWriter::write(const std::string& path) const {
  write_file(path, scene_name_, scene_description_, scene_source_, surfaces_, columns_);
}

void write_truth(const std::string& path, const Scene& scene, const TruthColumns& samples) {
  std::vector<SurfaceTruth> surfaces;
  for (const auto& s : scene.surfaces) surfaces.push_back(surface_truth(s));
  write_file(path, scene.name, scene.description, scene.source, surfaces, samples);
}

TruthFile parse_truth(std::span<const char> bytes, const std::string& source) {
  const char* nl = static_cast<const char*>(std::memchr(bytes.data(), '\n', bytes.size()));
  if (!nl) throw Error::input(source + ": byte 0", "no header line (not a helixscan truth file)");
  const auto header_len = static_cast<std::uint64_t>(nl - bytes.data()) + 1;
  const nlohmann::json doc =
      parse_json(std::string_view(bytes.data(), header_len - 1), source, "header is ");
  const JsonReader r(doc, source);
  r.expect_object(
      {"schema", "scene", "surfaces", "samples", "byte_order", "columns", "data_bytes", "crc32"});
  if (r.at("schema").text() != kSchema)
    r.at("schema").fail(std::string("expected \"") + kSchema + "\"");
  if (r.at("byte_order").text() != "little") r.at("byte_order").fail("expected \"little\"");
  const std::uint64_t data_bytes = bytes.size() - header_len;
  const auto n = static_cast<std::uint64_t>(r.at("samples").number(0, 1e15));
  if (static_cast<double>(n) != r.at("samples").value().get<double>())
    r.at("samples").fail("expected an integer");
  if (r.at("data_bytes").number(0, 1e18) != static_cast<double>(kBytesPerSample * n) ||
      data_bytes != kBytesPerSample * n)
    throw Error::input(source + ": byte " + std::to_string(header_len),
                       "expected " + std::to_string(kBytesPerSample * n) + " data bytes for " +
                           std::to_string(n) + " samples, found " + std::to_string(data_bytes));
  const auto cols = r.at("columns");
  cols.expect_array();
  const char* names[] = {"true_range_m", "surface_id", "mixed"};
  const char* dtypes[] = {"<f8", "<i4", "|u1"};
  const std::uint64_t offsets[] = {0, 8 * n, 12 * n};
  if (cols.size() != 3) cols.fail("expected the 3 columns true_range_m, surface_id, mixed");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto c = cols.at(i);
    c.expect_object({"name", "dtype", "offset_bytes"});
    if (c.at("name").text() != names[i] || c.at("dtype").text() != dtypes[i] ||
        c.at("offset_bytes").number(0, 1e18) != static_cast<double>(offsets[i]))
      c.fail(std::string("expected {\"name\": \"") + names[i] + "\", \"dtype\": \"" + dtypes[i] +
             "\", \"offset_bytes\": " + std::to_string(offsets[i]) + "}");
  }
  const std::span<const char> data = bytes.subspan(header_len);
  const auto crc = static_cast<std::uint32_t>(r.at("crc32").number(0, 4294967295.0));
  if (crc_of(data.data(), data.size()) != crc)
    throw Error::input(source + ": byte " + std::to_string(header_len),
                       "column data fail their CRC-32");

  TruthFile t;
  const auto scene = r.at("scene");
  scene.expect_object({"name", "description", "source"});
  t.scene_name = scene.at("name").text();
  t.scene_description = scene.at("description").text();
  t.scene_source = scene.at("source").text();
  const auto surfaces = r.at("surfaces");
  surfaces.expect_array();
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    t.surfaces.push_back(read_surface(surfaces.at(i)));
    if (t.surfaces.back().id != static_cast<std::int32_t>(i))
      surfaces.at(i).at("id").fail("expected id " + std::to_string(i) +
                                   " (ids are the list order)");
  }
  t.samples.true_range_m = column<double>(data, 0, n);
  t.samples.surface_id = column<std::int32_t>(data, 8 * n, n);
  t.samples.mixed = column<std::uint8_t>(data, 12 * n, n);
  const auto surface_count = static_cast<std::int32_t>(t.surfaces.size());
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::int32_t id = t.samples.surface_id[i];
    if (id < -1 || id >= surface_count)
      throw Error::input(source + ": byte " + std::to_string(header_len + 8 * n + 4 * i),
                         "sample " + std::to_string(i) + " names surface " + std::to_string(id) +
                             ", expected -1.." + std::to_string(surface_count - 1));
  }
  return t;
}

TruthFile read_truth(const std::string& path) {
  const std::vector<char> bytes = io::read_file_bytes(path);
  return parse_truth(bytes, path);
}

}  // namespace helix::sim
