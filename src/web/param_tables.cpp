#include "web/param_tables.hpp"

#include "core/acquisition_params.hpp"
#include "device/sim/sim_options.hpp"
#include "process/preprocess.hpp"

namespace helix::web {

nlohmann::json param_tables() {
  return {{"acquisition", AcquisitionParams::params().describe()},
          {"sim", sim::SimOptions::params().describe()},
          {"preprocess", process::PreprocessOptions::params().describe()}};
}

}  // namespace helix::web
