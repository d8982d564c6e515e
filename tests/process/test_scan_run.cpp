// One scan from its file through every stage (process/scan_run.hpp, scan_outputs.hpp): the same
// grid, mesh and report as the stages called one by one; the progress steps; the channels
// dropped; a real-sensor organized scan as a grid; the files written and their report keys.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <vector>

#include "core/error.hpp"
#include "io/sensors/organized_scan.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/raw_scan.hpp"
#include "process/pipeline_report.hpp"
#include "process/scan_outputs.hpp"
#include "process/scan_run.hpp"
#include "shared_data.hpp"

namespace helix::process {
namespace {

const std::string kDemo = io::testing::source_path("data/demo/wall-and-board.txt");
const std::string kOuster = io::testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");

PipelineOptions with_line_fit() {
  PipelineOptions o;
  o.stages = PipelineOptions::default_stages(/*line_fit=*/true);
  return o;
}

TEST(ScanRun, RawScanAsTheStagesOneByOne) {
  const PipelineOptions options = with_line_fit();
  std::vector<std::uint64_t> steps;
  ProcessedScan scan =
      process_scan({kDemo, ""}, options, [&](std::uint64_t done) { steps.push_back(done); });

  const io::RawScan raw = io::load_raw_scan(kDemo);
  PreprocessResult pre = preprocess(raw.samples, raw.rig, options.preprocess);
  const PipelineResult direct = run_pipeline(pre.grid, options);

  ASSERT_TRUE(scan.pre && scan.rig);
  EXPECT_EQ(scan.rig->name, raw.rig.name);
  EXPECT_EQ(scan.input.path, kDemo);
  EXPECT_EQ(scan.input.format, "thesis-text");
  EXPECT_EQ(scan.input.samples, raw.samples.size());
  EXPECT_EQ(scan.pre->points, pre.points);
  ASSERT_TRUE(scan.result.mesh && direct.mesh);
  EXPECT_EQ(scan.result.mesh->triangles, direct.mesh->triangles);
  ASSERT_TRUE(scan.result.mesh_linefit && direct.mesh_linefit);
  EXPECT_EQ(scan.result.mesh_linefit->triangles, direct.mesh_linefit->triangles);
  EXPECT_EQ(&scan.grid(), &scan.pre->grid);
  const auto x = scan.grid().get<double>(channel::kXM),
             x_direct = pre.grid.get<double>(channel::kXM);
  ASSERT_EQ(x.size(), x_direct.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    differ += !(x[k] == x_direct[k] || (std::isnan(x[k]) && std::isnan(x_direct[k])));
  EXPECT_EQ(differ, 0u);

  // No later stage reads the beam angles, E2 or the sample counts: they are gone.
  for (const auto name : {channel::kQ1Rad, channel::kQ2Rad, channel::kE2Deg, channel::kSamples})
    EXPECT_FALSE(scan.grid().has(name)) << name;
  EXPECT_TRUE(scan.grid().has(channel::kSegment));

  // Read, preprocess, then one step a grid stage, up to processing_steps.
  std::vector<std::uint64_t> expected;
  for (std::uint64_t i = 1; i <= processing_steps(options); ++i) expected.push_back(i);
  EXPECT_EQ(steps, expected);
  ASSERT_EQ(scan.read_times.size(), 2u);
  EXPECT_EQ(scan.read_times[0].first, "read");
  EXPECT_EQ(scan.read_times[1].first, "preprocess");

  // The report: the preprocessing's sections, then every stage's, timing_ms last.
  const nlohmann::ordered_json report = processing_report(scan);
  EXPECT_EQ(report["preprocess"]["points"], pre.points);
  EXPECT_EQ(report["mesh"]["triangles"], direct.mesh->triangles.size());
  EXPECT_TRUE(report.contains("line_fit"));
  EXPECT_EQ(report.back().size(), 2u + direct.timing_ms.size());
  EXPECT_EQ(std::prev(report.end()).key(), "timing_ms");
}

TEST(ScanRun, RigOverrideAndRerun) {
  PipelineOptions options;
  EXPECT_THROW(process_scan({kDemo, "no-such-rig.json"}, options), Error);
  ProcessedScan scan = process_scan({kDemo, "ar4000-helical"}, options);
  const std::size_t triangles = scan.result.mesh->triangles.size();
  options.triangulate.stepsize = 2;
  rerun_pipeline(scan, options);
  EXPECT_EQ(scan.options.triangulate.stepsize, 2);
  EXPECT_LT(scan.result.mesh->triangles.size(), triangles);
  EXPECT_EQ(processing_report(scan)["mesh"]["stepsize"], 2);
}

TEST(ScanRun, OrganizedScanIsAGridUnlessRawOnly) {
  std::vector<std::uint64_t> steps;
  const ProcessedScan scan =
      process_scan({kOuster, ""}, {}, [&](std::uint64_t done) { steps.push_back(done); });
  EXPECT_FALSE(scan.pre);
  EXPECT_FALSE(scan.rig);
  EXPECT_EQ(scan.input.format, io::to_string(io::detect_organized_format(kOuster)));
  EXPECT_EQ(scan.input.samples, scan.grid().size());
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.front(), 2u);  // no preprocessing step of its own
  EXPECT_EQ(steps.back(), processing_steps({}));
  const nlohmann::ordered_json report = processing_report(scan);
  EXPECT_TRUE(report.contains("grid"));
  EXPECT_FALSE(report.contains("preprocess"));

  EXPECT_THROW(process_scan({kOuster, "", /*organized_ok=*/false}, {}), Error);
}

TEST(ScanOutputs, PointsAndMeshesWhereTheStagesRan) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "scan_outputs";
  std::filesystem::create_directories(dir);
  const auto in_dir = [&](const std::string& name) { return (dir / name).string(); };

  const ProcessedScan scan = process_scan({kDemo, ""}, with_line_fit());
  std::vector<WrittenFile> files = write_geometry_files(scan, in_dir, "ply", /*ascii=*/true);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].key, "points");
  EXPECT_EQ(files[0].name, "points.ply");
  EXPECT_EQ(files[1].key, "mesh");
  EXPECT_EQ(files[1].name, "mesh.ply");
  EXPECT_EQ(files[2].key, "mesh_linefit");
  EXPECT_EQ(files[2].name, "mesh-linefit.ply");
  EXPECT_EQ(files[1].path, in_dir("mesh.ply"));
  const io::PlyData mesh = io::read_ply(files[1].path);
  EXPECT_EQ(mesh.triangles.size(), scan.result.mesh->triangles.size());
  EXPECT_EQ(io::read_ply(files[0].path).vertices.size(), scan.pre->points);

  PipelineOptions points_only;
  points_only.stages = {Stage::preprocess, Stage::resolution};
  files = write_geometry_files(process_scan({kDemo, ""}, points_only), in_dir, "xyz");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].name, "points.xyz");
  EXPECT_TRUE(std::filesystem::is_regular_file(in_dir("points.xyz")));
}

}  // namespace
}  // namespace helix::process
