#include "process/pipeline.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/params_json.hpp"
#include "process/preprocess/range_filter.hpp"

namespace helix::process {

namespace {

constexpr std::array<std::pair<Stage, std::string_view>, 7> kStageNames = {{
    {Stage::preprocess, "preprocess"},
    {Stage::resolution, "resolution"},
    {Stage::noise, "noise"},
    {Stage::segment, "segment"},
    {Stage::triangulate, "triangulate"},
    {Stage::sharp_features, "sharp_features"},
    {Stage::line_fit, "line_fit"},
}};

std::string known_stages() {
  std::string s;
  for (const auto& [stage, name] : kStageNames) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

// The stage each one reads the output of (resolution for noise and the mesh thresholds, the
// mesh for sharp features, the objects for line fitting).
std::optional<Stage> needs(Stage stage) {
  switch (stage) {
    case Stage::noise:
    case Stage::triangulate:
      return Stage::resolution;
    case Stage::sharp_features:
      return Stage::triangulate;
    case Stage::line_fit:
      return Stage::segment;
    default:
      return std::nullopt;
  }
}

// The options of one stage as JSON keys, through that stage's table; `apply` gets the table and
// the options member.
template <class F>
void with_table(Stage stage, PipelineOptions& o, F&& apply) {
  switch (stage) {
    case Stage::preprocess:
      return apply(PreprocessOptions::params(), o.preprocess);
    case Stage::noise:
      return apply(NoiseOptions::params(), o.noise);
    case Stage::segment:
      return apply(SegmentOptions::params(), o.segment);
    case Stage::triangulate:
      return apply(TriangulateOptions::params(), o.triangulate);
    case Stage::sharp_features:
      return apply(SharpFeatureOptions::params(), o.sharp_features);
    case Stage::line_fit:
      return apply(LineFitOptions::params(), o.line_fit);
    case Stage::resolution:
      return;  // no options of its own: α follows the triangulate stepsize
  }
}

bool in_lowest_vertex_order(const Mesh& mesh) {
  std::uint32_t last = 0;
  for (const auto& t : mesh.triangles) {
    const std::uint32_t lowest = std::min({t[0], t[1], t[2]});
    if (lowest < last) return false;
    last = lowest;
  }
  return true;
}

class StageTimer {
 public:
  StageTimer(PipelineResult& r, const std::function<void(Stage)>& done) : r_(r), done_(done) {}
  template <class F>
  void operator()(Stage stage, F&& body) {
    const auto start = std::chrono::steady_clock::now();
    body();
    r_.timing_ms.emplace_back(
        std::string(stage_name(stage)),
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    if (done_) done_(stage);
  }

 private:
  PipelineResult& r_;
  const std::function<void(Stage)>& done_;
};

}  // namespace

std::string_view stage_name(Stage stage) {
  for (const auto& [s, name] : kStageNames)
    if (s == stage) return name;
  return "unknown";
}

std::optional<Stage> stage_from_name(std::string_view name) {
  for (const auto& [s, n] : kStageNames)
    if (n == name) return s;
  return std::nullopt;
}

const ParamTable<SharpFeatureOptions>& SharpFeatureOptions::params() {
  static const ParamTable<SharpFeatureOptions> table = [] {
    ParamTable<SharpFeatureOptions> t("sharp_features");
    t.real("angle_rad", "sharp-angle", "rad", &SharpFeatureOptions::angle_rad, 1e-6, 3.14159,
           "an edge is sharp where its two triangles' normals differ by more than this; corners "
           "are vertices where three or more sharp edges meet");
    return t;
  }();
  return table;
}

std::vector<Stage> PipelineOptions::default_stages(bool line_fit) {
  std::vector<Stage> s = {Stage::preprocess, Stage::resolution,  Stage::noise,
                          Stage::segment,    Stage::triangulate, Stage::sharp_features};
  if (line_fit) s.push_back(Stage::line_fit);
  return s;
}

bool PipelineOptions::runs(Stage stage) const {
  return std::find(stages.begin(), stages.end(), stage) != stages.end();
}

void validate(const PipelineOptions& options, const std::string& where) {
  auto o = options;  // with_table hands out mutable members; validation reads only
  for (std::size_t i = 0; i < o.stages.size(); ++i) {
    const Stage stage = o.stages[i];
    const std::string at =
        where + "[" + std::to_string(i) + "] (" + std::string(stage_name(stage)) + ")";
    if (i > 0 && o.stages[i - 1] >= stage) {
      const std::string before(stage_name(o.stages[i - 1]));
      throw Error::usage(at, (o.stages[i - 1] == stage ? "stage appears twice"
                                                       : "stage comes after '" + before + "'") +
                                 std::string("; stages run once each, in the order ") +
                                 known_stages());
    }
    if (const auto need = needs(stage); need && !o.runs(*need))
      throw Error::usage(at, "stage '" + std::string(stage_name(stage)) + "' needs stage '" +
                                 std::string(stage_name(*need)) + "' before it");
  }
  for (const auto& [stage, name] : kStageNames)
    with_table(stage, o, [&](const auto& table, const auto& opts) { table.validate(opts); });
}

PipelineOptions parse_pipeline(const nlohmann::json& list, const std::string& source) {
  if (!list.is_array())
    throw Error::usage(source, std::string("a pipeline is a JSON list of {\"stage\": NAME, "
                                           "options...}, got a JSON ") +
                                   list.type_name());
  PipelineOptions o;
  o.stages.clear();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& item = list[i];
    const std::string index = source + "[" + std::to_string(i) + "]";
    if (!item.is_object() || !item.contains("stage") || !item["stage"].is_string())
      throw Error::usage(index, "each entry is an object with \"stage\": one of " + known_stages() +
                                    ", got " + item.dump());
    const std::string name = item["stage"].get<std::string>();
    const auto stage = stage_from_name(name);
    if (!stage)
      throw Error::usage(index + " (" + name + ")",
                         "unknown stage '" + name + "' (known: " + known_stages() + ")");
    const std::string at = index + " (" + name + ")";
    nlohmann::json keys = item;
    keys.erase("stage");
    if (*stage == Stage::resolution && !keys.empty())
      throw Error::usage(at,
                         "stage 'resolution' takes no options (its angle step follows the "
                         "triangulate stage's stepsize), got key '" +
                             keys.begin().key() + "'");
    with_table(*stage, o, [&](const auto& table, auto& opts) { table.apply_json(opts, keys, at); });
    o.stages.push_back(*stage);
  }
  validate(o, source);
  return o;
}

PipelineOptions read_pipeline_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::usage(path, "cannot open the pipeline file");
  nlohmann::json list;
  try {
    list = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error::usage(path, std::string("not valid JSON: ") + e.what());
  }
  return parse_pipeline(list, path);
}

nlohmann::json pipeline_to_json(const PipelineOptions& options) {
  auto o = options;
  nlohmann::json list = nlohmann::json::array();
  for (const Stage stage : o.stages) {
    nlohmann::json item = {{"stage", stage_name(stage)}};
    with_table(stage, o,
               [&](const auto& table, const auto& opts) { item.update(table.to_json(opts)); });
    list.push_back(std::move(item));
  }
  return list;
}

PipelineResult run_pipeline(Grid& grid, const PipelineOptions& o,
                            const std::function<void(Stage)>& on_stage_done) {
  validate(o);
  PipelineResult r;
  r.range_filtered = filter_range(grid, o.preprocess.min_range_m, o.preprocess.max_range_m);
  StageTimer timed(r, on_stage_done);
  const int stepsize = o.triangulate.stepsize;
  // Noise compares each point with its immediate neighbours, so it gets the resolutions of
  // stepsize 1 whatever the mesh's stepsize (the vertical one, its thesis threshold, is the same).
  std::vector<TourResolution> res_step1;
  if (o.runs(Stage::resolution)) {
    timed(Stage::resolution, [&] {
      r.resolution = tour_resolutions(grid, stepsize);
      if (stepsize != 1 && o.runs(Stage::noise)) res_step1 = tour_resolutions(grid, 1);
    });
  }
  const std::span<const TourResolution> noise_res =
      stepsize == 1 ? std::span<const TourResolution>(r.resolution) : res_step1;
  if (o.runs(Stage::noise))
    timed(Stage::noise, [&] { r.noise = mark_noise(grid, noise_res, o.noise); });
  if (o.runs(Stage::segment))
    timed(Stage::segment, [&] { r.segmentation = segment(grid, o.segment); });
  if (o.runs(Stage::triangulate))
    timed(Stage::triangulate, [&] { r.mesh = triangulate(grid, r.resolution, o.triangulate); });
  if (o.runs(Stage::sharp_features))
    timed(Stage::sharp_features, [&] {
      // triangulate's mesh, where only grid neighbours share edges (MeshKind::grid) unless one
      // step spans a whole row.
      // Cells welded into one vertex (scan thresholds) break the grid order.
      const MeshKind kind =
          static_cast<std::size_t>(stepsize) < grid.cols() && in_lowest_vertex_order(*r.mesh)
              ? MeshKind::grid
              : MeshKind::general;
      mark_sharp_features(*r.mesh, o.sharp_features.angle_rad, kind);
    });
  if (o.runs(Stage::line_fit)) {
    timed(Stage::line_fit, [&] {
      LineFitResult fit = fit_lines(grid, o.line_fit);
      // The projected points get their own resolutions: they moved along their beams.
      const auto projected_res = tour_resolutions(fit.projected, stepsize);
      r.mesh_linefit = triangulate(fit.projected, projected_res, o.triangulate);
      r.lines = std::move(fit.lines);
    });
  }
  return r;
}

}  // namespace helix::process
