#include "web/scan_store.hpp"

#include <fmt/chrono.h>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>

#include "core/error.hpp"
#include "web/http_error.hpp"

namespace helix::web {

namespace fs = std::filesystem;

namespace {

std::string sanitise(const std::string& label) {
  std::string out;
  for (char c : label) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-' || c == '_';
    out += ok ? c : '-';
    if (out.size() >= 40) break;
  }
  return out;
}

std::string iso_utc(fs::file_time_type t) {
  const auto sys = std::chrono::file_clock::to_sys(t);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", std::chrono::floor<std::chrono::seconds>(sys));
}

}  // namespace

std::string ScanStore::create(const std::string& label) {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  std::string base = fmt::format("{:%Y%m%d-%H%M%S}", now);
  const std::string tail = sanitise(label);
  if (!tail.empty()) base += "-" + tail;
  const fs::path scans = data_.root() / "scans";
  std::error_code ec;
  fs::create_directories(scans, ec);
  if (ec) throw Error::device(scans.string(), "cannot create the scans folder: " + ec.message());
  for (int n = 1; n < 1000; ++n) {
    const std::string id = n == 1 ? base : base + "-" + std::to_string(n);
    // create_directory is the atomic claim: two starts in one second get different ids.
    if (fs::create_directory(scans / id, ec)) return id;
    if (ec)
      throw Error::device((scans / id).string(), "cannot create the scan folder: " + ec.message());
  }
  throw Error::device(scans.string(), "too many scans named " + base);
}

fs::path ScanStore::folder(const std::string& id) const {
  if (!is_valid_id(id))
    throw HttpError::bad_request(
        "scan", "invalid scan id '" + id + "' (expected [A-Za-z0-9][A-Za-z0-9._-]{0,79})");
  const fs::path p = data_.resolve("scans/" + id, "scan");
  std::error_code ec;
  if (!fs::is_directory(p, ec)) throw HttpError::not_found("scan", "no scan '" + id + "'");
  return p;
}

fs::path ScanStore::file(const std::string& id, const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos || name.find('\\') != std::string::npos ||
      name.find('\0') != std::string::npos || name.front() == '.')
    throw HttpError::forbidden("file", "'" + name + "' is not a file name of a scan folder");
  folder(id);
  return data_.resolve("scans/" + id + "/" + name, "file");
}

nlohmann::json ScanStore::list() const {
  struct Row {
    fs::file_time_type modified;
    nlohmann::json j;
  };
  std::vector<Row> rows;
  const fs::path scans = data_.root() / "scans";
  std::error_code ec;
  for (fs::directory_iterator it(scans, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string id = it->path().filename().string();
    if (!is_valid_id(id) || !it->is_directory(ec) || !data_.contains(it->path())) continue;
    const auto modified = fs::last_write_time(it->path(), ec);
    rows.push_back({modified,
                    {{"id", id},
                     {"recording", fs::exists(it->path() / kRecordingName)},
                     {"processed", fs::exists(it->path() / kReportName)},
                     {"modified", iso_utc(modified)}}});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.modified != b.modified ? a.modified > b.modified
                                    : a.j["id"].get<std::string>() > b.j["id"].get<std::string>();
  });
  nlohmann::json out = nlohmann::json::array();
  for (auto& r : rows) out.push_back(std::move(r.j));
  return {{"scans", out}};
}

nlohmann::json ScanStore::files(const std::string& id) const {
  const fs::path dir = folder(id);
  std::vector<std::pair<std::string, std::uintmax_t>> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.starts_with(".") || name.ends_with(".tmp")) continue;
    if (!it->is_regular_file(ec) || !data_.contains(it->path())) continue;
    found.emplace_back(name, it->file_size(ec));
  }
  std::sort(found.begin(), found.end());
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [name, size] : found)
    out.push_back(
        {{"name", name}, {"size_bytes", size}, {"url", "/api/scans/" + id + "/files/" + name}});
  return out;
}

std::string ScanStore::relative(const std::string& id, const std::string& name) const {
  return "scans/" + id + "/" + name;
}

}  // namespace helix::web
