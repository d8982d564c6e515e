#include "web/server.hpp"

#include <httplib.h>

#include <algorithm>
#include <condition_variable>
#include <csignal>
#include <mutex>
#include <thread>

#include "core/error.hpp"
#include "web/api_context.hpp"
#include "web/http_util.hpp"
#include "web/security.hpp"
#include "web/static_files.hpp"

#ifndef HELIX_WEB_DIR
#define HELIX_WEB_DIR ""
#endif

namespace helix::web {

const ParamTable<ServerOptions>& ServerOptions::params() {
  static const ParamTable<ServerOptions> table = [] {
    using S = ServerOptions;
    ParamTable<S> t("server");
    t.integer("port", "port", "", &S::port, 0, 65535, "TCP port (0 = any free port)");
    t.text("bind", "bind", &S::bind, "address to listen on; anything but loopback needs --token");
    t.text("token", "token", &S::token,
           "secret every request must carry (Authorization: Bearer T, or ?token=T)");
    t.text("data_dir", "data", &S::data_dir,
           "the only folder the server reads and writes (created if missing)");
    return t;
  }();
  return table;
}

void validate(const ServerOptions& o) {
  ServerOptions::params().validate(o);
  if (o.bind.empty()) throw Error::usage("--bind", "the bind address is empty");
  if (!is_loopback_address(o.bind) && o.token.empty())
    throw Error::usage("--bind", "binding to '" + o.bind +
                                     "' (not loopback) needs --token: every request must then "
                                     "carry it");
  const bool token_ok = std::all_of(o.token.begin(), o.token.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.' || c == '~';
  });
  if (!token_ok)
    throw Error::usage("--token", "the token may hold only letters, digits and - _ . ~");
  if (!o.token.empty() && o.token.size() < 8)
    throw Error::usage("--token", "the token must be at least 8 characters");
  if (o.max_body_bytes == 0) throw Error::usage("max body", "must be positive");
}

struct Server::Impl {
  explicit Impl(ServerOptions o) : ctx(std::move(o)) {}

  ApiContext ctx;
  httplib::Server http;
  std::thread listener;
  int port = 0;
  std::mutex mutex;
  std::condition_variable exit_cv;
  bool exit_requested = false;
  bool stopped = false;
};

Server::Server(ServerOptions options) {
  validate(options);
  if (options.web_dir.empty()) options.web_dir = HELIX_WEB_DIR;
  impl_ = std::make_unique<Impl>(std::move(options));
  Impl& s = *impl_;
  ApiContext& ctx = s.ctx;

  const int threads = std::max(4, ctx.options.threads);
  s.http.new_task_queue = [threads] {
    return new httplib::ThreadPool(static_cast<std::size_t>(threads));
  };
  s.http.set_payload_max_length(ctx.options.max_body_bytes);
  s.http.set_keep_alive_timeout(2);
  s.http.set_read_timeout(10, 0);
  s.http.set_write_timeout(5, 0);

  const std::string token = ctx.options.token;
  s.http.set_pre_routing_handler([token](const httplib::Request& req, httplib::Response& res) {
    return admit(req, res, token) && admit_state_change(req, res)
               ? httplib::Server::HandlerResponse::Unhandled
               : httplib::Server::HandlerResponse::Handled;
  });
  // httplib answers some refusals itself (413, 404 for no route) without a body.
  s.http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    switch (res.status) {
      case 413:
        send_error(res, 413, "too_large", "body", "the request body exceeds the server's limit");
        break;
      case 404:
        send_error(res, 404, "not_found", req.path, "no such endpoint or file");
        break;
      default:
        send_error(res, res.status, "usage", req.path, "request refused");
    }
  });

  ctx.request_exit = [this] {
    std::lock_guard lock(impl_->mutex);
    impl_->exit_requested = true;
    impl_->exit_cv.notify_all();
  };

  add_core_routes(s.http, ctx);
  add_device_routes(s.http, ctx);
  add_scan_routes(s.http, ctx);
  add_plan_routes(s.http, ctx);
  add_acquisition_routes(s.http, ctx);
  add_process_routes(s.http, ctx);
  add_scan_manage_routes(s.http, ctx);

  // The built front end; a missing build only means there is no page, the API still works.
  std::error_code ec;
  if (!ctx.options.web_dir.empty() && std::filesystem::is_directory(ctx.options.web_dir, ec))
    add_static_routes(s.http, ctx.options.web_dir);
}

Server::~Server() {
  stop();
}

int Server::start() {
  Impl& s = *impl_;
  // Debian's httplib sends without MSG_NOSIGNAL: a client that vanishes mid-reply must cost its
  // own connection, not the process (and with it a recording in progress).
  std::signal(SIGPIPE, SIG_IGN);
  const std::string& bind = s.ctx.options.bind;
  const std::string host = bind == "localhost" ? "127.0.0.1" : bind;
  if (s.ctx.options.port == 0) {
    s.port = s.http.bind_to_any_port(host);
  } else {
    s.port = s.http.bind_to_port(host, s.ctx.options.port) ? s.ctx.options.port : -1;
  }
  if (s.port <= 0)
    throw Error::device("--bind", "cannot listen on " + bind + ":" +
                                      std::to_string(s.ctx.options.port) +
                                      " (address in use or not available)");
  s.listener = std::thread([&s] { s.http.listen_after_bind(); });
  return s.port;
}

void Server::wait() {
  std::unique_lock lock(impl_->mutex);
  impl_->exit_cv.wait(lock, [&] { return impl_->exit_requested || impl_->stopped; });
}

void Server::stop() {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.mutex);
    if (s.stopped) return;
    s.stopped = true;
    s.exit_cv.notify_all();
  }
  s.ctx.stopping = true;
  // The recording first (finalised, device released), then the streams and the listener.
  s.ctx.acquisition.shutdown();
  s.http.stop();
  if (s.listener.joinable()) s.listener.join();
}

int Server::port() const {
  return impl_->port;
}
const std::string& Server::data_root() const {
  return impl_->ctx.data.root().native();
}

}  // namespace helix::web
