#pragma once
/// One simulated scan, recorded: the body of `helixscan simulate`, also used by `helixscan demo`.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "core/acquisition_params.hpp"
#include "device/sim/scene/optics.hpp"
#include "device/sim/sim_options.hpp"

namespace helix::cli {

struct SimulateRequest {
  std::string scene;   ///< built-in scene name or scene file
  std::string output;  ///< FILE.hxs or FILE.txt
  std::string truth;   ///< ground-truth file, or empty for none
  std::string rig = "ar4000-helical";
  bool sampling_time_given = false;  ///< false: derive it from the vertical range (2.4.10)
  AcquisitionParams params;
  sim::SimOptions sim;
  sim::OpticsOptions optics;
};

/// Adds the flags shared by `simulate` and `demo`: --rig and the acquisition, simulator and
/// sensor-optics parameter tables. The caller sets `sampling_time_given` in its callback.
void add_simulation_flags(CLI::App& cmd, SimulateRequest& request);

/// Validates the request, runs the virtual rig as fast as possible into the output (and the truth
/// file), with a progress bar on a terminal. Returns the SPEC §8 summary object (`received`,
/// `written`, `dropped`, `gaps`, `jumps`, `tours`, `actual_sample_rate_hz`, `output`, ...).
nlohmann::json run_simulation(SimulateRequest request);

/// The one-line human summary of a `run_simulation` result.
std::string describe_simulation(const nlohmann::json& summary);

}  // namespace helix::cli
