#pragma once
/// An in-process `helixscan serve` on an ephemeral port, with a fresh data directory per test,
/// and httplib clients to talk to it.

#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "web/server.hpp"

namespace helix::web::test {

/// A scratch folder of the current test, created empty.
inline std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(::testing::TempDir()) / "helixscan-web" /
                   (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A running server; stopped at destruction.
struct TestServer {
  explicit TestServer(ServerOptions o = {}, const std::string& data_subdir = "data") {
    root = test_dir();
    o.port = 0;
    if (o.data_dir == ServerOptions{}.data_dir) o.data_dir = (root / data_subdir).string();
    options = o;
    server = std::make_unique<Server>(o);
    port = server->start();
  }
  ~TestServer() { server->stop(); }

  /// A client for 127.0.0.1:port; with a token it sends it as a Bearer header.
  std::unique_ptr<httplib::Client> client(const std::string& token = "") const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
    c->set_connection_timeout(5, 0);
    c->set_read_timeout(60, 0);
    if (!token.empty()) c->set_bearer_token_auth(token);
    return c;
  }

  std::filesystem::path data() const { return options.data_dir; }

  std::filesystem::path root;
  ServerOptions options;
  std::unique_ptr<Server> server;
  int port = 0;
};

inline nlohmann::json json_of(const httplib::Result& r) {
  if (!r) return nullptr;
  return nlohmann::json::parse(r->body, nullptr, false);
}

inline std::string post_json(httplib::Client& c, const std::string& path, const nlohmann::json& j,
                             int* status = nullptr) {
  auto r = c.Post(path.c_str(), j.dump(), "application/json");
  if (status) *status = r ? r->status : -1;
  return r ? r->body : std::string();
}

}  // namespace helix::web::test
