#include "web/static_files.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <memory>
#include <sstream>

#include "web/http_util.hpp"

namespace helix::web {

namespace fs = std::filesystem;

namespace {

std::string mime_of(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".txt" || p.filename() == "LICENSE") return "text/plain; charset=utf-8";
  return "application/octet-stream";
}


std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

/// The q-value of `coding` in an Accept-Encoding header: -1 when not listed (nor `*`).
double q_of(const std::string& header, const std::string& coding) {
  double star = -1, named = -1;
  std::stringstream in(ascii_lower(header));
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto semi = item.find(';');
    const std::string name = trim(item.substr(0, semi));
    double q = 1;
    if (semi != std::string::npos) {
      const std::string param = trim(item.substr(semi + 1));
      if (param.starts_with("q=")) q = std::strtod(param.c_str() + 2, nullptr);
    }
    if (name == coding) named = q;
    if (name == "*") star = q;
  }
  return named >= 0 ? named : star;
}

/// An HTTP date (RFC 9110 IMF-fixdate) of a file's modification time.
std::string http_date(fs::file_time_type t) {
  const auto sys = std::chrono::file_clock::to_sys(t);
  const std::time_t secs = std::chrono::system_clock::to_time_t(
      std::chrono::time_point_cast<std::chrono::system_clock::duration>(sys));
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%a, %d %b %Y %H:%M:%S GMT", &tm);
  return buf;
}

/// A strong validator of one stored representation: its size and modification time (the build
/// rewrites every file it changes), and the encoding, as the encodings differ in bytes.
std::string etag_of(std::uintmax_t size, fs::file_time_type t, const std::string& encoding) {
  std::ostringstream s;
  s << '"' << std::hex << size << '-' << t.time_since_epoch().count();
  if (!encoding.empty()) s << '-' << encoding;
  s << '"';
  return s.str();
}

bool etag_matches(const std::string& if_none_match, const std::string& etag) {
  if (trim(if_none_match) == "*") return true;
  std::stringstream in(if_none_match);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::string tag = trim(item);
    if (tag.starts_with("W/")) tag = tag.substr(2);  // If-None-Match compares weakly
    if (tag == etag) return true;
  }
  return false;
}

}  // namespace

std::string cache_control_for(const std::string& url_path) {
  // build.mjs names each vendor directory NAME-VERSION-HASH: new content, new URL.
  if (url_path.starts_with("/vendor/")) return "public, max-age=31536000, immutable";
  return "no-cache";
}

fs::path static_file_for(const fs::path& root, const std::string& url_path) {
  if (url_path.empty() || url_path[0] != '/') return {};
  if (url_path.find('\0') != std::string::npos || url_path.find('\\') != std::string::npos)
    return {};
  const fs::path rel = fs::path(url_path.substr(1)).lexically_normal();
  for (const auto& part : rel)
    if (part == "..") return {};
  fs::path p = root / rel;
  std::error_code ec;
  if (url_path.back() == '/' || fs::is_directory(p, ec)) p /= "index.html";
  if (!fs::is_regular_file(p, ec)) return {};
  return p;
}

std::string choose_encoding(const std::string& accept_encoding, bool have_br, bool have_gzip) {
  if (have_br && q_of(accept_encoding, "br") > 0) return "br";
  if (have_gzip && q_of(accept_encoding, "gzip") > 0) return "gzip";
  return "";
}

void add_static_routes(httplib::Server& http, const fs::path& root) {
  // Any path outside /api/ (the API's unknown paths keep the "no such endpoint" answer).
  http.Get(R"(/(?!api/).*)", [root](const httplib::Request& req, httplib::Response& res) {
    const fs::path file = static_file_for(root, req.path);
    if (file.empty()) {
      send_error(res, 404, "not_found", req.path, "no such endpoint or file");
      return;
    }
    std::error_code ec;
    const fs::path br = file.string() + ".br", gz = file.string() + ".gz";
    const std::string encoding = choose_encoding(req.get_header_value("Accept-Encoding"),
                                                 fs::is_regular_file(br, ec),
                                                 fs::is_regular_file(gz, ec));
    const fs::path sent = encoding == "br" ? br : encoding == "gzip" ? gz : file;
    const auto size = fs::file_size(sent, ec);
    const auto mtime = fs::last_write_time(sent, ec);
    if (ec) {
      send_error(res, 404, "not_found", req.path, "the file vanished while being served");
      return;
    }
    const std::string etag = etag_of(size, mtime, encoding);
    const std::string modified = http_date(mtime);
    res.set_header("ETag", etag);
    res.set_header("Last-Modified", modified);
    res.set_header("Cache-Control", cache_control_for(req.path));
    res.set_header("Vary", "Accept-Encoding");
    const bool fresh = req.has_header("If-None-Match")
                           ? etag_matches(req.get_header_value("If-None-Match"), etag)
                           : req.get_header_value("If-Modified-Since") == modified;
    if (fresh) {
      res.status = 304;
      return;
    }
    if (!encoding.empty()) res.set_header("Content-Encoding", encoding);
    auto in = std::make_shared<std::ifstream>(sent, std::ios::binary);
    if (!*in) {
      send_error(res, 500, "device", req.path, "cannot read the file");
      return;
    }
    // A provider with a known length: httplib sends the stored bytes as they are (a body set
    // with set_content would be compressed again on every request).
    res.set_content_provider(static_cast<std::size_t>(size), mime_of(file),
                             [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                               char buf[64 * 1024];
                               in->seekg(static_cast<std::streamoff>(offset));
                               in->read(buf, static_cast<std::streamsize>(
                                                 std::min(length, sizeof buf)));
                               const auto got = static_cast<std::size_t>(in->gcount());
                               if (got == 0) return false;
                               return sink.write(buf, got);
                             });
  });
}

}  // namespace helix::web
