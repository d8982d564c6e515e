#pragma once
/// The one way the project reads JSON text from outside (scene, pipeline and rig-profile files,
/// recording headers, Ouster metadata, API bodies): nesting is limited before nlohmann's parser
/// sees the text, so 100 000 nested '[' are a clear error instead of a deep recursion, and every
/// parse or number error names the source and the byte.

#include <cstddef>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace helix {

/// Deepest nesting of arrays and objects any JSON input may have (docs/errors.md). The deepest
/// the project writes is 5 (a scene's object list with its vertices).
inline constexpr int kMaxJsonDepth = 64;

/// How a reader names a byte of its file in messages ("scan.hxs:byte 16").
using ByteWhere = std::string (*)(const std::string& source, std::uint64_t byte);

/// Parses `text`. Throws Error(kind, "<source>: byte N", "<what> not valid JSON: ...") on a
/// syntax error or nesting deeper than kMaxJsonDepth (the byte where it got too deep), and
/// Error(kind, source, ...) for a number out of double's range. `what` is "" or ends in a space
/// ("recording header is "); `byte_base` is the text's offset inside its file; `where_at` names a
/// byte the reader's own way (default "<source>: byte N").
nlohmann::json parse_json(std::string_view text, const std::string& source,
                          const std::string& what = "", ErrorKind kind = ErrorKind::input,
                          std::size_t byte_base = 0, ByteWhere where_at = nullptr);

/// The byte offset at which `text` first nests deeper than `max_depth` (strings skipped), or
/// std::string_view::npos when it never does.
std::size_t first_too_deep(std::string_view text, int max_depth = kMaxJsonDepth);

}  // namespace helix
