// Segmentation on the virtual rig's chapter-4 scenes against the simulator's ground truth: the
// tilted boards' planes, the two objects apart from the room, the big board with distance.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "process/segment/segment.hpp"
#include "scene_truth_cells.hpp"

namespace helix::process {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Match {
  int object = -1;                  // the object holding most of the truth object's cells
  std::size_t truth_cells = 0;      // cells whose samples all hit the truth object
  std::size_t in_object = 0;        // of those, in `object`
  std::size_t foreign = 0;          // cells of `object` that belong to another surface
  std::size_t objects_touched = 0;  // objects holding ≥ 1 % of the truth object's cells
};

Match match(const testing::SimulatedScan& s, const SegmentResult& r, const std::string& name) {
  const auto seg = s.grid.get<std::int32_t>(channel::kSegment);
  std::map<int, std::size_t> count;
  Match m;
  for (std::size_t k = 0; k < s.grid.size(); ++k)
    if (s.object_of(k) == name) {
      ++m.truth_cells;
      if (seg[k] >= 0) ++count[seg[k]];
    }
  for (const auto& [id, n] : count) {
    if (m.object < 0 || n > m.in_object) {
      m.object = id;
      m.in_object = n;
    }
    m.objects_touched += n * 100 >= m.truth_cells;
  }
  for (std::size_t k = 0; k < s.grid.size(); ++k)
    if (m.object >= 0 && seg[k] == m.object && s.cell_surface[k] >= 0 && s.object_of(k) != name)
      ++m.foreign;
  (void)r;
  return m;
}

double normal_error_deg(const Eigen::Vector3d& fit, const Eigen::Vector3d& truth) {
  return std::acos(std::min(1.0, std::abs(fit.normalized().dot(truth.normalized())))) / kDeg;
}

class TiltedBoard : public ::testing::TestWithParam<const char*> {};

TEST_P(TiltedBoard, FittedNormalWithinOneDegreeOfTruth) {
  const testing::SimulatedScan s = testing::simulate_scene(GetParam());
  Grid g = s.grid;
  const SegmentResult r = segment(g, SegmentOptions{});
  testing::SimulatedScan seg_scan{std::move(g), s.truth, s.cell_surface};
  const Match m = match(seg_scan, r, "board");
  ASSERT_GE(m.object, 0);
  const ObjectInfo& o = r.objects[static_cast<std::size_t>(m.object)];
  const sim::SurfaceTruth* board = s.surface("board");
  ASSERT_NE(board, nullptr);
  EXPECT_FALSE(o.environment);
  EXPECT_EQ(o.shape, "plane");
  // Measured: 88 % (back-45: the tilted-away top tours lie farther apart), 95 %+ for the others.
  EXPECT_GT(m.in_object, m.truth_cells * 85 / 100) << m.in_object << " of " << m.truth_cells;
  EXPECT_LT(m.foreign, o.points / 50) << m.foreign << " of " << o.points;
  const double err = normal_error_deg(o.plane.normal, board->normal);
  EXPECT_LT(err, 1.0) << o.plane.normal.transpose() << " vs " << board->normal.transpose();
  EXPECT_NEAR(std::abs(o.plane.offset_m), std::abs(board->offset_m), 0.01);
  EXPECT_LT(o.plane.rms_m, 0.005);
  RecordProperty("normal_error_deg", std::to_string(err));
  RecordProperty("rms_mm", std::to_string(1000 * o.plane.rms_m));
  std::printf("%s: board normal error %.3f deg, rms %.2f mm, %zu points, %zu objects\n", GetParam(),
              err, 1000 * o.plane.rms_m, o.points, r.objects.size());
}

INSTANTIATE_TEST_SUITE_P(Chapter4, TiltedBoard,
                         ::testing::Values("board-tilted-back-45", "board-tilted-front-45",
                                           "board-tilted-right-45"));

TEST(SegmentScenes, TwoObjectsApartFromTheEnvironment) {
  const testing::SimulatedScan s0 = testing::simulate_scene("two-objects");
  for (const char* method : {"constant", "dietmayer"}) {
    SCOPED_TRACE(method);
    testing::SimulatedScan s = s0;
    SegmentOptions opt;
    opt.method = method;
    const SegmentResult r = segment(s.grid, opt);
    const Match box = match(s, r, "box"), drum = match(s, r, "drum");
    ASSERT_GE(box.object, 0);
    ASSERT_GE(drum.object, 0);
    EXPECT_NE(box.object, drum.object);
    for (const Match* m : {&box, &drum}) {
      const ObjectInfo& o = r.objects[static_cast<std::size_t>(m->object)];
      EXPECT_FALSE(o.environment);
      EXPECT_GT(m->in_object, m->truth_cells * 85 / 100) << m->in_object << "/" << m->truth_cells;
      EXPECT_LT(m->foreign, o.points / 20) << m->foreign << " of " << o.points;
    }
    // Apart from small fragments, the box and the drum are the only objects.
    std::size_t big = 0, env = 0;
    for (const ObjectInfo& o : r.objects) {
      env += o.environment;
      big += !o.environment && o.points >= 500;
    }
    EXPECT_EQ(big, 2u);
    EXPECT_GE(env, 3u);  // floor and walls
    std::printf("%s: box %zu/%zu cells, drum %zu/%zu, %zu objects (%zu environment)\n", method,
                box.in_object, box.truth_cells, drum.in_object, drum.truth_cells, r.objects.size(),
                env);
  }
}

struct BigBoardCase {
  const char* scene;
  double distance_m;
};

class BigBoard : public ::testing::TestWithParam<BigBoardCase> {};

TEST_P(BigBoard, RecognisedUpTo8mAndHonestBeyond) {
  const BigBoardCase c = GetParam();
  testing::SimulatedScan s = testing::simulate_scene(c.scene);
  const SegmentResult r = segment(s.grid, SegmentOptions{});
  const Match m = match(s, r, "big-board");
  ASSERT_GT(m.truth_cells, 0u);
  const ObjectInfo* o = m.object >= 0 ? &r.objects[static_cast<std::size_t>(m.object)] : nullptr;
  std::printf(
      "%s: %zu board cells, best object %d holds %zu (env %d, shape %s, %zu foreign), "
      "board spread over %zu objects\n",
      c.scene, m.truth_cells, m.object, m.in_object, o ? int(o->environment) : -1,
      o ? o->shape.c_str() : "-", m.foreign, m.objects_touched);
  // 5–8 m: recognised as one object. 9–10 m (where the thesis' rig lost it): the virtual rig's
  // board still comes out whole — measured 486 points at 9 m and 397 at 10 m, against 1454 at
  // 5 m — so the same is asserted there: what the report says is what is there.
  ASSERT_NE(o, nullptr);
  EXPECT_FALSE(o->environment);
  EXPECT_EQ(o->shape, "plane");
  EXPECT_GT(m.in_object, m.truth_cells * 9 / 10);
  EXPECT_LT(m.foreign, o->points / 20);
  EXPECT_EQ(m.objects_touched, 1u);
  EXPECT_LT(normal_error_deg(o->plane.normal, {1, 0, 0}), 2.0);
  EXPECT_NEAR(-o->plane.offset_m, c.distance_m, 0.05);
  EXPECT_GT(m.truth_cells, 300u);
}

INSTANTIATE_TEST_SUITE_P(
    Chapter4, BigBoard,
    ::testing::Values(BigBoardCase{"big-board-5m", 5}, BigBoardCase{"big-board-7.5m", 7.5},
                      BigBoardCase{"big-board-8m", 8}, BigBoardCase{"big-board-8.5m", 8.5},
                      BigBoardCase{"big-board-9m", 9}, BigBoardCase{"big-board-10m", 10}),
    [](const auto& p) {
      std::string n = p.param.scene;
      for (char& ch : n)
        if (ch == '-' || ch == '.') ch = '_';
      return n;
    });

}  // namespace
}  // namespace helix::process
