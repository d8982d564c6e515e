#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/beam_geometry.hpp"
#include "core/rig_profile.hpp"

namespace helix {
namespace {

TEST(RigProfile, DefaultIsTheThesisRig) {
  const RigProfile rig = default_rig_profile();
  EXPECT_EQ(rig.name, "ar4000-helical");
  EXPECT_EQ(rig.azimuth_counts_per_rev, 6152);
  EXPECT_EQ(rig.elevation_counts_per_rev, 4220000);
  EXPECT_DOUBLE_EQ(rig.elevation_per_mirror_deg, 2.0);
  EXPECT_DOUBLE_EQ(rig.sensor_max_range_m, 15.0);
  EXPECT_EQ(rig.buffer_min_samples, 5000);
  EXPECT_EQ(rig.half_fifo_samples(), 1024);  // 16 KB FIFO, 8-byte samples (C.3.4)
  EXPECT_NO_THROW(validate(rig, "default"));
}

TEST(RigProfile, JsonRoundTripKeepsEveryField) {
  RigProfile rig;
  rig.name = "my-rig";
  rig.azimuth_counts_per_rev = 6141;
  rig.elevation_per_mirror_deg = 1.0;
  const RigProfile back = rig_profile_from_json(to_json(rig), "mem");
  EXPECT_EQ(back.name, "my-rig");
  EXPECT_EQ(back.azimuth_counts_per_rev, 6141);
  EXPECT_DOUBLE_EQ(back.elevation_per_mirror_deg, 1.0);
  EXPECT_EQ(to_json(back), to_json(rig));
}

TEST(RigProfile, UnknownKeyIsAnInputErrorNamingIt) {
  try {
    rig_profile_from_json(nlohmann::json::parse(R"({"azimuth_count_per_rev": 6152})"), "rig.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("azimuth_count_per_rev"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("rig.json"), std::string::npos);
  }
}

TEST(RigProfile, OutOfRangeValueIsAnError) {
  EXPECT_THROW(rig_profile_from_json(nlohmann::json::parse(R"({"sensor_max_range_m": -1})"), "r"),
               Error);
  EXPECT_THROW(rig_profile_from_json(
                   nlohmann::json::parse(R"({"sensor_min_range_m": 20, "sensor_max_range_m": 15})"),
                   "r"),
               Error);
  EXPECT_THROW(rig_profile_from_json(nlohmann::json::parse(R"({"name": ""})"), "r"), Error);
}

TEST(RigProfile, LoadsFromFileAndReportsBadJsonWithOffset) {
  const std::string path = ::testing::TempDir() + "rig_profile_test.json";
  {
    std::ofstream out(path);
    out << R"({"name": "tilt-2d", "azimuth_counts_per_rev": 720})";
  }
  EXPECT_EQ(load_rig_profile(path).azimuth_counts_per_rev, 720);
  EXPECT_EQ(resolve_rig_profile(path).name, "tilt-2d");
  EXPECT_EQ(resolve_rig_profile("ar4000-helical").azimuth_counts_per_rev, 6152);
  {
    std::ofstream out(path);
    out << R"({"name": "x",)";
  }
  try {
    load_rig_profile(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_rig_profile(path + ".missing"), Error);
  std::remove(path.c_str());
}

TEST(RigProfile, SickTurntableIsATiM781SFanOnATurntable) {
  const RigProfile rig = resolve_rig_profile("sick-turntable");
  EXPECT_EQ(rig.name, "sick-turntable");
  EXPECT_TRUE(is_turntable(rig));
  EXPECT_FALSE(is_turntable(default_rig_profile()));
  EXPECT_EQ(rig.azimuth_counts_per_rev, 811);
  EXPECT_NO_THROW(validate(rig, "sick-turntable"));
  // Eq. 3.21 over the fan: RawE1 1 is −135° from straight ahead, 811 is +135°, 1/3° apart.
  const BeamGeometry g(rig);
  EXPECT_NEAR(g.q1_rad(1) * 180.0 / 3.14159265358979323846, -135.0, 1e-9);
  EXPECT_NEAR(g.q1_rad(811) * 180.0 / 3.14159265358979323846, 135.0, 1e-9);
  EXPECT_NEAR((g.q1_rad(2) - g.q1_rad(1)) * 180.0 / 3.14159265358979323846, 1.0 / 3.0, 1e-12);
  // The helical rig's Q1 is unchanged: RawE1 × 360 / 6152.
  EXPECT_DOUBLE_EQ(BeamGeometry(default_rig_profile()).q1_rad(1538),
                   1538.0 * 360.0 / 6152.0 * 3.14159265358979323846 / 180.0);
  // A JSON profile round-trips the new keys.
  const RigProfile back = rig_profile_from_json(to_json(rig), "json");
  EXPECT_EQ(back.geometry, "turntable");
  EXPECT_DOUBLE_EQ(back.azimuth_span_deg, rig.azimuth_span_deg);
}

TEST(RigProfile, TurntableGeometryTakesTheFastAngleAsElevation) {
  const double d = 3.14159265358979323846 / 180.0;
  double x, y, z;
  // Helical: Q1 azimuth, Q2 elevation (Eqs. 3.22–3.24).
  BeamGeometry(default_rig_profile()).point_m(2.0, 90.0 * d, 30.0 * d, x, y, z);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(y, 1.0, 1e-12);
  EXPECT_NEAR(z, 2.0 * std::cos(30.0 * d), 1e-12);
  // Turntable: a beam 30° up in a plane turned 90° by the table.
  BeamGeometry(sick_turntable_rig_profile()).point_m(2.0, 30.0 * d, 90.0 * d, x, y, z);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(y, 1.0, 1e-12);
  EXPECT_NEAR(z, 2.0 * std::cos(30.0 * d), 1e-12);
  // Straight up whatever the table's angle.
  BeamGeometry(sick_turntable_rig_profile()).point_m(1.0, 90.0 * d, 123.0 * d, x, y, z);
  EXPECT_NEAR(y, 1.0, 1e-12);
}

TEST(RigProfile, UnknownGeometryIsRefused) {
  try {
    rig_profile_from_json(nlohmann::json::parse(R"({"geometry": "spiral"})"), "r.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::input);
    EXPECT_NE(std::string(e.what()).find("helical or turntable"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace helix
