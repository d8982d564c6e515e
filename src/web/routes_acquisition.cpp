/// START SAMPLING, STOP and the live progress stream (docs/api.md "Acquisition").

#include <chrono>
#include <limits>
#include <nlohmann/json.hpp>

#include "web/api_context.hpp"
#include "web/http_error.hpp"
#include "web/http_util.hpp"

namespace helix::web {

namespace {

/// One watcher of the event stream: what it has been sent so far.
struct Watcher {
  std::uint64_t run = 0;
  std::uint64_t version = std::numeric_limits<std::uint64_t>::max();
  int last_tour = -1;
  bool finished_sent = false;
  bool error_sent = false;
  bool greeted = false;
  std::chrono::steady_clock::time_point last_write = std::chrono::steady_clock::now();
};

void event(std::string& out, const char* name, const std::string& data) {
  out += "event: ";
  out += name;
  out += "\ndata: ";
  out += data;
  out += "\n\n";
}

/// The events `w` has not seen yet of snapshot `s` ("" when there are none).
std::string events_since(Watcher& w, const LiveSnapshot& s) {
  std::string out;
  if (!w.greeted) {
    out += "retry: 2000\n\n";  // EventSource reconnects after 2 s and is replayed everything
    w.greeted = true;
  }
  if (s.run == 0) return out;
  if (s.run != w.run)
    w = Watcher{s.run,       std::numeric_limits<std::uint64_t>::max(), -1, false, false, true,
                w.last_write};
  if (s.version == w.version) return out;
  w.version = s.version;
  event(out, "stats", s.stats);
  for (const auto& [tour, points] : s.tours) {
    if (tour <= w.last_tour) continue;
    w.last_tour = tour;
    const std::string n = std::to_string(tour);
    event(out, "tour",
          "{\"scan\":" + nlohmann::json(s.scan).dump() + ",\"tour\":" + n + ",\"points\":" +
              std::to_string(points) + ",\"url\":\"/api/acquisition/tours/" + n + ".bin\"}");
  }
  if (s.error && !w.error_sent) {
    event(out, "error", *s.error);
    w.error_sent = true;
  }
  if (s.finished && !w.finished_sent) {
    event(out, "finished", *s.finished);
    w.finished_sent = true;
  }
  return out;
}

}  // namespace

void add_acquisition_routes(httplib::Server& http, ApiContext& ctx) {
  http.Post("/api/acquisition",
            json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
              nlohmann::json j = ctx.acquisition.start(body_object(req));
              res.status = 201;
              return j;
            }));
  http.Get("/api/acquisition", json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return ctx.acquisition.state();
           }));
  http.Post("/api/acquisition/stop",
            json_handler([&ctx](const httplib::Request&, httplib::Response&) {
              return ctx.acquisition.stop();
            }));
  http.Get("/api/acquisition/history",
           json_handler([&ctx](const httplib::Request&, httplib::Response&) {
             return ctx.acquisition.history();
           }));
  http.Get(R"(/api/acquisition/tours/(\d{1,9})\.bin)",
           json_handler([&ctx](const httplib::Request& req, httplib::Response& res) {
             const int n = std::stoi(path_match(req, 1));
             auto bytes = ctx.acquisition.tour_bin(n);
             if (!bytes)
               throw HttpError::not_found(
                   "tour", "tour " + std::to_string(n) + " is not assembled (yet, or any more)");
             res.set_content(std::move(*bytes), "application/octet-stream");
             return nlohmann::json();
           }));

  http.Get("/api/acquisition/events",
           json_handler([&ctx](const httplib::Request&, httplib::Response& res) {
             // Each stream holds a server thread; past the limit the API must still answer.
             if (ctx.event_streams.fetch_add(1) >= ctx.options.max_event_streams) {
               ctx.event_streams.fetch_sub(1);
               throw HttpError(503, "busy", "events",
                               "too many progress streams open (" +
                                   std::to_string(ctx.options.max_event_streams) + ")");
             }
             auto w = std::make_shared<Watcher>();
             res.set_header("Cache-Control", "no-cache");
             res.set_chunked_content_provider(
                 "text/event-stream",
                 [&ctx, w](std::size_t, httplib::DataSink& sink) {
                   if (ctx.stopping || ctx.acquisition.shutting_down()) {
                     sink.done();
                     return true;
                   }
                   // Waits on the session's snapshots, never on the engine; a slow socket
                   // only delays this watcher.
                   const LiveSnapshot s = ctx.acquisition.wait_for_change(
                       w->run, w->version, w->greeted ? AcquisitionSession::kIntervalMs : 0);
                   std::string out = events_since(*w, s);
                   const auto now = std::chrono::steady_clock::now();
                   if (out.empty()) {
                     if (now - w->last_write < std::chrono::seconds(15)) return true;
                     out = ": keep-alive\n\n";  // finds a vanished client
                   }
                   w->last_write = now;
                   return sink.write(out.data(), out.size());
                 },
                 [&ctx](bool) { ctx.event_streams.fetch_sub(1); });
             return nlohmann::json();
           }));
}

}  // namespace helix::web
