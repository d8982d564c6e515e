#pragma once
/// Several scans registered into one map, end to end: the body of `helixscan register` (issue 19).
/// Reads each scan as `helixscan process` does (in the frame `helixscan convert` writes points
/// in), registers them (process/register/), and writes DIR/poses.json, DIR/poses.kitti.txt,
/// DIR/3dtk/scanNNN.{pose,frames}, DIR/map.ply and DIR/report.json.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "process/register/map_integration.hpp"
#include "process/register/register_scans.hpp"

namespace helix::app {

struct RegisterRequest {
  std::vector<std::string> inputs;  ///< two or more scans; the first is the world frame
  std::string output_dir;           ///< created if missing
  std::string rig;                  ///< raw helix scans: a profile in place of the recording's
  std::string init_poses;           ///< KITTI pose text, one line per scan; empty: none
  bool uos_poses = false;           ///< initial poses from the 3DTK .pose beside each scan
  bool noise = false;               ///< run the noise stage and leave the noisy cells out
  process::RegistrationOptions registration;
  process::MapOptions map;
};

/// Runs the registration and writes the outputs. Returns the report (DIR/report.json, schema
/// helixscan.registration/1) with its "outputs". Throws helix::Error: usage for bad options or
/// fewer than two inputs, input for unreadable scans or pose files, device for failed writes.
nlohmann::ordered_json run_registration(const RegisterRequest& request);

/// One line per scan and the output paths, for people.
std::string describe_registration(const nlohmann::ordered_json& report);

}  // namespace helix::app
