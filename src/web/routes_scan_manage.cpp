/// The scans manager's requests (docs/api.md "Managing scans"): rename, delete, import a file.

#include <nlohmann/json.hpp>
#include <span>

#include "io/file_util.hpp"
#include "io/format_detect.hpp"
#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

namespace helix::web {

namespace {

const std::string kScanPath = "/api/scans/([A-Za-z0-9][A-Za-z0-9._-]{0,79})";

/// An uploaded file's name as a file name of the data directory: letters, digits, . - _ only,
/// no leading dot, at most 80 characters (400 otherwise).
std::string upload_name(const std::string& name) {
  if (name.empty() || name.size() > 80 || name.front() == '.')
    throw HttpError::bad_request("name", "give the file's name as ?name=FILE (1-80 characters, "
                                         "no leading dot)");
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-' || c == '_';
    if (!ok)
      throw HttpError::bad_request("name", "a file name of letters, digits and . - _ only: '" +
                                               name + "'");
  }
  return name;
}

}  // namespace

void add_scan_manage_routes(httplib::Server& http, ApiContext& ctx) {
  http.Post(kScanPath + "/rename",
            json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              const std::string id = path_match(req, 1);
              const nlohmann::json body = body_object(req);
              auto it = body.find("name");
              if (it == body.end() || !it->is_string())
                throw HttpError::bad_request("name", "give the new name as {\"name\": \"...\"}");
              ctx.scans.rename(id, it->get<std::string>());
              return nlohmann::json{{"id", id}, {"name", ctx.scans.display_name(id)}};
            }));

  http.Delete(kScanPath, json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
                const std::string id = path_match(req, 1);
                ctx.scans.folder(id);  // 400/404 first
                if (ctx.acquisition.is_recording(id))
                  throw HttpError::conflict("scan", "scan '" + id + "' is being recorded");
                ctx.processing.forget(id);  // 409 while processed
                ctx.scans.remove(id);
                return nlohmann::json{{"deleted", id}};
              }));

  // The body is the file as it is (any Content-Type but JSON's is taken as bytes), at most the
  // server's body limit. A helixscan recording becomes a new scan; a thesis acquisition text goes
  // to imports/, where the device list offers it for replay.
  http.Post("/api/scans/import",
            json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
              const std::string name = upload_name(req.get_param_value("name"));
              if (req.body.empty()) throw HttpError::bad_request("body", "the file is empty");
              const auto head = std::as_bytes(std::span(
                  req.body.data(), std::min(req.body.size(), io::kDetectBytes)));
              const io::FileFormat format = io::detect_format_bytes(head);
              nlohmann::json out = {{"name", name}, {"format", io::to_string(format)},
                                    {"size_bytes", req.body.size()}};
              auto write = [&](const std::filesystem::path& p) {
                io::write_file_atomically(p.string(),
                                          [&](std::ostream& o) { o.write(req.body.data(),
                                                     static_cast<std::streamsize>(req.body.size())); });
              };
              if (format == io::FileFormat::hxs) {
                const std::string id = ctx.scans.create("import-" + name);
                write(ctx.scans.file(id, kRecordingName));
                ctx.scans.rename(id, name);
                out["scan"] = id;
                out["path"] = ctx.scans.relative(id, kRecordingName);
              } else if (format == io::FileFormat::thesis_text) {
                std::error_code ec;
                std::filesystem::create_directories(ctx.data.root() / "imports", ec);
                const auto path = ctx.data.resolve("imports/" + name, "name");
                if (std::filesystem::exists(path, ec))
                  throw HttpError::conflict("name", "imports/" + name + " exists already");
                write(path);
                out["scan"] = nullptr;
                out["path"] = "imports/" + name;
              } else {
                throw HttpError(415, "usage", "body",
                                std::string("a helixscan recording (.hxs) or a thesis acquisition "
                                            "text can be imported; this file looks like ") +
                                    io::to_string(format));
              }
              res.status = 201;
              return out;
            }));
}

}  // namespace helix::web
