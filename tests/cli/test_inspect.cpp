#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/cli_run.hpp"
#include "io/hxs_fixture.hpp"

namespace helix {
namespace {

using test::CliRun;
using test::helixscan;
using test::slurp;

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = io::test::temp_path(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(Inspect, IntactRecordingAsJson) {
  const std::string path = io::test::temp_path("inspect_ok.hxs");
  io::test::write_small(path);
  const CliRun r = helixscan("inspect " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "hxs");
  EXPECT_EQ(j.at("format_version"), 1);
  EXPECT_EQ(j.at("device").at("name"), "sim:flat-board");
  EXPECT_EQ(j.at("rig_profile").at("name"), "test-rig");
  EXPECT_EQ(j.at("acquisition").at("sample_rate_hz"), 20000.0);
  EXPECT_EQ(j.at("samples"), 8);
  EXPECT_EQ(j.at("gaps"), 1);
  EXPECT_EQ(j.at("lost_samples"), 4);
  EXPECT_EQ(j.at("chunks").at("total"), 4);
  EXPECT_EQ(j.at("first_sample_time_ns"), 0);
  EXPECT_EQ(j.at("last_sample_time_ns"), 700000);
  EXPECT_EQ(j.at("clean_close"), true);
  EXPECT_EQ(j.at("recovery").at("intact"), true);
}

TEST(Inspect, CutRecordingIsReadableAndSaysWhatWasLost) {
  std::vector<io::test::ChunkSpan> chunks;
  const std::vector<char> file =
      io::test::write_small(io::test::temp_path("inspect_full.hxs"), &chunks);
  const std::size_t cut = chunks[2].begin + 32 + 50;  // inside the 5-sample chunk's payload
  const std::string path = write_file("inspect_cut.hxs", std::string(file.data(), cut));
  CliRun r = helixscan("inspect " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("samples"), 3);
  EXPECT_EQ(j.at("clean_close"), false);
  const auto& t = j.at("recovery").at("trailing");
  EXPECT_EQ(t.at("offset"), chunks[2].begin);
  EXPECT_EQ(t.at("bytes"), 82);
  EXPECT_EQ(t.at("cut_chunk_samples"), 5);
  EXPECT_EQ(j.at("recovery").at("good_end_offset"), chunks[2].begin);

  r = helixscan("inspect " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("NOT cleanly"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("82 bytes at byte " + std::to_string(chunks[2].begin)), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("5 samples lost"), std::string::npos) << r.out;
}

TEST(Inspect, DamagedChunkIsReportedWithItsOffset) {
  std::vector<io::test::ChunkSpan> chunks;
  std::vector<char> file = io::test::write_small(io::test::temp_path("inspect_dmg.hxs"), &chunks);
  file[chunks[0].begin + 40] ^= 0x02;
  const std::string path = write_file("inspect_dmg2.hxs", std::string(file.begin(), file.end()));
  const CliRun r = helixscan("inspect " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("damaged         152 bytes at byte " + std::to_string(chunks[0].begin)),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("CRC-32 mismatch"), std::string::npos) << r.out;
}

TEST(Inspect, BadFilesExitThree) {
  CliRun r = helixscan(
      "inspect " + write_file("inspect_bad.hxs", std::string("\x89HXS\r\n\x1a\n\x07\0\0\0", 12)));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("inspect_bad.hxs:byte 12: recording header cut short"), std::string::npos)
      << r.err;
  r = helixscan("inspect " + write_file("inspect_version.hxs",
                                        std::string("\x89HXS\r\n\x1a\n\x07\0\0\0\0\0\0\0", 16)));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("inspect_version.hxs:byte 8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("version 7"), std::string::npos) << r.err;
  r = helixscan("inspect " + io::test::temp_path("inspect_missing.hxs"));
  EXPECT_EQ(r.exit_code, 3);
  r = helixscan("inspect " + write_file("inspect_words.txt", "hello\nworld\n"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("unrecognised format: helixscan reads"), std::string::npos) << r.err;
}

TEST(Inspect, OtherFormatsGiveTheirNameAndSize) {
  const CliRun r =
      helixscan("inspect --json " + write_file("inspect_scan.txt", "262.107 1 0.0005 24\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("format"), "thesis_text");
  EXPECT_EQ(j.at("bytes"), 20);
}

TEST(Inspect, ThesisTextE2ExtentIsTheArcThroughTheIndex) {
  // The mirror passes its index mid-scan: E2 345° → 359.5° → 0.5° → 15°. The extent is that
  // 30° arc, not 0.5° .. 359.5°.
  const CliRun r = helixscan("inspect --json " + write_file("inspect_e2wrap.txt",
                                                            "1000 1 345 10\n1000 2 359.5 10\n"
                                                            "1000 3 0.5 10\n1000 4 15 10\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j.at("e2_deg")[0].get<double>(), 345.0);
  EXPECT_DOUBLE_EQ(j.at("e2_deg")[1].get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(j.at("e2_sweep_deg").get<double>(), 30.0);
  const CliRun text =
      helixscan("inspect " + write_file("inspect_e2wrap2.txt", "1000 1 345 10\n1000 2 15 10\n"));
  EXPECT_NE(text.out.find("345.000000 .. 15.000000 deg"), std::string::npos) << text.out;
}

TEST(Inspect, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(helixscan("inspect").exit_code, 2);
  EXPECT_EQ(helixscan("inspect --no-such-flag x").exit_code, 2);
  const CliRun r = helixscan("inspect --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--json"), std::string::npos);
}

}  // namespace
}  // namespace helix
