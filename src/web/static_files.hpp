#pragma once
/// The built front end (web/dist) as static files: the encodings compressed at build time
/// (web/scripts/build.mjs writes FILE.br and FILE.gz beside FILE) chosen by Accept-Encoding, and
/// validators so a reload costs 304s. Nothing is compressed per request.

#include <httplib.h>

#include <filesystem>
#include <string>

namespace helix::web {

/// How long a browser may keep a file without asking: a year, immutable, for files under a
/// versioned directory (`vendor/NAME-VERSION-HASH/`, whose name changes with their content);
/// "no-cache" (always revalidate, cheap with the ETag) for everything else.
std::string cache_control_for(const std::string& url_path);

/// The file's URL path under `root` → the file, or empty when the path leaves `root`, names a
/// directory without index.html, or does not exist. "/" and "/dir/" mean their index.html.
std::filesystem::path static_file_for(const std::filesystem::path& root, const std::string& url_path);

/// Which stored encoding to send: "br", "gzip" or "" (identity), from an Accept-Encoding header
/// (a q=0 refuses a coding) and which compressed siblings exist.
std::string choose_encoding(const std::string& accept_encoding, bool have_br, bool have_gzip);

/// Serves GET/HEAD of any path that no API route took, from `root` (404 JSON otherwise).
void add_static_routes(httplib::Server& http, const std::filesystem::path& root);

}  // namespace helix::web
