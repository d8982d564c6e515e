#pragma once
/// Reader of .hxs recordings that recovers every complete chunk of a damaged or cut-short file.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/sample.hpp"
#include "io/hxs/hxs_format.hpp"

namespace helix::io {

/// A run of samples known to be lost at acquisition (a gap chunk).
struct Gap {
  std::uint64_t first_index = 0;
  std::uint64_t count = 0;
  friend bool operator==(const Gap&, const Gap&) = default;
};

/// samples[offset .. offset+count) carry the consecutive stream indices first_index, first_index+1,
/// ...
struct SampleRun {
  std::uint64_t first_index = 0;
  std::size_t offset = 0;
  std::size_t count = 0;
  friend bool operator==(const SampleRun&, const SampleRun&) = default;
};

/// Bytes of the chunk area that could not be read, and why.
struct DamagedRegion {
  std::uint64_t offset = 0;  ///< byte offset in the file where the damage starts
  std::uint64_t bytes = 0;   ///< bytes skipped
  std::string reason;        ///< "chunk CRC mismatch", "bad sync word", ...
  /// Samples lost with it when known: the count of a chunk whose header checked, or the jump in
  /// stream index across a region whose header did not.
  std::optional<std::uint64_t> samples_lost;
};

/// What was recovered from a recording and what was lost, byte-exact.
struct RecoveryReport {
  std::uint64_t file_bytes = 0;
  std::uint64_t header_bytes = 0;     ///< the chunk area starts here
  std::uint64_t complete_chunks = 0;  ///< chunks read whole with both CRCs matching (end included)
  std::uint64_t good_end_offset = 0;  ///< end of the last complete chunk (header_bytes if none)
  bool clean_close = false;           ///< the end chunk was read
  bool end_totals_match = false;      ///< and its totals equal what was read
  std::uint64_t trailing_offset = 0;  ///< start of a chunk cut short by the end of the file
  std::uint64_t trailing_bytes = 0;   ///< its bytes present, all lost (0: the file ends cleanly)
  /// Samples the cut chunk's header announced, when that header is whole and its CRC matches.
  std::optional<std::uint64_t> cut_chunk_samples;
  std::string trailing_reason;
  std::vector<DamagedRegion> damaged;  ///< skipped regions in the middle, in file order
  /// Stream indices between the first and the last read that are neither a sample nor in a gap.
  std::uint64_t missing_samples = 0;

  /// Clean close, totals match, nothing damaged or cut.
  bool intact() const {
    return clean_close && end_totals_match && damaged.empty() && trailing_bytes == 0;
  }
};

struct RecordingContents {
  RecordingHeader header;
  std::vector<Sample> samples;  ///< in stream order
  std::vector<SampleRun> runs;  ///< stream indices of `samples`, contiguous runs
  std::vector<Gap> gaps;
  std::uint64_t sample_chunks = 0;
  std::uint64_t gap_chunks = 0;
  std::optional<hxs::EndTotals> end;  ///< the end chunk's totals, when present
  RecoveryReport recovery;

  std::uint64_t lost_samples() const;
};

/// Reads a whole recording. Error::input naming the file (and byte offset) when it cannot be
/// opened, lacks the magic, has a cut or damaged header or an unsupported version. Damage in the
/// chunk area never throws: it is reported in `recovery`.
RecordingContents read_recording(const std::string& path);
/// The same on bytes in memory; `name` is used in messages.
RecordingContents read_recording_bytes(std::span<const std::byte> bytes, const std::string& name);

}  // namespace helix::io
