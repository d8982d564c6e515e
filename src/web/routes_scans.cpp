/// GET /api/scans, /api/scans/{id}, its report and its files (docs/api.md "Scans").

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "core/json_read.hpp"
#include "io/file_util.hpp"
#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

namespace helix::web {

namespace {

/// A JSON file of the scan folder, or null when absent or unreadable.
nlohmann::json read_json_or_null(const std::filesystem::path& p) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return nullptr;
  std::ifstream in(p, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  try {
    return parse_json(text, p.string());
  } catch (const Error&) {
    return nullptr;
  }
}

const char* kId = "([A-Za-z0-9][A-Za-z0-9._-]{0,79})";

}  // namespace

void add_scan_routes(httplib::Server& http, ApiContext& ctx) {
  http.Get("/api/scans", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return ctx.scans.list();
           }));

  http.Get(std::string("/api/scans/") + kId,
           json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
             const std::string id = path_match(req, 1);
             const auto dir = ctx.scans.folder(id);
             nlohmann::json files = ctx.scans.files(id);
             // Exports not written yet are listed too: the first download writes them.
             std::set<std::string> have;
             for (const auto& f : files) have.insert(f["name"].get<std::string>());
             for (const auto& name : ctx.processing.available_exports(id))
               if (!have.count(name))
                 files.push_back({{"name", name},
                                  {"size_bytes", nullptr},
                                  {"url", "/api/scans/" + id + "/files/" + name}});
             return nlohmann::json{{"id", id},
                                   {"files", files},
                                   {"in_progress", ctx.acquisition.is_recording(id)},
                                   {"summary", read_json_or_null(dir / kSummaryName)},
                                   {"report", read_json_or_null(dir / kReportName)}};
           }));

  http.Get(std::string("/api/scans/") + kId + "/report",
           json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
             const std::string id = path_match(req, 1);
             nlohmann::json report = read_json_or_null(ctx.scans.file(id, kReportName));
             if (report.is_null())
               throw HttpError::not_found("report", "scan '" + id + "' is not processed yet");
             return report;
           }));

  // Any name: the scan store refuses separators and "..", so the match may be loose here and the
  // refusal still says why (403), instead of a bare 404 from the router.
  http.Get(std::string("/api/scans/") + kId + "/files/(.+)",
           json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
             const std::string id = path_match(req, 1);
             const std::string name = path_match(req, 2);
             const auto path = ctx.scans.file(id, name);  // 403 for a bad name
             if (!ctx.acquisition.is_recording(id)) ctx.processing.ensure_export(id, name);
             send_file(res, path, name);
             return nlohmann::json();
           }));
}

}  // namespace helix::web
