#pragma once
/// A raw scan from any format helixscan reads samples from — a `.hxs` recording or the thesis'
/// acquisition text — recognised by content, with the rig profile that goes with it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"
#include "io/format_detect.hpp"
#include "io/hxs/hxs_reader.hpp"

namespace helix::io {

struct RawScan {
  std::string path;
  FileFormat format = FileFormat::unknown;
  RigProfile rig;                                  ///< the recording's, or the one given
  std::optional<AcquisitionParams> acquisition;    ///< known for recordings only
  std::vector<Sample> samples;                     ///< in acquisition order
  bool has_temperature = false;                    ///< the samples carry a measured temperature
  std::uint64_t gaps = 0;                          ///< gap records (recordings)
  std::uint64_t lost_samples = 0;                  ///< samples recorded as lost (recordings)
  std::uint64_t unrecovered_samples = 0;           ///< lost to damage or a cut (recordings)
  /// What the .hxs reader recovered and lost (recordings only): damaged regions, a cut end,
  /// whether the file was closed cleanly.
  std::optional<RecoveryReport> recovery;
};

/// "hxs" or "thesis-text": the report's input.format.
std::string raw_format_name(FileFormat format);

/// Reads a raw scan. `rig_override` replaces the recording's profile and is the profile for thesis
/// text (default: the built-in one). Error::input naming the file for anything that is not a raw
/// scan (a PLY, an unknown format) or is malformed.
RawScan load_raw_scan(const std::string& path, const std::optional<RigProfile>& rig_override = {});

}  // namespace helix::io
