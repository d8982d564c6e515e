#include "app/pipeline_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace helix::app {

process::PipelineOptions read_pipeline_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error::usage(path, "cannot open the pipeline file");
  nlohmann::json list;
  try {
    list = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error::usage(path, std::string("not valid JSON: ") + e.what());
  }
  return process::parse_pipeline(list, path);
}

}  // namespace helix::app
