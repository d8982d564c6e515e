#pragma once
/// What a replay plays: the samples of a recording or of thesis text in stream order, with the
/// samples lost before each (gap records, and damaged regions of a recording), loaded once.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/acquisition_params.hpp"
#include "core/rig_profile.hpp"
#include "core/sample.hpp"

namespace helix::replay {

/// `lost` samples were lost immediately before samples[ordinal] (ordinal == size: at the end).
struct Loss {
  std::size_t ordinal = 0;
  std::uint64_t lost = 0;
  /// Of `lost`, the samples the file itself lost (damaged or cut chunks); the rest are the
  /// recording's gap records (lost by the device that recorded it).
  std::uint64_t damaged = 0;
  friend bool operator==(const Loss&, const Loss&) = default;
};

struct ReplaySource {
  std::string path;
  std::string format;                         ///< "hxs" or "thesis-text"
  RigProfile rig;                             ///< the recording's, or the one given
  std::optional<AcquisitionParams> recorded;  ///< the recording's parameters (.hxs only)
  std::vector<Sample> samples;                ///< in stream order
  std::vector<Loss> losses;                   ///< in order of ordinal, one per ordinal at most
  /// The samples carry their own times (strictly increasing somewhere); otherwise the replay
  /// times them at the configured sample rate, as the interface would have.
  bool timed = false;
  bool has_temperature = false;
};

/// Reads `path`, recognised by content. `rig` replaces the recording's profile and is the profile
/// for thesis text (default: the built-in one). Error::input naming the file (and line or byte)
/// for anything that is not a readable recording or thesis text. Damaged chunks of a recording
/// do not throw: the samples they held are replayed as lost.
ReplaySource load_replay_source(const std::string& path, const std::optional<RigProfile>& rig = {});

}  // namespace helix::replay
