#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "io/cloud/ply_reader.hpp"
#include "io/thesis/thesis_text.hpp"
#include "shared_data.hpp"

namespace helix {
namespace {

using test::helixscan;

const std::string kDemo = io::testing::source_path("data/demo/wall-and-board.txt");

TEST(ConvertCli, TextToRecordingAndBackKeepsEverySample) {
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/scan.hxs").exit_code, 0);
  const auto rec = io::read_recording(dir + "/scan.hxs");
  EXPECT_TRUE(rec.recovery.intact());
  const auto original = io::read_thesis_text(kDemo, default_rig_profile());
  EXPECT_EQ(rec.samples, original.samples);

  ASSERT_EQ(helixscan("convert " + dir + "/scan.hxs -o " + dir + "/back.txt").exit_code, 0);
  EXPECT_EQ(io::read_thesis_text(dir + "/back.txt", default_rig_profile()).samples,
            original.samples);
}

TEST(ConvertCli, RawScanToEveryPointFormat) {
  const std::string dir = test::test_dir();
  for (const char* ext : {"ply", "obj", "pcd", "xyz", "csv"}) {
    const std::string out = dir + "/points." + ext;
    const auto r = helixscan("convert " + kDemo + " -o " + out);
    EXPECT_EQ(r.exit_code, 0) << ext << ": " << r.err;
    EXPECT_GT(std::filesystem::file_size(out), 100000u) << ext;
  }
  ASSERT_EQ(helixscan("convert " + kDemo + " --preprocessed -o " + dir + "/pre.txt").exit_code, 0);
  EXPECT_NE(test::slurp(dir + "/pre.txt").find("x_mm"), std::string::npos);
}

TEST(ConvertCli, PlyToOtherFormatsAndAsciiPly) {
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/a.ply").exit_code, 0);
  ASSERT_EQ(helixscan("convert " + dir + "/a.ply -o " + dir + "/b.ply --ascii").exit_code, 0);
  const auto a = io::read_ply(dir + "/a.ply");
  const auto b = io::read_ply(dir + "/b.ply");
  EXPECT_EQ(b.header.format, io::PlyFormat::ascii);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(io::cloud_from_ply(a), io::cloud_from_ply(b));
  EXPECT_EQ(helixscan("convert " + dir + "/a.ply -o " + dir + "/c.obj").exit_code, 0);
}

TEST(ConvertCli, ImpossibleConversionsAreExit2) {
  const std::string dir = test::test_dir();
  ASSERT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/a.ply").exit_code, 0);
  EXPECT_EQ(helixscan("convert " + dir + "/a.ply -o " + dir + "/a.txt").exit_code, 2);
  EXPECT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/a.stl").exit_code, 2);
  EXPECT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/a.ply --preprocessed").exit_code, 2);
  ASSERT_EQ(helixscan("convert " + kDemo + " -o " + dir + "/s.hxs").exit_code, 0);
  EXPECT_EQ(helixscan("convert " + dir + "/s.hxs -o " + dir + "/t.hxs").exit_code, 2);
}

}  // namespace
}  // namespace helix
