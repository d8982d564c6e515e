// Segmentation on hand-made scans with known answers: a step edge, two planes meeting in a
// corner, a cylinder before a wall — for every breakpoint method — plus the spec parser, the
// threshold equations and invariance under a rigid motion (a scan's pose).
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>
#include <set>

#include "core/error.hpp"
#include "core/params_json.hpp"
#include "process/segment/breakpoints.hpp"
#include "process/segment/segment.hpp"
#include "synthetic_scan.hpp"

namespace helix::process {
namespace {

using testing::synth_grid;
using testing::SynthCylinder;
using testing::SynthPlane;
using testing::SynthScene;

constexpr double kDeg = std::numbers::pi / 180.0;
const char* const kMethods[] = {"constant", "dietmayer", "santos", "lee", "abd"};

// These scenes are a few planes and nothing else, so by the scale rule (a plane reaching 0.3 of
// the scan's extent is environment) every plane would be; they test the splitting, so the
// environment is decided by env_min_extent_m alone (test_segment_real checks the scale rule).
SegmentOptions scene_options() {
  SegmentOptions o;
  o.env_extent_fraction = 1.0;
  return o;
}

SegmentOptions with_method(const std::string& m) {
  SegmentOptions o = scene_options();
  o.method = m;
  return o;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) / kDeg;
}

// x = 2 m left of z = 0, x = 2.5 m right of it: a 0.5 m step facing the sensor.
SynthScene step_scene() {
  SynthScene s;
  SynthPlane near{{1, 0, 0}, 2.0};
  near.hi.z() = 0.0;
  SynthPlane far{{1, 0, 0}, 2.5};
  far.lo.z() = 0.0;
  s.planes = {near, far};
  return s;
}

TEST(Segment, StepEdgeSplitsIntoTwoPlanesWithEveryMethod) {
  const Grid g0 = synth_grid(step_scene(), 40, 120, -30.0, -10.0, 0.5, 0.002);
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    Grid g = g0;
    const SegmentResult r = segment(g, with_method(m));
    EXPECT_EQ(r.method, m);
    ASSERT_EQ(r.objects.size(), 2u);
    EXPECT_EQ(r.segments, 2u * 40u);  // each row splits once, at the step
    const auto seg = g.get<std::int32_t>(channel::kSegment);
    const auto z = g.get<double>(channel::kZM), x = g.get<double>(channel::kXM);
    std::size_t wrong = 0;
    const std::int32_t left = seg[g.index(20, 10)];
    for (std::size_t k = 0; k < g.size(); ++k) wrong += (x[k] < 2.25) != (seg[k] == left);
    EXPECT_EQ(wrong, 0u);
    for (const ObjectInfo& o : r.objects) {
      EXPECT_FALSE(o.environment);  // 1.2 m wide: shorter than env_min_extent_m
      EXPECT_EQ(o.shape, "plane");
      EXPECT_LT(angle_deg(o.plane.normal, {1, 0, 0}), 0.5);
      EXPECT_LT(o.plane.normal.x(), 0.0);  // towards the sensor
      EXPECT_LT(o.plane.rms_m, 0.003);
      EXPECT_NEAR(-o.plane.offset_m, o.bbox_min_m[0] < 2.25 ? 2.0 : 2.5, 0.005);
      // Columns at azimuth ≤ 0 (61 of them, 0° included) see the near plane.
      EXPECT_EQ(o.points, 40u * (o.bbox_min_m[0] < 2.25 ? 61u : 59u));
    }
    (void)z;
  }
}

// Two walls meeting in a concave corner at (2, ·, 2): one connected surface.
SynthScene corner_scene() {
  SynthScene s;
  s.planes = {{{1, 0, 0}, 2.0}, {{0, 0, 1}, 2.0}};
  return s;
}

TEST(Segment, CornerIsOneComponentAndTwoEnvironmentPlanes) {
  const Grid g0 = synth_grid(corner_scene(), 40, 140, 10.0, -10.0, 0.5, 0.002);
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    Grid g = g0;
    SegmentOptions o = with_method(m);
    o.env_max_planes = 0;  // breakpoints alone: the corner is continuous
    const SegmentResult whole = segment(g, o);
    ASSERT_EQ(whole.objects.size(), 1u);
    EXPECT_EQ(whole.objects[0].points, g.size());
    EXPECT_EQ(whole.objects[0].shape, "unknown");  // two planes are not one
    EXPECT_GT(whole.objects[0].plane.rms_m, 0.05);

    o.env_max_planes = 8;
    o.env_min_extent_m = 1.0;
    const SegmentResult split = segment(g, o);
    ASSERT_EQ(split.objects.size(), 2u);
    const auto seg = g.get<std::int32_t>(channel::kSegment);
    std::size_t unassigned = 0;
    for (std::size_t k = 0; k < g.size(); ++k) unassigned += seg[k] < 0;
    EXPECT_EQ(unassigned, 0u);
    std::set<int> axes;
    for (const ObjectInfo& ob : split.objects) {
      EXPECT_TRUE(ob.environment);
      EXPECT_EQ(ob.shape, "plane");
      EXPECT_LT(ob.plane.rms_m, 0.003);
      const bool along_x = angle_deg(ob.plane.normal, {1, 0, 0}) < 0.5;
      const bool along_z = angle_deg(ob.plane.normal, {0, 0, 1}) < 0.5;
      EXPECT_TRUE(along_x || along_z) << ob.plane.normal.transpose();
      axes.insert(along_x ? 0 : 2);
    }
    EXPECT_EQ(axes.size(), 2u);
  }
}

// A cylinder (r = 0.3 m at 2 m) before a wall 4 m away.
TEST(Segment, CylinderApartFromTheWallWithEveryMethod) {
  SynthScene s;
  s.planes = {{{1, 0, 0}, 4.0}};
  s.cylinders = {{2.0, 0.0, 0.3}};
  const Grid g0 = synth_grid(s, 40, 120, -30.0, -10.0, 0.5, 0.002);
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    Grid g = g0;
    const SegmentResult r = segment(g, with_method(m));
    ASSERT_GE(r.objects.size(), 2u);
    EXPECT_TRUE(r.objects[0].environment);  // the wall, 4.6 m wide
    EXPECT_EQ(r.objects[0].shape, "plane");
    EXPECT_LT(angle_deg(r.objects[0].plane.normal, {1, 0, 0}), 0.5);
    EXPECT_FALSE(r.objects[1].environment);
    const auto seg = g.get<std::int32_t>(channel::kSegment);
    const auto range = g.get<double>(channel::kRangeM);
    std::size_t cyl = 0, cyl_in_object = 0, wall_in_object = 0;
    for (std::size_t k = 0; k < g.size(); ++k) {
      const bool on_cylinder = range[k] < 3.0;
      cyl += on_cylinder;
      cyl_in_object += on_cylinder && seg[k] == 1;
      wall_in_object += !on_cylinder && seg[k] == 1;
    }
    // Beams grazing the silhouette land far apart and may split off; the bulk is one object.
    EXPECT_GT(cyl_in_object, cyl * 9 / 10);
    EXPECT_EQ(wall_in_object, 0u);
    EXPECT_EQ(r.objects[1].shape, "unknown");  // curved: RMS large against its 0.6 m width
    EXPECT_GT(r.objects[1].plane.rms_m, 0.02);
    for (const ObjectInfo& o : r.objects) {
      if (!o.environment) {
        EXPECT_GT(o.bbox_max_m[0], 1.69) << o.id;  // nothing nearer than the cylinder
      }
    }
  }
}

TEST(Segment, NoisyCellsNeverJoinAndInvalidCellsHaveNoId) {
  SynthScene s;
  s.planes = {{{1, 0, 0}, 2.0}};
  Grid g = synth_grid(s, 30, 60, -15.0, -7.5, 0.5, 0.0);
  auto noisy = g.add<std::uint8_t>(channel::kNoisy, 0);
  auto valid = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t i = 0; i < g.rows(); ++i) noisy[g.index(i, 30)] = 1;  // a noisy column
  valid[g.index(5, 5)] = 0;
  // The plane fills the whole scan, so by the scale rule it would be one environment plane
  // (both halves merged); this test is about the cells, so no environment.
  SegmentOptions o;
  o.env_max_planes = 0;
  const SegmentResult r = segment(g, o);
  ASSERT_EQ(r.objects.size(), 2u);  // the column cuts the plane in two
  const auto seg = g.get<std::int32_t>(channel::kSegment);
  for (std::size_t i = 0; i < g.rows(); ++i) EXPECT_EQ(seg[g.index(i, 30)], -1);
  EXPECT_EQ(seg[g.index(5, 5)], -1);
  EXPECT_NE(seg[g.index(0, 0)], seg[g.index(0, 59)]);
  EXPECT_EQ(r.objects[0].points + r.objects[1].points, g.size() - g.rows() - 1);
  for (std::size_t id = 0; id < r.objects.size(); ++id) EXPECT_EQ(r.objects[id].id, int(id));
}

TEST(Segment, SmallComponentsAreNotObjects) {
  SynthScene s;
  SynthPlane patch{{1, 0, 0}, 1.0};  // a 3 × 3 cell patch far ahead of a wall
  patch.lo = {-1e9, -0.012, -0.012};
  patch.hi = {1e9, 0.012, 0.012};
  s.planes = {patch, {{1, 0, 0}, 3.0}};
  Grid g = synth_grid(s, 21, 21, -5.0, -5.0, 0.5);
  const SegmentResult r = segment(g, SegmentOptions{});
  ASSERT_EQ(r.objects.size(), 1u);  // the wall; the 9-point patch is below min_object_points
  EXPECT_EQ(r.objects[0].points, g.size() - 9);
}

TEST(Segment, HelixRowsRunOnAcrossTheSeam) {
  Grid g(4, 50, /*helix=*/true);
  g.set_col_step_rad(2 * std::numbers::pi / 1000.0);  // 1.3 cm apart at 2 m
  auto r = g.add<double>(channel::kRangeM, 2.0);
  auto x = g.add<double>(channel::kXM), y = g.add<double>(channel::kYM),
       z = g.add<double>(channel::kZM);
  g.add<std::uint8_t>(channel::kValid, 1);
  // One helix turn per 4 rows: cell k at azimuth k·step, climbing slowly.
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double a = static_cast<double>(k) * g.col_step_rad();
    x[k] = 2.0 * std::cos(a);
    z[k] = 2.0 * std::sin(a);
    y[k] = 0.001 * static_cast<double>(k);
    r[k] = std::sqrt(x[k] * x[k] + y[k] * y[k] + z[k] * z[k]);
  }
  SegmentOptions o;
  o.env_max_planes = 0;
  const SegmentResult res = segment(g, o);
  EXPECT_EQ(res.segments, 1u);  // one run over the whole helix
  ASSERT_EQ(res.objects.size(), 1u);
  EXPECT_EQ(res.objects[0].points, g.size());
}

TEST(Segment, PosedScanSegmentsTheSame) {
  SynthScene s = step_scene();
  s.planes.push_back({{0, 1, 0}, -0.5});  // and a floor
  const Grid g0 = synth_grid(s, 40, 120, -30.0, -25.0, 0.5, 0.002);
  const Eigen::Affine3d T = Eigen::Translation3d(0.3, -7.5, 156.9) *
                            Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1.0, -0.3).normalized());
  for (const char* m : kMethods) {
    SCOPED_TRACE(m);
    Grid a = g0, b = g0;
    auto x = b.get<double>(channel::kXM), y = b.get<double>(channel::kYM),
         z = b.get<double>(channel::kZM);
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Eigen::Vector3d p = T * Eigen::Vector3d(x[k], y[k], z[k]);
      x[k] = p.x();
      y[k] = p.y();
      z[k] = p.z();
    }
    const SegmentResult ra = segment(a, with_method(m)), rb = segment(b, with_method(m));
    EXPECT_EQ(ra.segments, rb.segments);
    ASSERT_EQ(ra.objects.size(), rb.objects.size());
    for (std::size_t i = 0; i < ra.objects.size(); ++i) {
      EXPECT_EQ(ra.objects[i].points, rb.objects[i].points);
      EXPECT_LT(angle_deg(T.linear() * ra.objects[i].plane.normal, rb.objects[i].plane.normal),
                0.01);
      EXPECT_NEAR(ra.objects[i].plane.rms_m, rb.objects[i].plane.rms_m, 1e-6);
    }
  }
}

// The passes over the cells run in fixed parallel blocks whose sums are merged in block order:
// one thread or many give the same ids, points and planes, bit for bit. A room big enough for
// many blocks, with planes of the environment and objects before them.
TEST(Segment, SameSegmentsWithOneThreadOrMany) {
  SynthScene room;
  room.planes = {
      {{0, 1, 0}, -1.5}, {{1, 0, 0}, 4.0}, {{0, 0, 1}, 3.0}, {{0, 0, 1}, -3.0}, {{0, 1, 0}, 2.5}};
  room.cylinders = {{2.0, 0.5, 0.3, -1.5, 0.5}, {2.5, -1.0, 0.2, -1.5, 1.0}};
  const Grid g0 = synth_grid(room, 300, 900, -80.0, -60.0, 0.18, 0.003);
  Grid many = g0, single = g0;
  const SegmentResult r_many = segment(many, SegmentOptions{});
  SegmentResult r_single;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    r_single = segment(single, SegmentOptions{});
  }
  const auto seg_many = many.get<std::int32_t>(channel::kSegment);
  const auto seg_single = single.get<std::int32_t>(channel::kSegment);
  EXPECT_TRUE(std::equal(seg_many.begin(), seg_many.end(), seg_single.begin()));
  EXPECT_EQ(r_many.segments, r_single.segments);
  ASSERT_EQ(r_many.objects.size(), r_single.objects.size());
  std::size_t environment = 0;
  for (std::size_t i = 0; i < r_many.objects.size(); ++i) {
    const ObjectInfo &a = r_many.objects[i], &b = r_single.objects[i];
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.plane.normal, b.plane.normal);
    EXPECT_EQ(a.plane.offset_m, b.plane.offset_m);
    EXPECT_EQ(a.bbox_min_m, b.bbox_min_m);
    EXPECT_EQ(a.extent_m, b.extent_m);
    environment += a.environment;
  }
  EXPECT_GE(environment, 4u);                         // floor, ceiling, walls
  EXPECT_GE(r_many.objects.size(), environment + 2);  // and the two cylinders
}

TEST(Breakpoints, DistanceIsTheLawOfCosinesAndThresholdsFollowTheEquations) {
  const double da = 0.5 * kDeg;
  // Eq. 3.1 equals the distance of the two points.
  const Eigen::Vector3d p = 2.0 * Eigen::Vector3d(1, 0, 0),
                        q = 2.3 * Eigen::Vector3d(std::cos(da), 0, std::sin(da));
  EXPECT_NEAR(breakpoint_distance(2.0, 2.3, da), (p - q).norm(), 1e-12);
  const double c1 = std::sqrt(2 * (1 - std::cos(da)));
  SegmentOptions o;
  EXPECT_DOUBLE_EQ(BreakpointTest(o, da).threshold(2, 3), 0.05);
  o.method = "dietmayer";
  o.c0_m = 0.1;
  EXPECT_NEAR(BreakpointTest(o, da).threshold(3, 2), 0.1 + c1 * 2, 1e-12);  // Eq. 3.2
  o.method = "santos";
  o.beta_deg = 30;
  const double santos =
      0.1 +
      c1 * 2 / ((1 / std::tan(30 * kDeg)) * (std::cos(da / 2) - std::sin(da / 2)));  // Eq. 3.3
  EXPECT_NEAR(BreakpointTest(o, da).threshold(2, 3), santos, 1e-12);
  o.method = "abd";
  o.lambda_deg = 10;
  o.sigma_r_m = 0.01;
  EXPECT_NEAR(BreakpointTest(o, da).threshold(3, 2),
              3 * std::sin(da) / std::sin(10 * kDeg - da) + 0.01, 1e-12);  // Eq. 3.5
  o.method = "lee";
  o.lee_ratio = 0.1;
  EXPECT_FALSE(BreakpointTest(o, da).split(1.0, 1.2, 0.2));   // 0.2 / 2.2 < 0.1   (Eq. 3.4)
  EXPECT_TRUE(BreakpointTest(o, da).split(1.0, 1.25, 0.25));  // 0.25 / 2.25 > 0.1
  o.method = "abd";
  o.lambda_deg = 0.4;  // below Δα: Eq. 3.5 is undefined
  EXPECT_THROW(BreakpointTest(o, da), Error);
}

TEST(SegmentSpec, ParsesMethodsAndKeys) {
  EXPECT_EQ(parse_segment_spec("constant").method, "constant");
  EXPECT_DOUBLE_EQ(parse_segment_spec("constant:threshold=0.08").threshold_m, 0.08);
  const SegmentOptions d = parse_segment_spec("dietmayer:c0=0.07,min_object_points=50");
  EXPECT_EQ(d.method, "dietmayer");
  EXPECT_DOUBLE_EQ(d.c0_m, 0.07);
  EXPECT_EQ(d.min_object_points, 50);
  const SegmentOptions s = parse_segment_spec("santos: c0_m=0.02, beta=45");
  EXPECT_DOUBLE_EQ(s.c0_m, 0.02);
  EXPECT_DOUBLE_EQ(s.beta_deg, 45);
  EXPECT_DOUBLE_EQ(parse_segment_spec("lee:threshold=0.03").lee_ratio, 0.03);
  EXPECT_DOUBLE_EQ(parse_segment_spec("lee:ratio=0.04").lee_ratio, 0.04);
  const SegmentOptions a = parse_segment_spec("abd:lambda=12,sigma_r=0.02,env_min_extent=3");
  EXPECT_DOUBLE_EQ(a.lambda_deg, 12);
  EXPECT_DOUBLE_EQ(a.sigma_r_m, 0.02);
  EXPECT_DOUBLE_EQ(a.env_min_extent_m, 3);
  EXPECT_DOUBLE_EQ(parse_segment_spec("abd:threshold=0.03").sigma_r_m, 0.03);
}

void expect_usage(const std::string& spec, const std::string& words) {
  try {
    parse_segment_spec(spec);
    ADD_FAILURE() << spec << " did not throw";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(spec), std::string::npos) << e.what();
  }
}

TEST(SegmentSpec, RejectsWhatItCannotUse) {
  expect_usage("kmeans", "unknown method 'kmeans'");
  expect_usage("", "unknown method ''");
  expect_usage("dietmayer:lambda=5", "'lambda' is not a parameter of dietmayer");
  expect_usage("constant:c0=0.1", "'c0' is not a parameter of constant");
  expect_usage("constant:colour=red", "unknown key 'colour'");
  expect_usage("constant:threshold", "expected key=value");
  expect_usage("constant:threshold=abc", "must be a number");
  expect_usage("constant:threshold=-1", "threshold_m");
  expect_usage("constant:min_object_points=2.5", "must be an integer");
  expect_usage("santos:beta=95", "beta_deg");
  expect_usage("constant:method=lee", "unknown key 'method'");
}

TEST(SegmentOptionsTable, DescribesEveryParameterWithItsDefault) {
  const auto d = SegmentOptions::params().describe();
  EXPECT_EQ(d.size(), 14u);  // with env_extent_fraction (the scale rule)
  EXPECT_EQ(d[0].at("key"), "method");
  EXPECT_EQ(d[0].at("default"), "constant");
  SegmentOptions o;
  o.method = "watershed";
  Grid g = synth_grid(step_scene(), 4, 4, 0, 0, 0.5);
  EXPECT_THROW(segment(g, o), Error);
}

}  // namespace
}  // namespace helix::process

namespace helix::process {
namespace {

TEST(SegmentReport, SectionsInMillimetresAsSpecified) {
  Grid g = synth_grid(step_scene(), 40, 120, -30.0, -10.0, 0.5, 0.002);
  const SegmentResult r = segment(g, SegmentOptions{});
  const auto j = segment_report(r);
  EXPECT_EQ(j.at("segmentation").at("method"), "constant");
  EXPECT_EQ(j.at("segmentation").at("segments"), r.segments);
  ASSERT_EQ(j.at("objects").size(), 2u);
  const auto& o = j.at("objects")[0];
  for (const char* key :
       {"id", "environment", "points", "bbox_min_mm", "bbox_max_mm", "plane", "shape"})
    EXPECT_TRUE(o.contains(key)) << key;
  EXPECT_EQ(o.at("id"), 0);
  EXPECT_EQ(o.at("points"), r.objects[0].points);
  EXPECT_NEAR(o.at("bbox_min_mm")[0].get<double>(), 1000 * r.objects[0].bbox_min_m[0], 1e-3);
  EXPECT_NEAR(o.at("plane").at("offset_mm").get<double>(), 1000 * r.objects[0].plane.offset_m,
              1e-3);
  EXPECT_NEAR(o.at("plane").at("rms_mm").get<double>(), 1000 * r.objects[0].plane.rms_m, 1e-3);
  EXPECT_EQ(o.at("plane").at("normal").size(), 3u);
  EXPECT_EQ(o.at("shape"), "plane");
}

}  // namespace
}  // namespace helix::process
