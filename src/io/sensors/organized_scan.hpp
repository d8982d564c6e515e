#pragma once
/// One entry point for the foreign organized scans helixscan reads (3DTK .3d, Ouster pcap + JSON,
/// PCD, SICK scan CSV), recognised by content, into a non-helix Grid.

#include <string>
#include <string_view>

#include "core/grid.hpp"
#include "io/sensors/ouster_reader.hpp"

namespace helix::io {

enum class OrganizedFormat { uos3d, ouster_pcap, pcd, sick_csv, sick_pcapng_json, unknown };

/// "uos3d", "ouster_pcap", "pcd", "sick_csv", "sick_pcapng_json", "unknown".
const char* to_string(OrganizedFormat format);

/// By the first bytes: the libpcap magic, a PCD header keyword, the 3DTK "COLS x ROWS" line, a
/// SICK scan line, or the start of sick_scan_xd's JSON export of a CoLa-B capture. Throws Error::input naming the file when it cannot be read.
OrganizedFormat detect_organized_format(const std::string& path);
/// The same on a file's first bytes (up to 64 KiB are looked at).
OrganizedFormat detect_organized_format_bytes(std::string_view head);

/// What the format is, for people: "Ouster libpcap capture", "PCD point cloud", ….
const char* describe(OrganizedFormat format);

/// The metadata an Ouster capture needs: the capture's path with its extension replaced by .json.
std::string ouster_metadata_path(const std::string& pcap_path);

/// Reads the scan with each reader's defaults (the Ouster capture's frame of `ouster`, the first
/// unless told; the PCD's frame by organization; a 3DTK scan in the scanner's frame, its .pose not applied). Throws
/// Error::input for a file of no such format (naming what is read), a capture without its metadata
/// JSON, and whatever the reader finds malformed.
Grid read_organized_scan(const std::string& path, const OusterReadOptions& ouster = {});

}  // namespace helix::io
