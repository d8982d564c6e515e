// `inspect`, `convert` and `process` on real-sensor organized scans (docs/formats.md "Real-sensor
// scans read by helixscan"): the Ouster frame in tests/data/real, the others from
// HELIX_SHARED_DATA_DIR when it is there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/cli_run.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/cloud/ply_reader.hpp"
#include "shared_data.hpp"

namespace helix {
namespace {

using test::CliRun;
using test::helixscan;

const std::string kOuster = io::testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");

nlohmann::json inspect_json(const std::string& path) {
  const CliRun r = helixscan("inspect --json " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

std::string write(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(RealScansCli, InspectOusterCapture) {
  const auto j = inspect_json(kOuster);
  EXPECT_EQ(j.at("format"), "ouster_pcap");
  EXPECT_EQ(j.at("organized"), true);
  EXPECT_EQ(j.at("helix"), false);
  EXPECT_EQ(j.at("rows"), 32);
  EXPECT_EQ(j.at("cols"), 1024);
  EXPECT_EQ(j.at("cells"), 32768);
  EXPECT_EQ(j.at("valid_points"), 27310);  // as tests/io/test_real_organized_scan.cpp reads it
  std::vector<std::string> names;
  for (const auto& c : j.at("channels")) names.push_back(c.at("name"));
  for (const char* want : {"range_m", "x_m", "y_m", "z_m", "valid", "amplitude"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  const auto& e = j.at("extents_m");
  for (const char* axis : {"x", "y", "z"}) {
    EXPECT_LT(e.at(axis)[0].get<double>(), e.at(axis)[1].get<double>()) << axis;
    EXPECT_LT(std::abs(e.at(axis)[0].get<double>()), 250.0) << axis;  // the OS-1 reaches ~120 m+
  }
  EXPECT_GT(j.at("range_m")[0].get<double>(), 0.0);

  const CliRun text = helixscan("inspect " + kOuster);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("Ouster libpcap capture"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("32 × 1024 (rows × cols), 27310 valid points of 32768 cells"),
            std::string::npos)
      << text.out;
}

TEST(RealScansCli, ConvertWritesExactlyTheValidCells) {
  const std::string dir = test::test_dir();
  const CliRun r = helixscan("convert " + kOuster + " -o " + dir + "/os1.ply");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("27310 points"), std::string::npos) << r.out;
  const io::PlyData ply = io::read_ply(dir + "/os1.ply");
  const Grid g = io::read_organized_scan(kOuster);
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  const auto x = g.get<double>(channel::kXM), y = g.get<double>(channel::kYM),
             z = g.get<double>(channel::kZM);
  ASSERT_EQ(ply.vertices.size(), 27310u);
  std::size_t v = 0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (!valid[k]) continue;
    ASSERT_NEAR(ply.vertices[v][0], x[k], 1e-5) << k;  // float32 in the file
    ASSERT_NEAR(ply.vertices[v][1], y[k], 1e-5) << k;
    ASSERT_NEAR(ply.vertices[v][2], z[k], 1e-5) << k;
    ++v;
  }
  for (const char* ext : {"pcd", "xyz", "obj", "csv"}) {
    const std::string out = dir + "/os1." + ext;
    EXPECT_EQ(helixscan("convert " + kOuster + " -o " + out).exit_code, 0) << ext;
    EXPECT_GT(std::filesystem::file_size(out), 27310u * 6) << ext;
  }
  std::ifstream xyz(dir + "/os1.xyz");
  std::size_t lines = 0;
  for (std::string line; std::getline(xyz, line);) ++lines;
  EXPECT_EQ(lines, 27310u);
  // The written PCD reads back as the same points.
  const auto back = inspect_json(dir + "/os1.pcd");
  EXPECT_EQ(back.at("format"), "pcd");
  EXPECT_EQ(back.at("valid_points"), 27310);
  const auto orig = inspect_json(kOuster);
  for (const char* axis : {"x", "y", "z"})
    for (std::size_t i : {0u, 1u})
      EXPECT_NEAR(back.at("extents_m").at(axis)[i].get<double>(),
                  orig.at("extents_m").at(axis)[i].get<double>(), 1e-4);
}

TEST(RealScansCli, ConvertToARawFormatIsExit2) {
  const std::string dir = test::test_dir();
  for (const char* ext : {"txt", "hxs"}) {
    const CliRun r = helixscan("convert " + kOuster + " -o " + dir + "/out." + ext);
    EXPECT_EQ(r.exit_code, 2) << ext;
    EXPECT_NE(r.err.find("converts to .ply, .obj, .pcd, .xyz, .csv or .las"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/out." + ext));
  }
}

TEST(RealScansCli, ProcessRunsTheStagesAfterPreprocessing) {
  // A real-sensor scan is points already: every stage but preprocessing runs on its grid
  // (tests/cli/test_pipeline_cli.cpp checks the outputs in detail).
  const std::string dir = test::test_dir();
  const CliRun r = helixscan("process " + kOuster + " -o " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(test::slurp(dir + "/out/report.json"));
  EXPECT_EQ(report.at("input").at("format"), "ouster_pcap");
  EXPECT_FALSE(report.contains("preprocess"));
  EXPECT_EQ(report.at("grid").at("points"), 27310);
  EXPECT_TRUE(report.contains("mesh"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/preprocessed.txt"));
}

TEST(RealScansCli, AnAsciiPcdOfFourFieldsIsNotTakenForThesisText) {
  // Header lines, then rows of four numbers: the thesis text looks the same to a naive check.
  const std::string dir = test::test_dir();
  const std::string pcd = write(dir, "four.pcd",
                                "VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                                "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                                "1 2 3 40\n5 6 7 80\n");
  const auto j = inspect_json(pcd);
  EXPECT_EQ(j.at("format"), "pcd");
  EXPECT_EQ(j.at("valid_points"), 2);
  EXPECT_EQ(j.at("extents_m").at("x"), nlohmann::json::array({1.0, 5.0}));
  EXPECT_EQ(helixscan("convert " + pcd + " -o " + dir + "/four.xyz").exit_code, 0);
  EXPECT_EQ(helixscan("process " + pcd + " -o " + dir + "/out").exit_code, 0);
}

TEST(RealScansCli, SharedScansInspectAndConvert) {
  HELIX_REQUIRE_SHARED(uos, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(
      pcd, "pcl-stereo-table/table_scene_mug_stereo_textured.pcd");  // binary_compressed
  HELIX_REQUIRE_SHARED(sick, "sick-tim781s/tim781s_scans.csv");
  struct Case {
    std::string path, format;
    int rows, cols;
  };
  const std::string dir = test::test_dir();
  for (const Case& c : {Case{uos, "uos3d", 226, 360}, Case{pcd, "pcd", 480, 640},
                        Case{sick, "sick_csv", 140, 811}}) {
    SCOPED_TRACE(c.path);
    const auto j = inspect_json(c.path);
    EXPECT_EQ(j.at("format"), c.format);
    EXPECT_EQ(j.at("rows"), c.rows);
    EXPECT_EQ(j.at("cols"), c.cols);
    const auto valid = j.at("valid_points").get<std::uint64_t>();
    EXPECT_GT(valid, 0u);
    EXPECT_LE(valid, static_cast<std::uint64_t>(c.rows * c.cols));
    const std::string out = dir + "/" + c.format + ".ply";
    const CliRun r = helixscan("convert " + c.path + " -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(io::read_ply(out).vertices.size(), valid);
    EXPECT_EQ(helixscan("process " + c.path + " -o " + dir + "/" + c.format).exit_code, 0);
  }
}

}  // namespace
}  // namespace helix
