#pragma once
/// Recognises an input file by its first bytes, not by its extension (SPEC §8).

#include <cstddef>
#include <span>
#include <string>

namespace helix::io {

/// `organized`: a real-sensor organized scan (io/organized_scan.hpp says which).
enum class FileFormat { hxs, thesis_text, ply, organized, unknown };

/// "hxs", "thesis_text", "ply", "organized", "unknown".
const char* to_string(FileFormat format);

/// Looks at the first bytes of `path`. Throws Error::input naming the file when it cannot be read.
FileFormat detect_format(const std::string& path);
/// The same on the first bytes of a file (up to kDetectBytes are looked at).
FileFormat detect_format_bytes(std::span<const std::byte> head);

/// Why `path` (detected as unknown) cannot be read, for Error::input: every format helixscan
/// reads, so that no verb names only the ones it happens to read itself.
std::string unreadable_format_reason(const std::string& path);

/// How much of a file detection reads.
inline constexpr std::size_t kDetectBytes = 64 * 1024;

}  // namespace helix::io
