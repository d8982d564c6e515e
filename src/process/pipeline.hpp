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
#include "process/line_fit.hpp"
#include "process/noise.hpp"
#include "process/preprocess.hpp"
#include "process/resolution.hpp"
#include "process/segment.hpp"
#include "process/sharp_edges.hpp"
#include "process/triangulate.hpp"

namespace helix::process {

/// The stages in the only order they can run (each needs the ones its inputs come from).
enum class Stage { preprocess, resolution, noise, segment, triangulate, sharp_features, line_fit };

/// "preprocess", "resolution", "noise", "segment", "triangulate", "sharp_features", "line_fit".
std::string_view stage_name(Stage stage);
/// The stage of that name, or nullopt.
std::optional<Stage> stage_from_name(std::string_view name);

/// The sharp-feature stage's one parameter (the angle between neighbouring triangles' normals).
struct SharpFeatureOptions {
  double angle_rad = 0.5;  ///< SPEC §4: normals differing by more than 0.5 rad

  static const ParamTable<SharpFeatureOptions>& params();
};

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
/// Reads and parses a pipeline file; a missing file or invalid JSON is Error::usage naming it.
PipelineOptions read_pipeline_file(const std::string& path);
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

/// Runs the grid stages of `options.stages` (all but preprocess) on `grid`, which gains the
/// `noisy` and `segment` channels; `on_stage_done` (if set) is called after each stage. Throws
/// Error::usage for invalid options (see validate).
PipelineResult run_pipeline(Grid& grid, const PipelineOptions& options,
                            const std::function<void(Stage)>& on_stage_done = {});

}  // namespace helix::process
