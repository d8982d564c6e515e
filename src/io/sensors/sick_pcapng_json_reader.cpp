#include "io/sensors/sick_pcapng_json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.hpp"
#include "io/file_util.hpp"
#include "io/sensors/sick_cola_frame.hpp"
#include "io/sensors/sick_scan_grid.hpp"
#include "io/sensors/sick_scan_telegram.hpp"

namespace helix::io {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// "02:02:02:02:00:..." → bytes; false at anything else.
bool parse_colon_hex(const std::string& text, std::vector<std::uint8_t>& out) {
  out.clear();
  for (std::size_t i = 0; i < text.size(); i += 3) {
    if (i + 2 > text.size() || (i + 2 < text.size() && text[i + 2] != ':')) return false;
    const int hi = hex_digit(text[i]), lo = hex_digit(text[i + 1]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(static_cast<std::uint8_t>(hi * 16 + lo));
  }
  return true;
}

}  // namespace

bool looks_like_sick_pcapng_json(std::string_view head) {
  std::size_t i = 0;
  while (i < head.size() && (head[i] == ' ' || head[i] == '\n' || head[i] == '\r' || head[i] == '\t'))
    ++i;
  if (i == head.size() || head[i] != '[') return false;
  // The first segment is small: its keys come within the first few hundred bytes.
  const std::string_view first = head.substr(i, 4096);
  for (const char* key : {"\"_source\"", "\"layers\"", "\"tcp\"", "\"tcp.payload\""})
    if (first.find(key) == std::string_view::npos) return false;
  return true;
}

Grid read_sick_pcapng_json_bytes(std::string_view bytes, const std::string& name) {
  nlohmann::json segments;
  try {
    segments = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error::input(name + ":byte " + std::to_string(e.byte),
                       std::string("not valid JSON: ") + e.what());
  }
  if (!segments.is_array())
    throw Error::input(name, "expected a JSON list of TCP segments (sick_scan_xd's export)");
  sick::FrameDecoder decoder;
  sick::ScanTelegram t;
  std::string why;
  SickScans scans;
  std::vector<std::uint8_t> payload;
  std::size_t first_segment = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const std::string where = name + ": segment " + std::to_string(k);
    const nlohmann::json* hex = nullptr;
    const auto& seg = segments[k];
    if (seg.is_object() && seg.contains("_source") && seg["_source"].is_object() &&
        seg["_source"].contains("layers") && seg["_source"]["layers"].is_object() &&
        seg["_source"]["layers"].contains("tcp") && seg["_source"]["layers"]["tcp"].is_object() &&
        seg["_source"]["layers"]["tcp"].contains("tcp.payload"))
      hex = &seg["_source"]["layers"]["tcp"]["tcp.payload"];
    if (hex == nullptr || !hex->is_string())
      throw Error::input(where, "no _source.layers.tcp[\"tcp.payload\"] string");
    if (!parse_colon_hex(hex->get<std::string>(), payload))
      throw Error::input(where, "tcp.payload is not colon-separated hex bytes");
    decoder.feed(payload);
    for (sick::FrameResult r = decoder.next(); r != sick::FrameResult::need_more;
         r = decoder.next()) {
      if (r == sick::FrameResult::bad_checksum)
        throw Error::input(where, "a CoLa-B frame with a wrong checksum");
      if (r == sick::FrameResult::too_long)
        throw Error::input(where, "a CoLa-B frame length beyond any scan telegram");
      if (r != sick::FrameResult::frame) continue;  // bytes outside frames: not CoLa-B
      if (!sick::is_scan_telegram(decoder.payload())) continue;  // requests, answers, events
      if (!sick::decode_scan_telegram(decoder.payload(), t, why)) throw Error::input(where, why);
      const sick::ScanChannel* dist = t.channel("DIST1");
      if (dist == nullptr || dist->values.empty())
        throw Error::input(where, "a scan telegram without DIST1 values");
      const sick::ScanChannel* rssi = t.channel("RSSI1");
      const std::size_t n = dist->values.size();
      if (scans.rows == 0) {
        scans.cols = n;
        scans.start_deg = dist->start_angle_deg();
        scans.step_deg = dist->step_deg();
        first_segment = k;
      } else if (n != scans.cols || dist->start_angle_deg() != scans.start_deg ||
                 dist->step_deg() != scans.step_deg) {
        throw Error::input(where, "scan geometry (n, start, step) differs from the first "
                                  "telegram's in segment " +
                                      std::to_string(first_segment) +
                                      ": an organized grid needs one geometry");
      }
      // DIST × scale + offset = mm; a raw 0 is no echo whatever the offset.
      for (std::size_t i = 0; i < n; ++i)
        scans.ranges_mm.push_back(
            dist->values[i] == 0
                ? 0u
                : static_cast<std::uint32_t>(std::max(
                      1L, std::lround(dist->values[i] * static_cast<double>(dist->scale) +
                                      dist->offset))));
      // RSSI as 16 bits: an 8-bit channel is spread over them (× 257) like the CSV's.
      const bool with_rssi = rssi != nullptr && rssi->values.size() == n;
      for (std::size_t i = 0; i < n; ++i)
        scans.rssi.push_back(!with_rssi         ? std::uint16_t{0}
                             : rssi->bits == 8 ? static_cast<std::uint16_t>(rssi->values[i] * 257u)
                                               : rssi->values[i]);
      ++scans.rows;
    }
  }
  if (decoder.pending_bytes() > 0)
    throw Error::input(name, "the capture ends inside a CoLa-B frame (" +
                                 std::to_string(decoder.pending_bytes()) + " bytes of it)");
  if (scans.rows == 0) throw Error::input(name, "no sSN LMDscandata telegram in the capture");
  return sick_scan_grid(scans);
}

Grid read_sick_pcapng_json(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_sick_pcapng_json_bytes(std::string_view(bytes.data(), bytes.size()), path);
}

}  // namespace helix::io
