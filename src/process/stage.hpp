#pragma once
/// One processing stage as everything that runs or describes stages sees it: the pipeline (order,
/// needs, run), the pipeline JSON, the CLI flags, the web form and the report. Each stage defines
/// its StageDef once, beside its code (e.g. noise/noise.cpp's noise_stage()); the registry
/// (process/stage_registry.hpp) lists them in run order.

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace helix::process {

/// The stages in the only order they can run (each needs the ones its inputs come from).
enum class Stage { preprocess, resolution, noise, segment, triangulate, sharp_features, line_fit };

struct PipelineOptions;
struct PipelineResult;
struct StageRun;

/// A stage's ParamTable bound to where its options live in PipelineOptions, for code that does
/// not know the options' type.
class StageParams {
 public:
  virtual ~StageParams() = default;
  /// The table's owner ("noise"): the prefix of its parameters in messages.
  virtual const std::string& owner() const = 0;
  /// Every parameter bound to its value in `o` (CLI flags, the "given flags" overlay).
  virtual std::vector<BoundParam> bind(PipelineOptions& o) const = 0;
  /// Throws Error::usage naming the parameter for a value outside its range.
  virtual void validate(const PipelineOptions& o) const = 0;
  /// Sets the keys of `keys` (a JSON object); errors name `where` and the key.
  virtual void apply_json(PipelineOptions& o, const nlohmann::json& keys,
                          const std::string& where) const = 0;
  virtual nlohmann::json to_json(const PipelineOptions& o) const = 0;
  /// The table for the web form (ParamTable::describe).
  virtual nlohmann::json describe() const = 0;
};

/// The report gives lengths in millimetres (SPEC §4.1); the stages compute in metres.
inline constexpr double kMmPerM = 1000.0;

/// The report's section(s) of a stage that ran, added to `report` (SPEC §4.1, lengths in mm).
using ReportSection = void (*)(nlohmann::ordered_json& report, const PipelineOptions& options,
                               const PipelineResult& result);

struct StageDef {
  Stage stage = Stage::preprocess;
  std::string name;        ///< in the pipeline JSON, the report's timing_ms and messages
  std::string help_group;  ///< the CLI help's title for its flags (e.g. "Noisy points (3.30-3.31)")
  std::optional<Stage> needs;                 ///< the stage whose output it reads
  bool on_by_default = true;                  ///< in PipelineOptions::default_stages()
  std::unique_ptr<const StageParams> params;  ///< null: no options of its own
  std::string why_no_options;                 ///< said when options are given to one without
  void (*run)(StageRun&) = nullptr;           ///< null: runs before the grid exists (preprocessing)
  ReportSection report = nullptr;             ///< null: no section of its own
};

}  // namespace helix::process
