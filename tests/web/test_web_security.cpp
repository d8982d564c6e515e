// SPEC §6 security: token off loopback, loopback Host only, bounded bodies, nothing outside the
// data directory — each refused with its status code (docs/api.md "Security").

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "web/data_dir.hpp"
#include "web/security.hpp"
#include "web_test_util.hpp"

namespace helix::web {
namespace {

using test::json_of;
using test::TestServer;

const std::string kToken = "s3cret-token-42";

TEST(WebSecurity, NonLoopbackBindWithoutTokenIsRefusedAtStart) {
  ServerOptions o;
  o.bind = "0.0.0.0";
  o.data_dir = (test::test_dir() / "data").string();
  try {
    Server s(o);
    FAIL() << "a non-loopback bind without a token must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage);
    EXPECT_EQ(e.where(), "--bind");
  }
  o.token = "short";
  EXPECT_THROW(Server{o}, Error);  // too short a token
  o.token = "has space in it";
  EXPECT_THROW(Server{o}, Error);
}

TEST(WebSecurity, LoopbackAddresses) {
  EXPECT_TRUE(is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(is_loopback_address("127.1.2.3"));
  EXPECT_TRUE(is_loopback_address("::1"));
  EXPECT_TRUE(is_loopback_address("localhost"));
  EXPECT_FALSE(is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(is_loopback_address("127.0.0.1.evil.example"));
  EXPECT_FALSE(is_loopback_address("192.168.1.10"));
  EXPECT_FALSE(is_loopback_address("127.0.0"));
  EXPECT_EQ(host_without_port("127.0.0.1:8080"), "127.0.0.1");
  EXPECT_EQ(host_without_port("[::1]:80"), "::1");
  EXPECT_TRUE(same_secret("abc", "abc"));
  EXPECT_FALSE(same_secret("abc", "abd"));
  EXPECT_FALSE(same_secret("abc", "abcd"));
}

TEST(WebSecurity, OffLoopbackEveryRequestNeedsTheToken) {
  ServerOptions o;
  o.bind = "0.0.0.0";  // every interface: the off-loopback case, reached here through 127.0.0.1
  o.token = kToken;
  TestServer s(o);

  auto anon = s.client();
  auto r = anon->Get("/api/info");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(json_of(r)["error"]["kind"], "auth");
  EXPECT_TRUE(r->has_header("WWW-Authenticate"));
  // Static files and the event stream are behind the same rule.
  EXPECT_EQ(anon->Get("/")->status, 401);
  EXPECT_EQ(anon->Get("/api/acquisition/events")->status, 401);
  EXPECT_EQ(anon->Post("/api/exit", "{}", "application/json")->status, 401);

  auto wrong = s.client("not-the-token");
  EXPECT_EQ(wrong->Get("/api/info")->status, 403);
  EXPECT_EQ(anon->Get(("/api/info?token=" + kToken + "x").c_str())->status, 403);

  auto good = s.client(kToken);
  r = good->Get("/api/info");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json_of(r)["token_required"], true);

  // ?token= works for EventSource and links, and sets the cookie the page's assets then carry.
  r = anon->Get(("/api/info?token=" + kToken).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const std::string cookie = r->get_header_value("Set-Cookie");
  EXPECT_NE(cookie.find("helixscan_token=" + kToken), std::string::npos);
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_EQ(anon->Get("/api/info", {{"Cookie", "helixscan_token=" + kToken}})->status, 200);
  EXPECT_EQ(anon->Get("/api/info", {{"Cookie", "helixscan_token=nope-nope"}})->status, 403);
}

TEST(WebSecurity, LoopbackWithoutTokenRefusesForeignHostHeaders) {
  TestServer s;
  auto c = s.client();
  EXPECT_EQ(c->Get("/api/info")->status, 200);
  EXPECT_EQ(c->Get("/api/info", {{"Host", "localhost:1234"}})->status, 200);
  // DNS rebinding: a page on evil.example resolved to 127.0.0.1 still says its own host.
  auto r = c->Get("/api/info", {{"Host", "evil.example:8080"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  EXPECT_EQ(json_of(r)["error"]["where"], "Host");
}

TEST(WebSecurity, OversizeBodyIs413) {
  TestServer s;
  auto c = s.client();
  const std::string big(s.options.max_body_bytes + 1, ' ');
  auto r = c->Post("/api/plan", big, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(json_of(r)["error"]["kind"], "too_large");
  // Just under the limit is read (and then judged on its content).
  const std::string ok = "{}" + std::string(s.options.max_body_bytes - 2, ' ');
  r = c->Post("/api/device", ok, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);  // no "spec": a usage error, not a size error
}

TEST(WebSecurity, MalformedJsonIs400) {
  TestServer s;
  auto c = s.client();
  auto r = c->Post("/api/device", "{\"spec\": ", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(json_of(r)["error"]["kind"], "usage");
  r = c->Post("/api/device", "[1, 2]", "application/json");
  EXPECT_EQ(r->status, 400);
}

TEST(WebSecurity, PathTraversalIsRefused) {
  TestServer s;
  // A file outside the data directory, and a symlink inside pointing to it.
  const auto outside = s.root / "outside.txt";
  std::ofstream(outside) << "secret";
  std::ofstream(s.data() / "inside.txt") << "fine";
  std::filesystem::create_symlink(outside, s.data() / "link.txt");
  std::filesystem::create_directories(s.data() / "scans" / "a1");
  std::filesystem::create_directory_symlink(s.root, s.data() / "scans" / "escape");

  auto c = s.client();
  auto status = [&](const std::string& path) {
    auto r = c->Get(path.c_str());
    return r ? r->status : -1;
  };
  EXPECT_EQ(status("/api/files?path=inside.txt"), 200);
  EXPECT_EQ(c->Get("/api/files?path=inside.txt")->body, "fine");
  EXPECT_EQ(status("/api/files?path=../outside.txt"), 403);
  EXPECT_EQ(status("/api/files?path=scans/../../outside.txt"), 403);
  EXPECT_EQ(status("/api/files?path=" + outside.string()), 403);
  EXPECT_EQ(status("/api/files?path=link.txt"), 403);  // symlink escaping the directory
  EXPECT_EQ(status("/api/files?path=scans/escape/outside.txt"), 403);
  EXPECT_EQ(status("/api/files?path=missing.txt"), 404);
  // Scan files: a name never carries a separator.
  EXPECT_EQ(status("/api/scans/a1/files/..%2F..%2F..%2Foutside.txt"), 403);
  EXPECT_EQ(status("/api/scans/a1/files/../../outside.txt"), 403);
  EXPECT_EQ(status("/api/scans/escape"), 403);
  EXPECT_EQ(status("/api/scans/..%2F..%2Fetc"), 404);  // not a scan id: no route
  EXPECT_EQ(status("/api/scans/nope"), 404);
  // Device files too: a scene file outside the data directory is never loaded.
  auto r = c->Post("/api/device", R"({"spec": "sim:../outside.json"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  r = c->Post("/api/device", R"({"spec": "sim:/etc/passwd"})", "application/json");
  EXPECT_EQ(r->status, 403);
}

TEST(WebSecurity, DataDirResolve) {
  const auto root = test::test_dir();
  DataDir d((root / "d").string());
  EXPECT_EQ(d.resolve("a/b.txt", "x"), d.root() / "a" / "b.txt");
  EXPECT_THROW(d.resolve("", "x"), std::exception);
  EXPECT_THROW(d.resolve("a/../../b", "x"), std::exception);
  EXPECT_THROW(d.resolve("/etc/passwd", "x"), std::exception);
  EXPECT_THROW(d.resolve(std::string("a\0b", 3), "x"), std::exception);
  EXPECT_TRUE(is_valid_id("20261214-230000-flat-board"));
  EXPECT_FALSE(is_valid_id(".hidden"));
  EXPECT_FALSE(is_valid_id("a/b"));
  EXPECT_FALSE(is_valid_id(""));
}

TEST(WebSecurity, ExitStopsTheServer) {
  TestServer s;
  auto c = s.client();
  auto r = c->Post("/api/exit", "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json_of(r)["exiting"], true);
  s.server->wait();  // returns: exit was requested
  s.server->stop();
  auto after = s.client();
  after->set_connection_timeout(1, 0);
  EXPECT_FALSE(after->Get("/api/info"));
}


// Issue 17: a page on another origin (another local port too) must not drive the server.
TEST(WebSecurity, StateChangesFromAnotherOriginAre403) {
  TestServer s;
  auto c = s.client();
  const std::string own = "http://127.0.0.1:" + std::to_string(s.port);
  for (const httplib::Headers& h :
       {httplib::Headers{{"Origin", "http://127.0.0.1:1"}}, httplib::Headers{{"Origin", "null"}},
        httplib::Headers{{"Origin", "http://evil.example"}},
        httplib::Headers{{"Sec-Fetch-Site", "cross-site"}},
        httplib::Headers{{"Sec-Fetch-Site", "same-site"}}}) {
    auto r = c->Post("/api/exit", h, "{}", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 403) << h.begin()->first << ": " << h.begin()->second;
    EXPECT_EQ(json_of(r)["error"]["kind"], "forbidden");
    auto d = c->Delete("/api/device", h);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->status, 403);
  }
  // Reading is not a state change; the server's own page passes (and is then judged on content).
  EXPECT_EQ(c->Get("/api/info", {{"Origin", "http://127.0.0.1:1"}})->status, 200);
  auto r = c->Post("/api/device", {{"Origin", own}, {"Sec-Fetch-Site", "same-origin"}}, "{}",
                   "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(c->Get("/api/info")->status, 200);  // still serving: no exit went through
}

TEST(WebSecurity, NonJsonBodiesAre415WhateverTheirSize) {
  TestServer s;
  auto c = s.client();
  for (const std::string type :
       {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x", ""}) {
    auto r = c->Post("/api/exit", "{}", type);
    ASSERT_TRUE(r) << type;
    EXPECT_EQ(r->status, 415) << type;
    EXPECT_EQ(json_of(r)["error"]["where"], "Content-Type");
    // A form body over httplib's own 8 KiB form limit is refused for its type, not its size (the
    // client may see the connection close while it still sends the unread body).
    r = c->Post("/api/exit", std::string(20000, 'a'), type);
    if (r) {
      EXPECT_EQ(r->status, 415) << type;
    }
  }
  EXPECT_EQ(c->Get("/api/info")->status, 200);
  // application/json with a charset is JSON.
  auto r = c->Post("/api/device", "{}", "application/json; charset=utf-8");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

TEST(WebSecurity, ChunkedBodiesAreRefusedBeforeTheyAreRead) {
  TestServer s;
  auto c = s.client();
  auto r = c->Post(
      "/api/device",
      [](std::size_t offset, httplib::DataSink& sink) {
        if (offset == 0) {
          sink.write("{\"spec\":", 8);
          sink.write(" 1}", 3);
        }
        sink.done();
        return true;
      },
      "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 411);
  EXPECT_EQ(json_of(r)["error"]["where"], "Transfer-Encoding");
  // 64 MiB offered in chunks: refused at the headers, whatever follows (the client may see the
  // connection close mid-send), and the server goes on serving.
  const std::string block(1 << 20, ' ');
  auto big = c->Post(
      "/api/plan",
      [&](std::size_t offset, httplib::DataSink& sink) {
        if (offset < (std::size_t{64} << 20))
          sink.write(block.data(), block.size());
        else
          sink.done();
        return true;
      },
      "application/json");
  if (big) {
    EXPECT_EQ(big->status, 411);
  }
  EXPECT_EQ(s.client()->Get("/api/info")->status, 200);
}

TEST(WebSecurity, DeeplyNestedJsonBodyIs400NamingTheDepth) {
  TestServer s;
  auto c = s.client();
  auto r = c->Post("/api/plan", std::string(100000, '['), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  const std::string message = json_of(r)["error"]["message"];
  EXPECT_NE(message.find("nested deeper than 64"), std::string::npos) << message;
}

}  // namespace
}  // namespace helix::web
