#pragma once
/// A recording described as JSON: header, chunk and sample counts, and the recovery report.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "io/hxs/hxs_reader.hpp"

namespace helix::io {

/// What `helixscan inspect --json` prints for a recording (and the web API can serve).
nlohmann::json recording_summary(const RecordingContents& r, const std::string& path);

nlohmann::json to_json(const RecoveryReport& report);

}  // namespace helix::io
