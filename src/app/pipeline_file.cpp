#include "app/pipeline_file.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_read.hpp"

namespace helix::app {

process::PipelineOptions read_pipeline_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::usage(path, "cannot open the pipeline file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // Depth-limited (core/json_read.hpp); a pipeline's errors are usage errors (exit 2).
  return process::parse_pipeline(parse_json(text, path, "", ErrorKind::usage), path);
}

}  // namespace helix::app
