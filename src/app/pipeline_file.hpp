#pragma once
/// A pipeline file (`--pipeline FILE.json`, docs/processing.md): the list format of
/// process::parse_pipeline, read from disk.

#include <string>

#include "process/pipeline.hpp"

namespace helix::app {

/// Reads and parses a pipeline file; a missing file or invalid JSON is Error::usage naming it.
process::PipelineOptions read_pipeline_file(const std::string& path);

}  // namespace helix::app
