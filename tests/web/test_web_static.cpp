// The front end's static files (src/web/static_files.*): the encodings stored at build time sent
// as they are, validators and 304, a year's cache for versioned vendor files, no way out of the
// web directory; and the "no acquisition" state a freshly loaded page reads.
#include <gtest/gtest.h>

#include <fstream>

#include "web/static_files.hpp"
#include "web_test_util.hpp"

namespace helix::web {
namespace {

namespace fs = std::filesystem;
using test::TestServer;

void write(const fs::path& p, const std::string& bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << bytes;
}

struct StaticServer {
  StaticServer() {
    // Beside the test's folder, which TestServer empties when it starts.
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path web = fs::path(::testing::TempDir()) / "helixscan-web-static" / info->name();
    fs::remove_all(web);
    write(web / "index.html", "<!doctype html><p>identity</p>");
    write(web / "index.html.br", "BROTLI-BYTES");
    write(web / "index.html.gz", "GZIP-BYTES");
    write(web / "js/main.js", "export const x = 1;\n");
    write(web / "vendor/three-1.0.0-abc/three.module.js", "export default 3;\n");
    ServerOptions o;
    o.web_dir = web.string();
    server = std::make_unique<TestServer>(o);
  }
  /// A client that shows the bytes as sent (the stored "compressed" files here are not).
  std::unique_ptr<httplib::Client> client() const {
    auto c = server->client();
    c->set_decompress(false);
    return c;
  }
  std::unique_ptr<TestServer> server;
};

TEST(WebStatic, ChoosesTheStoredEncodingTheBrowserAccepts) {
  EXPECT_EQ(choose_encoding("gzip, deflate, br", true, true), "br");
  EXPECT_EQ(choose_encoding("gzip, deflate", true, true), "gzip");
  EXPECT_EQ(choose_encoding("br;q=0, gzip", true, true), "gzip");
  EXPECT_EQ(choose_encoding("*", true, false), "br");
  EXPECT_EQ(choose_encoding("", true, true), "");
  EXPECT_EQ(choose_encoding("br", false, true), "");
}

TEST(WebStatic, VersionedVendorFilesAreKeptForAYearTheRestRevalidated) {
  EXPECT_EQ(cache_control_for("/vendor/three-1.0.0-abc/three.module.js"),
            "public, max-age=31536000, immutable");
  EXPECT_EQ(cache_control_for("/index.html"), "no-cache");
  EXPECT_EQ(cache_control_for("/js/main.js"), "no-cache");
}

TEST(WebStatic, ServesThePrecompressedFileWithItsEncodingAndValidators) {
  StaticServer s;
  auto c = s.client();
  auto br = c->Get("/", {{"Accept-Encoding", "gzip, br"}});
  ASSERT_TRUE(br);
  EXPECT_EQ(br->status, 200);
  EXPECT_EQ(br->get_header_value("Content-Encoding"), "br");
  EXPECT_EQ(br->get_header_value("Vary"), "Accept-Encoding");
  EXPECT_EQ(br->get_header_value("Cache-Control"), "no-cache");
  EXPECT_EQ(br->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(br->body, "BROTLI-BYTES");  // the stored bytes, not compressed again
  const std::string etag = br->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_FALSE(br->get_header_value("Last-Modified").empty());

  auto gz = c->Get("/index.html", {{"Accept-Encoding", "gzip"}});
  ASSERT_TRUE(gz);
  EXPECT_EQ(gz->get_header_value("Content-Encoding"), "gzip");
  EXPECT_EQ(gz->body, "GZIP-BYTES");
  EXPECT_NE(gz->get_header_value("ETag"), etag);  // another representation, another tag

  auto plain = c->Get("/index.html", {{"Accept-Encoding", "identity"}});
  ASSERT_TRUE(plain);
  EXPECT_FALSE(plain->has_header("Content-Encoding"));
  EXPECT_EQ(plain->body, "<!doctype html><p>identity</p>");

  auto again = c->Get("/", {{"Accept-Encoding", "gzip, br"}, {"If-None-Match", etag}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 304);
  EXPECT_TRUE(again->body.empty());
  EXPECT_EQ(again->get_header_value("ETag"), etag);
  auto changed = c->Get("/", {{"Accept-Encoding", "gzip, br"}, {"If-None-Match", "\"other\""}});
  ASSERT_TRUE(changed);
  EXPECT_EQ(changed->status, 200);
}

TEST(WebStatic, AJavaScriptFileWithoutACompressedCopyIsSentAsItIs) {
  StaticServer s;
  auto c = s.client();
  auto js = c->Get("/js/main.js", {{"Accept-Encoding", "gzip, br"}});
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_FALSE(js->has_header("Content-Encoding"));
  EXPECT_EQ(js->body, "export const x = 1;\n");
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  auto vendor = c->Get("/vendor/three-1.0.0-abc/three.module.js");
  ASSERT_TRUE(vendor);
  EXPECT_EQ(vendor->get_header_value("Cache-Control"), "public, max-age=31536000, immutable");
}

TEST(WebStatic, NothingOutsideTheWebDirectory) {
  StaticServer s;
  auto c = s.client();
  for (const char* path : {"/../data/x", "/js/../../etc/passwd", "/nope.js", "/%2e%2e/etc/passwd"}) {
    auto r = c->Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
  }
  auto api = c->Get("/api/no-such-endpoint");
  ASSERT_TRUE(api);
  EXPECT_EQ(api->status, 404);
}

TEST(WebStatic, BeforeAnyAcquisitionTheStateSaysSoWithA200) {
  StaticServer s;
  auto c = s.client();
  auto r = c->Get("/api/acquisition");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const auto j = nlohmann::json::parse(r->body);
  EXPECT_EQ(j["running"], false);
  EXPECT_TRUE(j["scan"].is_null());
  EXPECT_TRUE(j["stats"].is_null());
}

}  // namespace
}  // namespace helix::web
