#include "web/param_tables.hpp"

#include <nlohmann/json.hpp>

#include "core/acquisition_params.hpp"
#include "core/params_json.hpp"
#include "device/sim/sim_options.hpp"
#include "process/pipeline.hpp"

namespace helix::web {

nlohmann::json param_tables() {
  return {{"acquisition", AcquisitionParams::params().describe()},
          {"sim", sim::SimOptions::params().describe()},
          {"preprocess", process::PreprocessOptions::params().describe()},
          {"noise", process::NoiseOptions::params().describe()},
          {"segment", process::SegmentOptions::params().describe()},
          {"triangulate", process::TriangulateOptions::params().describe()},
          {"sharp_features", process::SharpFeatureOptions::params().describe()},
          {"line_fit", process::LineFitOptions::params().describe()}};
}

}  // namespace helix::web
