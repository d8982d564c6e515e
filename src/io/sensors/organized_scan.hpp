#pragma once
/// One entry point for the foreign organized scans helixscan reads (3DTK .3d, Ouster pcap + JSON,
/// PCD, SICK scan CSV), recognised by content, into a non-helix Grid.

#include <string>
#include <string_view>

#include "core/grid.hpp"

namespace helix::io {

enum class OrganizedFormat { uos3d, ouster_pcap, pcd, sick_csv, unknown };

/// "uos3d", "ouster_pcap", "pcd", "sick_csv", "unknown".
const char* to_string(OrganizedFormat format);

/// By the first bytes: the libpcap magic, a PCD header keyword, the 3DTK "COLS x ROWS" line, or a
/// SICK scan line. Throws Error::input naming the file when it cannot be read.
OrganizedFormat detect_organized_format(const std::string& path);
/// The same on a file's first bytes (up to 64 KiB are looked at).
OrganizedFormat detect_organized_format_bytes(std::string_view head);

/// What the format is, for people: "Ouster libpcap capture", "PCD point cloud", ….
const char* describe(OrganizedFormat format);

/// The metadata an Ouster capture needs: the capture's path with its extension replaced by .json.
std::string ouster_metadata_path(const std::string& pcap_path);

/// Reads the scan with each reader's defaults (the Ouster capture's first frame, the PCD's
/// frame by organization; a 3DTK scan in the scanner's frame, its .pose not applied). Throws
/// Error::input for a file of no such format (naming what is read), a capture without its metadata
/// JSON, and whatever the reader finds malformed.
Grid read_organized_scan(const std::string& path);

}  // namespace helix::io
