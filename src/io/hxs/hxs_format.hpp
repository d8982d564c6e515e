#pragma once
/// The helixscan recording format (.hxs): constants, header, chunk and sample codecs
/// (docs/formats.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"

namespace helix::io {

/// What the recording says about the device it came from.
struct DeviceInfo {
  std::string name;                               ///< "sim:flat-board", "replay:scan.hxs", ...
  std::map<std::string, std::string> properties;  ///< driver facts: serial, calibration file, seed
  friend bool operator==(const DeviceInfo&, const DeviceInfo&) = default;
};

/// Everything a recording holds before its first chunk (SPEC §2.4 "Recorder").
struct RecordingHeader {
  std::uint32_t format_version = 0;  ///< filled by the writer and the reader; ignored on write
  std::string software = "helixscan 0.1.0";
  std::string start_time_utc;  ///< ISO 8601, e.g. "2024-05-01T10:00:00Z"; may be empty
  DeviceInfo device;
  RigProfile rig;
  AcquisitionParams acquisition;
};

namespace hxs {

/// PNG-style magic: a high byte, the name, CR LF, ^Z, LF, so 7-bit or text-mode copies are caught.
inline constexpr std::array<unsigned char, 8> kMagic = {0x89, 'H',  'X',  'S',
                                                        '\r', '\n', 0x1a, '\n'};
inline constexpr std::uint32_t kFormatVersion = 1;

// File header: magic (8), u32 version, u32 JSON length, JSON, u32 CRC-32 of all before it.
inline constexpr std::size_t kVersionOffset = 8;
inline constexpr std::size_t kJsonLengthOffset = 12;
inline constexpr std::size_t kJsonOffset = 16;
inline constexpr std::size_t kHeaderCrcBytes = 4;
inline constexpr std::uint32_t kMaxHeaderJsonBytes = 1u << 20;

// Chunk header, 32 bytes; see ChunkHeader for the fields.
inline constexpr std::array<unsigned char, 4> kSync = {'H', 'X', 'C', 'K'};
inline constexpr std::size_t kChunkHeaderBytes = 32;
inline constexpr std::size_t kChunkCrcOffset = 24;   ///< CRC of header bytes 0..23 + payload
inline constexpr std::size_t kHeaderCrcOffset = 28;  ///< CRC of header bytes 0..27

inline constexpr std::size_t kSampleRecordBytes = 40;
inline constexpr std::uint32_t kMaxChunkSamples = 65536;
inline constexpr std::size_t kGapPayloadBytes = 8;   ///< u64 lost sample count
inline constexpr std::size_t kEndPayloadBytes = 40;  ///< EndTotals, five u64

enum class ChunkKind : std::uint16_t { samples = 1, gap = 2, end = 3 };

/// The decoded fixed part of a chunk.
struct ChunkHeader {
  ChunkKind kind = ChunkKind::samples;
  std::uint16_t flags = 0;  ///< reserved, written 0, ignored on read
  std::uint32_t payload_bytes = 0;
  std::uint32_t sample_count = 0;  ///< samples in this chunk (0 for gap and end)
  std::uint64_t first_index = 0;   ///< stream index of the first sample (gap: first lost one)
  std::uint32_t chunk_crc = 0;     ///< CRC-32 of header bytes 0..23 followed by the payload
};

/// Totals of a cleanly closed recording (payload of the end chunk).
struct EndTotals {
  std::uint64_t samples = 0;
  std::uint64_t sample_chunks = 0;
  std::uint64_t gaps = 0;
  std::uint64_t lost_samples = 0;
  std::uint64_t next_index = 0;  ///< stream index after the last sample or gap
  friend bool operator==(const EndTotals&, const EndTotals&) = default;
};

/// zlib CRC-32, continuing from `crc` (start with 0).
std::uint32_t crc32(std::uint32_t crc, const unsigned char* data, std::size_t size);

/// The payload size a kind requires for `sample_count`; false for an unknown kind.
bool expected_payload_bytes(ChunkKind kind, std::uint32_t sample_count, std::uint32_t& bytes);

/// Writes the 32 header bytes, including the header CRC. `h.chunk_crc` must already be set.
void encode_chunk_header(const ChunkHeader& h, unsigned char* out);
/// Fills `h.chunk_crc` from the header fields and the payload.
void seal_chunk(ChunkHeader& h, const unsigned char* payload);

enum class HeaderCheck { ok, bad_sync, bad_crc };
/// Decodes 32 header bytes; ok only when the sync word and the header CRC match.
HeaderCheck decode_chunk_header(const unsigned char* in, ChunkHeader& h);
/// True when the chunk CRC over header bytes 0..23 and the payload matches `h.chunk_crc`.
bool chunk_crc_matches(const unsigned char* header, const unsigned char* payload,
                       std::uint32_t payload_bytes, std::uint32_t chunk_crc);

/// One Sample as a 40-byte little-endian record, every field, no padding.
void encode_sample(const Sample& s, unsigned char* out);
Sample decode_sample(const unsigned char* in);

void encode_end_totals(const EndTotals& t, unsigned char* out);
EndTotals decode_end_totals(const unsigned char* in);

/// The header JSON (UTF-8) of a recording: rig profile, acquisition parameters, device.
nlohmann::json header_to_json(const RecordingHeader& h);
/// Throws Error::input naming `where` when a key is missing, mistyped or out of range.
RecordingHeader header_from_json(const nlohmann::json& j, const std::string& where);
/// The whole file header: magic, version, JSON length, JSON, CRC.
std::vector<unsigned char> encode_file_header(const RecordingHeader& h);

}  // namespace hxs
}  // namespace helix::io
