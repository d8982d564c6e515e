#include <gtest/gtest.h>

#include <fstream>

#include "acquire/device_spec.hpp"
#include "core/error.hpp"

namespace helix::acquire {
namespace {

TEST(DeviceSpec, SimNamesItsScene) {
  DeviceRequest r;
  r.spec = "sim:flat-board";
  r.as_fast_as_possible = true;
  auto dev = make_device(r);
  EXPECT_EQ(dev->name(), "sim:flat-board");
  EXPECT_EQ(dev->rig().azimuth_counts_per_rev, 6152);
}

TEST(DeviceSpec, UnknownDriverIsAUsageErrorNamingTheFlag) {
  DeviceRequest r;
  r.spec = "serial:/dev/ttyS0";
  try {
    make_device(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("--device"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("sim:SCENE"), std::string::npos);
  }
}

TEST(DeviceSpec, SimWithoutSceneAndUnknownSceneAreErrors) {
  DeviceRequest r;
  r.spec = "sim:";
  EXPECT_THROW(make_device(r), Error);
  r.spec = "sim:no-such-scene";
  EXPECT_THROW(make_device(r), Error);
}

TEST(DeviceSpec, ReplayOpensRecordingsAndRejectsBadFiles) {
  DeviceRequest r;
  r.spec = "replay:";
  try {
    make_device(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 2);
    EXPECT_NE(std::string(e.what()).find("replay:scan.hxs"), std::string::npos);
  }
  const std::string junk = ::testing::TempDir() + "device-spec-junk.bin";
  std::ofstream(junk, std::ios::binary) << "\x01\x02 neither a recording nor text \xff";
  r.spec = "replay:" + junk;
  try {
    make_device(r);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 3);
  }
  const std::string text = ::testing::TempDir() + "device-spec.txt";
  std::ofstream(text) << "812 1 0.0001 31\n815 2 0.0002 30\n";
  r.spec = "replay:" + text;
  auto dev = make_device(r);
  EXPECT_EQ(dev->name(), "replay:" + text);
  bool listed = false;
  for (const auto& d : device_drivers()) listed = listed || d.rfind("replay:FILE", 0) == 0;
  EXPECT_TRUE(listed);
}

TEST(DeviceSpec, SickNamesTheScannerAndTakesTheTurntableRig) {
  DeviceRequest r;
  r.spec = "sick:192.0.2.7";  // constructed, not opened: nothing is connected to
  auto dev = make_device(r);
  EXPECT_EQ(dev->name(), "sick:192.0.2.7:2112");
  EXPECT_EQ(dev->rig().name, "sick-turntable");
  r.spec = "sick:192.0.2.7:2111?timeout_ms=100";
  r.rig = "ar4000-helical";
  dev = make_device(r);
  EXPECT_EQ(dev->name(), "sick:192.0.2.7:2111");
  EXPECT_EQ(dev->rig().name, "ar4000-helical");
  for (const char* bad : {"sick:", "sick:host:99999", "sick:host?speed=3"}) {
    r.spec = bad;
    try {
      make_device(r);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.exit_code(), 2) << bad;
      EXPECT_NE(std::string(e.what()).find("--device"), std::string::npos) << e.what();
    }
  }
  bool listed = false;
  for (const auto& d : device_drivers()) listed = listed || d.rfind("sick:HOST[:PORT]", 0) == 0;
  EXPECT_TRUE(listed);
}

}  // namespace
}  // namespace helix::acquire
