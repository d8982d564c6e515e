/// PROCESS DATA, re-mesh and the binary geometry (docs/api.md "Scans, processing, geometry").

#include <nlohmann/json.hpp>

#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

namespace helix::web {

namespace {

const std::string kScan = "/api/scans/([A-Za-z0-9][A-Za-z0-9._-]{0,79})";

void not_while_recording(ApiContext& ctx, const std::string& id) {
  if (ctx.acquisition.is_recording(id))
    throw HttpError::conflict("scan", "scan '" + id + "' is still being recorded");
}

}  // namespace

void add_process_routes(httplib::Server& http, ApiContext& ctx) {
  http.Post(kScan + "/process",
            json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              const std::string id = path_match(req, 1);
              not_while_recording(ctx, id);
              return nlohmann::json(ctx.processing.process(id, body_json(req)));
            }));
  http.Post(kScan + "/mesh", json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              return ctx.processing.remesh(path_match(req, 1), body_json(req));
            }));
  http.Get(kScan + "/points\\.bin",
           json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
             res.set_content(ctx.processing.points_bin(path_match(req, 1)),
                             "application/octet-stream");
             return nlohmann::json();
           }));
  http.Get(kScan + "/mesh\\.bin",
           json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
             const std::string variant = req.get_param_value("variant");
             if (!variant.empty() && variant != "line_fit")
               throw HttpError::bad_request("variant", "variant is 'line_fit' or absent");
             res.set_content(ctx.processing.mesh_bin(path_match(req, 1), variant == "line_fit"),
                             "application/octet-stream");
             return nlohmann::json();
           }));
}

}  // namespace helix::web
