// `helixscan process` as the whole pipeline (SPEC §4, §4.1, §8): the report against the schema,
// points.ply with noise and segment filled, the meshes, `--pipeline FILE.json` and its errors,
// real-sensor scans (Kurt3D, PCD, Ouster) end to end, and the demo's outputs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "cli/cli_run.hpp"
#include "io/cloud/ply_reader.hpp"
#include "shared_data.hpp"

namespace helix {
namespace {

using nlohmann::json;
using test::CliRun;
using test::helixscan;

const std::string kDemo = io::testing::source_path("data/demo/wall-and-board.txt");
const std::string kOuster = io::testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

json read_report(const std::string& dir) {
  return json::parse(test::slurp(dir + "/report.json"));
}

bool is_xyz(const json& v) {
  return v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number();
}

// Every key and type SPEC §4.1 lists for the sections of the stages that ran.
void expect_schema_sections(const json& r) {
  EXPECT_EQ(r.at("schema"), "helixscan.report/1");
  EXPECT_TRUE(r.at("input").at("path").is_string());
  EXPECT_TRUE(r.at("input").at("format").is_string());
  EXPECT_TRUE(r.at("input").at("samples").is_number_integer());
  ASSERT_TRUE(r.at("resolution").is_array());
  ASSERT_FALSE(r.at("resolution").empty());
  for (const auto& t : r.at("resolution")) {
    EXPECT_TRUE(t.at("tour").is_number_integer());
    for (const char* k : {"average_range_mm", "horizontal_mm", "vertical_mm", "diagonal_mm"})
      EXPECT_TRUE(t.at(k).is_number() || t.at(k).is_null()) << k;
  }
  EXPECT_TRUE(r.at("noise").at("method").is_string());
  EXPECT_TRUE(r.at("noise").at("noisy_points").is_number_integer());
  EXPECT_TRUE(r.at("segmentation").at("method").is_string());
  EXPECT_TRUE(r.at("segmentation").at("segments").is_number_integer());
  ASSERT_TRUE(r.at("objects").is_array());
  for (const auto& o : r.at("objects")) {
    EXPECT_TRUE(o.at("id").is_number_integer());
    EXPECT_TRUE(o.at("environment").is_boolean());
    EXPECT_TRUE(o.at("points").is_number_integer());
    EXPECT_TRUE(is_xyz(o.at("bbox_min_mm")));
    EXPECT_TRUE(is_xyz(o.at("bbox_max_mm")));
    EXPECT_TRUE(is_xyz(o.at("plane").at("normal")));
    EXPECT_TRUE(o.at("plane").at("offset_mm").is_number());
    EXPECT_TRUE(o.at("plane").at("rms_mm").is_number() || o.at("plane").at("rms_mm").is_null());
    EXPECT_TRUE(o.at("shape").is_string());
  }
  EXPECT_TRUE(r.at("mesh").at("stepsize").is_number_integer());
  EXPECT_TRUE(r.at("mesh").at("vertices").is_number_integer());
  EXPECT_TRUE(r.at("mesh").at("triangles").is_number_integer());
  ASSERT_TRUE(r.at("timing_ms").is_object());
  for (const auto& [stage, ms] : r.at("timing_ms").items()) EXPECT_TRUE(ms.is_number()) << stage;
  for (const char* stage :
       {"read", "resolution", "noise", "segment", "triangulate", "sharp_features", "write"})
    EXPECT_TRUE(r.at("timing_ms").contains(stage)) << stage;
}

// points.ply holds one vertex per valid cell with `noisy` and `segment` as the report counts them;
// mesh.ply the report's triangles.
void expect_points_and_mesh(const json& r, const std::string& dir) {
  const io::PlyData points = io::read_ply(dir + "/points.ply");
  const io::PlyValues* noisy = points.property("noisy");
  const io::PlyValues* segment = points.property("segment");
  ASSERT_NE(noisy, nullptr);
  ASSERT_NE(segment, nullptr);
  std::uint64_t n_noisy = 0;
  std::map<int, std::uint64_t> per_object;
  for (std::size_t v = 0; v < points.vertices.size(); ++v) {
    n_noisy += noisy->values[v] != 0;
    if (segment->values[v] >= 0) ++per_object[static_cast<int>(segment->values[v])];
    if (noisy->values[v] != 0) {
      EXPECT_EQ(segment->values[v], -1) << "noisy point in an object";
    }
  }
  EXPECT_EQ(n_noisy, r.at("noise").at("noisy_points").get<std::uint64_t>());
  ASSERT_EQ(per_object.size(), r.at("objects").size());
  for (const auto& o : r.at("objects"))
    EXPECT_EQ(per_object[o.at("id").get<int>()], o.at("points").get<std::uint64_t>())
        << "object " << o.at("id");

  const io::PlyData mesh = io::read_ply(dir + "/mesh.ply");
  EXPECT_EQ(mesh.vertices.size(), r.at("mesh").at("vertices").get<std::size_t>());
  EXPECT_EQ(mesh.triangles.size(), r.at("mesh").at("triangles").get<std::size_t>());
  EXPECT_GT(mesh.triangles.size(), 0u);
}

TEST(PipelineCli, HelixScanRunsEveryStageAndWritesEveryOutput) {
  const std::string dir = test::test_dir();
  const CliRun run = helixscan("process " + kDemo + " -o " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir);
  expect_schema_sections(r);
  EXPECT_EQ(r.at("rig").at("profile"), "ar4000-helical");
  EXPECT_EQ(r.at("preprocess").at("tours"), 6);
  EXPECT_EQ(r.at("resolution").size(), 6u);
  EXPECT_EQ(r.at("noise").at("method"), "mixed");
  EXPECT_EQ(r.at("segmentation").at("method"), "constant");
  EXPECT_EQ(r.at("mesh").at("stepsize"), 1);
  EXPECT_TRUE(r.at("timing_ms").contains("preprocess"));
  EXPECT_FALSE(r.contains("line_fit"));
  // The board in front of the wall is found as an object apart from the wall.
  EXPECT_GE(r.at("objects").size(), 2u);
  expect_points_and_mesh(r, dir);
  for (const char* out : {"report", "points", "mesh", "preprocessed"})
    EXPECT_TRUE(std::filesystem::exists(r.at("outputs").at(out).get<std::string>())) << out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/mesh-linefit.ply"));
  EXPECT_NE(run.out.find("mesh.ply"), std::string::npos) << run.out;
}

TEST(PipelineCli, FlagsReachTheirStages) {
  const std::string dir = test::test_dir();
  const CliRun run = helixscan("process " + kDemo + " -o " + dir +
                               " --stepsize 5 --noise thesis --segment dietmayer --horconst 1.5 "
                               "--verconst 1.2 --diaconst 1.5 --line-fit");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir);
  EXPECT_EQ(r.at("noise").at("method"), "thesis");
  EXPECT_EQ(r.at("segmentation").at("method"), "dietmayer");
  EXPECT_EQ(r.at("mesh").at("stepsize"), 5);
  ASSERT_TRUE(r.contains("line_fit"));
  EXPECT_TRUE(r.at("line_fit").at("lines").is_array());
  EXPECT_TRUE(r.at("timing_ms").contains("line_fit"));
  const io::PlyData linefit = io::read_ply(dir + "/mesh-linefit.ply");
  EXPECT_EQ(linefit.triangles.size(),
            r.at("line_fit").at("mesh").at("triangles").get<std::size_t>());
  EXPECT_EQ(r.at("outputs").at("mesh_linefit"), dir + "/mesh-linefit.ply");
  // Stepsize 5: every vertex is on a column that is a multiple of 5 (count = column + 1).
  const io::PlyData mesh = io::read_ply(dir + "/mesh.ply");
  const io::PlyValues* count = mesh.property("count");
  ASSERT_NE(count, nullptr);
  ASSERT_FALSE(count->values.empty());
  for (const double c : count->values) ASSERT_EQ(static_cast<long>(c - 1) % 5, 0) << c;
}

TEST(PipelineCli, APipelineFileRunsItsStagesWithItsOptions) {
  const std::string dir = test::test_dir();
  const std::string file = write(dir, "p.json", R"([
    {"stage": "preprocess", "max_reported_jumps": 3},
    {"stage": "resolution"},
    {"stage": "noise", "method": "thesis"},
    {"stage": "triangulate", "stepsize": 2, "horconst": 1.5}
  ])");
  const CliRun run = helixscan("process " + kDemo + " --pipeline " + file + " -o " + dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir + "/out");
  EXPECT_EQ(r.at("noise").at("method"), "thesis");
  EXPECT_EQ(r.at("mesh").at("stepsize"), 2);
  EXPECT_FALSE(r.contains("segmentation"));  // not listed, not run
  EXPECT_FALSE(r.contains("objects"));
  EXPECT_FALSE(r.at("mesh").contains("sharp_edges"));
  EXPECT_FALSE(r.at("timing_ms").contains("segment"));

  // A flag given beside the file overrides the file's value for that key only.
  const CliRun flag =
      helixscan("process " + kDemo + " --pipeline " + file + " --stepsize 3 -o " + dir + "/flag");
  ASSERT_EQ(flag.exit_code, 0) << flag.err;
  const json rf = read_report(dir + "/flag");
  EXPECT_EQ(rf.at("mesh").at("stepsize"), 3);
  EXPECT_EQ(rf.at("noise").at("method"), "thesis");
}

TEST(PipelineCli, PipelineFileErrorsAreExit2NamingFileIndexAndKey) {
  const std::string dir = test::test_dir();
  struct Case {
    std::string name, text;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"key.json",
       R"([{"stage": "resolution"}, {"stage": "noise", "treshold": 1}])",
       {"key.json[1] (noise)", "'treshold'"}},
      {"stage.json",
       R"([{"stage": "resolution"}, {"stage": "smoothing"}])",
       {"stage.json[1]", "unknown stage 'smoothing'"}},
      {"value.json",
       R"([{"stage": "resolution"}, {"stage": "triangulate", "stepsize": -4}])",
       {"value.json[1] (triangulate)", "'stepsize'", "-4"}},
      {"type.json",
       R"([{"stage": "resolution"}, {"stage": "triangulate", "horconst": "big"}])",
       {"type.json[1] (triangulate)", "'horconst'", "a number"}},
      {"order.json",
       R"([{"stage": "triangulate"}, {"stage": "resolution"}])",
       {"order.json[1] (resolution)", "after 'triangulate'"}},
      {"syntax.json", R"([{"stage": "noise",}])", {"syntax.json", "not valid JSON"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string file = write(dir, c.name, c.text);
    const CliRun run = helixscan("process " + kDemo + " --pipeline " + file + " -o " + dir + "/o");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    for (const std::string& part : c.says)
      EXPECT_NE(run.err.find(part), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o/report.json"));
  }
  EXPECT_EQ(helixscan("process " + kDemo + " --pipeline " + dir + "/none.json -o " + dir).exit_code,
            2);
  const CliRun seg = helixscan("process " + kDemo + " --segment nearest -o " + dir + "/o");
  EXPECT_EQ(seg.exit_code, 2);
  EXPECT_NE(seg.err.find("nearest"), std::string::npos) << seg.err;
  EXPECT_EQ(helixscan("process " + kDemo + " --noise loud -o " + dir + "/o").exit_code, 2);
}

TEST(PipelineCli, Kurt3dScanGoesThroughEveryStageButPreprocessing) {
  HELIX_REQUIRE_SHARED(scan, "3dtk-kurt3d/scan000.3d");
  const std::string dir = test::test_dir();
  const CliRun run = helixscan("process " + scan + " -o " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir);
  expect_schema_sections(r);
  EXPECT_EQ(r.at("input").at("format"), "uos3d");
  EXPECT_FALSE(r.contains("preprocess"));
  EXPECT_FALSE(r.at("timing_ms").contains("preprocess"));
  EXPECT_EQ(r.at("grid").at("rows"), 226);
  EXPECT_EQ(r.at("grid").at("cols"), 360);
  EXPECT_EQ(r.at("resolution").size(), 226u);
  // A room: its floor and walls come out as environment planes.
  std::size_t environment = 0;
  for (const auto& o : r.at("objects")) environment += o.at("environment").get<bool>();
  EXPECT_GE(environment, 2u);
  expect_points_and_mesh(r, dir);
  EXPECT_FALSE(std::filesystem::exists(dir + "/preprocessed.txt"));
  EXPECT_FALSE(r.at("outputs").contains("preprocessed"));
}

TEST(PipelineCli, PcdAndOusterScansEndToEnd) {
  const std::string dir = test::test_dir();
  std::vector<std::pair<std::string, std::string>> scans = {{kOuster, "ouster_pcap"}};
  const std::string pcd =
      io::testing::shared_data("pcl-stereo-table/table_scene_mug_stereo_textured.pcd");
  if (!pcd.empty()) scans.emplace_back(pcd, "pcd");
  for (const auto& [path, format] : scans) {
    SCOPED_TRACE(path);
    const std::string out = dir + "/" + format;
    const CliRun run = helixscan("process " + path + " --line-fit -o " + out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json r = read_report(out);
    expect_schema_sections(r);
    EXPECT_EQ(r.at("input").at("format"), format);
    EXPECT_EQ(r.at("input").at("samples"), r.at("grid").at("rows").get<std::uint64_t>() *
                                               r.at("grid").at("cols").get<std::uint64_t>());
    expect_points_and_mesh(r, out);
    EXPECT_TRUE(std::filesystem::exists(out + "/mesh-linefit.ply"));
  }
}

TEST(PipelineCli, ATinyPcdIsProcessedToo) {
  const std::string dir = test::test_dir();
  const std::string pcd = write(dir, "four.pcd",
                                "VERSION .7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\n"
                                "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                                "1 2 3 40\n5 6 7 80\n");
  const CliRun run = helixscan("process " + pcd + " -o " + dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir + "/out");
  EXPECT_EQ(r.at("grid").at("points"), 2);
  EXPECT_EQ(r.at("mesh").at("triangles"), 0);  // one row: nothing to triangulate
  EXPECT_EQ(io::read_ply(dir + "/out/points.ply").vertices.size(), 2u);
}

TEST(PipelineCli, DemoWritesTheMeshAndTheFullReport) {
  const std::string dir = test::test_dir();
  const CliRun run = helixscan("demo --scene two-objects --sampling-time 2 -o " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json r = read_report(dir);
  expect_schema_sections(r);
  EXPECT_EQ(r.at("input").at("format"), "hxs");
  expect_points_and_mesh(r, dir);
  for (const char* f : {"scan.hxs", "scan.truth", "preprocessed.txt", "mesh.ply"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  EXPECT_NE(run.out.find("mesh.ply"), std::string::npos) << run.out;
  // The demo meshes with the thesis' Fig. 3.36 constants (1.5 / 1.2 / 1.5): at the SPEC's default
  // constants of 1 only the surfaces facing the sensor are meshed, a few times fewer triangles.
  const CliRun ones = helixscan(
      "demo --scene two-objects --sampling-time 2 --horconst 1 "
      "--verconst 1 --diaconst 1 -o " +
      dir + "/ones");
  ASSERT_EQ(ones.exit_code, 0) << ones.err;
  const auto triangles = r.at("mesh").at("triangles").get<double>();
  const auto triangles_at_1 = read_report(dir + "/ones").at("mesh").at("triangles").get<double>();
  EXPECT_GT(triangles, 2 * triangles_at_1) << triangles << " against " << triangles_at_1;
}

TEST(PipelineCli, ConvertMeshWritesTheProcessMeshAsObj) {
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("process " + kDemo + " -o " + dir + "/p").exit_code, 0);
  const auto triangles = read_report(dir + "/p").at("mesh").at("triangles").get<std::size_t>();
  const CliRun run = helixscan("convert " + kDemo + " -o " + dir + "/mesh.obj --mesh");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream obj(dir + "/mesh.obj");
  std::size_t faces = 0;
  for (std::string line; std::getline(obj, line);) faces += line.rfind("f ", 0) == 0;
  EXPECT_EQ(faces, triangles);
  const CliRun xyz = helixscan("convert " + kDemo + " -o " + dir + "/mesh.xyz --mesh");
  EXPECT_EQ(xyz.exit_code, 2);
  EXPECT_NE(xyz.err.find(".ply or .obj"), std::string::npos) << xyz.err;
}

}  // namespace
}  // namespace helix
