#pragma once
/// The processing pipeline of 3.3.2 over any organized grid: resolutions per tour → noisy points
/// → segmentation and objects → triangulation → sharp features → (line fit + re-mesh), each stage
/// optional, timed, with its options from the stage's own ParamTable. Preprocessing (3.3.1) is the
/// caller's: it turns raw helix samples into the grid this runs on.

#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/grid.hpp"
#include "core/mesh.hpp"
#include "core/params.hpp"
#include "process/mesh/line_fit.hpp"
#include "process/mesh/sharp_edges.hpp"
#include "process/mesh/triangulate.hpp"
#include "process/noise/noise.hpp"
#include "process/preprocess/preprocess.hpp"
#include "process/preprocess/resolution.hpp"
#include "process/segment/segment.hpp"
#include "process/stage.hpp"
#include "process/stage_registry.hpp"

namespace helix::process {

/// Every stage's options and which stages run. Resolutions use triangulate.stepsize (Eq. 3.26's
/// α = s × 2π/6152); the line-fit stage re-meshes with the triangulate options.
struct PipelineOptions {
  PreprocessOptions preprocess;
  NoiseOptions noise;
  SegmentOptions segment;
  TriangulateOptions triangulate;
  SharpFeatureOptions sharp_features;
  LineFitOptions line_fit;
  std::vector<Stage> stages = default_stages();

  /// preprocess → resolution → noise → segment → triangulate → sharp_features (→ line_fit).
  static std::vector<Stage> default_stages(bool line_fit = false);
  bool runs(Stage stage) const;
};

/// Throws Error::usage naming `where`, the stage and the parameter for an option outside its
/// range, and for a stage list out of order, repeated, or missing a stage another needs.
void validate(const PipelineOptions& options, const std::string& where = "pipeline");

/// A pipeline as data: a JSON list of {"stage": NAME, KEY: VALUE ...} whose keys are that stage's
/// ParamTable keys; unlisted stages do not run, unlisted keys keep their defaults. Errors are
/// Error::usage naming `source`, the list index and the stage ("p.json[2] (noise)") and the key.
PipelineOptions parse_pipeline(const nlohmann::json& list, const std::string& source);
/// Sets in `o` the options of one pipeline entry {"stage": NAME, KEY: VALUE...} and returns its
/// stage. Errors are Error::usage naming `index` ("p.json[2]"), the stage and the key.
Stage apply_pipeline_entry(PipelineOptions& o, const nlohmann::json& entry,
                           const std::string& index);
/// The options as a pipeline list that parse_pipeline reads back to the same options.
nlohmann::json pipeline_to_json(const PipelineOptions& options);

/// What the stages found. Absent optionals are stages that did not run.
struct PipelineResult {
  std::uint64_t range_filtered = 0;        ///< points the range filter removed (preprocess options)
  std::vector<TourResolution> resolution;  ///< with triangulate.stepsize (the report's)
  std::optional<NoiseResult> noise;
  std::optional<SegmentResult> segmentation;
  std::optional<Mesh> mesh;  ///< with sharp_edges and corners when that stage ran
  std::optional<std::vector<TourLine>> lines;
  std::optional<Mesh> mesh_linefit;  ///< re-meshed from the points projected on their lines
  std::vector<std::pair<std::string, double>> timing_ms;  ///< stage name → wall time, in run order
};

/// What a stage's run reads and writes: the grid, the options, the results so far.
struct StageRun {
  Grid& grid;
  const PipelineOptions& options;
  PipelineResult& result;
  /// Noise compares each point with its immediate neighbours: the resolutions of stepsize 1 when
  /// the mesh's stepsize is another (the resolution stage fills it then).
  std::vector<TourResolution> resolution_step1;
};

/// Runs the grid stages of `options.stages` (all but preprocess) on `grid`, which gains the
/// `noisy` and `segment` channels; `on_stage_done` (if set) is called after each stage. Throws
/// Error::usage for invalid options (see validate).
PipelineResult run_pipeline(Grid& grid, const PipelineOptions& options,
                            const std::function<void(Stage)>& on_stage_done = {});

}  // namespace helix::process
