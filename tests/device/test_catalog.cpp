#include "device/drivers/catalog.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "device/sim/scene/builtin_scenes.hpp"

namespace helix::drivers {
namespace {

std::string error_of(const DeviceRequest& r, int* exit_code = nullptr) {
  try {
    make_device(r);
  } catch (const Error& e) {
    if (exit_code) *exit_code = e.exit_code();
    return e.what();
  }
  return "";
}

TEST(Catalog, EveryDriverHasAPrefixHelpAndFactory) {
  ASSERT_GE(drivers().size(), 2u);
  for (const Driver& d : drivers()) {
    EXPECT_EQ(find_driver(d.prefix), &d);
    EXPECT_NE(d.make, nullptr) << d.prefix;
    EXPECT_FALSE(std::string(d.help).empty()) << d.prefix;
  }
  EXPECT_EQ(find_driver("serial"), nullptr);
  const auto help = driver_help();
  ASSERT_EQ(help.size(), drivers().size());
  EXPECT_EQ(help[0], "sim:SCENE (the virtual rig; a built-in scene name or a scene file)");
  EXPECT_EQ(help[1], "replay:FILE (a .hxs recording or thesis text played back as a device)");
}

TEST(Catalog, ParseSpecSplitsAtTheFirstColon) {
  const ParsedSpec sim = parse_spec("sim:flat-board");
  EXPECT_STREQ(sim.driver->prefix, "sim");
  EXPECT_EQ(sim.argument, "flat-board");
  const ParsedSpec replay = parse_spec("replay:c:/scans/a.hxs");
  EXPECT_STREQ(replay.driver->prefix, "replay");
  EXPECT_EQ(replay.argument, "c:/scans/a.hxs");
  EXPECT_EQ(parse_spec("sim").argument, "");
}

TEST(Catalog, SimNamesItsScene) {
  DeviceRequest r;
  r.spec = "sim:flat-board";
  r.as_fast_as_possible = true;
  auto dev = make_device(r);
  EXPECT_EQ(dev->name(), "sim:flat-board");
  EXPECT_EQ(dev->rig().azimuth_counts_per_rev, 6152);
}

TEST(Catalog, UnknownPrefixIsAUsageErrorListingEveryKnownDriver) {
  DeviceRequest r;
  r.spec = "serial:/dev/ttyS0";
  int code = 0;
  const std::string message = error_of(r, &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(message.find("--device"), std::string::npos);
  EXPECT_NE(message.find("'serial:/dev/ttyS0'"), std::string::npos);
  for (const auto& line : driver_help()) EXPECT_NE(message.find(line), std::string::npos) << line;
}

TEST(Catalog, SimWithoutSceneAndUnknownSceneAreErrors) {
  DeviceRequest r;
  r.spec = "sim:";
  int code = 0;
  EXPECT_NE(error_of(r, &code).find("'sim:' needs a scene, e.g. sim:two-objects"),
            std::string::npos);
  EXPECT_EQ(code, 2);
  r.spec = "sim:no-such-scene";
  EXPECT_THROW(make_device(r), Error);
}

TEST(Catalog, ReplayOpensRecordingsAndRejectsBadFiles) {
  DeviceRequest r;
  r.spec = "replay:";
  int code = 0;
  EXPECT_NE(error_of(r, &code).find("replay:scan.hxs"), std::string::npos);
  EXPECT_EQ(code, 2);
  const std::string junk = ::testing::TempDir() + "catalog-junk.bin";
  std::ofstream(junk, std::ios::binary) << "\x01\x02 neither a recording nor text \xff";
  r.spec = "replay:" + junk;
  code = 0;
  error_of(r, &code);
  EXPECT_EQ(code, 3);
  const std::string text = ::testing::TempDir() + "catalog.txt";
  std::ofstream(text) << "812 1 0.0001 31\n815 2 0.0002 30\n";
  r.spec = "replay:" + text;
  auto dev = make_device(r);
  EXPECT_EQ(dev->name(), "replay:" + text);
}

TEST(Catalog, ScenesAreTheBuiltInScenesAsSimSpecs) {
  const auto listed = scenes();
  const auto builtin = sim::builtin_scenes();
  ASSERT_EQ(listed.size(), builtin.size());
  for (std::size_t i = 0; i < listed.size(); ++i) {
    EXPECT_EQ(listed[i].name, builtin[i].name);
    EXPECT_EQ(listed[i].description, builtin[i].description);
    EXPECT_EQ(listed[i].spec, "sim:" + builtin[i].name);
  }
  EXPECT_TRUE(std::any_of(listed.begin(), listed.end(),
                          [](const SceneEntry& s) { return s.name == "two-objects"; }));
}

TEST(Catalog, ReplayFilesAreRecognisedByContent) {
  const std::filesystem::path dir = ::testing::TempDir() + "catalog-replays";
  std::filesystem::create_directories(dir);
  const auto text = dir / "scan.dat";  // thesis text, whatever its extension
  std::ofstream(text) << "812 1 0.0001 31\n815 2 0.0002 30\n";
  const auto junk = dir / "junk.hxs";  // not a recording, whatever its extension
  std::ofstream(junk, std::ios::binary) << "\x01\x02\xff\xfe";
  const auto missing = dir / "missing.txt";
  const auto found = replay_files({junk, text, missing});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].path, text);
  EXPECT_EQ(found[0].format, io::FileFormat::thesis_text);
  EXPECT_EQ(found[0].size_bytes, std::filesystem::file_size(text));
}

}  // namespace
}  // namespace helix::drivers
