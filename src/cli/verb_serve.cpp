/// `helixscan serve`: the web application of SPEC §6 — the page and the JSON API of docs/api.md.

#include <fmt/core.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <thread>

#include "cli/common.hpp"
#include "cli/verbs.hpp"
#include "web/server.hpp"

namespace helix::cli {

namespace {

std::atomic<bool> g_serve_interrupted{false};

void on_serve_interrupt(int) {
  g_serve_interrupted = true;
}

}  // namespace

void add_serve_verb(CLI::App& app, VerbResult& result) {
  auto o = result.keep(std::make_shared<web::ServerOptions>());
  CLI::App* sub = app.add_subcommand(
      "serve", "Start the web application (device, measurements, sampling, processing, 3D view)");
  add_param_flags(*sub, *o, web::ServerOptions::params());
  sub->callback([o, &result] {
    result.exit_code = run_verb("serve", [&] {
      web::Server server(*o);
      const int port = server.start();
      std::string host = o->bind.find(':') != std::string::npos ? "[" + o->bind + "]" : o->bind;
      std::string url = fmt::format("http://{}:{}/", host, port);
      if (!o->token.empty()) url += "?token=" + o->token;
      fmt::print(stderr, "helixscan serve: {} (data in {}); Ctrl-C or EXIT stops\n", url,
                 server.data_root());
      fmt::print("{}\n", url);
      std::fflush(stdout);
      // Ctrl-C stops like EXIT does: a running acquisition is finalised first.
      std::signal(SIGINT, on_serve_interrupt);
      std::signal(SIGTERM, on_serve_interrupt);
      std::thread watcher([&] {
        while (!g_serve_interrupted) {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          if (g_serve_interrupted) server.stop();
        }
      });
      server.wait();
      g_serve_interrupted = true;
      watcher.join();
      server.stop();
      return 0;
    });
  });
}

}  // namespace helix::cli
