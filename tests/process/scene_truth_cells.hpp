#pragma once
// The virtual rig's chapter-4 scenes as the processing tests use them: `helixscan simulate
// --truth` (the built binary, as a user runs it), the recording preprocessed into a grid, and per
// cell the surface all its samples hit (as tests/cli/test_end_to_end.cpp places samples).

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_run.hpp"
#include "core/grid.hpp"
#include "device/sim/scene/truth.hpp"
#include "io/hxs/hxs_reader.hpp"
#include "process/preprocess.hpp"

namespace helix::testing {

struct SimulatedScan {
  Grid grid;
  sim::TruthFile truth;
  std::vector<std::int32_t> cell_surface;  ///< −1 nothing / no point, −3 mixed or disagreeing

  /// The object name of the cell's surface, "" when none.
  std::string object_of(std::size_t k) const {
    const std::int32_t s = cell_surface[k];
    return s < 0 ? std::string() : truth.surfaces.at(static_cast<std::size_t>(s)).object;
  }
  const sim::SurfaceTruth* surface(const std::string& object) const {
    for (const auto& s : truth.surfaces)
      if (s.object == object) return &s;
    return nullptr;
  }
};

/// A scratch folder named after the scene (parameterised test names hold '/').
inline std::string scene_dir(const std::string& scene) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "helixscan-segment" / scene;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline SimulatedScan simulate_scene(const std::string& scene, const std::string& args = "") {
  const std::string dir = scene_dir(scene);
  const std::string hxs = dir + "/scan.hxs", truth_path = dir + "/scan.truth";
  const std::string cmd = std::string(HELIXSCAN_BIN) + " simulate --scene " + scene + " " + args +
                          " -o " + hxs + " --truth " + truth_path + " >" + dir + "/out 2>" + dir +
                          "/err";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << test::slurp(dir + "/err");
  const io::RecordingContents rec = io::read_recording(hxs);
  SimulatedScan s;
  s.truth = sim::read_truth(truth_path);
  process::PreprocessResult pre = process::preprocess(rec.samples, rec.header.rig);
  s.grid = std::move(pre.grid);
  const Grid& g = s.grid;
  s.cell_surface.assign(g.size(), -2);
  std::size_t row = 0;
  std::uint32_t last = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const Sample& smp = rec.samples[i];
    if (smp.status & sample_status::kEncoderUnknown) continue;
    if (last != 0 && smp.raw_e1 < last) ++row;
    last = smp.raw_e1;
    if (smp.range_m <= 0) continue;
    std::int32_t& c = s.cell_surface[row * g.cols() + (smp.raw_e1 - 1)];
    const std::int32_t id = s.truth.samples.mixed[i] ? -3 : s.truth.samples.surface_id[i];
    c = c == -2 || c == id ? id : -3;
  }
  const auto valid = g.get<std::uint8_t>(channel::kValid);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (!valid[k] || s.cell_surface[k] == -2) s.cell_surface[k] = -1;
  return s;
}

}  // namespace helix::testing
