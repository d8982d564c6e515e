#pragma once
/// sick_scan_xd's `.pcapng.json` export of a CoLa-B conversation with a SICK 2D scanner (a JSON
/// list of TCP segments whose `tcp.payload` is colon-separated hex, both directions) → the scans
/// of its `sSN LMDscandata` telegrams, as the same organized grid as read_sick_csv: one row per
/// telegram, one column per beam of DIST1 (RSSI1 for the amplitude).

#include <string>
#include <string_view>

#include "core/grid.hpp"

namespace helix::io {

/// Requests, answers and other event telegrams are passed over. Throws Error::input naming the
/// file (and the segment) for text that is not such a list, hex that is not, a frame with a
/// wrong checksum, a telegram that does not decode or lacks DIST1, telegrams of differing
/// geometry, or none at all.
Grid read_sick_pcapng_json(const std::string& path);
Grid read_sick_pcapng_json_bytes(std::string_view bytes, const std::string& name);

/// True when the text starts as such an export: a JSON list whose first segment has "_source",
/// "layers", "tcp" and "tcp.payload" keys.
bool looks_like_sick_pcapng_json(std::string_view head);

}  // namespace helix::io
