/// GET /api/devices, POST/GET/DELETE /api/device (docs/api.md "Devices").

#include <nlohmann/json.hpp>

#include "web/api_context.hpp"
#include "web/http_util.hpp"

namespace helix::web {

void add_device_routes(httplib::Server& http, ApiContext& ctx) {
  http.Get("/api/devices", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return ctx.device.list();
           }));
  http.Post("/api/device", json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              return ctx.device.open(body_object(req));
            }));
  http.Get("/api/device", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return ctx.device.status();
           }));
  http.Delete("/api/device", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
                ctx.device.close();
                return nlohmann::json{{"open", false}};
              }));
}

}  // namespace helix::web
