#include "io/hxs/hxs_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/huge_pages.hpp"
#include "io/byte_order.hpp"
#include "io/file_util.hpp"

namespace helix::io {

namespace {

using hxs::ChunkHeader;
using hxs::ChunkKind;

std::string at_byte(const std::string& name, std::uint64_t offset) {
  return name + ":byte " + std::to_string(offset);
}

std::string hex32(std::uint32_t v) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

const char* kind_name(ChunkKind kind) {
  switch (kind) {
    case ChunkKind::samples:
      return "samples";
    case ChunkKind::gap:
      return "gap";
    case ChunkKind::end:
      return "end";
  }
  return "unknown";
}

/// Decodes magic, version, JSON and CRC; returns where the chunk area starts. Throws Error::input.
std::size_t read_file_header(const unsigned char* p, std::size_t size, const std::string& name,
                             RecordingHeader& header) {
  const auto& magic = hxs::kMagic;
  const std::size_t have = std::min(size, magic.size());
  if (!std::equal(p, p + have, magic.begin())) {
    const bool mangled = have >= 4 && std::equal(p + 1, p + 4, magic.begin() + 1);
    throw Error::input(at_byte(name, 0),
                       mangled ? "recording magic damaged (copied in text mode?): expected the "
                                 "bytes 89 48 58 53 0D 0A 1A 0A"
                               : "not a helixscan recording: expected the magic "
                                 "89 48 58 53 0D 0A 1A 0A");
  }
  if (size < hxs::kJsonOffset)
    throw Error::input(at_byte(name, size),
                       "recording header cut short: expected the 8-byte "
                       "magic, the format version and the header length "
                       "(16 bytes), the file has " +
                           std::to_string(size));
  const std::uint32_t version = le::get_u32(p + hxs::kVersionOffset);
  if (version != hxs::kFormatVersion)
    throw Error::input(at_byte(name, hxs::kVersionOffset),
                       "unsupported recording format version " + std::to_string(version) +
                           " (this helixscan reads version " + std::to_string(hxs::kFormatVersion) +
                           ")");
  const std::uint32_t json_bytes = le::get_u32(p + hxs::kJsonLengthOffset);
  if (json_bytes > hxs::kMaxHeaderJsonBytes)
    throw Error::input(at_byte(name, hxs::kJsonLengthOffset),
                       "header length " + std::to_string(json_bytes) + " exceeds the limit of " +
                           std::to_string(hxs::kMaxHeaderJsonBytes) + " bytes");
  const std::size_t crc_at = hxs::kJsonOffset + json_bytes;
  if (size < crc_at + hxs::kHeaderCrcBytes)
    throw Error::input(at_byte(name, size),
                       "recording header cut short: expected " + std::to_string(json_bytes) +
                           " bytes of header JSON at byte 16 and a CRC-32 at byte " +
                           std::to_string(crc_at) + ", the file has " + std::to_string(size) +
                           " bytes");
  const std::uint32_t stored = le::get_u32(p + crc_at);
  const std::uint32_t computed = hxs::crc32(0, p, crc_at);
  if (stored != computed)
    throw Error::input(at_byte(name, crc_at), "recording header damaged: CRC-32 " + hex32(stored) +
                                                  " stored, " + hex32(computed) + " computed");
  const auto* json_begin = reinterpret_cast<const char*>(p + hxs::kJsonOffset);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_begin, json_begin + json_bytes);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error::input(at_byte(name, hxs::kJsonOffset + (e.byte > 0 ? e.byte - 1 : 0)),
                       std::string("recording header is not valid JSON: ") + e.what());
  }
  header = hxs::header_from_json(j, at_byte(name, hxs::kJsonOffset));
  header.format_version = version;
  return crc_at + hxs::kHeaderCrcBytes;
}

/// Walks the chunk area, collecting what checks and reporting what does not.
class ChunkScanner {
 public:
  ChunkScanner(const unsigned char* p, std::size_t size, RecordingContents& out)
      : p_(p), size_(size), out_(out), report_(out.recovery) {}

  void run(std::size_t pos) {
    report_.good_end_offset = pos;
    while (pos < size_) {
      const std::size_t left = size_ - pos;
      if (left < hxs::kChunkHeaderBytes && is_sync_prefix(pos)) {
        cut_short(pos, "chunk header cut short: " + std::to_string(left) + " of " +
                           std::to_string(hxs::kChunkHeaderBytes) + " bytes present");
        return;
      }
      ChunkHeader h;
      const auto check = left < hxs::kChunkHeaderBytes ? hxs::HeaderCheck::bad_sync
                                                       : hxs::decode_chunk_header(p_ + pos, h);
      if (check != hxs::HeaderCheck::ok) {
        pos = resync(pos, check == hxs::HeaderCheck::bad_sync ? "no chunk sync word"
                                                              : "chunk header CRC mismatch");
        continue;
      }
      if (h.payload_bytes > left - hxs::kChunkHeaderBytes) {
        report_.cut_chunk_samples = h.sample_count;
        cut_short(pos, std::string(kind_name(h.kind)) +
                           " chunk cut short: " + std::to_string(left) + " of " +
                           std::to_string(hxs::kChunkHeaderBytes + h.payload_bytes) +
                           " bytes present");
        return;
      }
      const std::size_t next = pos + hxs::kChunkHeaderBytes + h.payload_bytes;
      if (!take(pos, h)) {
        pos = next;
        continue;
      }
      report_.complete_chunks += 1;
      report_.good_end_offset = next;
      pos = next;
      if (h.kind == ChunkKind::end) {
        // The writer ends here; anything after it was not written by a clean close.
        if (pos < size_) damage(pos, size_ - pos, "data after the end chunk", std::nullopt);
        return;
      }
    }
  }

 private:
  bool is_sync_prefix(std::size_t pos) const {
    const std::size_t n = std::min(size_ - pos, hxs::kSync.size());
    return std::equal(p_ + pos, p_ + pos + n, hxs::kSync.begin());
  }

  void cut_short(std::size_t pos, std::string reason) {
    report_.trailing_offset = pos;
    report_.trailing_bytes = size_ - pos;
    report_.trailing_reason = std::move(reason);
  }

  void damage(std::size_t pos, std::size_t bytes, std::string reason,
              std::optional<std::uint64_t> lost) {
    report_.damaged.push_back({pos, bytes, std::move(reason), lost});
  }

  /// A header that does not check: skip to the next sync word whose header checks (or that starts
  /// a header cut short by the end of the file), so later chunks are still recovered.
  std::size_t resync(std::size_t pos, const std::string& why) {
    std::size_t q = pos + 1;
    for (; q < size_; ++q) {
      const auto* hit = std::search(p_ + q, p_ + size_, hxs::kSync.begin(), hxs::kSync.end());
      q = static_cast<std::size_t>(hit - p_);
      if (q >= size_) break;
      ChunkHeader h;
      if (size_ - q < hxs::kChunkHeaderBytes ||
          hxs::decode_chunk_header(p_ + q, h) == hxs::HeaderCheck::ok)
        break;
    }
    q = std::min(q, size_);
    std::optional<std::uint64_t> lost;
    ChunkHeader h;
    if (expected_ && size_ - q >= hxs::kChunkHeaderBytes &&
        hxs::decode_chunk_header(p_ + q, h) == hxs::HeaderCheck::ok && h.first_index >= *expected_)
      lost = h.first_index - *expected_;
    damage(pos, q - pos,
           why + (q == size_ ? "; no later chunk found" : "; skipped to the next chunk"), lost);
    return q;
  }

  /// Checks the payload and order; appends samples or a gap. False when the chunk was skipped.
  bool take(std::size_t pos, const ChunkHeader& h) {
    const std::size_t length = hxs::kChunkHeaderBytes + h.payload_bytes;
    const unsigned char* payload = p_ + pos + hxs::kChunkHeaderBytes;
    const std::optional<std::uint64_t> announced =
        h.kind == ChunkKind::samples ? std::optional<std::uint64_t>(h.sample_count) : std::nullopt;
    std::uint32_t expected_bytes = 0;
    if (!hxs::expected_payload_bytes(h.kind, h.sample_count, expected_bytes) ||
        expected_bytes != h.payload_bytes) {
      damage(pos, length,
             "unknown chunk kind " + std::to_string(static_cast<unsigned>(h.kind)) +
                 " or payload size " + std::to_string(h.payload_bytes) + " not matching it",
             std::nullopt);
      return false;
    }
    if (!hxs::chunk_crc_matches(p_ + pos, payload, h.payload_bytes, h.chunk_crc)) {
      // The expected index stays put: the next chunk's jump counts these samples as missing.
      damage(pos, length,
             std::string(kind_name(h.kind)) + " chunk at stream index " +
                 std::to_string(h.first_index) + ": CRC-32 mismatch (payload damaged)",
             announced);
      return false;
    }
    if (expected_ && h.first_index < *expected_) {
      damage(pos, length,
             "chunk out of stream order: first index " + std::to_string(h.first_index) +
                 ", expected at least " + std::to_string(*expected_),
             std::nullopt);
      return false;
    }
    if (expected_) report_.missing_samples += h.first_index - *expected_;
    std::uint64_t count = h.sample_count;
    if (h.kind == ChunkKind::samples) {
      append_samples(h, payload);
    } else if (h.kind == ChunkKind::gap) {
      count = le::get_u64(payload);
      out_.gaps.push_back({h.first_index, count});
      out_.gap_chunks += 1;
    } else {
      out_.end = hxs::decode_end_totals(payload);
      report_.clean_close = true;
    }
    // A hostile count may wrap the index; saturate so the order check stays meaningful.
    const std::uint64_t end = h.first_index + count;
    expected_ = end < h.first_index ? UINT64_MAX : end;
    return true;
  }

  void append_samples(const ChunkHeader& h, const unsigned char* payload) {
    const std::size_t offset = out_.samples.size();
    for (std::uint32_t i = 0; i < h.sample_count; ++i)
      out_.samples.push_back(hxs::decode_sample(payload + i * hxs::kSampleRecordBytes));
    auto& runs = out_.runs;
    if (!runs.empty() && runs.back().first_index + runs.back().count == h.first_index)
      runs.back().count += h.sample_count;
    else
      runs.push_back({h.first_index, offset, h.sample_count});
    out_.sample_chunks += 1;
  }

  const unsigned char* p_;
  std::size_t size_;
  RecordingContents& out_;
  RecoveryReport& report_;
  std::optional<std::uint64_t> expected_;
};

}  // namespace

std::uint64_t RecordingContents::lost_samples() const {
  std::uint64_t n = 0;
  for (const Gap& g : gaps) n += g.count;
  return n;
}

RecordingContents read_recording_bytes(std::span<const std::byte> bytes, const std::string& name) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  RecordingContents out;
  const std::size_t start = read_file_header(p, bytes.size(), name, out.header);
  out.recovery.file_bytes = bytes.size();
  out.recovery.header_bytes = start;
  // Bounded by the input: at most one Sample per 40 bytes present.
  out.samples.reserve((bytes.size() - start) / hxs::kSampleRecordBytes);
  advise_huge_pages(out.samples.data(), out.samples.capacity() * sizeof(Sample));
  ChunkScanner(p, bytes.size(), out).run(start);
  if (out.end) {
    const hxs::EndTotals read{out.samples.size(), out.sample_chunks, out.gap_chunks,
                              out.lost_samples(), out.end->next_index};
    out.recovery.end_totals_match = read == *out.end;
  }
  return out;
}

RecordingContents read_recording(const std::string& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return read_recording_bytes(std::as_bytes(std::span(bytes)), path);
}

}  // namespace helix::io
