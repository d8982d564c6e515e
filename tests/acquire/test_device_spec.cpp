#include <gtest/gtest.h>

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

}  // namespace
}  // namespace helix::acquire
