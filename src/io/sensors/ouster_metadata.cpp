// Ouster sensor metadata JSON → OusterMetadata (the legacy / FW 2.x flat layout).

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/sensors/ouster_reader.hpp"

namespace helix::io {

namespace {

constexpr std::size_t kMaxPixels = 256;
constexpr std::size_t kMaxColumns = 16384;
constexpr std::size_t kMaxColumnsPerPacket = 128;

using nlohmann::json;

const json& member(const json& obj, const char* key, const std::string& name,
                   const std::string& path) {
  if (!obj.is_object() || !obj.contains(key))
    throw Error::input(name, "metadata has no key '" + path + key + "'");
  return obj.at(key);
}

double number(const json& v, const std::string& name, const std::string& key) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw Error::input(name, "metadata key '" + key + "' must be a finite number");
  return v.get<double>();
}

std::size_t count(const json& obj, const char* key, std::size_t max, const std::string& name,
                  const std::string& path) {
  const json& v = member(obj, key, name, path);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 1 ||
      v.get<std::int64_t>() > static_cast<std::int64_t>(max))
    throw Error::input(
        name, "metadata key '" + path + key + "' must be an integer in 1.." + std::to_string(max));
  return static_cast<std::size_t>(v.get<std::int64_t>());
}

std::vector<double> numbers(const json& obj, const char* key, std::size_t n,
                            const std::string& name) {
  const json& v = member(obj, key, name, "");
  if (!v.is_array() || v.size() != n)
    throw Error::input(name, std::string("metadata key '") + key + "' must be a list of " +
                                 std::to_string(n) + " numbers");
  std::vector<double> out;
  out.reserve(n);
  for (const json& e : v) out.push_back(number(e, name, key));
  return out;
}

}  // namespace

std::size_t OusterMetadata::packet_bytes() const {
  return columns_per_packet * (16 + 12 * pixels_per_column + 4);
}

OusterMetadata parse_ouster_metadata(std::string_view text, const std::string& name) {
  const json j = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    throw Error::input(name, "not a JSON object (expected Ouster sensor metadata)");
  OusterMetadata m;
  const json& format = member(j, "data_format", name, "");
  m.pixels_per_column = count(format, "pixels_per_column", kMaxPixels, name, "data_format.");
  m.columns_per_frame = count(format, "columns_per_frame", kMaxColumns, name, "data_format.");
  m.columns_per_packet =
      count(format, "columns_per_packet", kMaxColumnsPerPacket, name, "data_format.");
  const json& shifts = member(format, "pixel_shift_by_row", name, "data_format.");
  if (!shifts.is_array() || shifts.size() != m.pixels_per_column)
    throw Error::input(name, "metadata key 'data_format.pixel_shift_by_row' must be a list of " +
                                 std::to_string(m.pixels_per_column) + " integers");
  const auto w = static_cast<std::int64_t>(m.columns_per_frame);
  for (const json& s : shifts) {
    if (!s.is_number_integer() || s.get<std::int64_t>() <= -w || s.get<std::int64_t>() >= w)
      throw Error::input(name,
                         "metadata key 'data_format.pixel_shift_by_row' holds a value that "
                         "is not an integer in (-columns_per_frame, columns_per_frame)");
    m.pixel_shift_by_row.push_back(static_cast<int>(s.get<std::int64_t>()));
  }
  m.beam_altitude_deg = numbers(j, "beam_altitude_angles", m.pixels_per_column, name);
  m.beam_azimuth_deg = numbers(j, "beam_azimuth_angles", m.pixels_per_column, name);
  for (std::size_t u = 0; u < m.pixels_per_column; ++u) {
    if (std::abs(m.beam_altitude_deg[u]) > 90.0 || std::abs(m.beam_azimuth_deg[u]) > 180.0)
      throw Error::input(name, "metadata beam " + std::to_string(u) +
                                   " has an angle outside altitude ±90° / azimuth ±180°");
  }
  m.lidar_origin_to_beam_origin_mm = number(member(j, "lidar_origin_to_beam_origin_mm", name, ""),
                                            name, "lidar_origin_to_beam_origin_mm");
  const std::vector<double> t = numbers(j, "lidar_to_sensor_transform", 16, name);
  std::copy(t.begin(), t.end(), m.lidar_to_sensor_transform.begin());
  return m;
}

OusterMetadata read_ouster_metadata(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return parse_ouster_metadata(std::string_view(bytes.data(), bytes.size()), path);
}

}  // namespace helix::io
