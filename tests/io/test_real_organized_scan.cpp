// read_organized_scan: every real format by content, and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/sensors/organized_scan.hpp"
#include "real_scan_checks.hpp"

namespace helix::io {
namespace {

using testing::expect_error;

std::string ouster_pcap() {
  return testing::repo_data("ouster-os1-32/OS-1-32-G_v2.1.1_1024x10.pcap");
}

TEST(RealOrganizedScan, OusterCaptureWithItsMetadata) {
  EXPECT_EQ(detect_organized_format(ouster_pcap()), OrganizedFormat::ouster_pcap);
  EXPECT_EQ(ouster_metadata_path("/a/b.c/x.pcap"), "/a/b.c/x.json");
  const Grid g = read_organized_scan(ouster_pcap());
  EXPECT_EQ(g.rows(), 32u);
  EXPECT_EQ(g.cols(), 1024u);
  EXPECT_EQ(testing::valid_count(g), 27310u);
}

TEST(RealOrganizedScan, SharedScansByContent) {
  HELIX_REQUIRE_SHARED(uos, "3dtk-kurt3d/scan000.3d");
  HELIX_REQUIRE_SHARED(pcd, "pcl-stereo-table/table_scene_mug_stereo_textured.pcd");
  HELIX_REQUIRE_SHARED(sick, "sick-tim781s/tim781s_scans.csv");
  struct Case {
    std::string path;
    OrganizedFormat format;
    std::size_t rows, cols;
  };
  for (const Case& c :
       {Case{uos, OrganizedFormat::uos3d, 226, 360}, Case{pcd, OrganizedFormat::pcd, 480, 640},
        Case{sick, OrganizedFormat::sick_csv, 140, 811}}) {
    EXPECT_EQ(detect_organized_format(c.path), c.format) << c.path;
    const Grid g = read_organized_scan(c.path);
    EXPECT_EQ(g.rows(), c.rows) << c.path;
    EXPECT_EQ(g.cols(), c.cols) << c.path;
    EXPECT_FALSE(g.is_helix());
    for (const auto ch :
         {channel::kRangeM, channel::kXM, channel::kYM, channel::kZM, channel::kValid})
      EXPECT_TRUE(g.has(ch)) << c.path << " lacks " << ch;
  }
}

TEST(OrganizedScan, RecognisedByContentNotByExtension) {
  const testing::TempDir dir;
  const std::string a = dir.file("scan.txt"), b = dir.file("cloud.dat"), c = dir.file("x.log");
  testing::spit(a, "2 x 0\n1 2 3\n4 5 6\n");
  testing::spit(b,
                "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n");
  testing::spit(c, "# header\n7;8;-45;1;1;1000;500\n");
  EXPECT_EQ(detect_organized_format(a), OrganizedFormat::uos3d);
  EXPECT_EQ(detect_organized_format(b), OrganizedFormat::pcd);
  EXPECT_EQ(detect_organized_format(c), OrganizedFormat::sick_csv);
  EXPECT_EQ(read_organized_scan(a).rows(), 1u);
  EXPECT_EQ(read_organized_scan(b).cols(), 1u);
  EXPECT_EQ(read_organized_scan(c).cols(), 1u);
  EXPECT_STREQ(to_string(OrganizedFormat::sick_csv), "sick_csv");
}

TEST(OrganizedScan, RefusesWhatItCannotRead) {
  using E = ErrorKind;
  const testing::TempDir dir;
  const std::string text = dir.file("notes.3d"), empty = dir.file("empty.pcd"),
                    lone = dir.file("lone.pcap");
  testing::spit(text, "hello\n");
  testing::spit(empty, "");
  std::filesystem::copy_file(ouster_pcap(), lone);
  expect_error([&] { read_organized_scan(text); }, E::input,
               {text, "not an organized scan", "3DTK", "Ouster", "PCD", "SICK"});
  expect_error([&] { read_organized_scan(empty); }, E::input, {empty, "not an organized scan"});
  expect_error([&] { read_organized_scan(lone); }, E::input,
               {lone, "metadata beside it", dir.file("lone.json")});
  expect_error([&] { read_organized_scan(dir.file("absent.pcd")); }, E::input,
               {"absent.pcd", "cannot open"});
  // A recognised format that is malformed reports the reader's own message.
  const std::string bad = dir.file("bad.3d");
  testing::spit(bad, "3 x 1\n1 2\n");
  expect_error([&] { read_organized_scan(bad); }, E::input, {bad + ":2", "x y z"});
}

}  // namespace
}  // namespace helix::io
