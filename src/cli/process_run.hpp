#pragma once
/// One raw scan processed into a folder: the body of `helixscan process`, also used by
/// `helixscan demo`.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "process/preprocess.hpp"

namespace helix::cli {

struct ProcessRequest {
  std::string input;       ///< .hxs recording or the thesis' text
  std::string output_dir;  ///< created if missing
  std::string rig;         ///< empty: the recording's profile (ar4000-helical for text)
  std::string points_format = "ply";
  bool ascii = false;
  process::PreprocessOptions preprocess;
};

/// Adds the flags shared by `process` and `demo`: --rig, --format, --ascii and the preprocessing
/// parameter table. `with_rig` is false where the rig comes from elsewhere (the demo simulates
/// with it).
void add_processing_flags(CLI::App& cmd, ProcessRequest& request, bool with_rig = true);

/// Reads, preprocesses (3.3.1) and writes DIR/report.json, DIR/points.<format> and
/// DIR/preprocessed.txt. Returns the report (SPEC §4.1) with its "outputs".
nlohmann::ordered_json run_processing(const ProcessRequest& request);

/// The human summary of a `run_processing` report: one line, then the output paths.
std::string describe_processing(const nlohmann::ordered_json& report);

}  // namespace helix::cli
