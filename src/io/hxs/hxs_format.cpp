#include "io/hxs/hxs_format.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/byte_order.hpp"

namespace helix::io::hxs {

namespace {

constexpr const char* kFormatName = "helixscan.recording";

void encode_fields(const ChunkHeader& h, unsigned char* out) {
  std::copy(kSync.begin(), kSync.end(), out);
  le::put_u16(out + 4, static_cast<std::uint16_t>(h.kind));
  le::put_u16(out + 6, h.flags);
  le::put_u32(out + 8, h.payload_bytes);
  le::put_u32(out + 12, h.sample_count);
  le::put_u64(out + 16, h.first_index);
}

}  // namespace

std::uint32_t crc32(std::uint32_t crc, const unsigned char* data, std::size_t size) {
  // zlib takes uInt lengths; feed it in pieces so any size is covered.
  uLong c = crc;
  while (size > 0) {
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, std::numeric_limits<uInt>::max()));
    c = ::crc32(c, data, n);
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(c);
}

bool expected_payload_bytes(ChunkKind kind, std::uint32_t sample_count, std::uint32_t& bytes) {
  switch (kind) {
    case ChunkKind::samples:
      if (sample_count == 0 || sample_count > kMaxChunkSamples) return false;
      bytes = sample_count * static_cast<std::uint32_t>(kSampleRecordBytes);
      return true;
    case ChunkKind::gap:
      bytes = kGapPayloadBytes;
      return sample_count == 0;
    case ChunkKind::end:
      bytes = kEndPayloadBytes;
      return sample_count == 0;
  }
  return false;
}

void encode_chunk_header(const ChunkHeader& h, unsigned char* out) {
  encode_fields(h, out);
  le::put_u32(out + kChunkCrcOffset, h.chunk_crc);
  le::put_u32(out + kHeaderCrcOffset, crc32(0, out, kHeaderCrcOffset));
}

void seal_chunk(ChunkHeader& h, const unsigned char* payload) {
  unsigned char fields[kChunkCrcOffset];
  encode_fields(h, fields);
  h.chunk_crc = crc32(crc32(0, fields, sizeof fields), payload, h.payload_bytes);
}

HeaderCheck decode_chunk_header(const unsigned char* in, ChunkHeader& h) {
  if (!std::equal(kSync.begin(), kSync.end(), in)) return HeaderCheck::bad_sync;
  if (crc32(0, in, kHeaderCrcOffset) != le::get_u32(in + kHeaderCrcOffset))
    return HeaderCheck::bad_crc;
  h.kind = static_cast<ChunkKind>(le::get_u16(in + 4));
  h.flags = le::get_u16(in + 6);
  h.payload_bytes = le::get_u32(in + 8);
  h.sample_count = le::get_u32(in + 12);
  h.first_index = le::get_u64(in + 16);
  h.chunk_crc = le::get_u32(in + kChunkCrcOffset);
  return HeaderCheck::ok;
}

bool chunk_crc_matches(const unsigned char* header, const unsigned char* payload,
                       std::uint32_t payload_bytes, std::uint32_t chunk_crc) {
  return crc32(crc32(0, header, kChunkCrcOffset), payload, payload_bytes) == chunk_crc;
}

void encode_sample(const Sample& s, unsigned char* out) {
  le::put_f64(out + 0, s.range_m);
  le::put_f64(out + 8, s.e2_deg);
  le::put_u64(out + 16, static_cast<std::uint64_t>(s.time_ns));
  le::put_u32(out + 24, s.raw_e1);
  le::put_u32(out + 28, s.raw_e2);
  le::put_f32(out + 32, s.temperature_c);
  out[36] = s.amplitude;
  out[37] = s.ambient;
  le::put_u16(out + 38, s.status);
}

Sample decode_sample(const unsigned char* in) {
  Sample s;
  s.range_m = le::get_f64(in + 0);
  s.e2_deg = le::get_f64(in + 8);
  s.time_ns = static_cast<std::int64_t>(le::get_u64(in + 16));
  s.raw_e1 = le::get_u32(in + 24);
  s.raw_e2 = le::get_u32(in + 28);
  s.temperature_c = le::get_f32(in + 32);
  s.amplitude = in[36];
  s.ambient = in[37];
  s.status = le::get_u16(in + 38);
  return s;
}

void encode_end_totals(const EndTotals& t, unsigned char* out) {
  le::put_u64(out + 0, t.samples);
  le::put_u64(out + 8, t.sample_chunks);
  le::put_u64(out + 16, t.gaps);
  le::put_u64(out + 24, t.lost_samples);
  le::put_u64(out + 32, t.next_index);
}

EndTotals decode_end_totals(const unsigned char* in) {
  return {le::get_u64(in + 0), le::get_u64(in + 8), le::get_u64(in + 16), le::get_u64(in + 24),
          le::get_u64(in + 32)};
}

nlohmann::json header_to_json(const RecordingHeader& h) {
  return {{"format", kFormatName},
          {"software", h.software},
          {"start_time_utc", h.start_time_utc},
          {"device", {{"name", h.device.name}, {"properties", h.device.properties}}},
          {"rig_profile", to_json(h.rig)},
          {"acquisition", to_json(h.acquisition)}};
}

RecordingHeader header_from_json(const nlohmann::json& j, const std::string& where) {
  auto fail = [&](const std::string& what) -> RecordingHeader { throw Error::input(where, what); };
  if (!j.is_object()) return fail("header JSON must be an object");
  if (j.value("format", std::string()) != kFormatName)
    return fail(std::string("header key 'format' must be \"") + kFormatName + "\"");
  RecordingHeader h;
  try {
    // Unknown top-level keys are tolerated: a later minor addition stays readable
    // (docs/formats.md).
    h.software = j.value("software", std::string());
    h.start_time_utc = j.value("start_time_utc", std::string());
    const nlohmann::json& device = j.at("device");
    h.device.name = device.at("name").get<std::string>();
    if (device.contains("properties"))
      h.device.properties = device.at("properties").get<std::map<std::string, std::string>>();
    h.rig = rig_profile_from_json(j.at("rig_profile"), where + ", header 'rig_profile'");
    h.acquisition = acquisition_params_from_json(
        j.at("acquisition"), where + ", header 'acquisition'", ErrorKind::input);
  } catch (const nlohmann::json::exception& e) {
    return fail(std::string("header JSON: ") + e.what());
  }
  return h;
}

std::vector<unsigned char> encode_file_header(const RecordingHeader& h) {
  // Invalid UTF-8 in a device name must not stop a recording: replace it rather than throw.
  const std::string json =
      header_to_json(h).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (json.size() > kMaxHeaderJsonBytes)
    throw Error::usage("recording header",
                       "header JSON exceeds " + std::to_string(kMaxHeaderJsonBytes) + " bytes");
  std::vector<unsigned char> out(kJsonOffset + json.size() + kHeaderCrcBytes);
  std::copy(kMagic.begin(), kMagic.end(), out.begin());
  le::put_u32(out.data() + kVersionOffset, kFormatVersion);
  le::put_u32(out.data() + kJsonLengthOffset, static_cast<std::uint32_t>(json.size()));
  std::copy(json.begin(), json.end(), out.begin() + kJsonOffset);
  const std::size_t crc_at = kJsonOffset + json.size();
  le::put_u32(out.data() + crc_at, crc32(0, out.data(), crc_at));
  return out;
}

}  // namespace helix::io::hxs
