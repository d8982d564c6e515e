/// POST /api/plan and POST /api/measure/{what} (docs/api.md "Parameters and the plan",
/// "Measurements before sampling").

#include <nlohmann/json.hpp>

#include "acquire/measure.hpp"
#include "acquire/planner.hpp"
#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

namespace helix::web {

namespace {

nlohmann::json plan(const nlohmann::json& body, const RigProfile& rig) {
  acquire::PlanRequest request;
  check_sample_rate_json(body, rig);  // the rig's range, before the table's generic one
  AcquisitionParams::params().apply_json(request.params, body, "params");
  // What the user left out, the planner derives (the recommended rate, the buffer helixscan
  // needs, the sampling time from the vertical range).
  request.sample_rate_given = body.contains("sample_rate_hz");
  request.buffer_size_given = body.contains("buffer_size_samples");
  request.sampling_time_given = body.contains("sampling_time_s");
  const acquire::Plan p = acquire::make_plan(request, rig);
  AcquisitionParams filled = request.params;
  filled.sample_rate_hz = p.sample_rate_hz;
  filled.buffer_size_samples = p.buffer_size_samples;
  filled.callback_threshold_samples = p.callback_threshold_samples;
  filled.sampling_time_s = p.sampling_time_s;
  return {{"params", to_json(filled)}, {"plan", acquire::to_json(p)}};
}

nlohmann::json measure(const std::string& what, const nlohmann::json& body, Device& device) {
  acquire::MeasureOptions options;
  if (auto it = body.find("window_s"); it != body.end()) {
    if (!it->is_number() || !(it->get<double>() > 0 && it->get<double>() <= 60))
      throw HttpError::bad_request("window_s", "window_s must be a number in (0, 60] s");
    options.window_s = it->get<double>();
  }
  if (auto it = body.find("params"); it != body.end())
    AcquisitionParams::params().apply_json(options.params, *it, "params");
  nlohmann::json j;
  if (what == "temperature") {
    const double t = acquire::measure_temperature_c(device);
    const double set_point = device.rig().temperature_set_point_c;
    j = {{"temperature_c", t},
         {"set_point_c", set_point},
         {"warm", t >= set_point - acquire::WarmupOptions{}.tolerance_c}};
  } else if (what == "mirror-speed") {
    j = acquire::to_json(acquire::measure_mirror_speed(device, options), "mirror_speed_deg_min");
  } else if (what == "scanner-speed") {
    j = acquire::to_json(acquire::measure_scanner_speed(device, options), "scanner_speed_deg_s");
  } else {
    j = acquire::to_json(acquire::measure_max_range(device, options));
  }
  j["measure"] = what;
  j["device"] = device.name();
  return j;
}

}  // namespace

void add_plan_routes(httplib::Server& http, ApiContext& ctx) {
  http.Post("/api/plan", json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              return plan(body_object(req), ctx.device.rig());
            }));
  http.Post("/api/measure/([a-z-]+)",
            json_handler([&ctx](const httplib::Request& req, httplib::Response&) {
              const std::string what = path_match(req, 1);
              if (what != "temperature" && what != "mirror-speed" && what != "scanner-speed" &&
                  what != "max-range")
                throw HttpError::bad_request(
                    "measure", "unknown measurement '" + what +
                                   "' (temperature, mirror-speed, scanner-speed, max-range)");
              const nlohmann::json body = body_object(req);
              return ctx.device.with_device([&](Device& d) { return measure(what, body, d); });
            }));
}

}  // namespace helix::web
