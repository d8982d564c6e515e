// The API as the page drives it: open the virtual rig, measure, plan, start sampling, watch the
// progress stream, stop; 20 watchers on a 50 000 samples/s real-time scan lose no sample.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "web_test_util.hpp"

namespace helix::web {
namespace {

using nlohmann::json;
using test::json_of;
using test::post_json;
using test::TestServer;

/// Polls GET /api/acquisition until the summary is there (or the deadline passes).
json wait_for_summary(httplib::Client& c, double timeout_s = 120) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const json j = json_of(c.Get("/api/acquisition"));
    if (j.is_object() && !j["summary"].is_null()) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return nullptr;
}

json open_device(httplib::Client& c, const std::string& spec, bool fast) {
  int status = 0;
  const std::string body =
      post_json(c, "/api/device", {{"spec", spec}, {"as_fast_as_possible", fast}}, &status);
  EXPECT_EQ(status, 200) << body;
  return json::parse(body, nullptr, false);
}

TEST(WebAcquire, DevicesListTheBuiltInScenes) {
  TestServer s;
  auto c = s.client();
  const json d = json_of(c->Get("/api/devices"));
  ASSERT_TRUE(d.is_object());
  ASSERT_FALSE(d["scenes"].empty());
  bool found = false;
  for (const auto& sc : d["scenes"]) found = found || sc["spec"] == "sim:flat-board";
  EXPECT_TRUE(found);
  EXPECT_EQ(json_of(c->Get("/api/device"))["open"], false);
  int status = 0;
  // Neither a built-in scene nor a scene file in the data directory.
  post_json(*c, "/api/device", {{"spec", "sim:no-such-scene"}}, &status);
  EXPECT_EQ(status, 404);
  post_json(*c, "/api/device", {{"spec", "warp:drive"}}, &status);
  EXPECT_EQ(status, 400);
  const json opened = open_device(*c, "sim:flat-board", true);
  EXPECT_EQ(opened["open"], true);
  EXPECT_EQ(opened["spec"], "sim:flat-board");
  EXPECT_EQ(opened["rig"]["azimuth_counts_per_rev"], 6152);
  EXPECT_EQ(json_of(c->Delete("/api/device"))["open"], false);
}

TEST(WebAcquire, PlanAndItsRefusals) {
  TestServer s;
  auto c = s.client();
  int status = 0;
  json p = json::parse(post_json(
      *c, "/api/plan",
      {{"scanner_speed_deg_s", 460}, {"mirror_speed_deg_min", 90}, {"vertical_range_deg", 60}},
      &status));
  ASSERT_EQ(status, 200) << p.dump();
  EXPECT_NEAR(p["plan"]["sampling_time_s"].get<double>(), 20.0, 1e-9);  // 2.4.10
  EXPECT_EQ(p["plan"]["recommended_sample_rate_hz"], 10000.0);          // Table 2.6: 450–470
  for (const char* k : {"min_sample_rate_hz", "actual_sample_rate_hz", "buffer_size_thesis",
                        "buffer_size_needed", "expected_tours", "points_per_tour", "warnings"})
    EXPECT_TRUE(p["plan"].contains(k)) << k;
  EXPECT_EQ(p["params"]["sample_rate_hz"], p["plan"]["recommended_sample_rate_hz"]);

  p = json::parse(post_json(*c, "/api/plan",
                            {{"buffer_size_samples", 6000}, {"callback_threshold_samples", 7000}},
                            &status));
  EXPECT_EQ(status, 400);
  EXPECT_EQ(p["error"]["where"], "--callback-threshold");
  p = json::parse(post_json(*c, "/api/plan", {{"sample_rate_hz", 60000}}, &status));
  EXPECT_EQ(status, 400);
  EXPECT_EQ(p["error"]["where"], "--sample-rate");
  p = json::parse(post_json(*c, "/api/plan", {{"no_such_key", 1}}, &status));
  EXPECT_EQ(status, 400);
  p = json::parse(post_json(*c, "/api/plan", {{"sample_rate_hz", "fast"}}, &status));
  EXPECT_EQ(status, 400);
}

TEST(WebAcquire, MeasurementsNeedAnOpenDevice) {
  TestServer s;
  auto c = s.client();
  int status = 0;
  post_json(*c, "/api/measure/temperature", json::object(), &status);
  EXPECT_EQ(status, 409);
  open_device(*c, "sim:flat-board", true);
  json t = json::parse(post_json(*c, "/api/measure/temperature", json::object(), &status));
  ASSERT_EQ(status, 200) << t.dump();
  EXPECT_GT(t["temperature_c"].get<double>(), 30.0);  // powered for 30 min: warm
  EXPECT_EQ(t["warm"], true);
  json m = json::parse(post_json(*c, "/api/measure/scanner-speed",
                                 {{"window_s", 1.0}, {"params", {{"scanner_speed_deg_s", 500}}}},
                                 &status));
  ASSERT_EQ(status, 200) << m.dump();
  EXPECT_NEAR(m["scanner_speed_deg_s"].get<double>(), 500.0, 25.0);
  m = json::parse(post_json(*c, "/api/measure/mirror-speed", {{"window_s", 1.0}}, &status));
  ASSERT_EQ(status, 200) << m.dump();
  EXPECT_NEAR(m["mirror_speed_deg_min"].get<double>(), 90.0, 5.0);
  post_json(*c, "/api/measure/max-range", {{"window_s", 1.0}}, &status);
  EXPECT_EQ(status, 200);
  post_json(*c, "/api/measure/colour", json::object(), &status);
  EXPECT_EQ(status, 400);
  post_json(*c, "/api/measure/temperature", {{"window_s", 1e6}}, &status);
  EXPECT_EQ(status, 400);
}

TEST(WebAcquire, FullSimulatedScanIsRecordedIntoItsScanFolder) {
  TestServer s;
  auto c = s.client();
  int status = 0;
  post_json(*c, "/api/acquisition", {{"params", json::object()}}, &status);
  EXPECT_EQ(status, 409);  // no device yet
  open_device(*c, "sim:flat-board", true);
  post_json(*c, "/api/acquisition", {{"params", {{"min_range_m", 5}, {"max_range_m", 4}}}},
            &status);
  EXPECT_EQ(status, 400);

  const json params = {
      {"sample_rate_hz", 10000}, {"sampling_time_s", 2.0}, {"buffer_size_samples", 20000}};
  const json started = json::parse(
      post_json(*c, "/api/acquisition", {{"params", params}, {"name", "web test"}}, &status));
  ASSERT_EQ(status, 201) << started.dump();
  const std::string id = started["scan"];
  EXPECT_EQ(started["recording"], "scans/" + id + "/recording.hxs");
  EXPECT_NE(id.find("web-test"), std::string::npos);
  post_json(*c, "/api/acquisition", {{"params", params}}, &status);
  // Either still running (409) or already done (201 for a second scan) — never disturbing this one.
  EXPECT_TRUE(status == 409 || status == 201) << status;

  const json done = wait_for_summary(*c);
  ASSERT_TRUE(done.is_object());
  const json& sum = done["summary"];
  EXPECT_EQ(sum["dropped"], 0);
  EXPECT_EQ(sum["received"], sum["written"]);
  EXPECT_NEAR(sum["received"].get<double>(), 20000.0, 1.0);  // 2 s at 10 000 samples/s
  EXPECT_GE(sum["tours"].get<int>(), 2);
  EXPECT_EQ(done["stats"]["finished"], true);

  const json info = json_of(c->Get(("/api/scans/" + done["scan"].get<std::string>()).c_str()));
  ASSERT_TRUE(info.is_object());
  EXPECT_EQ(info["summary"]["written"], sum["written"]);
  std::set<std::string> names;
  for (const auto& f : info["files"]) names.insert(f["name"]);
  EXPECT_TRUE(names.count("recording.hxs"));
  EXPECT_TRUE(names.count("acquisition.json"));
  auto rec =
      c->Get(("/api/scans/" + done["scan"].get<std::string>() + "/files/recording.hxs").c_str());
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->status, 200);
  EXPECT_EQ(rec->body.size(),
            std::filesystem::file_size(s.data() / done["recording"].get<std::string>()));
  EXPECT_NE(rec->get_header_value("Content-Disposition").find("recording.hxs"), std::string::npos);

  // The preview's tours, binary.
  auto tour = c->Get("/api/acquisition/tours/1.bin");
  ASSERT_TRUE(tour);
  ASSERT_EQ(tour->status, 200);
  EXPECT_EQ(tour->body.substr(0, 4), "HXTR");
  EXPECT_EQ(c->Get("/api/acquisition/tours/99999.bin")->status, 404);
  const json h = json_of(c->Get("/api/acquisition/history"));
  EXPECT_FALSE(h["elapsed_s"].empty());
  EXPECT_EQ(h["elapsed_s"].size(), h["buffer_fill"].size());

  const json scans = json_of(c->Get("/api/scans"));
  EXPECT_FALSE(scans["scans"].empty());
}

/// One watcher of the progress stream, reading until `finished` (or `quit_after` events).
struct StreamWatcher {
  int stats = 0, tours = 0, finished = 0;
  std::uint64_t last_received = 0;
  bool monotonic = true;
  std::string buffer;

  bool feed(const char* data, std::size_t n, int quit_after) {
    buffer.append(data, n);
    for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos;) {
      const std::string ev = buffer.substr(0, end);
      buffer.erase(0, end + 2);
      const auto name_at = ev.find("event: ");
      const auto data_at = ev.find("data: ");
      if (name_at == std::string::npos || data_at == std::string::npos) continue;
      const std::string name = ev.substr(name_at + 7, ev.find('\n', name_at) - name_at - 7);
      const json j = json::parse(ev.substr(data_at + 6), nullptr, false);
      if (name == "stats") {
        ++stats;
        const auto r = j["stats"]["received"].get<std::uint64_t>();
        monotonic = monotonic && r >= last_received;
        last_received = r;
      } else if (name == "tour") {
        ++tours;
      } else if (name == "finished") {
        ++finished;
        return false;
      }
      if (quit_after > 0 && stats + tours >= quit_after) return false;
    }
    return true;
  }
};

TEST(WebAcquire, TwentyWatchersOnA50kRealTimeScanDropNothing) {
  TestServer s;
  auto c = s.client();
  open_device(*c, "sim:two-objects", /*fast=*/false);  // paced in real time

  constexpr int kWatchers = 20;
  std::vector<StreamWatcher> watchers(kWatchers);
  std::vector<std::thread> threads;
  std::atomic<int> connected{0};
  for (int i = 0; i < kWatchers; ++i) {
    threads.emplace_back([&, i] {
      auto wc = s.client();
      // Every fourth watcher walks away early: a vanished client must not matter either.
      const int quit_after = i % 4 == 3 ? 3 : 0;
      bool counted = false;
      wc->Get("/api/acquisition/events", [&](const char* data, std::size_t n) {
        if (!counted) {
          connected.fetch_add(1);
          counted = true;
        }
        return watchers[static_cast<std::size_t>(i)].feed(data, n, quit_after);
      });
    });
  }
  for (int tries = 0; connected.load() < kWatchers && tries < 200; ++tries)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_EQ(connected.load(), kWatchers);

  int status = 0;
  const json started = json::parse(post_json(*c, "/api/acquisition",
                                             {{"params",
                                               {{"sample_rate_hz", 50000},
                                                {"sampling_time_s", 3.0},
                                                {"buffer_size_samples", 25000},
                                                {"callback_threshold_samples", 1000},
                                                {"scanner_speed_deg_s", 600}}}},
                                             &status));
  ASSERT_EQ(status, 201) << started.dump();
  const json done = wait_for_summary(*c, 60);
  for (auto& t : threads) t.join();
  ASSERT_TRUE(done.is_object());
  const json& sum = done["summary"];
  EXPECT_EQ(sum["dropped"], 0) << sum.dump();
  EXPECT_EQ(sum["gaps"], 0);
  EXPECT_EQ(sum["received"], sum["written"]);
  EXPECT_NEAR(sum["received"].get<double>(), 150000.0, 1.0);  // 3 s at 50 000 samples/s
  for (int i = 0; i < kWatchers; ++i) {
    const auto& w = watchers[static_cast<std::size_t>(i)];
    EXPECT_TRUE(w.monotonic) << i;
    if (i % 4 == 3) continue;
    EXPECT_EQ(w.finished, 1) << "watcher " << i;
    EXPECT_GE(w.stats, 8) << "watcher " << i;  // 3 s at 4 snapshots a second
    EXPECT_GE(w.tours, 4) << "watcher " << i;  // 600 deg/s for 3 s: 5 tours begun
  }
}

TEST(WebAcquire, StopEndsAScanCleanlyAndTheDeviceIsBusyMeanwhile) {
  TestServer s;
  auto c = s.client();
  open_device(*c, "sim:flat-board", false);
  int status = 0;
  post_json(*c, "/api/acquisition",
            {{"params", {{"sample_rate_hz", 5000}, {"sampling_time_s", 30.0}}}}, &status);
  ASSERT_EQ(status, 201);
  std::this_thread::sleep_for(std::chrono::milliseconds(600));
  post_json(*c, "/api/device", {{"spec", "sim:cylinder"}}, &status);
  EXPECT_EQ(status, 409);
  EXPECT_EQ(c->Delete("/api/device")->status, 409);
  post_json(*c, "/api/measure/temperature", json::object(), &status);
  EXPECT_EQ(status, 409);
  post_json(*c, "/api/acquisition/stop", json::object(), &status);
  EXPECT_EQ(status, 200);
  const json done = wait_for_summary(*c, 20);
  ASSERT_TRUE(done.is_object());
  EXPECT_EQ(done["summary"]["stop_reason"], "stop_requested");
  EXPECT_EQ(done["summary"]["dropped"], 0);
  EXPECT_EQ(done["summary"]["received"], done["summary"]["written"]);
  EXPECT_LT(done["summary"]["received"].get<double>(), 5000.0 * 10);
  // The device is free again.
  EXPECT_EQ(json_of(c->Delete("/api/device"))["open"], false);
}

TEST(WebAcquire, ServerStopFinalisesARunningRecording) {
  std::string recording;
  std::filesystem::path data;
  {
    TestServer s;
    data = s.data();
    auto c = s.client();
    open_device(*c, "sim:flat-board", false);
    int status = 0;
    const json started = json::parse(
        post_json(*c, "/api/acquisition",
                  {{"params", {{"sample_rate_hz", 5000}, {"sampling_time_s", 30.0}}}}, &status));
    ASSERT_EQ(status, 201);
    recording = started["recording"];
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    post_json(*c, "/api/exit", json::object(), &status);
    EXPECT_EQ(status, 200);
    s.server->wait();
  }  // stop(): the acquisition is stopped and written before the server goes
  const auto dir = (data / recording).parent_path();
  std::ifstream in(dir / "acquisition.json");
  const json sum = json::parse(in, nullptr, false);
  ASSERT_TRUE(sum.is_object());
  EXPECT_EQ(sum["stop_reason"], "stop_requested");
  EXPECT_EQ(sum["received"], sum["written"]);
  EXPECT_GT(sum["written"].get<int>(), 0);
}

}  // namespace
}  // namespace helix::web
