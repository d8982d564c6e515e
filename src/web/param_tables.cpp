#include "web/param_tables.hpp"

#include <nlohmann/json.hpp>

#include "core/acquisition_params.hpp"
#include "core/params_json.hpp"
#include "device/sim/sim_options.hpp"
#include "process/stage_registry.hpp"

namespace helix::web {

nlohmann::json param_tables() {
  nlohmann::json tables = {{"acquisition", AcquisitionParams::params().describe()},
                           {"sim", sim::SimOptions::params().describe()}};
  for (const process::StageDef* def : process::registered_stages())
    if (def->params) tables[def->name] = def->params->describe();
  return tables;
}

}  // namespace helix::web
