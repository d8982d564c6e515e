// The pipeline: stage lists as data (parse, errors naming file/index/key, order), and a run of
// every stage over a hand-made grid (a board in front of a wall) with its report sections.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "app/pipeline_report.hpp"
#include "process/pipeline.hpp"

namespace helix::process {
namespace {

using nlohmann::json;

// The message of the Error::usage that `f` throws ("" when it throws none).
template <class F>
std::string usage_error(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::usage) << e.what();
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PipelineParse, AGoodListSetsTheStagesAndTheirOptions) {
  const json list = json::parse(R"([
    {"stage": "resolution"},
    {"stage": "noise", "method": "thesis"},
    {"stage": "triangulate", "stepsize": 4, "horconst": 1.5},
    {"stage": "sharp_features", "angle_rad": 0.3}
  ])");
  const PipelineOptions o = parse_pipeline(list, "p.json");
  EXPECT_EQ(o.stages, (std::vector<Stage>{Stage::resolution, Stage::noise, Stage::triangulate,
                                          Stage::sharp_features}));
  EXPECT_EQ(o.noise.method, "thesis");
  EXPECT_EQ(o.triangulate.stepsize, 4);
  EXPECT_DOUBLE_EQ(o.triangulate.horconst, 1.5);
  EXPECT_DOUBLE_EQ(o.triangulate.verconst, TriangulateOptions{}.verconst);  // unlisted: default
  EXPECT_DOUBLE_EQ(o.sharp_features.angle_rad, 0.3);
  EXPECT_FALSE(o.runs(Stage::segment));
  EXPECT_FALSE(o.runs(Stage::preprocess));
}

TEST(PipelineParse, TheDefaultsWrittenOutReadBackTheSame) {
  PipelineOptions o;
  o.stages = PipelineOptions::default_stages(/*line_fit=*/true);
  o.segment.method = "dietmayer";
  o.triangulate.stepsize = 3;
  const json written = pipeline_to_json(o);
  ASSERT_EQ(written.size(), 7u);
  EXPECT_EQ(written[0]["stage"], "preprocess");
  EXPECT_EQ(written[6]["stage"], "line_fit");
  const PipelineOptions back = parse_pipeline(written, "written");
  EXPECT_EQ(back.stages, o.stages);
  EXPECT_EQ(pipeline_to_json(back), written);
}

TEST(PipelineParse, AnUnknownKeyNamesTheFileTheIndexAndTheKey) {
  const json list = json::parse(R"([{"stage": "resolution"}, {"stage": "noise", "metod": "x"}])");
  const std::string e = usage_error([&] { parse_pipeline(list, "p.json"); });
  EXPECT_TRUE(has(e, "p.json[1] (noise)")) << e;
  EXPECT_TRUE(has(e, "'metod'")) << e;
  EXPECT_TRUE(has(e, "method")) << e;  // the known keys are listed
}

TEST(PipelineParse, AnUnknownStageNamesItAndTheKnownOnes) {
  const std::string e =
      usage_error([&] { parse_pipeline(json::parse(R"([{"stage": "smooth"}])"), "p.json"); });
  EXPECT_TRUE(has(e, "p.json[0]")) << e;
  EXPECT_TRUE(has(e, "unknown stage 'smooth'")) << e;
  EXPECT_TRUE(has(e, "triangulate")) << e;
  const std::string no_stage =
      usage_error([&] { parse_pipeline(json::parse(R"([{"method": "thesis"}])"), "p.json"); });
  EXPECT_TRUE(has(no_stage, "p.json[0]")) << no_stage;
  EXPECT_TRUE(has(no_stage, "\"stage\"")) << no_stage;
}

TEST(PipelineParse, ABadValueNamesTheKeyAndWhatIsExpected) {
  const std::string range = usage_error([&] {
    parse_pipeline(
        json::parse(R"([{"stage": "resolution"}, {"stage": "triangulate", "stepsize": 0}])"),
        "p.json");
  });
  EXPECT_TRUE(has(range, "p.json[1] (triangulate)")) << range;
  EXPECT_TRUE(has(range, "'stepsize'")) << range;
  const std::string type = usage_error([&] {
    parse_pipeline(json::parse(R"([{"stage": "resolution"}, {"stage": "noise", "method": 3}])"),
                   "p.json");
  });
  EXPECT_TRUE(has(type, "p.json[1] (noise)")) << type;
  EXPECT_TRUE(has(type, "'method'")) << type;
  const std::string choice = usage_error([&] {
    parse_pipeline(json::parse(R"([{"stage": "resolution"}, {"stage": "noise", "method": "all"}])"),
                   "p.json");
  });
  EXPECT_TRUE(has(choice, "thesis|mixed|off")) << choice;
  EXPECT_TRUE(has(usage_error([&] {
                    parse_pipeline(json::parse(R"([{"stage": "resolution", "stepsize": 2}])"), "p");
                  }),
                  "takes no options"));
}

TEST(PipelineParse, StagesRunOnceInOrderAndAfterWhatTheyNeed) {
  const std::string order = usage_error([&] {
    parse_pipeline(json::parse(R"([{"stage": "segment"}, {"stage": "resolution"}])"), "p.json");
  });
  EXPECT_TRUE(has(order, "p.json[1] (resolution)")) << order;
  EXPECT_TRUE(has(order, "after 'segment'")) << order;
  const std::string twice = usage_error([&] {
    parse_pipeline(json::parse(R"([{"stage": "segment"}, {"stage": "segment"}])"), "p.json");
  });
  EXPECT_TRUE(has(twice, "twice")) << twice;
  const std::string needs =
      usage_error([&] { parse_pipeline(json::parse(R"([{"stage": "triangulate"}])"), "p.json"); });
  EXPECT_TRUE(has(needs, "needs stage 'resolution'")) << needs;
  EXPECT_TRUE(has(usage_error([&] { parse_pipeline(json::parse(R"({"stage": "noise"})"), "p"); }),
                  "JSON list"));
  EXPECT_EQ(usage_error([&] { parse_pipeline(json::array(), "p"); }),
            "");  // nothing to run is fine
}

// A wall at x = 3 m seen by a 24 × 80 beam grid (0.5° apart), with a 0.6 m board at x = 2 m in
// front of its middle: two surfaces and a 1 m depth step between them.
struct BoardScene {
  static constexpr std::size_t kRows = 24, kCols = 80;
  static constexpr double kStepRad = 0.5 * std::numbers::pi / 180.0;
  Grid grid{kRows, kCols, false};
  std::vector<std::uint8_t> on_board;

  BoardScene() {
    grid.set_col_step_rad(kStepRad);
    auto range = grid.add<double>(channel::kRangeM, 0.0);
    auto x = grid.add<double>(channel::kXM, 0.0);
    auto y = grid.add<double>(channel::kYM, 0.0);
    auto z = grid.add<double>(channel::kZM, 0.0);
    auto amp = grid.add<float>(channel::kAmplitude, 120.0f);
    auto valid = grid.add<std::uint8_t>(channel::kValid, 1);
    on_board.assign(grid.size(), 0);
    std::uint64_t lcg = 7;
    for (std::size_t i = 0; i < kRows; ++i) {
      for (std::size_t j = 0; j < kCols; ++j) {
        const std::size_t k = grid.index(i, j);
        const double q1 = (static_cast<double>(j) - 40.0) * kStepRad;
        const double q2 = (static_cast<double>(i) - 12.0) * kStepRad;
        const double dx = std::cos(q2) * std::cos(q1), dy = std::sin(q2),
                     dz = std::cos(q2) * std::sin(q1);
        const bool board = j >= 30 && j < 50 && i >= 4 && i < 20;
        lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
        const double noise_m = (static_cast<double>(lcg >> 40) / 16777216.0 - 0.5) * 0.002;
        const double r = (board ? 2.0 : 3.0) / dx + noise_m;
        range[k] = r;
        x[k] = r * dx;
        y[k] = r * dy;
        z[k] = r * dz;
        amp[k] = board ? 150.0f : 100.0f;
        valid[k] = 1;
        on_board[k] = board ? 1 : 0;
      }
    }
  }
};

PipelineOptions grid_stages(bool line_fit) {
  PipelineOptions o;
  o.stages = PipelineOptions::default_stages(line_fit);
  o.stages.erase(o.stages.begin());  // no preprocess: the grid is points already
  o.segment.min_object_points = 10;
  // The thesis' constants (3.3.2.4): with 1, an edge as long as its tour's mean spacing is cut
  // as often as kept, and off-axis beams on a flat wall are spaced wider than the mean.
  o.triangulate.horconst = 1.5;
  o.triangulate.verconst = 1.2;
  o.triangulate.diaconst = 1.5;
  return o;
}

TEST(PipelineRun, EveryStageRunsTimedInOrderAndFillsTheChannels) {
  BoardScene scene;
  const PipelineOptions o = grid_stages(/*line_fit=*/true);
  std::vector<Stage> done;
  const PipelineResult r = run_pipeline(scene.grid, o, [&](Stage s) { done.push_back(s); });
  EXPECT_EQ(done, o.stages);
  ASSERT_EQ(r.timing_ms.size(), o.stages.size());
  for (std::size_t i = 0; i < o.stages.size(); ++i) {
    EXPECT_EQ(r.timing_ms[i].first, stage_name(o.stages[i]));
    EXPECT_GE(r.timing_ms[i].second, 0.0);
  }
  ASSERT_EQ(r.resolution.size(), BoardScene::kRows);
  ASSERT_TRUE(r.noise && r.segmentation && r.mesh && r.lines && r.mesh_linefit);
  EXPECT_EQ(r.noise->method, "mixed");
  EXPECT_TRUE(scene.grid.has(channel::kNoisy));
  const auto seg = scene.grid.get<std::int32_t>(channel::kSegment);

  // The board and the wall are different objects: no board cell shares an id with a wall cell.
  std::set<std::int32_t> board_ids, wall_ids;
  for (std::size_t k = 0; k < scene.grid.size(); ++k)
    if (seg[k] >= 0) (scene.on_board[k] ? board_ids : wall_ids).insert(seg[k]);
  ASSERT_FALSE(board_ids.empty());
  ASSERT_FALSE(wall_ids.empty());
  for (const std::int32_t id : board_ids) EXPECT_EQ(wall_ids.count(id), 0u) << id;

  // The mesh covers both surfaces and never bridges the 1 m step between them.
  ASSERT_GT(r.mesh->triangle_count(), 2500u);  // of 2 × 23 × 79 = 3634 cells' triangles
  for (const auto& t : r.mesh->triangles) {
    const auto b = scene.on_board[r.mesh->vertex_cell[t[0]]];
    EXPECT_EQ(scene.on_board[r.mesh->vertex_cell[t[1]]], b);
    EXPECT_EQ(scene.on_board[r.mesh->vertex_cell[t[2]]], b);
  }
  // The line fit re-meshes the same two surfaces from the projected points.
  EXPECT_GT(r.mesh_linefit->triangle_count(), 2500u);
  EXPECT_FALSE(r.lines->empty());
}

TEST(PipelineRun, AStageNotListedDoesNotRunAndLeavesItsChannelAbsent) {
  BoardScene scene;
  PipelineOptions o;
  o.stages = {Stage::resolution, Stage::triangulate};
  const PipelineResult r = run_pipeline(scene.grid, o);
  EXPECT_FALSE(r.noise || r.segmentation || r.lines);
  EXPECT_FALSE(scene.grid.has(channel::kNoisy));
  EXPECT_FALSE(scene.grid.has(channel::kSegment));
  ASSERT_TRUE(r.mesh);
  ASSERT_EQ(r.timing_ms.size(), 2u);

  nlohmann::ordered_json report = {{"schema", "helixscan.report/1"}};
  app::add_pipeline_sections(report, o, r);
  EXPECT_TRUE(report.contains("resolution"));
  EXPECT_TRUE(report.contains("mesh"));
  EXPECT_FALSE(report["mesh"].contains("sharp_edges"));
  for (const char* absent : {"noise", "segmentation", "objects", "line_fit"})
    EXPECT_FALSE(report.contains(absent)) << absent;
}

TEST(PipelineRun, StepsizeScalesTheResolutionsAndTheMesh) {
  BoardScene one, four;
  PipelineOptions o = grid_stages(false);
  const PipelineResult r1 = run_pipeline(one.grid, o);
  o.triangulate.stepsize = 4;
  const PipelineResult r4 = run_pipeline(four.grid, o);
  // Eq. 3.27 with α = s × step: four times the angle, about four times the spacing.
  EXPECT_NEAR(r4.resolution[5].horizontal_m / r1.resolution[5].horizontal_m, 4.0, 0.01);
  EXPECT_NEAR(r4.resolution[5].vertical_m, r1.resolution[5].vertical_m, 1e-12);
  // The noise test still compared immediate neighbours: the same points are noisy.
  EXPECT_EQ(r4.noise->noisy_points, r1.noise->noisy_points);
  EXPECT_LT(r4.mesh->vertex_count() * 3, r1.mesh->vertex_count());
}

TEST(PipelineReport, SectionsFollowTheSchemaInMillimetres) {
  BoardScene scene;
  const PipelineOptions o = grid_stages(/*line_fit=*/true);
  const PipelineResult r = run_pipeline(scene.grid, o);
  nlohmann::ordered_json report = {{"schema", "helixscan.report/1"},
                                   {"timing_ms", {{"read", 1.0}}}};
  app::add_pipeline_sections(report, o, r);
  std::vector<std::string> keys;
  for (const auto& [k, v] : report.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"schema", "resolution", "noise", "segmentation",
                                            "objects", "mesh", "line_fit", "timing_ms"}));
  const auto& res = report["resolution"];
  ASSERT_EQ(res.size(), BoardScene::kRows);
  EXPECT_TRUE(res[0]["tour"].is_number_integer());
  for (const char* k : {"average_range_mm", "horizontal_mm", "vertical_mm", "diagonal_mm"})
    EXPECT_TRUE(res[3][k].is_number()) << k;
  EXPECT_NEAR(res[3]["average_range_mm"].get<double>(), r.resolution[3].average_range_m * 1000,
              1e-9);
  EXPECT_TRUE(report["noise"]["method"].is_string());
  EXPECT_TRUE(report["noise"]["noisy_points"].is_number_integer());
  EXPECT_TRUE(report["segmentation"]["segments"].is_number_integer());
  ASSERT_EQ(report["objects"].size(), r.segmentation->objects.size());
  for (const auto& obj : report["objects"]) {
    EXPECT_TRUE(obj["id"].is_number_integer());
    EXPECT_TRUE(obj["environment"].is_boolean());
    EXPECT_TRUE(obj["points"].is_number_integer());
    ASSERT_EQ(obj["bbox_min_mm"].size(), 3u);
    ASSERT_EQ(obj["bbox_max_mm"].size(), 3u);
    ASSERT_EQ(obj["plane"]["normal"].size(), 3u);
    EXPECT_TRUE(obj["plane"]["offset_mm"].is_number());
    EXPECT_TRUE(obj["shape"].is_string());
  }
  // The board (x = 2 m) and the wall (x = 3 m) as bounding boxes in millimetres.
  bool board_found = false;
  for (const auto& obj : report["objects"])
    board_found = board_found || (std::fabs(obj["bbox_min_mm"][0].get<double>() - 2000) < 10 &&
                                  std::fabs(obj["bbox_max_mm"][0].get<double>() - 2000) < 10);
  EXPECT_TRUE(board_found) << report["objects"].dump();
  EXPECT_EQ(report["mesh"]["stepsize"], 1);
  EXPECT_EQ(report["mesh"]["triangles"], r.mesh->triangle_count());
  EXPECT_TRUE(report["mesh"]["sharp_edges"].is_number_integer());
  EXPECT_TRUE(report["line_fit"]["lines"].is_array());
  EXPECT_EQ(report["line_fit"]["mesh"]["triangles"], r.mesh_linefit->triangle_count());
  // The stages' times follow the ones already there.
  std::vector<std::string> timed;
  for (const auto& [k, v] : report["timing_ms"].items()) timed.push_back(k);
  ASSERT_EQ(timed.size(), 1 + o.stages.size());
  EXPECT_EQ(timed[0], "read");
  EXPECT_EQ(timed[1], "resolution");
}

}  // namespace
}  // namespace helix::process
