#pragma once
/// One scan processed into a folder: the body of `helixscan process`, also used by
/// `helixscan demo`.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "io/sensors/ouster_reader.hpp"
#include "process/pipeline.hpp"

namespace helix::cli {

struct ProcessRequest {
  std::string input;       ///< .hxs recording, the thesis' text, or a real-sensor organized scan
  std::string output_dir;  ///< created if missing
  std::string rig;         ///< empty: the recording's profile (ar4000-helical for text)
  std::string points_format = "ply";
  bool ascii = false;
  bool write_preprocessed = true;     ///< DIR/preprocessed.txt for a raw helix scan
  process::PipelineOptions pipeline;  ///< the defaults with the command line's flags on top
  std::string pipeline_file;          ///< --pipeline FILE.json: stages and options as data
  std::string segment_spec;           ///< --segment METHOD[:k=v,...]
  bool line_fit = false;              ///< --line-fit
  std::set<std::string> given_flags;  ///< stage flags the command line set (note_given_flags)
  io::OusterReadOptions ouster{};     ///< --frame: which frame of an Ouster capture
};

/// Adds the flags shared by `process` and `demo`: --rig, --format, --ascii, --no-preprocessed,
/// --pipeline, --segment, --line-fit and every stage's parameter table. `with_rig` is false where
/// the rig comes from elsewhere (the demo simulates with it).
void add_processing_flags(CLI::App& cmd, ProcessRequest& request, bool with_rig = true);

/// Records which stage flags `cmd` was given, so they override a --pipeline file's values. Call
/// from the subcommand's callback.
void note_given_flags(const CLI::App& cmd, ProcessRequest& request);

/// The pipeline to run: the --pipeline file (or the default stages) with the command line's
/// flags, --segment and --line-fit on top. Throws Error::usage naming the file, index and key.
process::PipelineOptions resolve_pipeline(const ProcessRequest& request);

/// Reads the scan, runs the pipeline (preprocessing first for raw helix input) and writes
/// DIR/report.json, DIR/points.<format>, DIR/mesh.ply, DIR/mesh-linefit.ply (with line fitting)
/// and, for a raw helix scan, DIR/preprocessed.txt (unless !write_preprocessed). Returns the report
/// (SPEC §4.1) with its "outputs".
nlohmann::ordered_json run_processing(const ProcessRequest& request);

/// The human summary of a `run_processing` report: one line, then the output paths.
std::string describe_processing(const nlohmann::ordered_json& report);

}  // namespace helix::cli
