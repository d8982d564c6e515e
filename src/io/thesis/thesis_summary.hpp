#pragma once
/// The thesis' acquisition text described as JSON: its layout, value ranges and the jump check
/// of Eq. 3.20 (with the default rig's 6152 counts a turn).

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "io/thesis/thesis_text.hpp"

namespace helix::io {

/// What `helixscan inspect --json` prints for thesis text read from `path` (and the web API can
/// serve): columns, line counts, range/E2/amplitude extents, tours and jumps.
nlohmann::json thesis_text_summary(const ThesisText& text, const std::string& path);

}  // namespace helix::io
