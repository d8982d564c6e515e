#include "web/scan_store.hpp"

#include <fmt/chrono.h>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>

#include "core/error.hpp"
#include "io/file_util.hpp"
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

/// A JSON file, or null when absent or unreadable.
nlohmann::json json_file_or_null(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return nullptr;
  std::ifstream in(p, std::ios::binary);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_discarded() ? nlohmann::json(nullptr) : j;
}

/// The scans manager's row of one scan: what the acquisition summary says of it.
void add_summary(nlohmann::json& row, const nlohmann::json& summary) {
  if (!summary.is_object()) return;
  auto num = [&](const char* key) {
    auto it = summary.find(key);
    return it != summary.end() && it->is_number() ? *it : nlohmann::json(nullptr);
  };
  row["device"] = summary.value("device", std::string());
  row["samples"] = num("received");
  row["lost_samples"] = num("dropped");
  row["duration_s"] = num("sampling_time_s");
  row["ok"] = summary.value("ok", true);
}

}  // namespace

std::string ScanStore::display_name(const std::string& id) const {
  const nlohmann::json meta = json_file_or_null(folder(id) / kMetaName);
  return meta.is_object() ? meta.value("name", std::string()) : std::string();
}

void ScanStore::rename(const std::string& id, const std::string& name) {
  const fs::path dir = folder(id);
  if (name.empty() || name.size() > 80)
    throw HttpError::bad_request("name", "a scan's name has 1 to 80 characters");
  for (const char ch : name)
    if (const auto c = static_cast<unsigned char>(ch); c < 0x20 || c == 0x7f)
      throw HttpError::bad_request("name", "a scan's name has no control characters");
  nlohmann::json meta = json_file_or_null(dir / kMetaName);
  if (!meta.is_object()) meta = nlohmann::json::object();
  meta["name"] = name;
  io::write_file_atomically((dir / kMetaName).string(),
                            [&](std::ostream& out) { out << meta.dump(2) << '\n'; });
}

void ScanStore::remove(const std::string& id) {
  const fs::path dir = folder(id);
  std::error_code ec;
  fs::remove_all(dir, ec);
  if (ec) throw Error::device(dir.string(), "cannot delete the scan folder: " + ec.message());
}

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
    nlohmann::json row = {{"id", id},
                          {"name", nullptr},
                          {"recording", fs::exists(it->path() / kRecordingName)},
                          {"processed", fs::exists(it->path() / kReportName)},
                          {"modified", iso_utc(modified)},
                          {"device", nullptr},
                          {"samples", nullptr},
                          {"lost_samples", nullptr},
                          {"duration_s", nullptr},
                          {"recording_bytes", nullptr}};
    const auto size = fs::file_size(it->path() / kRecordingName, ec);
    if (!ec) row["recording_bytes"] = size;
    const nlohmann::json meta = json_file_or_null(it->path() / kMetaName);
    if (meta.is_object() && meta.contains("name")) row["name"] = meta["name"];
    add_summary(row, json_file_or_null(it->path() / kSummaryName));
    rows.push_back({modified, std::move(row)});
  }
  // Newest first by id (it starts with the UTC time of the recording): renaming a scan, which
  // touches its folder, does not move it.
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.j["id"].get<std::string>() > b.j["id"].get<std::string>();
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
