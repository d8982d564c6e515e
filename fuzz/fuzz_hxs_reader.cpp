/// libFuzzer target for the .hxs reader: no crash, hang or unbounded allocation on any input, and
/// the recovery report always describes the bytes it was given.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/error.hpp"
#include "io/byte_order.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace {

using namespace helix::io;

void require(bool ok) {
  if (!ok) __builtin_trap();
}

/// Recomputes every CRC the bytes appear to carry, so mutations reach the JSON header and the
/// chunk logic behind the checksums instead of stopping at them.
void repair_crcs(std::vector<unsigned char>& b) {
  if (b.size() < hxs::kJsonOffset) return;
  const std::uint64_t json = le::get_u32(b.data() + hxs::kJsonLengthOffset);
  std::size_t pos = hxs::kJsonOffset + json;
  if (pos + hxs::kHeaderCrcBytes > b.size()) return;
  le::put_u32(b.data() + pos, hxs::crc32(0, b.data(), pos));
  pos += hxs::kHeaderCrcBytes;
  while (pos + hxs::kChunkHeaderBytes <= b.size()) {
    unsigned char* h = b.data() + pos;
    if (h[0] != 'H' || h[1] != 'X' || h[2] != 'C' || h[3] != 'K') {
      ++pos;
      continue;
    }
    const std::uint32_t payload = le::get_u32(h + 8);
    const bool whole = payload <= b.size() - pos - hxs::kChunkHeaderBytes;
    if (whole) {
      const std::uint32_t crc = hxs::crc32(0, h, hxs::kChunkCrcOffset);
      le::put_u32(h + hxs::kChunkCrcOffset, hxs::crc32(crc, h + hxs::kChunkHeaderBytes, payload));
    }
    le::put_u32(h + hxs::kHeaderCrcOffset, hxs::crc32(0, h, hxs::kHeaderCrcOffset));
    if (!whole) return;
    pos += hxs::kChunkHeaderBytes + payload;
  }
}

void read_and_check(std::span<const unsigned char> bytes) {
  try {
    const RecordingContents r = read_recording_bytes(std::as_bytes(bytes), "fuzz.hxs");
    const RecoveryReport& rep = r.recovery;
    require(rep.file_bytes == bytes.size());
    require(rep.header_bytes <= rep.good_end_offset && rep.good_end_offset <= rep.file_bytes);
    std::size_t in_runs = 0;
    for (const SampleRun& run : r.runs) {
      require(run.offset == in_runs && run.count > 0);
      in_runs += run.count;
    }
    require(in_runs == r.samples.size());
    std::uint64_t last = rep.header_bytes;
    for (const DamagedRegion& d : rep.damaged) {
      require(d.offset >= last && d.bytes > 0 && d.offset + d.bytes <= rep.file_bytes);
      last = d.offset + d.bytes;
    }
    if (rep.trailing_bytes > 0) require(rep.trailing_offset + rep.trailing_bytes == rep.file_bytes);
    require(r.samples.size() * hxs::kSampleRecordBytes <= bytes.size());
  } catch (const helix::Error& e) {
    require(e.kind() == helix::ErrorKind::input);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_and_check({data, size});
  std::vector<unsigned char> repaired(data, data + size);
  repair_crcs(repaired);
  read_and_check(repaired);
  return 0;
}
