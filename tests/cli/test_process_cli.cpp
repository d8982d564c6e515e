#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli/cli_run.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/thesis/preprocessed_text.hpp"
#include "shared_data.hpp"

namespace helix {
namespace {

using test::helixscan;

const std::string kDemo = io::testing::source_path("data/demo/wall-and-board.txt");

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ProcessCli, DemoScanGivesReportPointsAndPreprocessedText) {
  const std::string dir = test::test_dir();
  const auto r = helixscan("process " + kDemo + " -o " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("6 tours"), std::string::npos) << r.out;

  const auto report = nlohmann::json::parse(test::slurp(dir + "/out/report.json"));
  EXPECT_EQ(report["schema"], "helixscan.report/1");
  EXPECT_EQ(report["input"]["format"], "thesis-text");
  EXPECT_EQ(report["input"]["samples"], 46956);
  EXPECT_EQ(report["preprocess"]["tours"], 6);
  EXPECT_EQ(report["preprocess"]["jumps"], 0);
  const auto points = report["preprocess"]["points"].get<std::size_t>();
  EXPECT_GT(points, 30000u);
  for (const char* stage : {"read", "preprocess", "write"})
    EXPECT_TRUE(report["timing_ms"].contains(stage)) << stage;

  // The point cloud opens as a PLY with one vertex per point, in metres, inside the room.
  const io::PlyData ply = io::read_ply(dir + "/out/points.ply");
  EXPECT_EQ(ply.vertices.size(), points);
  EXPECT_EQ(ply.header.format, io::PlyFormat::binary_little_endian);
  ASSERT_NE(ply.property("tour"), nullptr);
  for (const auto& v : ply.vertices) {
    ASSERT_GE(v[0], -2.01);
    ASSERT_LE(v[0], 3.01);
    ASSERT_GE(v[1], -0.58);
  }
  const io::PreprocessedText text = io::read_preprocessed_text(dir + "/out/preprocessed.txt");
  EXPECT_EQ(text.points.size(), points);
}

TEST(ProcessCli, BoardStandsWhereTheGeneratorPutIt) {
  // The demo scan's board faces the sensor at x = 1.5 m (tools/make_demo_scan.cpp): points
  // straight ahead within its outline lie on that plane to a few millimetres.
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("process " + kDemo + " -o " + dir).exit_code, 0);
  const io::PlyData ply = io::read_ply(dir + "/points.ply");
  std::size_t on_board = 0;
  for (const auto& v : ply.vertices) {
    if (std::fabs(v[2]) < 0.35 && std::fabs(v[1]) < 0.25 && v[0] > 0 && v[0] < 2.0) {
      ++on_board;
      EXPECT_NEAR(v[0], 1.5, 0.005);
    }
  }
  EXPECT_GT(on_board, 500u);
}

TEST(ProcessCli, JsonPrintsTheReport) {
  const std::string dir = test::test_dir();
  const auto r = helixscan("process " + kDemo + " -o " + dir + " --json --format xyz");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "helixscan.report/1");
  EXPECT_TRUE(std::filesystem::exists(dir + "/points.xyz"));
  EXPECT_EQ(j["outputs"]["points"], dir + "/points.xyz");
}

TEST(ProcessCli, MalformedInputIsExit3NamingFileAndLine) {
  const std::string dir = test::test_dir();
  const std::string bad = write(dir, "bad.txt", "853 1 0.0001 31\n842 1 0.0003\n");
  const auto r = helixscan("process " + bad + " -o " + dir + "/out");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("bad.txt:2"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/report.json"));
}

TEST(ProcessCli, NotARawScanIsExit3) {
  const std::string dir = test::test_dir();
  const std::string junk = write(dir, "junk.bin", std::string("\x01\x02\x03\0 not a scan", 15));
  EXPECT_EQ(helixscan("process " + junk + " -o " + dir + "/out").exit_code, 3);
}

TEST(ProcessCli, BadUsageIsExit2) {
  const std::string dir = test::test_dir();
  EXPECT_EQ(helixscan("process " + kDemo).exit_code, 2);  // no -o
  EXPECT_EQ(helixscan("process " + kDemo + " -o " + dir + " --format stl").exit_code, 2);
  const auto r = helixscan("process " + kDemo + " -o " + dir + " --max-reported-jumps -1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("max-reported-jumps"), std::string::npos) << r.err;
  EXPECT_EQ(helixscan("process " + dir + "/missing.txt -o " + dir).exit_code, 2);
  EXPECT_EQ(helixscan("").exit_code, 2);
}

TEST(ProcessCli, BadRigProfileIsExit3NamingTheKey) {
  const std::string dir = test::test_dir();
  const std::string rig = write(dir, "rig.json", R"({"azimuth_counts": 6152})");
  const auto r = helixscan("process " + kDemo + " -o " + dir + " --rig " + rig);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("azimuth_counts"), std::string::npos) << r.err;
}

TEST(ProcessCli, EveryVerbHasHelp) {
  for (const char* verb : {"process", "inspect", "convert"}) {
    const auto r = helixscan(std::string(verb) + " --help");
    EXPECT_EQ(r.exit_code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb;
  }
}

}  // namespace
}  // namespace helix
