// PROCESS DATA through the API: a simulated scan recorded, processed, its report checked against
// the scene, the geometry fetched in binary, every download written, re-meshed without
// re-sampling.

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "web_test_util.hpp"

namespace helix::web {
namespace {

using nlohmann::json;
using test::json_of;
using test::post_json;
using test::TestServer;

std::uint32_t word(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

/// Records a short as-fast-as-possible scan of `scene`; returns its id.
std::string record(httplib::Client& c, const std::string& scene) {
  int status = 0;
  post_json(c, "/api/device", {{"spec", "sim:" + scene}, {"as_fast_as_possible", true}}, &status);
  EXPECT_EQ(status, 200);
  const json started = json::parse(post_json(
      c, "/api/acquisition",
      {{"params",
        {{"sample_rate_hz", 10000}, {"sampling_time_s", 4.0}, {"vertical_range_deg", 60}}}},
      &status));
  EXPECT_EQ(status, 201) << started.dump();
  for (int i = 0; i < 2400; ++i) {
    const json j = json_of(c.Get("/api/acquisition"));
    if (!j["summary"].is_null()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return started.value("scan", std::string());
}

// The pipeline list of `--pipeline FILE` (docs/processing.md) that PROCESS DATA takes: the
// default stages, triangulate with `tri`, line fitting when asked.
json pipeline(const json& tri, bool line_fit = false) {
  json list = json::array();
  for (const char* stage :
       {"preprocess", "resolution", "noise", "segment", "triangulate", "sharp_features"})
    list.push_back({{"stage", stage}});
  list[4].update(tri);
  if (line_fit) list.push_back({{"stage", "line_fit"}});
  return list;
}

TEST(WebProcess, RecordProcessDownloadRemesh) {
  TestServer s;
  auto c = s.client();
  const std::string id = record(*c, "two-objects");
  ASSERT_FALSE(id.empty());
  const std::string base = "/api/scans/" + id;
  int status = 0;

  // Before processing: no geometry, no re-mesh, no report.
  EXPECT_EQ(c->Get((base + "/points.bin").c_str())->status, 409);
  EXPECT_EQ(c->Get((base + "/report").c_str())->status, 404);
  post_json(*c, base + "/mesh", json::array({{{"stage", "triangulate"}, {"stepsize", 2}}}),
            &status);
  EXPECT_EQ(status, 409);
  // Invalid processing parameters are refused naming the key.
  json bad = json::parse(post_json(*c, base + "/process", pipeline({{"stepsize", 0}}), &status));
  EXPECT_EQ(status, 400);
  EXPECT_NE(bad["error"]["message"].get<std::string>().find("stepsize"), std::string::npos);
  json noisy = pipeline(json::object());
  noisy[2]["method"] = "guess";
  post_json(*c, base + "/process", noisy, &status);
  EXPECT_EQ(status, 400);
  const json unknown =
      json::parse(post_json(*c, base + "/process", json::array({{{"stage", "colour"}}}), &status));
  EXPECT_EQ(status, 400);
  EXPECT_EQ(unknown["error"]["where"], "pipeline[0] (colour)");
  EXPECT_NE(unknown["error"]["message"].get<std::string>().find("unknown stage 'colour'"),
            std::string::npos);
  // The other, older format (an object of stage parts) is no pipeline.
  post_json(*c, base + "/process", {{"triangulate", {{"stepsize", 1}}}}, &status);
  EXPECT_EQ(status, 400);
  post_json(*c, "/api/scans/no-such-scan/process", json::object(), &status);
  EXPECT_EQ(status, 404);

  const json report = json::parse(
      post_json(*c, base + "/process", pipeline({{"stepsize", 1}}, /*line_fit=*/true), &status));
  ASSERT_EQ(status, 200) << report.dump();
  EXPECT_EQ(report["schema"], "helixscan.report/1");
  EXPECT_EQ(report["input"]["format"], "hxs");
  EXPECT_EQ(report["input"]["samples"], 40000);  // 4 s at 10 000 samples/s
  EXPECT_GE(report["preprocess"]["tours"].get<int>(), 4);
  EXPECT_GT(report["mesh"]["triangles"].get<int>(), 1000);
  EXPECT_EQ(report["mesh"]["stepsize"], 1);
  // Two objects in front of the walls: at least two objects apart from the environment.
  int objects = 0;
  for (const auto& o : report["objects"]) objects += !o["environment"].get<bool>();
  EXPECT_GE(objects, 2) << report["objects"].dump();
  EXPECT_EQ(json_of(c->Get((base + "/report").c_str()))["mesh"], report["mesh"]);

  // The geometry in binary agrees with the report.
  auto pts = c->Get((base + "/points.bin").c_str());
  ASSERT_TRUE(pts);
  ASSERT_EQ(pts->status, 200);
  EXPECT_EQ(pts->body.substr(0, 4), "HXPT");
  EXPECT_EQ(word(pts->body, 8), report["preprocess"]["points"].get<std::uint32_t>());
  EXPECT_EQ(word(pts->body, 16), 6152u);
  auto mesh = c->Get((base + "/mesh.bin").c_str());
  ASSERT_TRUE(mesh);
  ASSERT_EQ(mesh->status, 200);
  EXPECT_EQ(mesh->body.substr(0, 4), "HXMS");
  EXPECT_EQ(word(mesh->body, 12), report["mesh"]["triangles"].get<std::uint32_t>());
  EXPECT_EQ(c->Get((base + "/mesh.bin?variant=line_fit").c_str())->status, 200);
  EXPECT_EQ(c->Get((base + "/mesh.bin?variant=other").c_str())->status, 400);

  // Every download.
  const json info = json_of(c->Get(base.c_str()));
  std::set<std::string> names;
  for (const auto& f : info["files"]) names.insert(f["name"]);
  for (const char* n : {"recording.hxs", "recording.txt", "report.json", "points.ply",
                        "points-ascii.ply", "points.obj", "points.pcd", "points.xyz", "points.csv",
                        "mesh.ply", "mesh.obj", "mesh-linefit.ply", "preprocessed.txt"}) {
    ASSERT_TRUE(names.count(n)) << n;
    auto f = c->Get((base + "/files/" + n).c_str());
    ASSERT_TRUE(f) << n;
    EXPECT_EQ(f->status, 200) << n;
    EXPECT_GT(f->body.size(), 100u) << n;
  }
  auto ply = c->Get((base + "/files/points-ascii.ply").c_str());
  EXPECT_EQ(ply->body.substr(0, 3), "ply");
  EXPECT_NE(ply->body.find("format ascii"), std::string::npos);
  EXPECT_EQ(c->Get((base + "/files/nothing.bin").c_str())->status, 404);

  // Re-mesh with stepsize 4 and the thesis' constants: the same mesh as processing afresh with
  // them, without re-sampling or re-reading.
  const json tri = {{"stepsize", 4}, {"horconst", 1.5}, {"verconst", 1.2}, {"diaconst", 1.5}};
  json remesh = json::array({tri});
  remesh[0]["stage"] = "triangulate";
  const json remeshed = json::parse(post_json(*c, base + "/mesh", remesh, &status));
  ASSERT_EQ(status, 200) << remeshed.dump();
  EXPECT_EQ(remeshed["mesh"]["stepsize"], 4);
  EXPECT_GT(remeshed["mesh"]["triangles"].get<int>(), 0);
  EXPECT_NE(remeshed["mesh"]["triangles"], report["mesh"]["triangles"]);
  EXPECT_EQ(json_of(c->Get((base + "/report").c_str()))["mesh"], remeshed["mesh"]);
  mesh = c->Get((base + "/mesh.bin").c_str());
  EXPECT_EQ(word(mesh->body, 16), 4u);
  EXPECT_EQ(word(mesh->body, 12), remeshed["mesh"]["triangles"].get<std::uint32_t>());
  post_json(*c, base + "/mesh", json::array({{{"stage", "noise"}, {"method", "off"}}}), &status);
  EXPECT_EQ(status, 400);  // a re-mesh changes the triangulation only
  const json fresh =
      json::parse(post_json(*c, base + "/process", pipeline(tri, /*line_fit=*/true), &status));
  ASSERT_EQ(status, 200);
  EXPECT_EQ(fresh["mesh"], remeshed["mesh"]);
}

}  // namespace
}  // namespace helix::web
