/// GET /api/info, GET /api/params, POST /api/exit, GET /api/files (docs/api.md "Server").

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/rig_profile.hpp"
#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"
#include "web/param_tables.hpp"

namespace helix::web {

namespace {

std::string mime_of(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".json") return "application/json";
  if (ext == ".txt" || ext == ".xyz" || ext == ".csv" || ext == ".obj" || ext == ".pcd")
    return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

}  // namespace

void send_file(httplib::Response& res, const std::filesystem::path& path,
               const std::string& download_name) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw HttpError::not_found("file", "no file '" + path.filename().string() + "'");
  const auto size = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  auto in = std::make_shared<std::ifstream>(path, std::ios::binary);
  if (ec || !*in) throw Error::device(path.filename().string(), "cannot read the file");
  if (!download_name.empty())
    res.set_header("Content-Disposition", "attachment; filename=\"" + download_name + "\"");
  res.set_content_provider(size, mime_of(path),
                           [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             char buf[64 * 1024];
                             in->seekg(static_cast<std::streamoff>(offset));
                             const std::size_t n = std::min(length, sizeof buf);
                             in->read(buf, static_cast<std::streamsize>(n));
                             const auto got = static_cast<std::size_t>(in->gcount());
                             if (got == 0) return false;  // the file shrank under us: end the reply
                             return sink.write(buf, got);
                           });
}

void add_core_routes(httplib::Server& http, ApiContext& ctx) {
  http.Get("/api/info", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return nlohmann::json{{"name", "helixscan"},
                                   {"version", "0.1.0"},
                                   {"data_dir", ctx.data.root().string()},
                                   {"token_required", !ctx.options.token.empty()},
                                   {"max_body_bytes", ctx.options.max_body_bytes},
                                   {"rig", to_json(RigProfile{})}};
           }));

  http.Get("/api/params", json_handler([](const httplib::Request&, httplib::Response&) {
             return param_tables();
           }));

  http.Post("/api/exit", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
              if (ctx.request_exit) ctx.request_exit();
              return nlohmann::json{{"exiting", true}};
            }));

  http.Get("/api/files", json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
             if (!req.has_param("path"))
               throw HttpError::bad_request("path", "give the file as ?path=RELATIVE/PATH");
             const auto p = ctx.data.resolve(req.get_param_value("path"), "path");
             send_file(res, p, p.filename().string());
             return nlohmann::json();
           }));
}

}  // namespace helix::web
